//! Automatic tuning of the FOAIC's FOPID gains (kp, ki, kd, λ, μ of eq. 36/37) by a
//! derivative-free global search, every evaluation a full closed-loop simulation.
//!
//! - [`gains`]: the search box over the gain set ([`crate::experiment::Gains`]) and the
//!   optimizer's coordinates;
//! - [`objective`]: what one run scores (MSE of eq. 45, ITAE) and how cases combine (worst, mean);
//! - [`constraints`]: what makes a gain set unacceptable (Matignon-unstable, diverged, saturated,
//!   too much overshoot) and the penalty that steers the search away from it;
//! - [`search`]: the [`search::Evaluate`] interface the simulator implements, and the search:
//!   argmin's particle swarm (every swarm generation simulated in parallel with rayon), then
//!   argmin's Nelder–Mead on (kp, ki, kd) from the best point;
//! - [`cutoff`] and [`online`]: runs that keep no trace and stop once their candidate's cost is
//!   decided, without changing what the search visits or finds; [`reuse`]: a run asked for
//!   twice in one tuning is simulated once.

pub mod command;
pub mod constraints;
pub mod cutoff;
pub mod gains;
pub mod objective;
pub mod online;
pub mod reuse;
pub mod search;
pub mod simulated;

pub use constraints::{Constraints, OvershootScope, Violation};
pub use gains::SearchBox;
pub use objective::{Aggregate, Objective, Outcome};
pub use search::{tune, CaseResult, Evaluate, Normalization, Settings, TuneReport};
