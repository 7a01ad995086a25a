//! The guard: wraps any [`Strategy`] so that no bad measurement or reference ever reaches its
//! state or the command, and supervises the axis: an overload retracts until released, a
//! controller that keeps receiving bad data or none backs off, and (optionally) the commands
//! are shaped, the sensor tared and its force filtered. The parts live in [`crate::safety`];
//! the state machine and every transition are listed there.
//!
//! # Plausibility checks (every sample, in this order)
//!
//! | check | rejection |
//! |---|---|
//! | `f_r` non-finite or outside `force_ref_bounds` | [`Rejection::ReferenceOutOfRange`] |
//! | `x` non-finite or outside `position_bounds` | [`Rejection::PositionOutOfRange`] |
//! | `f_e` NaN or ±∞ | [`Rejection::ForceNotFinite`] |
//! | `|f_e − f_prev| > max_force_step`, not confirmed (below) | [`Rejection::ForceJump`] |
//! | `f_e < −force_limit` | [`Rejection::ForceOutOfRange`] |
//!
//! *Jump confirmation*: a reading that jumps by more than `max_force_step` from the last accepted
//! one is held back for one sample. If the next reading lies within `max_force_step` of it, the
//! new level is real (a stiffness change, an impact, a lost contact) and is accepted; otherwise
//! the held reading was a one-sample spike and is dropped. Real level changes are thus seen one
//! sample (0.2 ms) late, single-sample spikes never.
//!
//! A rejected sample is not given to the strategy (its state cannot be poisoned); the last good
//! command is held and `status.rejected` says why. A rejected sample that does not reach
//! `max_rejected` in a row is forgotten on the next accepted sample (the count restarts).
//!
//! # Accepted samples
//!
//! In order: the `f_r` ramp (shaping), the overload rule ([`crate::safety::overload`]: a
//! confirmed reading above the threshold, or above `force_limit`, starts the protective
//! retraction in this sample), the tare ([`crate::safety::tare`]: while it collects, the
//! command holds the initial one), the bias correction and the low-pass, the strategy's step,
//! and the shaping of `x_d` ([`crate::safety::shaping`]). When the shaping's follower changes
//! the command (its limits bind), the strategy is told what was applied
//! ([`Strategy::command_limited`]) and conditions its state on it, so that binding limits slow
//! the loop down instead of winding it up into a limit cycle
//! ([`crate::strategy::conditioning`]); the applied command is then the last good one.
//!
//! # Protective modes
//!
//! Overload, retracting, released-holding and faulted ([`Mode`]) are latched: they are left only
//! by [`GuardedState::reset`], which also resets the strategy, so a supervisor (or an operator)
//! decides when pressing may resume. `status.mode` says which one on every sample.
//!
//! # Cost
//!
//! With shaping, tare and low-pass off (the paper's scenarios, [`crate::paper::guard`]) an
//! accepted sample gives the strategy exactly the sample it would get unguarded and returns
//! its command unchanged but for `status.mode`: the guarded traces are the unguarded ones.
//!
//! The step has a common path: a state that has started, is in Approach or Contact and is
//! tared (one flag in the state) and a sample that passes one fused test of the checks above
//! (with `|f_e| ≤ force_limit`, which also settles the overload rule's `f_e > force_limit`)
//! go straight to the accepted sample's work. Every other sample takes the full rule in the
//! order of the tables above; both give the same commands and states (unit-tested).

use crate::error::{finite, ordered, positive, ConfigError};
use crate::safety::{
    transition, Event, Fault, FollowerState, LowPass, MissedConfig, Mode, OverloadConfig,
    Retraction, RetractionConfig, Shaping, ShapingConfig, TareConfig, TareState, TareStep,
};
use crate::strategy::{Applied, Command, Foaic, FoaicState, Rejection, Sample, Status, Strategy};

/// Configuration of the guard and its supervision. All in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct GuardConfig {
    /// Largest plausible `|f_e|`, N (> 0). A confirmed reading above it is an overload, one
    /// below `−force_limit` a rejection.
    pub force_limit: f32,
    /// Largest plausible change of `f_e` in one sample, N (> 0).
    pub max_force_step: f32,
    /// Plausible range `(min, max)` of the measured position `x`, m.
    pub position_bounds: (f32, f32),
    /// Admissible range `(min, max)` of the desired force `f_r`, N.
    pub force_ref_bounds: (f32, f32),
    /// Consecutive rejected samples that fault the supervisor (≥ 1).
    pub max_rejected: u16,
    /// Sample period `T`, s (> 0).
    pub sample_period: f32,
    /// Overload thresholds ([`crate::safety::overload`]).
    pub overload: OverloadConfig,
    /// The protective retraction ([`crate::safety::retraction`]).
    pub retraction: RetractionConfig,
    /// Missed-sample limits ([`crate::safety::missed`]).
    pub missed: MissedConfig,
    /// Set-point shaping, off when `None` ([`crate::safety::shaping`]).
    pub shaping: Option<ShapingConfig>,
    /// Tare in free space before the first contact, off when `None` ([`crate::safety::tare`]).
    pub tare: Option<TareConfig>,
    /// Corner of the first-order low-pass on `f_e`, rad/s, off when `None`
    /// ([`crate::safety::low_pass`]).
    pub force_low_pass: Option<f32>,
}

/// A strategy behind the guard. Coefficients: immutable, `Copy` when `S` is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Guarded<S> {
    inner: S,
    config: GuardConfig,
    retraction: Retraction,
    shaping: Option<Shaping>,
    low_pass: Option<LowPass>,
}

/// State of [`Guarded`].
///
/// `repr(C)`, in this field order: the wrapped strategy's state at offset 0, so that the step
/// hands it to the strategy without an offset (measured on the Cortex-M4F, `tests/firmware/run`:
/// 3 instructions fewer per guarded step); the 4-byte fields, then the 2-byte and the 1-byte
/// ones, so that there is no padding but at the end (the same size as Rust's own layout, which
/// the C interface's storage sizes state).
#[derive(Debug, Clone, PartialEq, Default)]
#[repr(C)]
pub struct GuardedState<St> {
    /// The wrapped strategy's state.
    pub inner: St,
    /// The last good command (the initial one before the first accepted sample).
    last: Command,
    /// The last accepted sample, as read (before the tare and the low-pass).
    last_sample: Option<Sample>,
    /// A jump held back for confirmation, N.
    pending: Option<f32>,
    /// The position follower: the command's position and velocity.
    motion: FollowerState,
    /// The desired force given to the strategy (after the ramp), N.
    f_r: f32,
    /// Output of the force low-pass, N.
    filtered: f32,
    /// The sensor bias removed from every reading, N (0 without a tare).
    bias: f32,
    /// The retraction goal, m.
    goal: f32,
    tare: TareState,
    release_run: u32,
    rejected_run: u16,
    missed_run: u16,
    mode: Mode,
    fault: Option<Fault>,
    started: bool,
    tared: bool,
    filter_started: bool,
    clearing: bool,
    /// `started`, in Approach or Contact, and tared (or no tare): the step's common path
    /// applies (`refresh_steady` keeps it equal to that after every write of those fields;
    /// `false` in a `Default` state, whose `started` is `false`).
    steady: bool,
}

impl<St: Default> GuardedState<St> {
    /// Back to t = 0: leaves every protective mode, forgets the tare, resets the strategy.
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// Sets `steady` from the fields it stands for; called after every write of `started`,
    /// `mode` or `tared`, so that `steady` always equals its condition.
    #[inline(always)]
    fn refresh_steady(&mut self) {
        self.steady = self.started && !self.mode.is_protective() && self.tared;
    }

    /// `true` while in a protective mode (overload, retracting, released-holding, faulted).
    pub fn in_safe_state(&self) -> bool {
        self.mode.is_protective()
    }

    /// The supervisor's mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Why the supervisor faulted, once it has.
    pub fn fault(&self) -> Option<Fault> {
        self.fault
    }

    /// The sensor bias the tare found (0 before the tare or without one), N.
    pub fn bias(&self) -> f32 {
        self.bias
    }
}

impl<S: Strategy> Guarded<S> {
    /// Validates the configuration: positive `force_limit`, `max_force_step`, `sample_period`;
    /// ordered bound pairs; `max_rejected ≥ 1`; then [`OverloadConfig::validate`],
    /// [`Retraction::new`], [`MissedConfig::validate`], [`Shaping::new`],
    /// [`TareConfig::validate`], [`LowPass::new`]. With shaping on, the retraction's speed and
    /// acceleration must not exceed the shaping limits (`retraction.speed`,
    /// `retraction.acceleration`), so that no command exceeds them.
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
        let t = config.sample_period;
        finite(positive(t.into(), "sample_period")?, "sample_period")?;
        config.overload.validate(config.force_limit)?;
        let retraction = Retraction::new(&config.retraction, t)?;
        config.missed.validate()?;
        let shaping = match &config.shaping {
            Some(s) => {
                let shaped = Shaping::new(s, t)?;
                if config.retraction.speed > s.max_velocity {
                    return Err(ConfigError::OutOfRange("retraction.speed"));
                }
                if config.retraction.acceleration > s.max_acceleration {
                    return Err(ConfigError::OutOfRange("retraction.acceleration"));
                }
                Some(shaped)
            }
            None => None,
        };
        if let Some(tare) = &config.tare {
            tare.validate()?;
        }
        let low_pass = match config.force_low_pass {
            Some(w) => Some(LowPass::new(w, t)?),
            None => None,
        };
        Ok(Self {
            inner,
            config: *config,
            retraction,
            shaping,
            low_pass,
        })
    }

    /// The wrapped strategy.
    pub fn inner(&self) -> &S {
        &self.inner
    }

    /// The configuration.
    pub fn config(&self) -> &GuardConfig {
        &self.config
    }

    /// The force error `f_r − f_e` the wrapped strategy last saw, N: of the last accepted
    /// sample, with `f_r` after the shaping's ramp and `f_e` after the tare and the low-pass
    /// (0 before the first accepted sample). What a bumpless retune of the strategy needs
    /// ([`Guarded::retune`]; the C interface retunes its guarded FOAIC with it).
    pub fn last_force_error(&self, state: &GuardedState<S::State>) -> f32 {
        match state.last_sample {
            Some(s) => {
                let f = if self.low_pass.is_some() {
                    state.filtered
                } else {
                    s.f_e - state.bias
                };
                state.f_r - f
            }
            None => 0.0,
        }
    }

    /// No new sample arrived in this period: coasts, holds or faults by the missed-sample rule
    /// ([`crate::safety::missed`]); a retraction continues. Never fails, never panics.
    pub fn step_missed(&self, state: &mut GuardedState<S::State>) -> Command {
        let f_r = if state.started {
            state.f_r
        } else {
            self.config.force_ref_bounds.0
        };
        self.start(state, f_r);
        state.missed_run = state.missed_run.saturating_add(1);
        let limit = state.missed_run >= self.config.missed.retract_after;
        match state.mode {
            Mode::Approach | Mode::Contact => {
                if limit {
                    return self.protect(state, Event::Fault(Fault::MissedSamples));
                }
                let mut cmd = match state.last_sample {
                    Some(s) if state.missed_run < self.config.missed.hold_after && state.tared => {
                        self.accepted::<false>(state, s)
                    }
                    _ => self.hold(state),
                };
                if !cmd.status.safe_state() {
                    cmd.status.rejected = Some(Rejection::Missed);
                }
                cmd
            }
            Mode::Overload | Mode::Retracting => {
                if limit {
                    self.set_mode(state, Event::Fault(Fault::MissedSamples));
                    return self.protective(state);
                }
                self.retracting(state, None)
            }
            Mode::ReleasedHolding | Mode::Faulted => self.protective(state),
        }
    }

    fn reference_or_lowest(&self, f_r: f32) -> f32 {
        let (lo, hi) = self.config.force_ref_bounds;
        if f_r >= lo && f_r <= hi {
            f_r
        } else {
            lo
        }
    }

    /// First call on a state not built by [`Strategy::initial_state`] (a `Default` one, or
    /// one after [`GuardedState::reset`]): [`Guarded::begin`] with this sample's `f_r`.
    #[inline(always)]
    fn start(&self, state: &mut GuardedState<S::State>, f_r: f32) {
        if !state.started {
            self.begin(state, f_r);
        }
    }

    /// The first step's own work: the initial command for `f_r` (the lowest admissible one
    /// when `f_r` is outside `force_ref_bounds`), the follower at rest there, the ramp at
    /// `f_r`. Out of line: done once, by [`Strategy::initial_state`] or by the first step.
    #[cold]
    #[inline(never)]
    fn begin(&self, state: &mut GuardedState<S::State>, f_r: f32) {
        let f_r = self.reference_or_lowest(f_r);
        let c = self.inner.initial_command(f_r);
        state.started = true;
        state.last = c;
        state.motion = FollowerState::at_rest(c.x_d);
        state.f_r = f_r;
        state.tared = self.config.tare.is_none();
        state.refresh_steady();
    }

    /// One sample in a protective mode: the retraction goes on (Overload, Retracting) or holds
    /// (ReleasedHolding, Faulted). Out of line: the normal modes' step does not carry it.
    #[inline(never)]
    fn step_protective(&self, state: &mut GuardedState<S::State>, sample: Sample) -> Command {
        match state.mode {
            Mode::Overload | Mode::Retracting => {
                let f = sample.f_e - state.bias;
                self.retracting(state, f.is_finite().then_some(f))
            }
            _ => self.protective(state),
        }
    }

    fn set_mode(&self, state: &mut GuardedState<S::State>, event: Event) {
        let next = transition(state.mode, event);
        if next != state.mode {
            if let Event::Fault(f) = event {
                state.fault = Some(f);
            }
            log_transition(state.mode, next, event);
            state.mode = next;
            state.refresh_steady();
        }
    }

    /// The plausibility checks. The common case first: with a last accepted reading (finite,
    /// as every accepted one), a reading within `max_force_step` of it is finite too, so its
    /// finiteness test is implied (the first reading has none: it is tested for finiteness);
    /// when these six compares pass, every check of [`Guarded::check_in_order`] passes and it
    /// would change no state. Otherwise that one decides, in the documented order.
    #[inline(always)]
    fn check(&self, state: &mut GuardedState<S::State>, s: &Sample) -> Result<(), Rejection> {
        let c = &self.config;
        let in_range = s.f_r >= c.force_ref_bounds.0
            && s.f_r <= c.force_ref_bounds.1
            && s.x >= c.position_bounds.0
            && s.x <= c.position_bounds.1
            && s.f_e >= -c.force_limit;
        match state.last_sample {
            Some(prev) => {
                if in_range && (s.f_e - prev.f_e).abs() <= c.max_force_step {
                    return Ok(());
                }
            }
            None => {
                if in_range && s.f_e.is_finite() {
                    return Ok(());
                }
            }
        }
        self.check_in_order(state, s)
    }

    /// The plausibility checks in the order of the module's table (the first failing one is
    /// the rejection); a jump is held back for confirmation here.
    #[inline(never)]
    fn check_in_order(
        &self,
        state: &mut GuardedState<S::State>,
        s: &Sample,
    ) -> Result<(), Rejection> {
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
        if let Some(prev) = state.last_sample {
            if !((s.f_e - prev.f_e).abs() <= c.max_force_step) {
                let confirmed = state
                    .pending
                    .is_some_and(|p| (s.f_e - p).abs() <= c.max_force_step);
                if !confirmed {
                    state.pending = Some(s.f_e);
                    return Err(Rejection::ForceJump);
                }
            }
        }
        if !(s.f_e >= -c.force_limit) {
            return Err(Rejection::ForceOutOfRange);
        }
        Ok(())
    }

    /// A normal-mode command out: through the shaping follower, or tracked by it.
    #[inline(always)]
    fn output(&self, state: &mut GuardedState<S::State>, cmd: Command) -> Command {
        let mut cmd = cmd;
        match &self.shaping {
            Some(s) => cmd.x_d = s.motion.step(&mut state.motion, cmd.x_d),
            None => self.retraction.motion.track(&mut state.motion, cmd.x_d),
        }
        cmd.status.mode = Some(state.mode);
        cmd
    }

    /// The last good command again (shaped: the follower stops at its last target).
    fn hold(&self, state: &mut GuardedState<S::State>) -> Command {
        let last = state.last;
        self.output(state, last)
    }

    /// One sample of a protective mode: `x_d` follows the retraction goal, `u = 0`.
    fn protective(&self, state: &mut GuardedState<S::State>) -> Command {
        let x_d = self.retraction.motion.step(&mut state.motion, state.goal);
        Command {
            x_d,
            u: 0.0,
            status: Status {
                in_contact: state.last.status.in_contact,
                saturated: false,
                rejected: None,
                mode: Some(state.mode),
            },
            ..state.last
        }
    }

    /// Enters a protective mode from Approach or Contact: the goal `max_distance` away from
    /// the command's position; unshaped, the velocity clamped to the retraction speed.
    fn protect(&self, state: &mut GuardedState<S::State>, event: Event) -> Command {
        self.set_mode(state, event);
        if self.shaping.is_none() {
            // Shaped commands are already within the limits, which the retraction's are
            // inside; unshaped ones may move at any speed.
            let v = self.retraction.motion.max_velocity();
            state.motion.v = crate::safety::limit_magnitude(state.motion.v, v);
        }
        state.goal = state.motion.x - self.retraction.max_distance;
        state.motion.target = state.goal;
        state.release_run = 0;
        state.clearing = false;
        self.protective(state)
    }

    /// One sample of Overload or Retracting with the reading `f` (N, after the tare), `None`
    /// when there is none usable.
    fn retracting(&self, state: &mut GuardedState<S::State>, f: Option<f32>) -> Command {
        let r = &self.retraction;
        if !state.clearing {
            match f {
                Some(f) if f < r.release_force => {
                    state.release_run = state.release_run.saturating_add(1);
                    self.set_mode(state, Event::BelowRelease);
                }
                _ => {
                    state.release_run = 0;
                    self.set_mode(state, Event::AboveRelease);
                }
            }
            if state.release_run >= r.release_samples {
                state.clearing = true;
                let stop = r.motion.stopping_point(&state.motion);
                state.goal = (stop - r.clearance).max(state.goal);
                state.motion.target = state.goal;
            }
        }
        let mut cmd = self.protective(state);
        if state.motion.x == state.goal && state.motion.v == 0.0 {
            let event = if state.clearing {
                Event::Cleared
            } else {
                Event::Fault(Fault::RetractionExhausted)
            };
            self.set_mode(state, event);
            cmd.status.mode = Some(state.mode);
        }
        cmd
    }

    /// A sample that passed the checks (or the last one again, coasting). `STEADY`: the
    /// caller (the step's common path) has seen `state.steady` (so the tare is done) and
    /// `|f_e| ≤ force_limit`, which leave out the tare's test and the overload rule's
    /// `f_e > force_limit` (false then); the verdicts and the command are those of
    /// `STEADY = false`.
    #[inline(always)]
    fn accepted<const STEADY: bool>(
        &self,
        state: &mut GuardedState<S::State>,
        s: Sample,
    ) -> Command {
        state.f_r = match &self.shaping {
            Some(sh) => sh.ramp(state.f_r, s.f_r),
            None => s.f_r,
        };
        let f = s.f_e - state.bias;
        if self.config.overload.exceeded(f, state.f_r)
            || (!STEADY && s.f_e > self.config.force_limit)
        {
            return self.protect(state, Event::Overload);
        }
        // Tared (or no tare) and no low-pass: the reading goes to the strategy as it is.
        let f = if (STEADY || state.tared) && self.low_pass.is_none() {
            f
        } else {
            match self.tare_and_filter(state, s.f_e, f) {
                Ok(f) => f,
                Err(cmd) => return cmd,
            }
        };
        let cmd = self.inner.step(
            &mut state.inner,
            Sample {
                f_e: f,
                x: s.x,
                f_r: state.f_r,
            },
        );
        // Shaped, with a strategy whose command is finite with its `x_d` (FOAIC): the follower's
        // common landing ([`crate::safety::Follower::land`]) proves `x_d` finite, so that
        // landing comes first and stands for the finiteness test; it changes nothing when it
        // does not apply, and the full path below follows.
        let landed = S::FINITE_WHEN_X_D_IS
            && match &self.shaping {
                Some(sh) => sh.motion.land(&mut state.motion, cmd.x_d),
                None => false,
            };
        if !landed {
            // For a strategy whose command is finite with its `x_d` (FOAIC), one test.
            let finite = if S::FINITE_WHEN_X_D_IS {
                cmd.x_d.is_finite()
            } else {
                cmd.x_d.is_finite() && cmd.x_r.is_finite() && cmd.u.is_finite()
            };
            if !finite {
                state.inner = S::State::default();
                return self.protect(state, Event::Fault(Fault::NonFiniteCommand));
            }
        }
        state.last = cmd;
        // transition(Approach | Contact, Stepped { in_contact }), without the general match.
        let next = if cmd.status.in_contact {
            Mode::Contact
        } else {
            Mode::Approach
        };
        // Approach ↔ Contact: `steady` is unchanged (it depends on the mode being one of them).
        #[cfg(feature = "defmt-log")]
        if next != state.mode {
            log_transition(
                state.mode,
                next,
                Event::Stepped {
                    in_contact: cmd.status.in_contact,
                },
            );
        }
        state.mode = next;
        let mut cmd = cmd;
        if !landed {
            match &self.shaping {
                Some(sh) => {
                    // For a strategy whose command is finite with its `x_d`, the landing
                    // was tried above (and changed nothing): the same inputs, the same no.
                    if S::FINITE_WHEN_X_D_IS || !sh.motion.land(&mut state.motion, cmd.x_d) {
                        cmd.x_d = self.follow_limited(sh, state, cmd.x_d);
                    }
                }
                None => self.retraction.motion.track(&mut state.motion, cmd.x_d),
            }
        }
        cmd.status.mode = Some(next);
        cmd
    }

    /// The tare while it collects (`Err`: the command of this sample, held or protective) and
    /// the low-pass: the force `f` (N, the reading `f_e` less the bias) the strategy is given.
    /// Out of line: a tared guard without a low-pass does not carry it.
    #[inline(never)]
    fn tare_and_filter(
        &self,
        state: &mut GuardedState<S::State>,
        f_e: f32,
        f: f32,
    ) -> Result<f32, Command> {
        if !state.tared {
            if let Some(t) = &self.config.tare {
                match state.tare.add(t, f_e) {
                    TareStep::Collecting => {}
                    TareStep::Bias(b) => {
                        state.bias = b;
                        state.tared = true;
                        state.refresh_steady();
                    }
                    TareStep::Refused => {
                        return Err(self.protect(state, Event::Fault(Fault::TareRefused)));
                    }
                }
                return Err(self.hold(state));
            }
        }
        Ok(match &self.low_pass {
            Some(lp) => {
                state.filtered = if state.filter_started {
                    lp.step(state.filtered, f)
                } else {
                    f
                };
                state.filter_started = true;
                state.filtered
            }
            None => f,
        })
    }

    /// The shaping follower's step by its full rule, when its common landing did not apply
    /// ([`crate::safety::Follower::land`]): the applied `x_d` (m); when the follower did not
    /// land on `target`, the strategy is conditioned on it ([`Guarded::condition`]).
    #[inline(never)]
    fn follow_limited(&self, sh: &Shaping, state: &mut GuardedState<S::State>, target: f32) -> f32 {
        let (x_d, landed) = sh.motion.step_general(&mut state.motion, target);
        if !landed {
            self.condition(state);
        }
        x_d
    }

    /// The shaping follower did not land on the strategy's command (`last`, this sample's):
    /// it applied `motion.x` in its place. The strategy conditions its state on that
    /// ([`Strategy::command_limited`]) and moves its command by the returned shift; the
    /// shifted command becomes the strategy's: the follower's last target, so that it reads
    /// the next request's velocity from there, and the last good command that a rejected
    /// sample holds (eq. C5 of [`crate::strategy::conditioning`]). Out of line and taken only
    /// while the limits bind: a step whose limits do not bind tests the follower's flag and
    /// nothing else (measured on the Cortex-M4F, `tests/firmware/run`: the supervised FOAIC's
    /// worst step 585 → 592 instructions, the guarded one without shaping 524 → 530, from the
    /// register allocation of the function that holds the call; inlined, 594 and 532).
    #[cold]
    #[inline(never)]
    fn condition(&self, state: &mut GuardedState<S::State>) {
        let requested = state.last;
        let shift = self.inner.command_limited(
            &mut state.inner,
            &Applied {
                requested,
                x_d: state.motion.x,
            },
        );
        if shift != 0.0 {
            let x_d = requested.x_d + shift;
            state.motion.target = x_d;
            state.last.x_d = x_d;
        }
    }

    /// One sample by the full rule: the first-step work on a state not yet started, the
    /// missed-sample count's reset, the protective modes, the plausibility checks in their
    /// order, the tare; then `steady` for the next step. Out of line: a steady state's
    /// plausible samples do not take it ([`Strategy::step`]).
    #[inline(never)]
    fn step_in_full(&self, state: &mut GuardedState<S::State>, sample: Sample) -> Command {
        let cmd = self.step_rule(state, sample);
        state.refresh_steady();
        cmd
    }

    #[inline(always)]
    fn step_rule(&self, state: &mut GuardedState<S::State>, sample: Sample) -> Command {
        self.start(state, sample.f_r);
        state.missed_run = 0;
        if state.mode.is_protective() {
            return self.step_protective(state, sample);
        }
        match self.check(state, &sample) {
            Ok(()) => {
                state.rejected_run = 0;
                state.pending = None;
                state.last_sample = Some(sample);
                self.accepted::<false>(state, sample)
            }
            Err(why) => {
                state.rejected_run = state.rejected_run.saturating_add(1);
                if state.rejected_run >= self.config.max_rejected {
                    return self.protect(state, Event::Fault(Fault::RejectedSamples));
                }
                let mut cmd = self.hold(state);
                cmd.status.rejected = Some(why);
                cmd
            }
        }
    }

    /// The common path's plausibility test: the six compares of [`Guarded::check`] with
    /// `|f_e| ≤ force_limit` in place of `f_e ≥ −force_limit` (which it implies, as it implies
    /// `f_e` finite: the first reading, with no last one, needs no other test). `true` proves
    /// that every check passes (and that the overload rule's `f_e > force_limit` is false);
    /// `false` leaves the verdict to the full rule. Changes nothing.
    #[inline(always)]
    fn plausible(&self, state: &GuardedState<S::State>, s: &Sample) -> bool {
        let c = &self.config;
        let in_range = s.f_r >= c.force_ref_bounds.0
            && s.f_r <= c.force_ref_bounds.1
            && s.x >= c.position_bounds.0
            && s.x <= c.position_bounds.1
            && s.f_e.abs() <= c.force_limit;
        match state.last_sample {
            Some(prev) => in_range && (s.f_e - prev.f_e).abs() <= c.max_force_step,
            None => in_range,
        }
    }
}

/// Logs one transition of the state machine through defmt (feature `defmt-log`): `info` between
/// the normal modes, `warn` into a protective one. Without the feature it compiles to nothing.
#[inline(always)]
fn log_transition(from: Mode, to: Mode, event: Event) {
    #[cfg(feature = "defmt-log")]
    {
        if to.is_protective() {
            defmt::warn!("guard: {} -> {} ({})", from, to, event);
        } else {
            defmt::info!("guard: {} -> {} ({})", from, to, event);
        }
    }
    #[cfg(not(feature = "defmt-log"))]
    let _ = (from, to, event);
}

impl<S: Strategy> Strategy for Guarded<S> {
    type State = GuardedState<S::State>;

    /// The common path first (the module's "Cost"): a steady state (started, in Approach or
    /// Contact, tared) and a sample that passes the fused check (`plausible`) go straight to
    /// the accepted sample's work, which is then that of the full rule (`step_in_full`: its
    /// tests of the first step, the mode and the tare are decided by `steady`; its checks
    /// would pass). Everything else (a rejection, a jump's confirmation, a reading above
    /// `force_limit`, a protective mode, the tare while it collects, the first step on a
    /// `Default` state) takes the full rule, in the documented order.
    #[inline]
    fn step(&self, state: &mut Self::State, sample: Sample) -> Command {
        if state.steady && self.plausible(state, &sample) {
            state.missed_run = 0;
            state.rejected_run = 0;
            state.pending = None;
            state.last_sample = Some(sample);
            return self.accepted::<true>(state, sample);
        }
        self.step_in_full(state, sample)
    }

    /// The state at t = 0 for the desired force `f_r`: the wrapped strategy's, with the first
    /// step's own work done (the initial command, the follower at rest there, the ramp at
    /// `f_r`), so that no step carries it. For the first sample's `f_r` the commands
    /// are those of a `Default` state (whose first step does that work). Built in place by
    /// [`Strategy::init_state`].
    fn initial_state(&self, f_r: f32) -> Self::State {
        let mut state = GuardedState::default();
        self.init_state(&mut state, f_r);
        state
    }

    /// [`Strategy::initial_state`] where `state` lies: every field back to its default
    /// ([`GuardedState::reset`]), the wrapped strategy's state by its own `init_state`, then
    /// the first step's work. Out of line, so that its temporaries do not stay in the frame
    /// of the caller's control loop.
    #[inline(never)]
    fn init_state(&self, state: &mut Self::State, f_r: f32) {
        state.reset();
        self.inner.init_state(&mut state.inner, f_r);
        self.begin(state, f_r);
    }

    fn initial_command(&self, f_r: f32) -> Command {
        self.inner.initial_command(f_r)
    }

    fn missed(&self, state: &mut Self::State) -> Option<Command> {
        Some(self.step_missed(state))
    }
}

impl<const N: usize, const ON_MEASUREMENT: bool> Guarded<Foaic<N, ON_MEASUREMENT>> {
    /// Bumpless retuning through the guard: `new` may change the strategy's coefficients and
    /// the guard's configuration. The strategy is retuned by [`Foaic::retune`] with the force
    /// error it last saw; the guard's state (mode, follower, ramp, tare) carries over, so the
    /// next command continues from the last one's position and velocity.
    pub fn retune(&self, new: &Self, state: &mut GuardedState<FoaicState<N>>) {
        let last_df = self.last_force_error(state);
        self.inner.retune(&new.inner, &mut state.inner, last_df);
    }
}

#[cfg(test)]
mod tests {
    //! The step's common path against the full rule: [`Strategy::step`] (the common path when
    //! `steady` and [`Guarded::plausible`] allow it) and [`Guarded::step_in_full`] (the full
    //! rule on every sample) give the same command and the same state on every sample of
    //! long random runs through every rule (rejections, spikes, confirmed jumps, readings
    //! above `force_limit`, overloads, retractions, missed samples, the tare, the low-pass,
    //! resets), for each configuration; `steady` always equals its condition.
    use super::*;
    use crate::paper::{self, PaperSurface};
    use crate::safety::TareConfig;

    /// xorshift32: a reproducible sequence without a dependency.
    struct Rng(u32);

    impl Rng {
        fn next(&mut self) -> u32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 17;
            self.0 ^= self.0 << 5;
            self.0
        }

        /// Uniform in [0, 1).
        fn unit(&mut self) -> f32 {
            (self.next() >> 8) as f32 / (1u32 << 24) as f32
        }
    }

    /// The paper's guard, with shaping, with shaping and a tare, with a tare and a low-pass.
    fn configs() -> [GuardConfig; 4] {
        let guard = paper::guard();
        let shaped = GuardConfig {
            shaping: Some(paper::shaping()),
            ..guard
        };
        let tare = Some(TareConfig {
            samples: 20,
            max_std: 0.5,
        });
        [
            guard,
            shaped,
            GuardConfig { tare, ..shaped },
            GuardConfig {
                tare,
                force_low_pass: Some(300.0),
                ..guard
            },
        ]
    }

    fn steady_condition<St>(s: &GuardedState<St>) -> bool {
        s.started && !s.mode.is_protective() && s.tared
    }

    #[test]
    fn common_path_is_the_full_rule() {
        let foaic = Foaic::<5>::new(&paper::foaic(PaperSurface::Plane)).unwrap();
        let mut rng = Rng(0x9e37_79b9);
        let mut fast_steps = 0u32;
        // Samples in each mode (in the order of `Mode`), then samples not yet tared.
        let mut modes = [0u32; 7];
        for (c, config) in configs().iter().enumerate() {
            let guard = Guarded::new(foaic, config).unwrap();
            for run in 0..40 {
                let mut f_r = 12.0;
                let mut fast = if run % 2 == 0 {
                    guard.initial_state(f_r)
                } else {
                    GuardedState::default()
                };
                let mut full = fast.clone();
                // The paper's plane at 0.3 m, 5000 N/m, with a sensor bias.
                let (mut x, mut bias, mut x_e) = (guard.initial_command(f_r).x_d, 0.3, 0.3);
                for k in 0..3000 {
                    let event = rng.unit();
                    if event < 0.001 || (fast.in_safe_state() && event < 0.004) {
                        fast.reset();
                        full.reset();
                    }
                    if event < 0.01 {
                        f_r = rng.unit() * 620.0 - 10.0; // sometimes outside the bounds
                    }
                    if (0.01..0.013).contains(&event) {
                        x_e = 0.3 + (rng.unit() - 0.5) * 0.004; // a level change of the force
                    }
                    if (0.013..0.015).contains(&event) {
                        bias = rng.unit();
                    }
                    let noise = (rng.unit() - 0.5) * 0.2;
                    let mut f_e = 5000.0 * (x - x_e).max(0.0) + bias + noise;
                    // Bad readings in every run, ten times rarer in half of them (so that
                    // some retractions see the 100 clean samples of a release).
                    let reading = rng.unit() * if run % 4 < 2 { 1.0 } else { 10.0 };
                    if reading < 0.01 {
                        f_e = f32::NAN;
                    } else if reading < 0.02 {
                        f_e += 50.0; // a one-sample spike
                    } else if reading < 0.022 {
                        f_e = 1200.0 + rng.unit() * 100.0; // above force_limit
                    } else if reading < 0.0225 {
                        f_e = 450.0; // an overload when confirmed
                    } else if reading < 0.025 {
                        f_e = -1100.0; // below −force_limit
                    } else if reading < 0.027 {
                        f_e = f32::INFINITY;
                    }
                    let x_read = if rng.unit() < 0.005 { 1.5 } else { x };
                    let (a, b) = if rng.unit() < 0.01 {
                        (guard.step_missed(&mut fast), guard.step_missed(&mut full))
                    } else {
                        let sample = Sample {
                            f_e,
                            x: x_read,
                            f_r,
                        };
                        if fast.steady {
                            fast_steps += 1;
                        }
                        (
                            guard.step(&mut fast, sample),
                            guard.step_in_full(&mut full, sample),
                        )
                    };
                    assert_eq!(a, b, "config {c}, run {run}, sample {k}: command");
                    assert_eq!(fast, full, "config {c}, run {run}, sample {k}: state");
                    assert_eq!(fast.steady, steady_condition(&fast), "config {c}: steady");
                    x = a.x_d;
                    modes[fast.mode as usize] += 1;
                    if !fast.tared {
                        modes[6] += 1;
                    }
                }
            }
        }
        // Every mode and the tare were visited, and the common path was taken on most samples
        // (about 200 000 of 480 000 with this seed), so the comparison covers each of them.
        assert!(
            modes.iter().all(|&n| n > 100),
            "samples per mode, not tared: {modes:?}"
        );
        assert!(
            fast_steps > 100_000,
            "{fast_steps} samples on a steady state"
        );
    }
}
