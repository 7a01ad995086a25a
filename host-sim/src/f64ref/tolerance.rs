//! The tolerance file of the conformance tests (`fixtures/tolerances.toml`): per signal an
//! absolute and a relative bound on the rms and the max deviation, each with its reason; the
//! known exceptions by name with theirs; and the regression bounds, at the measured level of
//! each group of runs plus a stated headroom. An exception or regression bound that matches no
//! run is an error ([`Tolerances::check_all_used`]): a bound that judges nothing hides a
//! renamed run or a fixed problem.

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

/// Relative bounds of one signal in a [`Regression`] (fractions of the signal's scale; the
/// absolute part is the signal's resolution floor).
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RegressionBound {
    /// Bound on the rms deviation, relative part.
    pub rms_rel: f64,
    /// Bound on the max deviation, relative part.
    pub max_rel: f64,
}

/// Bounds at the measured level of a group of runs, so that a regression far inside the
/// goal's bounds still fails. Checked in addition to the signal bounds (or the exception).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Regression {
    /// Runs concerned, as [`Exception::name`] (one `*`).
    pub name: String,
    /// Bounds of the contact force.
    pub f_e: RegressionBound,
    /// Bounds of the commanded position.
    pub x_d: RegressionBound,
    /// The measured figures behind the bounds.
    pub reason: String,
}

impl Regression {
    /// The bounds of each signal, by its name in `tolerances.toml`.
    pub fn bounds(&self) -> [(&'static str, RegressionBound); 2] {
        [("f_e", self.f_e), ("x_d", self.x_d)]
    }

    /// The bounds of `signal` (`f_e` or `x_d`), if it is one of the two.
    pub fn bound(&self, signal: &str) -> Option<RegressionBound> {
        self.bounds()
            .into_iter()
            .find(|(name, _)| *name == signal)
            .map(|(_, b)| b)
    }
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
    /// Regression bounds.
    #[serde(default)]
    pub regressions: Vec<Regression>,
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

    /// The first regression bounds matching run `name`, if any are listed.
    pub fn regression(&self, name: &str) -> Option<&Regression> {
        self.regressions.iter().find(|r| matches(&r.name, name))
    }

    /// Checks that every exception and every regression bound is the one chosen for at least
    /// one of `runs` (every run the conformance tests judge, by name) and one of the file's
    /// signals (a regression bound: one run that is compared, not `skip`ped). An entry that
    /// matches no run, or only runs for which an earlier entry is chosen, judges nothing.
    ///
    /// # Errors
    /// Names every unused entry.
    pub fn check_all_used(&self, runs: &[String]) -> Result<()> {
        let pairs = || {
            runs.iter()
                .flat_map(|r| self.signals.keys().map(move |s| (r.as_str(), s.as_str())))
        };
        let mut unused: Vec<String> = self
            .exceptions
            .iter()
            .filter(|e| {
                !pairs().any(|(r, s)| self.exception(r, s).is_some_and(|f| std::ptr::eq(f, *e)))
            })
            .map(|e| format!("exception `{}` ({})", e.name, e.signal))
            .collect();
        // A run that is not compared (`skip` for every signal) is judged by no regression bound.
        let compared = || {
            runs.iter().filter(|r| {
                self.signals
                    .keys()
                    .any(|s| !self.exception(r, s).is_some_and(|e| e.skip))
            })
        };
        unused.extend(
            self.regressions
                .iter()
                .filter(|g| {
                    !compared().any(|r| self.regression(r).is_some_and(|f| std::ptr::eq(f, *g)))
                })
                .map(|g| format!("regression bound `{}`", g.name)),
        );
        anyhow::ensure!(
            unused.is_empty(),
            "tolerances.toml: these entries match no run the conformance tests judge (or only \
             runs an earlier entry already decides): {}",
            unused.join(", ")
        );
        Ok(())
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
    use super::{matches, Tolerances};

    #[test]
    fn an_entry_that_decides_no_run_is_an_error() {
        let text = |extra: &str| {
            format!(
                "[signals.f_e]\nscale = \"s\"\nsettle = 0.1\nsettle_reason = \"r\"\n\
                 switch_skip = 0.0\nswitch_skip_reason = \"r\"\n\
                 rms = {{ abs = 0.0, abs_reason = \"r\", rel = 0.1, rel_reason = \"r\" }}\n\
                 max = {{ abs = 0.0, abs_reason = \"r\", rel = 0.1, rel_reason = \"r\" }}\n\
                 {extra}"
            )
        };
        let exception = |name: &str| {
            format!(
                "[[exceptions]]\nname = \"{name}\"\nsignal = \"f_e\"\nmax_rel = 0.2\nreason = \"r\"\n"
            )
        };
        let regression = |name: &str| {
            format!(
                "[[regressions]]\nname = \"{name}\"\nreason = \"r\"\n\
                 f_e = {{ rms_rel = 0.01, max_rel = 0.01 }}\nx_d = {{ rms_rel = 0.01, max_rel = 0.01 }}\n"
            )
        };
        let runs = ["ideal/a.cic".to_owned(), "ideal/b.cic".to_owned()];
        let parse = |t: String| toml::from_str::<Tolerances>(&t).unwrap();
        let used = parse(text(
            &(exception("ideal/a.cic") + &regression("ideal/*.cic")),
        ));
        assert!(used.check_all_used(&runs).is_ok());
        // No such run.
        let e = parse(text(&exception("ideal/c.cic")))
            .check_all_used(&runs)
            .unwrap_err();
        assert!(
            e.to_string().contains("exception `ideal/c.cic` (f_e)"),
            "{e}"
        );
        // Shadowed by an earlier entry for the only run it matches.
        let e = parse(text(
            &(exception("ideal/*.cic") + &exception("ideal/b.cic")),
        ))
        .check_all_used(&runs)
        .unwrap_err();
        assert!(e.to_string().contains("exception `ideal/b.cic`"), "{e}");
        assert!(!e.to_string().contains("`ideal/*.cic`"), "{e}");
        // A regression bound of runs that are not compared.
        let skip =
            "[[exceptions]]\nname = \"ideal/*\"\nsignal = \"f_e\"\nskip = true\nreason = \"r\"\n";
        let e = parse(text(&(skip.to_owned() + &regression("ideal/*.cic"))))
            .check_all_used(&runs)
            .unwrap_err();
        assert!(
            e.to_string().contains("regression bound `ideal/*.cic`"),
            "{e}"
        );
    }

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
