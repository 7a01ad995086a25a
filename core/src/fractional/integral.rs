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

use super::oustaloup::{Band, Oustaloup, OustaloupForm, OustaloupState};
use crate::error::{finite, ConfigError};

/// How `D^−λ` is realized (see the module docs for the measured comparison).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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

/// State of a [`FractionalIntegral`]: the Oustaloup sections, and for the split form the
/// previous filter output and the integrator accumulator. `Default` is at rest.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FractionalIntegralState<const S: usize> {
    pub(crate) filter: OustaloupState<S>,
    /// Split: previous output of the s^(1−λ) filter.
    pub(crate) prev: f32,
    /// Split: integrator accumulator (the operator's output).
    pub(crate) acc: f32,
}

impl<const S: usize> FractionalIntegralState<S> {
    /// Back to rest.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

impl<const S: usize> FractionalIntegral<S> {
    /// Designs `D^−λ`. Rejects λ outside (0, 1] (`OutOfRange("lambda")`), non-finite fields and
    /// every band error of [`Oustaloup::new`].
    pub fn new(cfg: &FractionalIntegralConfig) -> Result<Self, ConfigError> {
        let lambda = finite(f64::from(cfg.lambda), "lambda")?;
        if !(lambda > 0.0 && lambda <= 1.0) {
            return Err(ConfigError::OutOfRange("lambda"));
        }
        let band = Band::new(cfg.omega_b, cfg.omega_h, cfg.sample_period)?;
        Ok(Self::design(lambda, &band, cfg.realization))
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
    pub fn step(&self, state: &mut FractionalIntegralState<S>, u: f32) -> f32 {
        let v = self.filter.step(&mut state.filter, u);
        match self.realization {
            IntegralRealization::Literal => v,
            IntegralRealization::Split => {
                let acc = state.acc + self.half_period * (v + state.prev);
                if acc.is_finite() {
                    state.acc = acc;
                }
                state.prev = v;
                state.acc
            }
        }
    }

    /// The same operator in f64 on the same coefficients (`x` section states, `prev_acc` =
    /// (previous filter output, accumulator)): reference for the f32-vs-f64 tests.
    pub fn step_f64(&self, x: &mut [f64; S], prev_acc: &mut (f64, f64), u: f64) -> f64 {
        let v = self.filter.step_f64(x, u);
        match self.realization {
            IntegralRealization::Literal => v,
            IntegralRealization::Split => {
                prev_acc.1 += f64::from(self.half_period) * (v + prev_acc.0);
                prev_acc.0 = v;
                prev_acc.1
            }
        }
    }

    /// The state at rest under the constant input `u`, keeping the accumulator `acc` of the
    /// split form (the literal form has none). Used for bumpless retuning.
    pub(crate) fn steady_state(&self, u: f32, acc: f32) -> FractionalIntegralState<S> {
        let filter = self.filter.steady_state(u);
        let prev = (self.filter.dc_gain() * f64::from(u)) as f32;
        match self.realization {
            IntegralRealization::Literal => FractionalIntegralState {
                filter,
                prev: 0.0,
                acc: 0.0,
            },
            IntegralRealization::Split => FractionalIntegralState {
                filter,
                prev: if prev.is_finite() { prev } else { 0.0 },
                acc,
            },
        }
    }
}
