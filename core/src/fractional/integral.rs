//! The fractional integral `D^−λ` (the `ki/s^λ` term of eq. 36) in its two realizations:
//! the literal Oustaloup of `s^−λ` and the split `(1/s)·s^(1−λ)`.
//!
//! # Literal or split (measured)
//!
//! *Literal* (as the paper writes it): the Oustaloup of s^−λ. Its DC gain is finite,
//! `ω_b^−λ` (31.6 for λ = ½ over the default band), so there is no true integral action below
//! ω_b: a constant error leaves a steady-state offset.
//! *Split* (FOMCON's `oustapid`): a Tustin integrator `T/2 (1 + z⁻¹)/(1 − z⁻¹)` after the
//! Oustaloup of s^(1−λ). One pole sits exactly at z = 1 (true integral action); the anti-windup
//! of the FOPID is what keeps it bounded.
//!
//! The figures measured by `tests/integral_oracle.rs` are listed in the [`super`] module docs;
//! [`IntegralRealization::default`] is chosen from them.

use super::oustaloup::{
    Band, Oustaloup, OustaloupCoefficients, OustaloupForm, OustaloupState, OustaloupStateF64,
};
use crate::compensated::KahanSum;
use crate::error::{finite_f32, positive_f32, ConfigError};

/// How `D^−λ` is realized (see the module docs for the measured comparison).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// Layout-stable: the C interface (core/ffi) reads C-written coefficients as this type in place.
#[repr(u8)]
pub enum IntegralRealization {
    /// The Oustaloup of `s^−λ` (eq. 32–33 with α = −λ): finite DC gain `ω_b^−λ`.
    Literal,
    /// `(1/s)·s^(1−λ)`: a Tustin integrator after the Oustaloup of `s^(1−λ)`; true integral
    /// action. The default (see the module docs for the measured reason).
    #[default]
    Split,
}

/// Settings of one fractional integral `D^−λ`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FractionalIntegralConfig {
    /// Order λ of the integral, in (0, 1] (paper: 0 < λ ≤ 1).
    pub lambda: f32,
    /// Lower band edge ω_b, rad/s.
    pub omega_b: f32,
    /// Upper band edge ω_h, rad/s (< π/T).
    pub omega_h: f32,
    /// Sample period T, s.
    pub sample_period: f32,
    /// Literal or split realization.
    pub realization: IntegralRealization,
}

impl FractionalIntegralConfig {
    /// `D^−lambda` at `sample_period` (s) with ω_b = 1e-3 rad/s, ω_h = 1e3 rad/s and the
    /// default realization ([`IntegralRealization::Split`]).
    pub fn new(lambda: f32, sample_period: f32) -> Self {
        Self {
            lambda,
            omega_b: super::OustaloupConfig::DEFAULT_OMEGA_B,
            omega_h: super::OustaloupConfig::DEFAULT_OMEGA_H,
            sample_period,
            realization: IntegralRealization::default(),
        }
    }
}

/// `D^−λ` with `S` sections in its Oustaloup part. `Copy`, immutable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FractionalIntegral<const S: usize> {
    /// Literal: Oustaloup of s^−λ. Split: Oustaloup of s^(1−λ).
    filter: Oustaloup<S>,
    realization: IntegralRealization,
    /// T/2, s (trapezoidal integrator of the split form).
    half_period: f32,
}

/// Precomputed coefficients of a [`FractionalIntegral`]: plain `Copy` data for the
/// design-off-target path ([`FractionalIntegral::from_coefficients`]), produced on the host by
/// [`FractionalIntegral::coefficients`].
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
pub struct FractionalIntegralCoefficients<const S: usize> {
    /// The Oustaloup part: of s^−λ (literal) or s^(1−λ) (split).
    pub filter: OustaloupCoefficients<S>,
    /// Literal or split.
    pub realization: IntegralRealization,
    /// T/2, s: half the filter's sample period (the split form's trapezoidal integrator).
    pub half_period: f32,
}

/// State of a [`FractionalIntegral`]: the Oustaloup sections, and for the split form the
/// previous filter output and the integrator accumulator. `Default` is at rest.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FractionalIntegralState<const S: usize> {
    pub(crate) filter: OustaloupState<S>,
    /// Split: previous output of the s^(1−λ) filter.
    pub(crate) prev: f32,
    /// Split: integrator accumulator (the operator's output), Kahan-compensated
    /// (`KahanSum`, `compensated.rs`).
    pub(crate) acc: KahanSum,
}

impl<const S: usize> FractionalIntegralState<S> {
    /// Back to rest.
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// Scales the Oustaloup part's history (section outputs, previous input and the split
    /// form's previous filter output) by `k`, as if its past input had been `k` times larger;
    /// the accumulator is kept. A non-finite result leaves the state unchanged.
    pub(crate) fn scale_filter(&mut self, k: f32) {
        let mut scaled = *self;
        scaled.filter.x.iter_mut().for_each(|x| *x *= k);
        scaled.filter.prev *= k;
        scaled.prev *= k;
        if scaled.filter.x.iter().all(|x| x.is_finite())
            && scaled.filter.prev.is_finite()
            && scaled.prev.is_finite()
        {
            *self = scaled;
        }
    }
}

impl<const S: usize> FractionalIntegral<S> {
    /// Designs `D^−λ`. Rejects λ outside (0, 1] (`OutOfRange("lambda")`), non-finite fields and
    /// every band error of [`Oustaloup::new`].
    pub fn new(cfg: &FractionalIntegralConfig) -> Result<Self, ConfigError> {
        let lambda = finite_f32(cfg.lambda, "lambda")?;
        if !(lambda > 0.0 && lambda <= 1.0) {
            return Err(ConfigError::OutOfRange("lambda"));
        }
        let lambda = f64::from(lambda);
        let band = Band::new(cfg.omega_b, cfg.omega_h, cfg.sample_period)?;
        Ok(Self::design(lambda, &band, cfg.realization))
    }

    /// Builds the operator from precomputed coefficients without the f64 design maths: the
    /// checks of [`Oustaloup::from_coefficients`] on `filter`, and `half_period` finite, > 0
    /// and equal to half the filter's sample period (`OutOfRange("half_period")`).
    pub fn from_coefficients(c: &FractionalIntegralCoefficients<S>) -> Result<Self, ConfigError> {
        let filter = Oustaloup::from_coefficients(&c.filter)?;
        let half_period = positive_f32(c.half_period, "half_period")?;
        if half_period != 0.5 * filter.sample_period() {
            return Err(ConfigError::OutOfRange("half_period"));
        }
        Ok(Self {
            filter,
            realization: c.realization,
            half_period,
        })
    }

    /// The precomputed coefficients, for [`FractionalIntegral::from_coefficients`].
    pub fn coefficients(&self) -> FractionalIntegralCoefficients<S> {
        FractionalIntegralCoefficients {
            filter: self.filter.coefficients(),
            realization: self.realization,
            half_period: self.half_period,
        }
    }

    pub(crate) fn design(lambda: f64, band: &Band, realization: IntegralRealization) -> Self {
        let alpha = match realization {
            IntegralRealization::Literal => -lambda,
            IntegralRealization::Split => 1.0 - lambda,
        };
        Self {
            filter: Oustaloup::design(alpha, band, OustaloupForm::Xue),
            realization,
            half_period: (0.5 * band.t) as f32,
        }
    }

    /// The realization this operator uses.
    pub fn realization(&self) -> IntegralRealization {
        self.realization
    }

    /// The Oustaloup part (of s^−λ for the literal form, of s^(1−λ) for the split form).
    pub fn filter(&self) -> &Oustaloup<S> {
        &self.filter
    }

    /// One sample of `y ≈ D^−λ u` (y in u's unit·s^λ). Non-finite input is held as in
    /// [`Oustaloup::step`]; an accumulator update that would overflow is skipped (held).
    #[inline(always)]
    pub fn step(&self, state: &mut FractionalIntegralState<S>, u: f32) -> f32 {
        let v = self.filter.step(&mut state.filter, u);
        match self.realization {
            IntegralRealization::Literal => v,
            IntegralRealization::Split => {
                // Compensated (Kahan) accumulation: the increment T/2 (v + v_prev) is often
                // far below one ulp of the accumulator on long runs (measured: a plain f32 sum
                // drifts 3 % from its f64 twin after 2e6 samples; compensated, see the tests).
                // An update that would overflow is skipped (the sum held).
                state.acc.add_if_finite(self.half_period * (v + state.prev));
                state.prev = v;
                state.acc.value()
            }
        }
    }

    /// One sample of `D^−λ u` whose output may not move beyond `[room_lo, room_hi]` in the
    /// direction it is moving from `last` (clamping anti-windup, used by the FOPID), for the
    /// split form (the caller has matched on [`Self::realization`]): the Oustaloup part always
    /// advances; the accumulator is clamped to the room (never pushed back past `last`), and
    /// its Kahan compensation cleared. Returns the output and whether the limit acted.
    ///
    /// The fast path is the common one, an output inside the room: two compares.
    #[inline(always)]
    pub(crate) fn step_limited_split(
        &self,
        state: &mut FractionalIntegralState<S>,
        u: f32,
        last: f32,
        room_lo: f32,
        room_hi: f32,
    ) -> (f32, bool) {
        // Only the accumulator is needed from before the step (no state snapshot).
        let entry_acc = state.acc.value();
        let y = self.step(state, u);
        // Inside the room (or a NaN room, ignored as `f32::max/min` do): nothing to limit.
        if !(y > room_hi || y < room_lo) {
            return (y, false);
        }
        let over = y > room_hi && y > last;
        let under = y < room_lo && y < last;
        if !(over || under) {
            return (y, false);
        }
        // `y` and `entry_acc` are finite (the accumulator never holds a non-finite value).
        let held = if over {
            let bound = if room_hi > entry_acc {
                room_hi
            } else {
                entry_acc
            };
            if bound < y {
                bound
            } else {
                y
            }
        } else {
            let bound = if room_lo < entry_acc {
                room_lo
            } else {
                entry_acc
            };
            if bound > y {
                bound
            } else {
                y
            }
        };
        state.acc.set(held);
        (held, true)
    }

    /// [`Self::step_limited_split`] for the literal form: the operator is linear in its input,
    /// so the step is taken on the largest fraction `s` in [0, 1] of `u` that keeps the output
    /// inside the room (s = 0 lets the state evolve freely with no new input); the state is
    /// the same interpolation of the zero-input and full-input successor states.
    ///
    /// Out of line: inlined into the FOPID's step, its state copies raised the register
    /// pressure of the split path the paper's controller runs (measured on the Cortex-M4F:
    /// stack spills in every FOAIC step).
    #[inline(never)]
    pub(crate) fn step_limited_literal(
        &self,
        state: &mut FractionalIntegralState<S>,
        u: f32,
        last: f32,
        room_lo: f32,
        room_hi: f32,
    ) -> (f32, bool) {
        let entry = *state;
        let y = self.step(state, u);
        let over = y > room_hi && y > last;
        let under = y < room_lo && y < last;
        if !(over || under) {
            return (y, false);
        }
        let room = if over { room_hi } else { room_lo };
        let full = *state;
        let mut free = entry;
        let y0 = self.step(&mut free, 0.0);
        let span = y - y0;
        let frac = if span != 0.0 {
            ((room - y0) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let mut blended = full;
        for ((b, f0), f1) in blended
            .filter
            .x
            .iter_mut()
            .zip(free.filter.x.iter())
            .zip(full.filter.x.iter())
        {
            *b = f0 + frac * (f1 - f0);
        }
        // The last input is blended with the rest: the blended step saw frac·u.
        blended.filter.prev = free.filter.prev + frac * (full.filter.prev - free.filter.prev);
        *state = blended;
        (y0 + frac * span, true)
    }

    /// Conditional integration after a limited sample ([`crate::strategy::conditioning`],
    /// eq. C3): if the last input `u` pushed the output against the sign of `cut`
    /// (`u · cut < 0`), it is taken back as if it had been 0 ([`Oustaloup::retract_last_input`]:
    /// the operator is linear), so that the operator integrates the input with its limited
    /// samples gated out, `D^−λ (u · [not limited])`. Split form: the accumulator and the
    /// previous filter output follow the changed filter output `Δv` (`acc ← acc + T/2 Δv`,
    /// `v_prev ← v_prev + Δv`). An input that pulls back out of the limit is kept. Returns the
    /// change of the output, in the output's unit (0 when kept). Constant time.
    #[inline]
    pub(crate) fn drop_limited_input(
        &self,
        state: &mut FractionalIntegralState<S>,
        cut: f32,
    ) -> f32 {
        if !(state.filter.last_input() * cut < 0.0) {
            return 0.0;
        }
        let dv = self.filter.retract_last_input(&mut state.filter);
        match self.realization {
            IntegralRealization::Literal => dv,
            IntegralRealization::Split => {
                let di = self.half_period * dv;
                state.acc.add(di);
                state.prev += dv;
                di
            }
        }
    }

    /// The same operator in f64 on the same coefficients (`filter` the Oustaloup part's f64
    /// state, `prev_acc` = (previous filter output, accumulator)): reference for the
    /// f32-vs-f64 tests.
    pub fn step_f64(
        &self,
        filter: &mut OustaloupStateF64<S>,
        prev_acc: &mut (f64, f64),
        u: f64,
    ) -> f64 {
        let v = self.filter.step_f64(filter, u);
        match self.realization {
            IntegralRealization::Literal => v,
            IntegralRealization::Split => {
                prev_acc.1 += f64::from(self.half_period) * (v + prev_acc.0);
                prev_acc.0 = v;
                prev_acc.1
            }
        }
    }

    /// The state a retuned integral restarts from, keeping the split accumulator `acc`:
    /// split form: its s^(1−λ) part at equilibrium for the constant input `u` (DC gain
    /// ω_b^(1−λ) ≤ 1, so it feeds the integrator what a long-constant input would, with no
    /// first-sample transient); literal form: at rest (its equilibrium would be
    /// ω_b^−λ · u, 31.6 u for λ = ½, to be cancelled by an equally large offset).
    pub(crate) fn restart_state(&self, u: f32, acc: f32) -> FractionalIntegralState<S> {
        match self.realization {
            IntegralRealization::Literal => FractionalIntegralState::default(),
            IntegralRealization::Split => {
                let prev = (self.filter.dc_gain() * f64::from(u)) as f32;
                FractionalIntegralState {
                    filter: self.filter.steady_state(u),
                    prev: if prev.is_finite() { prev } else { 0.0 },
                    acc: KahanSum::new(acc),
                }
            }
        }
    }
}
