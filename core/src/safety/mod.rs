//! Safety supervision of a force-controlled axis: the parts that [`crate::guard::Guarded`]
//! puts around any strategy so that it protects the arm, the surface and a person from the
//! controller, not only the controller from bad numbers. One concept per file:
//!
//! - [`mode`]: the state machine (six modes, its events, the transition function);
//! - [`overload`]: which force is an overload and which an implausible reading;
//! - [`retraction`]: the protective retraction, its release rule and distance bound;
//! - [`shaping`]: velocity and acceleration limits on `x_d`, the ramp on `f_r`;
//! - [`motion`]: the bounded-velocity, bounded-acceleration follower both of them use;
//! - [`tare`]: the sensor bias estimated in free space; [`low_pass`]: the force filter;
//! - [`missed`]: what the supervisor does when no sample arrived.
//!
//! # The state machine
//!
//! ```text
//!            Stepped(contact)                 Overload
//!  Approach <----------------> Contact ------------------> Overload <---------+
//!      |   Stepped(no contact)    |                          |  BelowRelease  | AboveRelease
//!      |         Overload         |                          v                |
//!      +--------------------------|----------------------> Retracting --------+
//!      |                          |                          | Cleared
//!      | Fault                    | Fault                    v
//!      +-----------> Faulted <----+--- Fault (also from   ReleasedHolding
//!                                      Overload, Retracting)
//! ```
//!
//! Every transition, with the sample that causes it (the events of [`mode::Event`]):
//!
//! | # | from | to | when |
//! |---|---|---|---|
//! | 1 | Approach | Contact | an accepted sample that the strategy's estimator sees in contact |
//! | 2 | Contact | Approach | an accepted sample out of contact |
//! | 3 | Approach, Contact | Overload | a plausible reading above the overload threshold ([`overload`]); the retraction starts in that sample |
//! | 4 | Overload | Retracting | a finite reading below `retraction.release_force` |
//! | 5 | Retracting | Overload | a reading at or above it, or an implausible one, before the release is confirmed |
//! | 6 | Retracting | ReleasedHolding | the force stayed below the release threshold for `release_time` and the clearance has been added (the follower stopped at its goal) |
//! | 7 | Approach, Contact | Faulted | `max_rejected` rejected samples in a row; `missed.retract_after` misses in a row; a non-finite command from the strategy; a refused tare |
//! | 8 | Overload, Retracting | Faulted | `missed.retract_after` misses in a row; the retraction reached `max_distance` without a release |
//! | 9 | any | Approach | [`GuardedState::reset`](crate::guard::GuardedState::reset) (the only way out of ReleasedHolding and Faulted) |
//!
//! Everything else keeps the mode: a rejected sample or a missed one below its limit in
//! Approach or Contact (the command holds), any sample in ReleasedHolding or Faulted.
//!
//! With shaping, a normal-mode command whose `x_d` the follower changed (binding limits) is
//! handed back to the strategy ([`Strategy::command_limited`](crate::Strategy::command_limited),
//! anti-windup, [`crate::strategy::conditioning`]); a strategy that conditions on it makes the
//! applied `x_d` its command, which a later rejected or missed sample then holds. The mode is
//! not affected.
//!
//! Protective modes (Overload to Faulted) ignore the strategy: `u = 0`, `x_d` follows the
//! retraction goal through [`motion::Follower`] at `retraction.speed` and
//! `retraction.acceleration`, starting from the last command's position and velocity (the
//! velocity clamped to the retraction speed when the commands were not shaped).
//!
//! With the `defmt` feature [`Mode`], [`Fault`], [`Event`] and the [`Status`](crate::Status)
//! that carries the mode are `defmt::Format`. With the `defmt-log` feature (which implies
//! `defmt`) the guard's step logs every transition itself, `defmt::info!` between Approach and
//! Contact and `defmt::warn!` into a protective mode, with the event that caused it; without it
//! the step does not log (a defmt user need not provide a global logger, and the firmware's
//! cost probes count the step without logging).

pub mod low_pass;
pub mod missed;
pub mod mode;
pub mod motion;
pub mod overload;
pub mod retraction;
pub mod shaping;
pub mod tare;

pub use low_pass::LowPass;
pub use missed::MissedConfig;
pub use mode::{transition, Event, Fault, Mode};
pub use motion::{Follower, FollowerState};
pub use overload::OverloadConfig;
pub use retraction::{Retraction, RetractionConfig};
pub use shaping::{Shaping, ShapingConfig};
pub use tare::{TareConfig, TareState, TareStep};

/// `x` limited to `[−limit, limit]` (`limit` > 0, checked at construction).
///
/// `f32::clamp` without its `min > max` assertion: that assertion cannot fire here, but it
/// links `panic_fmt` and the float formatting code into every firmware that steps the guard
/// (34 KB of flash, measured by the C API's panic-path check). Two compare-selects, like
/// `clamp` (`f32::max`/`min` cost 29 more instructions per supervised step on the M4F, measured,
/// for their NaN rules); a NaN `x` passes through as NaN, as with `clamp`.
#[inline]
pub(crate) fn limit_magnitude(x: f32, limit: f32) -> f32 {
    let x = if x < -limit { -limit } else { x };
    if x > limit {
        limit
    } else {
        x
    }
}

/// The smaller of `a` and `b`, for finite operands (every caller's are): one compare-select.
/// `f32::min` is a call to `fminf` on ARMv7E-M (its NaN rule needs a second compare), about 12
/// instructions with the call; the follower and the overload threshold used six per
/// supervised step (measured: 703 → 632 instructions with these and the follower inlined).
/// A NaN `b` is returned as is; for `a == b` (±0 included) `b` is returned.
#[inline(always)]
pub(crate) fn smaller(a: f32, b: f32) -> f32 {
    if a < b {
        a
    } else {
        b
    }
}

/// The larger of `a` and `b`, for finite operands: one compare-select (see [`smaller`]).
#[inline(always)]
pub(crate) fn larger(a: f32, b: f32) -> f32 {
    if a > b {
        a
    } else {
        b
    }
}
