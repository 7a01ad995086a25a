//! Stability tools for the FOAIC loop of Section 4.2 on top of the core's checks
//! ([`foaic::stability::routh_hurwitz`] on eq. 42/43, [`foaic::stability::matignon`] on eq. 40,
//! both with the FOPID's derivative roll-off `1/(1 + s/ω_r)` when the scenario's FOAIC uses one):
//! verdicts over a stiffness range ([`range`]), the stability boundary in `ki` and its crossing
//! frequency by D-decomposition ([`boundary`]), and two-gain stability maps ([`map`]).
//!
//! Every check here is the paper's linear model: ideal position control (x = x_d), a purely
//! elastic environment f_e = k_e (x − x_e), frozen environment estimates and exact fractional
//! operators in continuous time (the roll-off included, the Oustaloup band not). The sampled,
//! Oustaloup-approximated loop the simulator runs can differ near the boundary;
//! `host-sim/tests/stability_simulated.rs` and TUNING.md measure by how much.

pub mod boundary;
pub mod command;
pub mod map;
pub mod plot;
pub mod range;

pub use boundary::{critical_ki, Crossing};
pub use map::{MapAxis, StabilityMap};
pub use range::{check_range, RangeReport, StiffnessVerdict};
