//! The fractional-order PID of eq. 36, `C(s) = kp + ki/s^λ + kd s^μ`, with a per-term output
//! breakdown, output limits with clamping anti-windup on the integral, an optional derivative
//! roll-off and bumpless retuning.
//!
//! # Realization
//!
//! - P: `kp e`.
//! - I: `D^−λ (ki e)` by [`FractionalIntegral`] (literal or split, see [`crate::fractional`]).
//!   The gain `ki` is applied *before* the operator, so its state is in newtons and a change of
//!   `ki` only weights future errors (no output jump, as pid-rs stores `ki·e`).
//! - D: `kd · R(s) · s^μ e` with the Oustaloup of `s^μ` and the optional first-order roll-off
//!   `R(s) = ω_r/(s + ω_r)` (Tustin prewarped at ω_r). `kd` is applied *after* the operator: a
//!   change of `kd` then scales a smooth signal instead of feeding a step into a differentiator.
//!
//! # Anti-windup: clamping the integral to the room the limits leave
//!
//! Each sample first computes P and D, then the room `[lo − p − d, hi − p − d]` the output
//! limits leave for the integral term. If the integral would leave that room in the direction
//! it is moving, it is limited to the room's edge (never pushed back past its previous
//! value): the split form clamps its integrator accumulator (the Oustaloup part before it
//! keeps running); the literal form, being linear in its input, takes the step on the largest
//! fraction of the error that keeps it inside the room (fraction 0: the state evolves with no
//! new input). The output is then clamped to `output_limits` and `saturated` set. A plain
//! "hold the integral state" rule was tried first and measured to lock up: the held
//! Oustaloup state repeats the same first-sample transient for ever, so the output parked
//! 1.4 N below a 10 N limit in a 20 s saturation test. Clamping was chosen over
//! back-calculation because it needs no tracking gain to tune and cannot feed a correction
//! through the long memory of the fractional sections.
//!
//! # Bad input
//!
//! A non-finite error, or one beyond [`Fopid::error_limit`] (≥ 1e20 N for the paper's
//! designs), is replaced by the last accepted error (held). The operators cannot overflow:
//! below that limit neither the derivative nor its roll-off can (bounded-input bound, see
//! [`Oustaloup::step`](crate::fractional::Oustaloup::step)), the integral's Oustaloup part
//! holds inputs beyond its own input limit, and the split accumulator skips an overflowing
//! update. If a finite but huge error (≳ f32::MAX/k_p) still makes the
//! unsaturated sum non-finite, the previous output is returned with `saturated = true`; the
//! operators (and a literal integral's decaying retuning offset) keep that sample (finite),
//! the last error, integral term and output are not updated. The state never holds a non-finite value.
//!
//! # Bumpless retuning
//!
//! [`Fopid::retune`] keeps every operator state whose design did not change; an operator whose
//! design changed (new λ, μ, band, T or roll-off) is restarted: the derivative, the roll-off
//! and the s^(1−λ) part of a split integral at their equilibrium for the last error (small DC
//! gains, no first-sample kick), a literal integral at rest (its equilibrium ω_b^−λ·ki·e
//! would need an equally large cancelling offset). It then evaluates the new controller on
//! that error and folds the difference to the last applied output into the integral (the
//! split accumulator, or for the literal form an offset that decays at the literal filter's
//! slowest pole, which is what an integral state of that filter would do). The next `step`
//! with the same error returns the last output.

use crate::error::{finite_f32, non_negative_f32, ordered_f32, positive_f32, ConfigError};
use crate::fractional::oustaloup::{
    chain_limit, Band, Differentiating, DifferentiatingState, Oustaloup, OustaloupForm,
};
use crate::fractional::section::Section;
use crate::fractional::{
    FractionalIntegral, FractionalIntegralCoefficients, FractionalIntegralState,
    IntegralRealization, OustaloupCoefficients, OustaloupConfig, SectionCoefficients,
};
use core::f64::consts::PI;

/// Settings of a fractional-order PID (eq. 36), in physical units. The controller acts on the
/// force error Δf = f_r − f_e (N, eq. 37) and outputs the impedance input u (N).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FopidConfig {
    /// Proportional gain k_p (dimensionless, N/N), finite and ≥ 0.
    pub kp: f32,
    /// Integral gain k_i (1/s^λ), finite and ≥ 0.
    pub ki: f32,
    /// Derivative gain k_d (s^μ), finite and ≥ 0.
    pub kd: f32,
    /// Integral order λ, in (0, 1] (paper, Section 3.4: 0 < λ, μ ≤ 1).
    pub lambda: f32,
    /// Derivative order μ, in (0, 1].
    pub mu: f32,
    /// Lower Oustaloup band edge ω_b, rad/s (both operators).
    pub omega_b: f32,
    /// Upper Oustaloup band edge ω_h, rad/s, below the Nyquist limit π/T.
    pub omega_h: f32,
    /// Sample period T, s.
    pub sample_period: f32,
    /// Realization of `ki/s^λ`.
    pub integral: IntegralRealization,
    /// (lower, upper) output limits, N; finite, lower < upper.
    pub output_limits: (f32, f32),
    /// Corner ω_r of the optional derivative roll-off `ω_r/(s + ω_r)`, rad/s (> 0, < π/T);
    /// `None` = no roll-off (the Oustaloup of s^μ is then flat at ω_h^μ above ω_h).
    pub derivative_rolloff: Option<f32>,
}

impl FopidConfig {
    /// Default output limits, N: ±1 kN, a safety bound above anything the paper's gains
    /// produce (their largest term is the derivative's first-sample response to a 12 N error
    /// step: at most `kd ω_h^μ · 12 N` = 0.3 · 251 · 12 ≈ 900 N, measured 844 N at T = 0.2 ms
    /// with the default band).
    pub const DEFAULT_OUTPUT_LIMITS: (f32, f32) = (-1000.0, 1000.0);

    /// The paper's parameterization (eq. 36) with the documented defaults for what it leaves
    /// unstated: ω_b = 1e-3 rad/s, ω_h = 1e3 rad/s (FOMCON's), the default
    /// [`IntegralRealization`] (split), output limits [`Self::DEFAULT_OUTPUT_LIMITS`] and no
    /// derivative roll-off (the paper has none). Example, plane scenario:
    /// `FopidConfig::paper(0.85, 0.1, 0.3, 0.5, 0.8, 2e-4)`.
    pub fn paper(kp: f32, ki: f32, kd: f32, lambda: f32, mu: f32, sample_period: f32) -> Self {
        Self {
            kp,
            ki,
            kd,
            lambda,
            mu,
            omega_b: OustaloupConfig::DEFAULT_OMEGA_B,
            omega_h: OustaloupConfig::DEFAULT_OMEGA_H,
            sample_period,
            integral: IntegralRealization::default(),
            output_limits: Self::DEFAULT_OUTPUT_LIMITS,
            derivative_rolloff: None,
        }
    }
}

/// One sample of the FOPID: the three terms and their limited sum, N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FopidOutput {
    /// Proportional term `kp e`, N.
    pub p: f32,
    /// Integral term `ki D^−λ e` (after anti-windup), N.
    pub i: f32,
    /// Derivative term `kd D^μ e` (after the optional roll-off), N.
    pub d: f32,
    /// `p + i + d` clamped to the output limits, N. Always finite.
    pub total: f32,
    /// The output limits acted in this sample: the unsaturated sum was outside them, or the
    /// anti-windup limited the integral to the room they leave (or the sample was discarded).
    pub saturated: bool,
}

/// The fractional-order PID of eq. 36 with `S` Oustaloup sections per operator. `Copy`,
/// immutable; see the module docs for the realization, anti-windup and retuning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fopid<const S: usize> {
    kp: f32,
    ki: f32,
    kd: f32,
    integral: FractionalIntegral<S>,
    /// The Oustaloup of s^μ (μ > 0: always the differentiating form).
    derivative: Differentiating<S>,
    rolloff: Option<Section>,
    lo: f32,
    hi: f32,
    /// Per-sample decay distance of the retuning offset (literal form; 0 for split).
    offset_decay: f32,
    /// Largest accepted |error|, N (see [`Fopid::error_limit`]).
    error_limit: f32,
}

/// Precomputed coefficients of a [`Fopid`]: plain `Copy` data (f32, `bool`, enums), for
/// building the controller on a target without the f64 design maths
/// ([`Fopid::from_coefficients`]); produced on the host by [`Fopid::coefficients`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "[crate::fractional::BranchCoefficients; S]: serde::Serialize",
        deserialize = "[crate::fractional::BranchCoefficients; S]: serde::Deserialize<'de>"
    ))
)]
// Layout-stable: the C interface (core/ffi) reads C-written coefficients as this type in place.
#[repr(C)]
pub struct FopidCoefficients<const S: usize> {
    /// Proportional gain k_p, ≥ 0.
    pub kp: f32,
    /// Integral gain k_i (1/s^λ), ≥ 0.
    pub ki: f32,
    /// Derivative gain k_d (s^μ), ≥ 0.
    pub kd: f32,
    /// The operator `D^−λ`.
    pub integral: FractionalIntegralCoefficients<S>,
    /// The Oustaloup operator of `s^μ`.
    pub derivative: OustaloupCoefficients<S>,
    /// The derivative roll-off `ω_r/(s + ω_r)` as one low-pass-form section, if any.
    pub rolloff: Option<SectionCoefficients>,
    /// (lower, upper) output limits, N; finite, lower < upper.
    pub output_limits: (f32, f32),
    /// Per-sample decay distance of the literal form's retuning offset, in [0, 2) (0 for the
    /// split form).
    pub offset_decay: f32,
}

/// State of a [`Fopid`]. `Default` is at rest with zero error and zero output.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FopidState<const S: usize> {
    integral: FractionalIntegralState<S>,
    derivative: DifferentiatingState<S>,
    /// Roll-off section state.
    rolloff: f32,
    /// Retuning offset of the literal integral, N.
    offset: f32,
    last_error: f32,
    /// Last accepted separate derivative input of [`Fopid::step_with_derivative_input`], N (0 if none yet).
    last_derivative_input: f32,
    last_i: f32,
    last_total: f32,
}

impl<const S: usize> FopidState<S> {
    /// Back to rest.
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// The last applied (limited) output, N.
    pub fn last_output(&self) -> f32 {
        self.last_total
    }

    /// The last accepted separate derivative input of [`Fopid::step_with_derivative_input`], N (0 if none).
    pub fn last_derivative_input(&self) -> f32 {
        self.last_derivative_input
    }
}

/// The input limit of the derivative chain, Oustaloup of s^μ then the roll-off (in f32, the
/// same in [`Fopid::new`] and [`Fopid::from_coefficients`]); 0 if its bound overflows.
fn error_limit<const S: usize>(derivative: &Differentiating<S>, rolloff: Option<&Section>) -> f32 {
    chain_limit(derivative.operator().unit_bounds(), rolloff.copied())
}

impl<const S: usize> Fopid<S> {
    /// Builds the controller. Rejects: `kp`, `ki`, `kd` non-finite (`NonFinite`) or negative
    /// (`Negative`); `lambda`, `mu` outside (0, 1] (`OutOfRange`); every band error of
    /// [`Oustaloup::new`]; non-finite `output_limits` (`NonFinite("output_limits")`) or
    /// lower ≥ upper (`InvertedRange("output_limits")`); a roll-off that is not > 0
    /// (`NotPositive`) or at/above π/T (`AboveNyquist("derivative_rolloff")`).
    pub fn new(cfg: &FopidConfig) -> Result<Self, ConfigError> {
        let kp = non_negative_f32(cfg.kp, "kp")?;
        let ki = non_negative_f32(cfg.ki, "ki")?;
        let kd = non_negative_f32(cfg.kd, "kd")?;
        let lambda = finite_f32(cfg.lambda, "lambda")?;
        if !(lambda > 0.0 && lambda <= 1.0) {
            return Err(ConfigError::OutOfRange("lambda"));
        }
        let mu = finite_f32(cfg.mu, "mu")?;
        if !(mu > 0.0 && mu <= 1.0) {
            return Err(ConfigError::OutOfRange("mu"));
        }
        let (lambda, mu) = (f64::from(lambda), f64::from(mu));
        let band = Band::new(cfg.omega_b, cfg.omega_h, cfg.sample_period)?;
        let (lo, hi) = ordered_f32(cfg.output_limits.0, cfg.output_limits.1, "output_limits")?;
        let rolloff = match cfg.derivative_rolloff {
            None => None,
            Some(w) => {
                let w = f64::from(positive_f32(w, "derivative_rolloff")?);
                // π/T is a derived design limit: computed, and compared, in f64.
                if w >= PI / band.t {
                    return Err(ConfigError::AboveNyquist("derivative_rolloff"));
                }
                let kappa = w / libm::tan(0.5 * w * band.t);
                Some(Section::tustin_lowpass(w, kappa))
            }
        };
        let integral = FractionalIntegral::design(lambda, &band, cfg.integral);
        let offset_decay = match cfg.integral {
            IntegralRealization::Literal => integral.filter().slowest_pole_distance(),
            IntegralRealization::Split => 0.0,
        };
        // μ > 0: the design is in the differentiating form.
        let derivative = Differentiating::new(Oustaloup::design(mu, &band, OustaloupForm::Xue))
            .ok_or(ConfigError::OutOfRange("mu"))?;
        Ok(Self {
            kp,
            ki,
            kd,
            integral,
            error_limit: error_limit(&derivative, rolloff.as_ref()),
            derivative,
            rolloff,
            lo,
            hi,
            offset_decay,
        })
    }

    /// Builds the controller from precomputed coefficients, checked in f32 without the f64
    /// design maths. Rejects: `kp`, `ki`, `kd` non-finite or negative; every error of
    /// [`FractionalIntegral::from_coefficients`] and [`Oustaloup::from_coefficients`]; a
    /// derivative whose sample period differs from the integral's, or that is not in the
    /// differentiating form (`OutOfRange("derivative")`: s^μ with μ > 0 always is); a roll-off section that is not finite and stable
    /// (`NonFinite`/`OutOfRange("rolloff")`), or one that makes the derivative chain's gain
    /// bound overflow (`OutOfRange("rolloff")`); non-finite or inverted `output_limits`;
    /// `offset_decay` outside [0, 2) (`OutOfRange("offset_decay")`).
    pub fn from_coefficients(c: &FopidCoefficients<S>) -> Result<Self, ConfigError> {
        let kp = non_negative_f32(c.kp, "kp")?;
        let ki = non_negative_f32(c.ki, "ki")?;
        let kd = non_negative_f32(c.kd, "kd")?;
        let integral = FractionalIntegral::from_coefficients(&c.integral)?;
        let derivative = Differentiating::new(Oustaloup::from_coefficients(&c.derivative)?)
            .ok_or(ConfigError::OutOfRange("derivative"))?;
        if derivative.operator().sample_period() != integral.filter().sample_period() {
            return Err(ConfigError::OutOfRange("derivative"));
        }
        let rolloff = match &c.rolloff {
            None => None,
            Some(r) => Some(Section::from_coefficients(r, "rolloff")?),
        };
        let (lo, hi) = ordered_f32(c.output_limits.0, c.output_limits.1, "output_limits")?;
        let offset_decay = non_negative_f32(c.offset_decay, "offset_decay")
            .map_err(|_| ConfigError::OutOfRange("offset_decay"))?;
        if !(offset_decay < 2.0) {
            return Err(ConfigError::OutOfRange("offset_decay"));
        }
        let error_limit = error_limit(&derivative, rolloff.as_ref());
        if !(error_limit > 0.0) {
            return Err(ConfigError::OutOfRange("rolloff"));
        }
        Ok(Self {
            kp,
            ki,
            kd,
            integral,
            derivative,
            rolloff,
            lo,
            hi,
            offset_decay,
            error_limit,
        })
    }

    /// The precomputed coefficients, for [`Fopid::from_coefficients`].
    pub fn coefficients(&self) -> FopidCoefficients<S> {
        FopidCoefficients {
            kp: self.kp,
            ki: self.ki,
            kd: self.kd,
            integral: self.integral.coefficients(),
            derivative: self.derivative.operator().coefficients(),
            rolloff: self.rolloff.as_ref().map(Section::coefficients),
            output_limits: (self.lo, self.hi),
            offset_decay: self.offset_decay,
        }
    }

    /// Largest |error| `step` accepts, N; a larger (or non-finite) error is replaced by the
    /// last accepted one. It is the input limit of the derivative chain (the Oustaloup of
    /// s^μ followed by the roll-off, bounded as one cascade, see
    /// [`Oustaloup::step`]): below it neither can overflow, so neither needs a test of its
    /// own. ≥ 1e20 N for the paper's designs.
    pub fn error_limit(&self) -> f32 {
        self.error_limit
    }

    /// The integral operator `D^−λ`.
    pub fn integral(&self) -> &FractionalIntegral<S> {
        &self.integral
    }

    /// The Oustaloup operator of `s^μ`.
    pub fn derivative(&self) -> &Oustaloup<S> {
        self.derivative.operator()
    }

    /// (lower, upper) output limits, N.
    pub fn output_limits(&self) -> (f32, f32) {
        (self.lo, self.hi)
    }

    /// P on `e`, D on `d_in` (advancing the derivative state) and the decayed offset.
    fn p_d(&self, state: &mut FopidState<S>, e: f32, d_in: f32) -> (f32, f32, f32) {
        let p = self.kp * e;
        let offset = state.offset - self.offset_decay * state.offset;
        let raw_d = self.derivative.step(&mut state.derivative, d_in);
        let shaped = match &self.rolloff {
            Some(sec) => sec.step(&mut state.rolloff, raw_d),
            None => raw_d,
        };
        (p, self.kd * shaped, offset)
    }

    /// Advances the three operators (P and I on `e`, D on `d_in`) without limits: (p, i, d).
    fn advance(&self, state: &mut FopidState<S>, e: f32, d_in: f32) -> (f32, f32, f32) {
        let (p, d, offset) = self.p_d(state, e, d_in);
        let i = self.integral.step(&mut state.integral, self.ki * e) + offset;
        (p, i, d)
    }

    /// One control sample on the force error `error` = Δf = f_r − f_e (N). Constant time,
    /// never fails; see the module docs for anti-windup and the handling of bad input.
    ///
    /// The operators advance in place: no snapshot of the state (a 68-byte copy measured at
    /// ~100 instructions per step on the Cortex-M4F; local copies committed at the end cost
    /// ~30 more in register spills), and no finiteness test per block (the error limit
    /// bounds the derivative chain). Inlined, see `tests/firmware/BENCHMARKS-firmware.md`.
    #[inline(always)]
    pub fn step(&self, state: &mut FopidState<S>, error: f32) -> FopidOutput {
        self.step_with_derivative_input(state, error, None)
    }

    /// [`Self::step`] with the derivative acting on `Some(derivative_input)` (N) instead of the
    /// error: `u = kp e + ki D^−λ e + kd D^μ derivative_input` (a two-degree-of-freedom FOPID;
    /// `None` is [`Self::step`]). With `derivative_input = −f_e` (derivative on the measurement)
    /// the derivative does not respond to steps of f_r, nor to the error step at start-up, which
    /// on a stiff surface is what makes the contact overshoot (`TUNING.md`). A non-finite or
    /// out-of-limit `derivative_input` is replaced by the last accepted one, as the error is.
    /// One code path for both (the firmware budgets count this step).
    #[inline(always)]
    pub fn step_with_derivative_input(
        &self,
        state: &mut FopidState<S>,
        error: f32,
        derivative_input: Option<f32>,
    ) -> FopidOutput {
        // One test for NaN, ±∞ and inputs beyond the derivative chain's input limit.
        let e = if error.abs() <= self.error_limit {
            error
        } else {
            state.last_error
        };
        let d_in = match derivative_input {
            None => e,
            Some(y) => {
                let y = if y.abs() <= self.error_limit {
                    y
                } else {
                    state.last_derivative_input
                };
                state.last_derivative_input = y;
                y
            }
        };
        let p = self.kp * e;
        let raw_d = self.derivative.step_accepted(&mut state.derivative, d_in);
        let d = self.kd
            * match &self.rolloff {
                // Always in the low-pass form (its zero is at z = −1, d_z = 2); bounded by
                // the error limit, like the derivative.
                Some(sec) => sec.step(&mut state.rolloff, raw_d),
                None => raw_d,
            };
        // The integral term within the room the limits leave for it, given this sample's P
        // and D, and the retuning offset it includes.
        let (i, limited) = match self.integral.realization() {
            // The split form holds its retuning offset in the accumulator: `state.offset` is
            // 0 (`retune` folds it in, and its decay distance is 0), so it is not read.
            IntegralRealization::Split => self.integral.step_limited_split(
                &mut state.integral,
                self.ki * e,
                state.last_i,
                self.lo - p - d,
                self.hi - p - d,
            ),
            IntegralRealization::Literal => {
                // The offset decays with the operator states (kept even if the sum below is
                // not finite, as they are).
                let offset = state.offset - self.offset_decay * state.offset;
                state.offset = offset;
                let (raw_i, limited) = self.integral.step_limited_literal(
                    &mut state.integral,
                    self.ki * e,
                    state.last_i - offset,
                    self.lo - p - d - offset,
                    self.hi - p - d - offset,
                );
                (raw_i + offset, limited)
            }
        };
        let unsat = p + i + d;
        // Clamp by compares (`f32::max/min` are library calls on ARMv7E-M). The common case,
        // inside the (finite) limits, is two compares and implies a finite sum.
        let (total, saturated) = if unsat >= self.lo && unsat <= self.hi {
            (unsat, limited)
        } else if !unsat.is_finite() {
            return Self::discarded(state);
        } else if unsat > self.hi {
            (self.hi, true)
        } else {
            (self.lo, true)
        };
        state.last_error = e;
        state.last_i = i;
        state.last_total = total;
        FopidOutput {
            p,
            i,
            d,
            total,
            saturated,
        }
    }

    /// The output of a sample whose unsaturated sum is not finite: the last output, held
    /// (see the module docs). Out of line and cold.
    #[cold]
    #[inline(never)]
    fn discarded(state: &FopidState<S>) -> FopidOutput {
        FopidOutput {
            p: state.last_total - state.last_i,
            i: state.last_i,
            d: 0.0,
            total: state.last_total,
            saturated: true,
        }
    }

    /// The output of the last [`Self::step`] drove a command that the guard's set-point
    /// shaping limited by `cut` (`x_d − x_d^req`, m; the output raises `x_d`, eq. 37):
    /// conditional integration ([`crate::strategy::conditioning`], eq. C3). The integral's
    /// input of that sample is dropped if it pushed the output further in the direction that
    /// was cut (for `cut < 0` a growing integral, for `cut > 0` a falling one); P, D and the
    /// output of that sample stay as applied (`last_output` is what the impedance model
    /// received). Constant time, no failure; see [`FractionalIntegral`] for the split and
    /// literal forms.
    #[inline]
    pub fn command_limited(&self, state: &mut FopidState<S>, cut: f32) {
        state.last_i += self.integral.drop_limited_input(&mut state.integral, cut);
    }

    /// Hands the running state over from `self` to `new` between two samples without an
    /// output jump: after this, `new.step(state, last_error)` returns (to f32 rounding) the
    /// last output applied by `self`, clamped into `new`'s limits. `last_error` is the error of
    /// that last sample (N; a non-finite value falls back to the error the state remembers).
    ///
    /// Gains-only retunes keep every operator state (the split integral's s^(1−λ) history is
    /// rescaled to the new ki), so the output then continues smoothly. When μ, the band, T or
    /// the roll-off change, the restarted derivative has no record of the error's slope: the
    /// following samples show a transient of about `kd ω_h^μ |Δe|` (its high-frequency gain
    /// times the per-sample change of the error) that decays at the fast corners (ms).
    pub fn retune(&self, new: &Self, state: &mut FopidState<S>, last_error: f32) {
        self.retune_with_derivative_input(new, state, last_error, None);
    }

    /// [`Self::retune`] for a controller stepped by [`Self::step_with_derivative_input`]: the derivative is
    /// restarted on `Some(last_derivative_input)` (N; non-finite: the one the state remembers;
    /// `None`: on the error, as [`Self::retune`]), the proportional and integral parts on
    /// `last_error`.
    pub fn retune_with_derivative_input(
        &self,
        new: &Self,
        state: &mut FopidState<S>,
        last_error: f32,
        last_derivative_input: Option<f32>,
    ) {
        let e = if last_error.is_finite() {
            last_error
        } else {
            state.last_error
        };
        let d_in = match last_derivative_input {
            None => e,
            Some(y) if y.is_finite() => y,
            Some(_) => state.last_derivative_input,
        };
        let target = state.last_total.max(new.lo).min(new.hi);
        let same_integral = new.integral == self.integral;
        if same_integral
            && new.ki != self.ki
            && new.integral.realization() == IntegralRealization::Split
        {
            // The s^(1−λ) part of a split integral is linear in its input ki·e: rescale its
            // history to the new ki (or restart it if the old ki was 0), so that it does not
            // see a step of (ki_new − ki_old)·e. The accumulator is kept.
            if self.ki != 0.0 {
                state.integral.scale_filter(new.ki / self.ki);
            } else {
                let acc = state.integral.acc.value();
                state.integral = new.integral.restart_state(new.ki * e, acc);
            }
        }
        if !same_integral {
            let acc = match self.integral.realization() {
                IntegralRealization::Split => state.integral.acc.value(),
                IntegralRealization::Literal => 0.0,
            };
            state.integral = new.integral.restart_state(new.ki * e, acc);
        }
        if new.integral.realization() == IntegralRealization::Split {
            // A split integral holds its offset in the accumulator.
            state.integral.acc.shift(state.offset);
            state.offset = 0.0;
        }
        if new.derivative != self.derivative {
            state.derivative = Differentiating::steady_state(d_in);
        }
        if new.rolloff != self.rolloff || new.derivative != self.derivative {
            let dc = new.derivative.operator().dc_gain() * f64::from(d_in);
            state.rolloff = match &new.rolloff {
                Some(sec) => sec.equilibrium(dc).1 as f32,
                None => 0.0,
            };
            if !state.rolloff.is_finite() {
                state.rolloff = 0.0;
            }
        }
        // Dry run of the new controller on the last error, then absorb the difference.
        let mut probe = *state;
        let (p, i, d) = new.advance(&mut probe, e, d_in);
        let delta = target - (p + i + d);
        if !delta.is_finite() {
            return;
        }
        match new.integral.realization() {
            IntegralRealization::Split => state.integral.acc.shift(delta),
            IntegralRealization::Literal => {
                state.offset += delta / (1.0 - new.offset_decay);
            }
        }
        state.last_i = i + delta;
        state.last_total = target;
        state.last_error = e;
        if last_derivative_input.is_some() {
            state.last_derivative_input = d_in;
        }
    }
}
