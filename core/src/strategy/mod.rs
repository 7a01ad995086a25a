//! The interface every force-tracking strategy (CIC, AIC, VIC, FOAIC) implements, and the
//! per-sample measurement and command types it exchanges with the position loop.
//!
//! Sign conventions along the contact axis (paper, Section 3.1): `x` grows *into* the surface,
//! the contact force `f_e = k_e (x − x_e)` is positive while pressing (eq. 6), `Δf = f_r − f_e`
//! (eq. 37) and `Δx = x_d − x_r`.
//!
//! | strategy | reference `x_r` | force law `u(Δf)` | source |
//! |---|---|---|---|
//! | [`Cic`] | fixed, eq. 14 with the initial estimates | `Δf` | paper, Section 3.1 |
//! | [`Aic`] | adaptive, eq. 24 | `Δf` | reconstruction of ref. \[20\] |
//! | [`Vic`] | adaptive, eq. 24 | `Δf + bΦ`, `k = 0` (variable damping) | Duan et al. 2018, for ref. \[22\] |
//! | [`Foaic`] | adaptive, eq. 24 | FOPID of `Δf`, eq. 37 | the paper, Section 4 |

mod aic;
mod cic;
pub mod conditioning;
mod foaic;
mod loop_core;
mod vic;

use crate::safety::Mode;

pub use aic::{Aic, AicCoefficients, AicConfig, AicState};
pub use cic::{Cic, CicCoefficients, CicConfig, CicState};
pub use conditioning::Applied;
pub use foaic::{Foaic, FoaicCoefficients, FoaicConfig, FoaicOnMeasurement, FoaicState};
pub use vic::{Vic, VicCoefficients, VicConfig, VicState};

/// One control sample: what the strategy reads from the sensors and the task.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Sample {
    /// Measured contact force `f_e` along the contact axis, N (positive while pressing).
    pub f_e: f32,
    /// Measured end-effector position `x` along the contact axis, m.
    pub x: f32,
    /// Desired contact force `f_r`, N.
    pub f_r: f32,
}

/// What a strategy commands for one sample, with the internals worth logging.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Command {
    /// Commanded position `x_d = x_r + Δx` for the inner position loop, m (eq. 3).
    pub x_d: f32,
    /// Reference trajectory `x_r`, m (eq. 14 with fixed estimates for CIC, eq. 24 otherwise).
    pub x_r: f32,
    /// Current stiffness estimate `k̂_e`, N/m (the fixed initial value for CIC).
    pub k_e_hat: f32,
    /// Current surface-position estimate `x̂_e`, m (the fixed initial value for CIC).
    pub x_e_hat: f32,
    /// Force input `u` of the impedance model (eq. 4 / 37), N.
    pub u: f32,
    /// Flags describing this sample.
    pub status: Status,
}

/// Flags of one sample. All `false` is a normal sample out of contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Status {
    /// The measured force exceeded the contact threshold of the estimator's gating (or is
    /// positive when no gating is configured).
    pub in_contact: bool,
    /// A displacement, velocity, output or estimator bound was active in this sample.
    pub saturated: bool,
    /// Why this sample was rejected, if it was (the last good command was held).
    pub rejected: Option<Rejection>,
    /// The supervisor's mode ([`crate::safety::Mode`]) behind [`crate::guard::Guarded`];
    /// `None` from a strategy that is not guarded.
    pub mode: Option<Mode>,
}

impl Status {
    /// `true` in a protective mode of the supervisor (overload, retracting, released-holding,
    /// faulted): the strategy no longer drives the command.
    pub const fn safe_state(&self) -> bool {
        match self.mode {
            Some(m) => m.is_protective(),
            None => false,
        }
    }
}

/// Why a sample was rejected by the input guard (or was missing).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Rejection {
    /// The measured force was NaN or infinite.
    ForceNotFinite,
    /// The measured force was beyond the configured magnitude limit.
    ForceOutOfRange,
    /// The measured force changed by more than a real contact can in one sample.
    ForceJump,
    /// The measured position was NaN, infinite or outside the configured limits.
    PositionOutOfRange,
    /// The desired force was NaN, infinite or outside the configured limits.
    ReferenceOutOfRange,
    /// No sample arrived in this period ([`crate::guard::Guarded::step_missed`]): the command
    /// coasted on the last accepted sample or held the last command.
    Missed,
}

/// A force-tracking strategy: immutable coefficients (`self`, `Copy`, built once by a fallible
/// constructor) stepping a separate state. The step runs in constant time, never allocates and
/// never panics.
pub trait Strategy {
    /// The mutable state; `Default` is the state at t = 0 (estimates at their initial values,
    /// impedance at rest).
    type State: Default + Clone + core::fmt::Debug;

    /// `true` if every command of [`Strategy::step`] is finite whenever its `x_d` is: its `u`
    /// is finite for every input and `x_d = x_r + Δx` with a finite `Δx`, so a finite `x_d`
    /// implies a finite `x_r`. The guard then tests `x_d` alone for its non-finite-command
    /// fault (the same verdict, fewer instructions). `false` (the default): the guard tests
    /// `x_d`, `x_r` and `u`. FOAIC: its FOPID's output is always finite (clamped, or the last
    /// output held) and the impedance model's `Δx` is bounded by its displacement limit.
    const FINITE_WHEN_X_D_IS: bool = false;

    /// Advances one sample period.
    fn step(&self, state: &mut Self::State, sample: Sample) -> Command;

    /// The command the strategy would issue at t = 0 for the desired force `f_r` before any
    /// measurement (x_d = x_r(0)): where a simulation starts the arm at rest.
    fn initial_command(&self, f_r: f32) -> Command;

    /// The state at t = 0 for the desired force `f_r` (N), ready for the first
    /// [`Strategy::step`]. The default is `Self::State::default()`; a strategy whose first step
    /// does work of its own on a default state (the guard: the initial command, the follower
    /// at rest, the ramp's start) does it here instead, so that no step carries it, with the
    /// same commands when `f_r` is the first sample's. Not for the control period: call it
    /// when the axis starts.
    fn initial_state(&self, f_r: f32) -> Self::State {
        let _ = f_r;
        Self::State::default()
    }

    /// [`Strategy::initial_state`] in place: sets `state` to the state at t = 0 for `f_r` (N),
    /// the same value. The default is `*state = self.initial_state(f_r)`; a strategy with a
    /// large state (the guard) builds it where it lies instead, so that a control loop that
    /// owns its state does not also hold a returned copy and its builder's temporaries on its
    /// stack (measured on the Cortex-M4F, `tests/firmware/run`: the supervised FOAIC's whole
    /// loop takes 684 B of stack with `initial_state`, 544 B with `init_state`).
    /// Not for the control period: call it when the axis starts.
    fn init_state(&self, state: &mut Self::State, f_r: f32) {
        *state = self.initial_state(f_r);
    }

    /// No new sample arrived in this period. `None` (the default, every bare strategy): no
    /// missed-sample rule, the caller holds its last command. The guard answers with its rule
    /// ([`crate::guard::Guarded::step_missed`]: coast, hold, then the faulted retraction).
    fn missed(&self, state: &mut Self::State) -> Option<Command> {
        let _ = state;
        None
    }

    /// The command of the last [`Strategy::step`] was not applied as requested: the guard's
    /// set-point shaping ([`crate::safety::shaping`]) limited its `x_d`. Called by
    /// [`crate::guard::Guarded`] right after that step, and only then (never on a sample whose
    /// command passed unchanged, a held or a protective one), so that the strategy can condition
    /// its state on the command that was actually applied (anti-windup,
    /// [`crate::strategy::conditioning`]). Returns how far (m) it moved its command,
    /// `requested.x_d` → `requested.x_d + shift`, toward the applied one (its state re-based);
    /// the guard then takes the shifted command as the strategy's (its last good command and
    /// the follower's last target, eq. C5 there). The default does nothing and returns 0: the
    /// guard keeps following the request as before, and such a strategy may wind up against
    /// binding limits.
    fn command_limited(&self, state: &mut Self::State, applied: &Applied) -> f32 {
        let _ = (state, applied);
        0.0
    }
}
