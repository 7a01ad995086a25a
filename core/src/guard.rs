//! The input guard: wraps any [`Strategy`] so that no bad measurement or reference ever reaches
//! its state or the command, and a controller that keeps receiving bad data backs off.
//!
//! # Fault model and what the guard does
//!
//! Each sample is checked before the strategy sees it:
//!
//! | check | rejection |
//! |---|---|
//! | `f_e` NaN or ±∞ | [`Rejection::ForceNotFinite`] |
//! | `|f_e| > force_limit` | [`Rejection::ForceOutOfRange`] |
//! | `|f_e − f_prev| > max_force_step`, not confirmed (below) | [`Rejection::ForceJump`] |
//! | `x` non-finite or outside `position_bounds` | [`Rejection::PositionOutOfRange`] |
//! | `f_r` non-finite or outside `force_ref_bounds` | [`Rejection::ReferenceOutOfRange`] |
//!
//! *Jump confirmation*: a reading that jumps by more than `max_force_step` from the last accepted
//! one is held back for one sample. If the next reading lies within `max_force_step` of it, the
//! new level is real (a stiffness change, an impact, a lost contact) and is accepted; otherwise
//! the held reading was a one-sample spike and is dropped. Real level changes are thus seen one
//! sample (0.2 ms) late, single-sample spikes never.
//!
//! A rejected sample is not given to the strategy (its state cannot be poisoned); the last good
//! command is held and `status.rejected` says why.
//!
//! # Safe state
//!
//! After `max_rejected` consecutive rejected samples, or if the strategy ever produced a
//! non-finite command (defence in depth: with the checks above this cannot happen), the guard
//! enters the safe state: it retracts `x_d` along −x (away from the surface) from the last good
//! command at `retract_speed` until it has backed off by `retract_distance`, then holds there.
//! `status.safe_state` is set on every sample from then on.
//!
//! **Recovery rule**: the safe state is latched. It is left only by [`GuardedState::reset`], which
//! also resets the strategy to its initial state, so a supervisor (or an operator) decides when
//! pressing may resume. A rejected sample that does not reach the limit resets the count on the
//! next accepted sample.

use crate::error::{finite, ordered, positive, ConfigError};
use crate::strategy::{Command, Rejection, Sample, Status, Strategy};

/// Limits of the input guard. All in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct GuardConfig {
    /// Largest plausible `|f_e|`, N (> 0).
    pub force_limit: f32,
    /// Largest plausible change of `f_e` in one sample, N (> 0).
    pub max_force_step: f32,
    /// Plausible range `(min, max)` of the measured position `x`, m.
    pub position_bounds: (f32, f32),
    /// Admissible range `(min, max)` of the desired force `f_r`, N.
    pub force_ref_bounds: (f32, f32),
    /// Consecutive rejected samples that trigger the safe state (≥ 1).
    pub max_rejected: u16,
    /// Retraction speed in the safe state, m/s (> 0).
    pub retract_speed: f32,
    /// Total retraction in the safe state, m (> 0).
    pub retract_distance: f32,
    /// Sample period `T`, s (> 0).
    pub sample_period: f32,
}

/// A strategy behind the input guard. Coefficients: immutable, `Copy` when `S` is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Guarded<S> {
    inner: S,
    config: GuardConfig,
    retract_step: f32,
}

/// State of [`Guarded`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GuardedState<St> {
    /// The wrapped strategy's state.
    pub inner: St,
    last: Option<Command>,
    last_force: Option<f32>,
    pending: Option<f32>,
    rejected_run: u16,
    safe: bool,
    retracted: f32,
}

impl<St: Default> GuardedState<St> {
    /// Back to t = 0: leaves the safe state and resets the strategy.
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// `true` while latched in the safe state.
    pub fn in_safe_state(&self) -> bool {
        self.safe
    }
}

impl<S: Strategy> Guarded<S> {
    /// Validates the limits: positive `force_limit`, `max_force_step`, `retract_speed`,
    /// `retract_distance`, `sample_period`; ordered bound pairs; `max_rejected ≥ 1`.
    pub fn new(inner: S, config: &GuardConfig) -> Result<Self, ConfigError> {
        positive(config.force_limit.into(), "force_limit")?;
        positive(config.max_force_step.into(), "max_force_step")?;
        ordered(
            config.position_bounds.0.into(),
            config.position_bounds.1.into(),
            "position_bounds",
        )?;
        ordered(
            config.force_ref_bounds.0.into(),
            config.force_ref_bounds.1.into(),
            "force_ref_bounds",
        )?;
        if config.max_rejected == 0 {
            return Err(ConfigError::NotPositive("max_rejected"));
        }
        let v = positive(config.retract_speed.into(), "retract_speed")?;
        positive(config.retract_distance.into(), "retract_distance")?;
        let t = positive(config.sample_period.into(), "sample_period")?;
        finite(v * t, "retract_speed")?;
        Ok(Self {
            inner,
            config: *config,
            retract_step: (v * t) as f32,
        })
    }

    /// The wrapped strategy.
    pub fn inner(&self) -> &S {
        &self.inner
    }

    fn check(&self, state: &mut GuardedState<S::State>, s: &Sample) -> Result<(), Rejection> {
        let c = &self.config;
        if !(s.f_r >= c.force_ref_bounds.0 && s.f_r <= c.force_ref_bounds.1) {
            return Err(Rejection::ReferenceOutOfRange);
        }
        if !(s.x >= c.position_bounds.0 && s.x <= c.position_bounds.1) {
            return Err(Rejection::PositionOutOfRange);
        }
        if !s.f_e.is_finite() {
            return Err(Rejection::ForceNotFinite);
        }
        if !(s.f_e.abs() <= c.force_limit) {
            return Err(Rejection::ForceOutOfRange);
        }
        if let Some(prev) = state.last_force {
            if !((s.f_e - prev).abs() <= c.max_force_step) {
                let confirmed = state
                    .pending
                    .is_some_and(|p| (s.f_e - p).abs() <= c.max_force_step);
                if !confirmed {
                    state.pending = Some(s.f_e);
                    return Err(Rejection::ForceJump);
                }
            }
        }
        Ok(())
    }

    fn held(&self, state: &GuardedState<S::State>, f_r: f32) -> Command {
        match state.last {
            Some(c) => c,
            None => {
                let c = &self.config;
                let f_r = if f_r >= c.force_ref_bounds.0 && f_r <= c.force_ref_bounds.1 {
                    f_r
                } else {
                    c.force_ref_bounds.0
                };
                self.inner.initial_command(f_r)
            }
        }
    }

    fn safe_command(&self, state: &mut GuardedState<S::State>, f_r: f32) -> Command {
        let mut cmd = self.held(state, f_r);
        if state.retracted < self.config.retract_distance {
            state.retracted =
                (state.retracted + self.retract_step).min(self.config.retract_distance);
        }
        cmd.x_d -= state.retracted;
        cmd.u = 0.0;
        cmd.status = Status {
            safe_state: true,
            ..Status::default()
        };
        cmd
    }
}

impl<S: Strategy> Strategy for Guarded<S> {
    type State = GuardedState<S::State>;

    fn step(&self, state: &mut Self::State, sample: Sample) -> Command {
        if state.safe {
            return self.safe_command(state, sample.f_r);
        }
        match self.check(state, &sample) {
            Ok(()) => {
                let cmd = self.inner.step(&mut state.inner, sample);
                if !(cmd.x_d.is_finite() && cmd.x_r.is_finite() && cmd.u.is_finite()) {
                    state.inner = S::State::default();
                    state.safe = true;
                    return self.safe_command(state, sample.f_r);
                }
                state.last = Some(cmd);
                state.last_force = Some(sample.f_e);
                state.pending = None;
                state.rejected_run = 0;
                cmd
            }
            Err(why) => {
                state.rejected_run = state.rejected_run.saturating_add(1);
                if state.rejected_run >= self.config.max_rejected {
                    state.safe = true;
                    return self.safe_command(state, sample.f_r);
                }
                let mut cmd = self.held(state, sample.f_r);
                cmd.status.rejected = Some(why);
                cmd
            }
        }
    }

    fn initial_command(&self, f_r: f32) -> Command {
        self.inner.initial_command(f_r)
    }
}
