//! The online environment estimator of Section 3.2 (eqs. 16–26) and the adaptive reference
//! trajectory of eq. 24.
//!
//! Model: `f̂_e = k̂_e (x − x̂_e)` (eq. 16, with the measured `x`). Update law, eq. 23:
//!
//! ```text
//! k̂_e' = −η1 · x · (f̂_e − f_e)
//! x̂_e' = +(f̂_e − f_e) / k̂_e · (η1 · x · x̂_e + η2)
//! ```
//!
//! **Eq. 25 is a typo.** As printed it integrates `x̂_e' = −(f̂_e − f_e)/k̂_e · (…)`; the
//! Lyapunov derivation (eqs. 19–22, `V̇ = −2 (f̂_e − f_e)² ≤ 0`) gives eq. 23's plus sign.
//! Simulated literally on the paper's plane scenario the printed sign diverges (x̂_e runs away
//! and the force is lost); [`EstimatorLaw::Eq25Printed`] exists only so a test can show it.
//!
//! Integration: forward Euler at the sample period. The estimation error obeys
//! `φ̇ = −Γ⁻¹ [x, −1]ᵀ [x, −1] φ`, whose only non-zero rate is `η1 x² + η2` ≈ 20 1/s for the
//! paper's values: at T = 0.2 ms that is `|λT|` ≈ 4e-3, far inside Euler's stability limit of 2.
//! Both estimates are accumulated with Kahan compensation (`KahanSum`, `compensated.rs`): the
//! per-sample increment of `k̂_e` (`T η1 x e` ≈ 4.5e-3·e N/m) is below half an f32 ulp of
//! 4500 N/m (2.4e-4) once |e| < 0.05 N, and a plain sum would freeze the adaptation exactly
//! where it matters.
//!
//! A projection clamps `k̂_e` and `x̂_e` into configured bounds after every update (the law and
//! eq. 24 divide by `k̂_e`, so its lower bound must be > 0). Optional contact gating freezes the
//! adaptation while the measured force is below a threshold (off by default, as in the paper).
//! With a single regressor `[x, −1]` and an almost constant `x`, `k_e` and `x_e` are not
//! separately identifiable: `f̂_e → f_e`, but `k̂_e` need not reach `k_e`.

use crate::compensated::KahanSum;
use crate::error::{finite_f32, ordered_f32, positive_f32, ConfigError};

/// Smallest admissible lower projection bound of `k̂_e`, N/m. The reference `x_r = x̂_e + f_r/k̂_e`
/// divides by `k̂_e`: a bound near zero (a subnormal, say) turns a finite `f_r` into an infinite
/// command. No contact worth controlling is softer than 1 N/m.
pub const MIN_STIFFNESS_BOUND: f32 = 1.0;

/// Which sign the `x̂_e` update uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// Layout-stable: the C interface (core/ffi) reads C-written coefficients as this type in place.
#[repr(u8)]
pub enum EstimatorLaw {
    /// Eq. 23: `x̂_e' = +(f̂_e − f_e)/k̂_e · (η1 x x̂_e + η2)`, the sign the Lyapunov derivation gives.
    #[default]
    Eq23,
    /// Eq. 25 exactly as printed (a minus sign): diverges. For demonstrating the typo only.
    Eq25Printed,
}

/// Parameters of the environment estimator (Section 3.2).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct EstimatorConfig {
    /// Adaptation rate `η1 = 1/r1`, 1/(m·s) per N … (eq. 26), > 0. Paper: 75.
    pub eta1: f32,
    /// Adaptation rate `η2 = 1/r2` (eq. 25), > 0. Paper: 13.
    pub eta2: f32,
    /// Initial stiffness estimate `k̂_e(0)`, N/m. Paper: 4500.
    pub k_e_hat0: f32,
    /// Initial surface-position estimate `x̂_e(0)`, m. Paper: 0.295.
    pub x_e_hat0: f32,
    /// Projection bounds `(min, max)` of `k̂_e`, N/m; `min > 0`.
    pub k_e_bounds: (f32, f32),
    /// Projection bounds `(min, max)` of `x̂_e`, m.
    pub x_e_bounds: (f32, f32),
    /// Sample period `T`, s.
    pub sample_period: f32,
    /// Contact gating: adapt only while the measured force exceeds this threshold, N.
    /// `None` (the paper's behaviour) always adapts.
    pub contact_threshold: Option<f32>,
    /// Sign of the `x̂_e` update: eq. 23 (correct) or eq. 25 as printed.
    pub law: EstimatorLaw,
}

/// Coefficients of the estimator: the checked [`EstimatorCoefficients`] with the law's sign
/// as the factor the step multiplies by. The rates `η1`, `η2` and `T` are not kept: the step
/// uses only their products `T η1`, `T η2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvironmentEstimator {
    c: EstimatorCoefficients,
    /// +1 for [`EstimatorLaw::Eq23`], −1 for [`EstimatorLaw::Eq25Printed`].
    sign: f32,
}

/// Precomputed coefficients of an [`EnvironmentEstimator`], what its step uses and nothing
/// else: plain `Copy` data for building it on a target without f64 code
/// ([`EnvironmentEstimator::from_coefficients`]); produced on the host by
/// [`EnvironmentEstimator::coefficients`]. The fields after the two products are those of
/// [`EstimatorConfig`] of the same name, with the same rules.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// Layout-stable: the C interface (core/ffi) reads C-written coefficients as this type in place.
#[repr(C)]
pub struct EstimatorCoefficients {
    /// `T η1` per sample, 1/(m·s)·s … (the f32 rounding of the f64 product), > 0.
    pub t_eta1: f32,
    /// `T η2` per sample (the f32 rounding of the f64 product), > 0.
    pub t_eta2: f32,
    /// Initial stiffness estimate `k̂_e(0)`, N/m, inside `k_e_bounds`.
    pub k_e_hat0: f32,
    /// Initial surface-position estimate `x̂_e(0)`, m, inside `x_e_bounds`.
    pub x_e_hat0: f32,
    /// Projection bounds `(min, max)` of `k̂_e`, N/m; `min ≥` [`MIN_STIFFNESS_BOUND`].
    pub k_e_bounds: (f32, f32),
    /// Projection bounds `(min, max)` of `x̂_e`, m.
    pub x_e_bounds: (f32, f32),
    /// Contact gating threshold, N (`None`: always adapt).
    pub contact_threshold: Option<f32>,
    /// Sign of the `x̂_e` update.
    pub law: EstimatorLaw,
}

/// Estimator state, stored as deviations from the initial estimates so that `Default` is the
/// state at t = 0 and f32 resolution is spent on the change, not on the 0.3 m offset. Both
/// deviations are Kahan-compensated sums (`KahanSum`, `compensated.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EstimatorState {
    /// `k̂_e − k̂_e(0)`, N/m.
    dk: KahanSum,
    /// `x̂_e − x̂_e(0)`, m.
    dxe: KahanSum,
}

impl EstimatorState {
    /// Back to the initial estimates.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

/// The estimates after one update.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Estimate {
    /// `k̂_e`, N/m.
    pub k_e_hat: f32,
    /// `x̂_e`, m.
    pub x_e_hat: f32,
    /// The projection was active in this update.
    pub projected: bool,
    /// The measured force was above the gating threshold (or positive without gating).
    pub in_contact: bool,
}

impl Estimate {
    /// Reference trajectory of eq. 24, `x_r = x̂_e + f_r / k̂_e`, m.
    pub fn reference(&self, f_r: f32) -> f32 {
        self.x_e_hat + f_r / self.k_e_hat
    }
}

/// The checks of [`EnvironmentEstimator::new`] on the rates and the period.
fn validate_rates(config: &EstimatorConfig) -> Result<(), ConfigError> {
    positive_f32(config.eta1, "eta1")?;
    positive_f32(config.eta2, "eta2")?;
    positive_f32(config.sample_period, "sample_period")?;
    Ok(())
}

/// The checks shared by [`EnvironmentEstimator::new`] and
/// [`EnvironmentEstimator::from_coefficients`]: bounds, initial estimates, gating.
fn validate_estimates(c: &EstimatorCoefficients) -> Result<(), ConfigError> {
    let (k_lo, k_hi) = ordered_f32(c.k_e_bounds.0, c.k_e_bounds.1, "k_e_bounds")?;
    positive_f32(k_lo, "k_e_bounds")?;
    if k_lo < MIN_STIFFNESS_BOUND {
        return Err(ConfigError::OutOfRange("k_e_bounds"));
    }
    let (x_lo, x_hi) = ordered_f32(c.x_e_bounds.0, c.x_e_bounds.1, "x_e_bounds")?;
    let k0 = finite_f32(c.k_e_hat0, "k_e_hat0")?;
    let x0 = finite_f32(c.x_e_hat0, "x_e_hat0")?;
    if !(k_lo..=k_hi).contains(&k0) {
        return Err(ConfigError::OutOfRange("k_e_hat0"));
    }
    if !(x_lo..=x_hi).contains(&x0) {
        return Err(ConfigError::OutOfRange("x_e_hat0"));
    }
    if let Some(th) = c.contact_threshold {
        finite_f32(th, "contact_threshold")?;
    }
    Ok(())
}

impl EnvironmentEstimator {
    /// Validates the configuration: `eta1`, `eta2`, `sample_period` finite and > 0; both bound
    /// pairs ordered; `k_e_bounds.0 ≥` [`MIN_STIFFNESS_BOUND`]; the initial estimates finite
    /// and inside their bounds;
    /// a gating threshold, if any, finite.
    pub fn new(config: &EstimatorConfig) -> Result<Self, ConfigError> {
        validate_rates(config)?;
        let t = f64::from(config.sample_period);
        let c = EstimatorCoefficients {
            t_eta1: (t * f64::from(config.eta1)) as f32,
            t_eta2: (t * f64::from(config.eta2)) as f32,
            k_e_hat0: config.k_e_hat0,
            x_e_hat0: config.x_e_hat0,
            k_e_bounds: config.k_e_bounds,
            x_e_bounds: config.x_e_bounds,
            contact_threshold: config.contact_threshold,
            law: config.law,
        };
        validate_estimates(&c)?;
        Ok(Self::from_checked(c))
    }

    /// Builds the estimator from precomputed coefficients, checked in f32 (no f64 code): the
    /// checks of [`EnvironmentEstimator::new`] on the bounds, initial estimates and gating,
    /// and `t_eta1`, `t_eta2` finite and > 0 (`NonFinite`/`NotPositive`).
    pub fn from_coefficients(c: &EstimatorCoefficients) -> Result<Self, ConfigError> {
        validate_estimates(c)?;
        positive_f32(c.t_eta1, "t_eta1")?;
        positive_f32(c.t_eta2, "t_eta2")?;
        Ok(Self::from_checked(*c))
    }

    /// The precomputed coefficients, for [`EnvironmentEstimator::from_coefficients`].
    pub fn coefficients(&self) -> EstimatorCoefficients {
        self.c
    }

    fn from_checked(c: EstimatorCoefficients) -> Self {
        Self {
            c,
            sign: match c.law {
                EstimatorLaw::Eq23 => 1.0,
                EstimatorLaw::Eq25Printed => -1.0,
            },
        }
    }

    /// The current estimates without updating them.
    pub fn estimate(&self, state: &EstimatorState) -> Estimate {
        Estimate {
            k_e_hat: self.c.k_e_hat0 + state.dk.value(),
            x_e_hat: self.c.x_e_hat0 + state.dxe.value(),
            projected: false,
            in_contact: false,
        }
    }

    /// One Euler step of eq. 23 with the measured force `f_e` (N) and position `x` (m), then the
    /// projection. Inputs whose model error `f̂_e − f_e` is not finite (a NaN or infinite `f_e`
    /// or `x`, or finite ones so large that `k̂_e (x − x̂_e) − f_e` overflows, |x| ≳ 1e33 m)
    /// leave the state unchanged (the guard upstream rejects them). One test of that error
    /// replaces a test of each input (measured: 8 instructions per step on the Cortex-M4F).
    #[inline(always)]
    pub fn step(&self, state: &mut EstimatorState, f_e: f32, x: f32) -> Estimate {
        let c = &self.c;
        let before = self.estimate(state);
        let in_contact = match c.contact_threshold {
            Some(th) => f_e > th,
            None => f_e > 0.0,
        };
        let gated = c.contact_threshold.is_some() && !in_contact;
        let (k, xe) = (before.k_e_hat, before.x_e_hat);
        let e = k * (x - xe) - f_e; // f̂_e − f_e (eq. 17)
        if gated || !e.is_finite() {
            return Estimate {
                in_contact,
                ..before
            };
        }
        let inc_k = -c.t_eta1 * x * e;
        let inc_x = self.sign * e / k * (c.t_eta1 * x * xe + c.t_eta2);
        state.dk.add(inc_k);
        state.dxe.add(inc_x);
        let k_new = c.k_e_hat0 + state.dk.value();
        let x_new = c.x_e_hat0 + state.dxe.value();
        // The common case, both estimates inside their bounds: four compares.
        let (k_lo, k_hi) = c.k_e_bounds;
        let (x_lo, x_hi) = c.x_e_bounds;
        if k_new >= k_lo && k_new <= k_hi && x_new >= x_lo && x_new <= x_hi {
            return Estimate {
                k_e_hat: k_new,
                x_e_hat: x_new,
                projected: false,
                in_contact,
            };
        }
        Estimate {
            in_contact,
            ..self.project(state, k_new, x_new)
        }
    }

    /// The projection of [`EnvironmentEstimator::step`] onto the bounds, for estimates `k_new`,
    /// `x_new` of which at least one is outside its bounds (or not finite). Out of line and
    /// cold, as the impedance model's bounds (the common case carries only the compares).
    #[cold]
    #[inline(never)]
    fn project(&self, state: &mut EstimatorState, k_new: f32, x_new: f32) -> Estimate {
        let c = &self.c;
        let (k_lo, k_hi) = c.k_e_bounds;
        if !(k_new >= k_lo && k_new <= k_hi) {
            let k_c = if k_new > k_hi { k_hi } else { k_lo };
            state.dk.set(k_c - c.k_e_hat0);
        }
        let (x_lo, x_hi) = c.x_e_bounds;
        if !(x_new >= x_lo && x_new <= x_hi) {
            let x_c = if x_new > x_hi { x_hi } else { x_lo };
            state.dxe.set(x_c - c.x_e_hat0);
        }
        Estimate {
            projected: true,
            ..self.estimate(state)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper(law: EstimatorLaw) -> EstimatorConfig {
        EstimatorConfig {
            law,
            ..crate::paper::estimator()
        }
    }

    #[test]
    fn first_samples_match_hand_derived_values() {
        // x = 0.3, f_e = 10 N: f̂ = 4500·0.005 = 22.5, e = 12.5;
        // Δk̂ = −T η1 x e = −2e-4·75·0.3·12.5 = −0.05625;
        // Δx̂ = +e/k̂ (T η1 x x̂ + T η2) = 12.5/4500·(2e-4·75·0.3·0.295 + 2e-4·13) = 1.091875e-5.
        let est = EnvironmentEstimator::new(&paper(EstimatorLaw::Eq23)).unwrap();
        let mut st = EstimatorState::default();
        let e = est.step(&mut st, 10.0, 0.3);
        // f32 of 4500 has ulp 4.9e-4: the hand value must be met to that ulp.
        assert!(
            (e.k_e_hat - (4500.0 - 0.05625)).abs() < 5e-4,
            "{}",
            e.k_e_hat
        );
        // x̂ near 0.295 has ulp 3e-8.
        assert!(
            (e.x_e_hat - (0.295 + 1.091875e-5)).abs() < 3e-8,
            "{}",
            e.x_e_hat
        );
        assert!((e.reference(12.0) - (e.x_e_hat + 12.0 / e.k_e_hat)).abs() < 1e-9);
    }

    #[test]
    fn gating_freezes_adaptation_out_of_contact() {
        let mut cfg = paper(EstimatorLaw::Eq23);
        cfg.contact_threshold = Some(0.5);
        let est = EnvironmentEstimator::new(&cfg).unwrap();
        let mut st = EstimatorState::default();
        let e = est.step(&mut st, 0.0, 0.29);
        assert_eq!((e.k_e_hat, e.x_e_hat, e.in_contact), (4500.0, 0.295, false));
    }

    #[test]
    fn rejects_bad_fields_by_name() {
        let mut c = paper(EstimatorLaw::Eq23);
        c.eta1 = -1.0;
        assert_eq!(
            EnvironmentEstimator::new(&c),
            Err(ConfigError::NotPositive("eta1"))
        );
        let mut c = paper(EstimatorLaw::Eq23);
        c.k_e_bounds = (5000.0, 100.0);
        assert_eq!(
            EnvironmentEstimator::new(&c),
            Err(ConfigError::InvertedRange("k_e_bounds"))
        );
        let mut c = paper(EstimatorLaw::Eq23);
        c.k_e_bounds = (0.0, 100.0);
        assert_eq!(
            EnvironmentEstimator::new(&c),
            Err(ConfigError::NotPositive("k_e_bounds"))
        );
        let mut c = paper(EstimatorLaw::Eq23);
        c.x_e_hat0 = 20.0;
        assert_eq!(
            EnvironmentEstimator::new(&c),
            Err(ConfigError::OutOfRange("x_e_hat0"))
        );
    }
}
