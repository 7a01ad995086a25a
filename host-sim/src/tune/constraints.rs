//! What makes a gain set unacceptable to the tuner, checked in this order: not stable by
//! Matignon's criterion (Lemma 1 on eq. 40, with the derivative roll-off when the scenario has
//! one) at some stiffness — rejected before any simulation —;
//! the simulated run diverged; a controller or actuator limit was active in more than a small
//! share of the samples (the run left the unsaturated regime the gains are meant for; a few
//! samples are tolerated because the paper's own gains hit the impedance velocity bound for a
//! few milliseconds at first contact, through the derivative's response to the force step);
//! the overshoot exceeded the bound (by default the contact transient's, before the error window:
//! the paper's meaning; `OvershootScope::Run` bounds the peak excess anywhere in the run).
//!
//! An unacceptable gain set costs [`INFEASIBLE`] × (1 + severity), far above any acceptable
//! cost (an acceptable cost is the normalized score, about 1 for the paper's gains), and ordered
//! so that the swarm is still pulled towards the acceptable region: a small overshoot excess is
//! better than saturation, which is better than divergence, which is better than instability.

use crate::experiment::{Gains, LoopModel, StiffnessRange};
use crate::tune::objective::Outcome;
use foaic::stability::matignon;
use std::fmt;

/// Base cost of an unacceptable gain set.
pub const INFEASIBLE: f64 = 1e3;

/// The constraints of a tuning run.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraints {
    /// Largest acceptable overshoot, % (`None`: no bound).
    pub max_overshoot_pct: Option<f64>,
    /// Which overshoot the bound applies to.
    pub overshoot_scope: OvershootScope,
    /// Largest acceptable share (0–1) of samples with a controller or actuator limit active
    /// (`None`: no bound).
    pub max_saturated_fraction: Option<f64>,
    /// Stiffnesses (N/m) at which Matignon's criterion must hold besides each case's own.
    pub stability_stiffness: Vec<f64>,
}

impl Default for Constraints {
    /// Contact overshoot ≤ 1 % (the paper calls FOAIC's overshoot "almost none"; 1 % of f_r is
    /// below the 2 % settling band, so a tuned set never leaves it at contact); limits active in at most 1 % of the samples
    /// (50 ms of a 5 s run: an order of magnitude more than the paper's gains need at contact);
    /// no extra stiffnesses.
    fn default() -> Self {
        Self {
            max_overshoot_pct: Some(1.0),
            overshoot_scope: OvershootScope::Contact,
            max_saturated_fraction: Some(0.01),
            stability_stiffness: Vec::new(),
        }
    }
}

impl Constraints {
    /// Adds 8 log-spaced samples of `range` to the stiffnesses checked for stability.
    pub fn with_stability_range(mut self, range: StiffnessRange) -> Self {
        self.stability_stiffness.extend(range.samples(8));
        self
    }
}

/// Where the overshoot bound applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OvershootScope {
    /// The contact transient, before the error window opens (the paper's "overshoot during
    /// contact"; the contact overshoot of the metrics module).
    Contact,
    /// Anywhere in the run: also bounds every tracking peak on a moving surface.
    Run,
}

impl OvershootScope {
    /// The CLI name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Contact => "contact",
            Self::Run => "run",
        }
    }

    /// The overshoot of `o` this scope bounds, %.
    pub fn of(self, o: &Outcome) -> f64 {
        match self {
            Self::Contact => o.contact_overshoot_pct,
            Self::Run => o.overshoot_pct,
        }
    }
}

/// Why a gain set was rejected.
#[derive(Debug, Clone, PartialEq)]
pub enum Violation {
    /// Matignon's criterion fails at `k_e` (N/m) with margin `margin` (rad, ≤ 0).
    Unstable {
        /// Stiffness, N/m.
        k_e: f64,
        /// Matignon margin, rad.
        margin: f64,
    },
    /// The check itself failed (e.g. the root finder did not converge); the message says why.
    Unchecked(String),
    /// The simulated run produced a non-finite force.
    Diverged,
    /// A controller or actuator limit was active in a share `fraction` (0–1) of the samples,
    /// above the bound `max`.
    Saturated {
        /// Measured share.
        fraction: f64,
        /// Bound.
        max: f64,
    },
    /// The overshoot `pct` (%) exceeded the bound `max` (%).
    Overshoot {
        /// Measured overshoot, %.
        pct: f64,
        /// Bound, %.
        max: f64,
        /// Which overshoot.
        scope: OvershootScope,
    },
}

impl Violation {
    /// The cost of a gain set rejected for this reason.
    pub fn cost(&self) -> f64 {
        let severity = match self {
            Self::Overshoot { pct, max, .. } => ((pct - max) / 100.0).clamp(0.0, 1.0),
            Self::Saturated { .. } => 1.5,
            Self::Diverged => 2.5,
            Self::Unchecked(_) => 3.5,
            Self::Unstable { margin, .. } => 4.0 + (-margin).clamp(0.0, 1.0),
        };
        INFEASIBLE * (1.0 + severity)
    }
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unstable { k_e, margin } => write!(
                f,
                "unstable by Matignon at k_e = {k_e:.0} N/m (margin {margin:.4} rad)"
            ),
            Self::Unchecked(why) => write!(f, "stability not checkable: {why}"),
            Self::Diverged => f.write_str("the simulation diverged"),
            Self::Saturated { fraction, max } => write!(
                f,
                "a controller or actuator limit was active in {:.2} % of the samples (bound {:.2} %)",
                100.0 * fraction,
                100.0 * max
            ),
            Self::Overshoot { pct, max, scope } => {
                let what = match scope {
                    OvershootScope::Contact => "contact overshoot",
                    OvershootScope::Run => "overshoot (anywhere in the run)",
                };
                write!(f, "{what} {pct:.3} % above the bound {max} %")
            }
        }
    }
}

/// Matignon's criterion for `gains` in `model` (impedance and derivative roll-off) at every
/// stiffness of `k_e`.
pub fn stability_violation(
    gains: &Gains,
    model: &LoopModel,
    k_e: impl IntoIterator<Item = f64>,
) -> Option<Violation> {
    for k in k_e {
        match matignon(&gains.loop_parameters(model, k)) {
            Ok(v) if v.stable => {}
            Ok(v) => {
                return Some(Violation::Unstable {
                    k_e: k,
                    margin: v.margin,
                })
            }
            Err(e) => return Some(Violation::Unchecked(format!("{e} at k_e = {k} N/m"))),
        }
    }
    None
}

/// The first constraint a simulated run breaks, if any.
pub fn run_violation(o: &Outcome, c: &Constraints) -> Option<Violation> {
    if o.diverged() {
        return Some(Violation::Diverged);
    }
    if let Some(max) = c.max_saturated_fraction {
        if o.saturated_fraction > max {
            return Some(Violation::Saturated {
                fraction: o.saturated_fraction,
                max,
            });
        }
    }
    let pct = c.overshoot_scope.of(o);
    match c.max_overshoot_pct {
        Some(max) if pct > max => Some(Violation::Overshoot {
            pct,
            max,
            scope: c.overshoot_scope,
        }),
        _ => None,
    }
}
