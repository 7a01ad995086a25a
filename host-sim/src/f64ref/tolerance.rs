//! The tolerance file of the conformance tests (`fixtures/tolerances.toml`): per signal an
//! absolute and a relative bound on the rms and the max deviation, each with its reason, and
//! the known exceptions by name with theirs.

use anyhow::{Context, Result};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// A bound `abs + rel · scale` on one figure, with the reasons for both numbers.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Bound {
    /// Absolute part, in the signal's unit.
    pub abs: f64,
    /// Why the absolute part is that number.
    pub abs_reason: String,
    /// Relative part, a fraction of the signal's scale (see [`SignalTolerance::scale`]).
    pub rel: f64,
    /// Why the relative part is that number.
    pub rel_reason: String,
}

impl Bound {
    /// The bound for a run whose scale is `scale`.
    pub fn limit(&self, scale: f64) -> f64 {
        self.abs + self.rel * scale
    }
}

/// Tolerances of one signal.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SignalTolerance {
    /// What the relative bounds are fractions of (a sentence; the code computes it).
    pub scale: String,
    /// Bound on the rms deviation over the whole run.
    pub rms: Bound,
    /// Bound on the max deviation after `settle` seconds.
    pub max: Bound,
    /// Start of the max window, s.
    pub settle: f64,
    /// Why the max window starts there.
    pub settle_reason: String,
    /// Width of the window left out of both figures at each step of the desired force f_r, s.
    pub switch_skip: f64,
    /// Why.
    pub switch_skip_reason: String,
}

/// A run whose figures are allowed to exceed the signal bounds, with the measured reason.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Exception {
    /// `<plant>/<scenario>.<strategy>`, for example `ideal/sine-constant.cic`; one `*` matches
    /// any run of characters (`ideal/*-step.foaic`).
    pub name: String,
    /// Signal concerned (`f_e` or `x_d`).
    pub signal: String,
    /// Replacement rms bound (relative part of the scale), if any.
    pub rms_rel: Option<f64>,
    /// Replacement max bound (relative part of the scale), if any.
    pub max_rel: Option<f64>,
    /// The run is not compared at all (its reference is not a reference), if true.
    #[serde(default)]
    pub skip: bool,
    /// Why, with the measurement that shows it.
    pub reason: String,
}

/// The whole file.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Tolerances {
    /// Per-signal tolerances (`f_e`, `x_d`).
    pub signals: BTreeMap<String, SignalTolerance>,
    /// Known exceptions.
    #[serde(default)]
    pub exceptions: Vec<Exception>,
}

impl Tolerances {
    /// Reads and parses a tolerance file.
    ///
    /// # Errors
    /// A missing file or invalid TOML, naming the file and the key.
    pub fn read(path: &Path) -> Result<Self> {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        toml::from_str(&text).with_context(|| format!("parsing {}", path.display()))
    }

    /// The tolerance of `signal`.
    ///
    /// # Errors
    /// A signal the file does not list.
    pub fn signal(&self, signal: &str) -> Result<&SignalTolerance> {
        self.signals
            .get(signal)
            .with_context(|| format!("tolerances.toml has no [signals.{signal}]"))
    }

    /// The first exception matching run `name` and `signal`, if one is listed.
    pub fn exception(&self, name: &str, signal: &str) -> Option<&Exception> {
        self.exceptions
            .iter()
            .find(|e| e.signal == signal && matches(&e.name, name))
    }
}

/// Whether `name` matches `pattern` (at most one `*`, matching any run of characters).
fn matches(pattern: &str, name: &str) -> bool {
    match pattern.split_once('*') {
        None => pattern == name,
        Some((head, tail)) => {
            name.len() >= head.len() + tail.len() && name.starts_with(head) && name.ends_with(tail)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::matches;

    #[test]
    fn wildcard_matches_one_run_of_characters() {
        assert!(matches("ideal/*-step.foaic", "ideal/force-step.foaic"));
        assert!(!matches("ideal/*-step.foaic", "ideal/force-step.aic"));
        assert!(!matches(
            "ideal/*-step.foaic",
            "ideal-unbounded/force-step.foaic"
        ));
        assert!(matches(
            "ideal/plane-constant.cic",
            "ideal/plane-constant.cic"
        ));
        assert!(!matches("ab*ba", "aba"));
    }
}
