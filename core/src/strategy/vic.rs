//! VIC, "adaptive variable impedance control" (the paper's ref. [22], Zhou Y et al.).
//!
//! **A reconstruction**: the paper does not give this law. We implement the variable-damping law
//! of Duan, Gan, Chen and Dai, *Adaptive variable impedance control for dynamic contact force
//! tracking in uncertain environment*, Robotics and Autonomous Systems 102 (2018), the usual
//! reading of "adaptive variable impedance": zero stiffness along the contact axis and a damping
//! `b + Δb(t)` adapted from the force error of the previous sample,
//!
//! ```text
//! m Δẍ + (b + Δb(t)) Δẋ = Δf(t),   Δb(t) = −b Φ(t) / Δẋ(t),
//! Φ(t) = Φ(t − T) + σ Δf(t − T) / b.
//! ```
//!
//! Multiplying out, `Δb Δẋ = −b Φ`, so the law is executed in its product form
//! `m Δẍ + b Δẋ = Δf + b Φ` and the division by the velocity in `Δb` is never evaluated (it is
//! singular at every velocity reversal). `b Φ` is a running sum of `σ Δf`: integral action on
//! the force error with gain `σ / T` per second. Sign: Duan's `Δb` is written with the force
//! error `f_e − f_d`; in this crate's convention (`Δf = f_r − f_e`, eq. 37) the sign above is the
//! one that adds integral action (the other sign is unstable for every σ > 0). With ideal
//! position control on a plane the loop is `m s³ + b s² + k_e s + k_e σ / T`, stable (Routh) iff
//! `σ < b T / m` (0.4 for the paper's b, m and T). The reference is the adaptive one of eq. 24,
//! as for AIC and FOAIC ("the common parameters of these four algorithms remained consistent").
//! σ is not stated by the paper; [`crate::paper::vic`] documents the value used.

use crate::error::{non_negative_f32, positive_f32, ConfigError};
use crate::estimator::{EnvironmentEstimator, EstimatorCoefficients, EstimatorConfig};
use crate::impedance::{ImpedanceCoefficients, ImpedanceConfig, ImpedanceModel};
use crate::strategy::loop_core::{LoopCore, LoopCoreState};
use crate::strategy::{Applied, Command, Sample, Strategy};

/// Configuration of [`Vic`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct VicConfig {
    /// The impedance model; Duan's law uses `k = 0` along the contact axis.
    pub impedance: ImpedanceConfig,
    /// The environment estimator (Section 3.2) producing the reference.
    pub estimator: EstimatorConfig,
    /// Damping adaptation rate σ (dimensionless, per sample), `0 ≤ σ < b T / m`.
    pub sigma: f32,
    /// Bound on the adaptive force term `|b Φ|`, N (> 0): anti-windup of the running sum.
    pub max_adaptive_force: f32,
}

/// Precomputed coefficients of [`Vic`]: plain `Copy` data for building it on a target without
/// the f64 design maths ([`Vic::from_coefficients`]); produced on the host by
/// [`Vic::coefficients`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct VicCoefficients {
    /// The impedance model.
    pub impedance: ImpedanceCoefficients,
    /// The environment estimator (Section 3.2).
    pub estimator: EstimatorCoefficients,
    /// Damping adaptation rate σ (dimensionless, per sample), as checked by [`Vic::new`].
    pub sigma: f32,
    /// Bound on the adaptive force term `|b Φ|`, N.
    pub max_adaptive_force: f32,
}

/// Adaptive variable (damping) impedance control. Coefficients: immutable, `Copy`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vic {
    core: LoopCore<EnvironmentEstimator>,
    sigma: f32,
    max_adaptive_force: f32,
}

/// State of [`Vic`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VicState {
    core: LoopCoreState,
    /// `b Φ(t)`, N.
    b_phi: f32,
    /// `Δf(t − T)`, N.
    last_df: f32,
}

impl VicState {
    /// Back to the initial estimates, at rest, `Φ = 0`.
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// The adaptive force term `b Φ`, N.
    pub fn adaptive_force(&self) -> f32 {
        self.b_phi
    }
}

impl Vic {
    /// Validates the configuration. `sigma` must be finite, ≥ 0 and below `b T / m` (the
    /// stability limit above; `OutOfRange("sigma")` otherwise).
    pub fn new(config: &VicConfig) -> Result<Self, ConfigError> {
        let impedance = ImpedanceModel::new(&config.impedance)?;
        let sigma = non_negative_f32(config.sigma, "sigma")?;
        // The limit b T / m is a derived design quantity: computed, and compared, in f64.
        let limit = f64::from(config.impedance.b) * f64::from(config.impedance.sample_period)
            / f64::from(config.impedance.m);
        if f64::from(sigma) >= limit {
            return Err(ConfigError::OutOfRange("sigma"));
        }
        positive_f32(config.max_adaptive_force, "max_adaptive_force")?;
        Ok(Self {
            core: LoopCore {
                reference: EnvironmentEstimator::new(&config.estimator)?,
                impedance,
            },
            sigma: config.sigma,
            max_adaptive_force: config.max_adaptive_force,
        })
    }
}

impl Vic {
    /// Builds the controller from precomputed coefficients, checked in f32 without the f64
    /// design maths: [`ImpedanceModel::from_coefficients`] (which rejects an unstable `Φ`),
    /// [`EnvironmentEstimator::from_coefficients`], `sigma` finite and ≥ 0,
    /// `max_adaptive_force` finite and > 0. The stability limit `σ < b T / m` is a design-time
    /// check of [`Vic::new`]: the coefficients keep only `Φ − I` and `Γ`, not `m`, `b` and `T`,
    /// so coefficients made by [`Vic::coefficients`] have passed it and others are the
    /// caller's responsibility. `Vic::from_coefficients(&v.coefficients())` equals `v`.
    pub fn from_coefficients(c: &VicCoefficients) -> Result<Self, ConfigError> {
        let impedance = ImpedanceModel::from_coefficients(&c.impedance)?;
        non_negative_f32(c.sigma, "sigma")?;
        positive_f32(c.max_adaptive_force, "max_adaptive_force")?;
        Ok(Self {
            core: LoopCore {
                reference: EnvironmentEstimator::from_coefficients(&c.estimator)?,
                impedance,
            },
            sigma: c.sigma,
            max_adaptive_force: c.max_adaptive_force,
        })
    }

    /// The precomputed coefficients, for [`Vic::from_coefficients`] (run on the host).
    pub fn coefficients(&self) -> VicCoefficients {
        VicCoefficients {
            impedance: self.core.impedance.coefficients(),
            estimator: self.core.reference.coefficients(),
            sigma: self.sigma,
            max_adaptive_force: self.max_adaptive_force,
        }
    }
}

impl Strategy for Vic {
    type State = VicState;

    fn step(&self, state: &mut VicState, sample: Sample) -> Command {
        // Φ(t) = Φ(t−T) + σ Δf(t−T)/b, kept as b Φ and clamped (anti-windup).
        let mut b_phi = state.b_phi + self.sigma * state.last_df;
        let saturated = !(b_phi.abs() <= self.max_adaptive_force);
        if saturated {
            b_phi = if b_phi > 0.0 {
                self.max_adaptive_force
            } else {
                -self.max_adaptive_force
            };
        }
        state.b_phi = b_phi;
        let df = sample.f_r - sample.f_e;
        state.last_df = if df.is_finite() { df } else { 0.0 };
        self.core
            .step(&mut state.core, sample, |df| (df + b_phi, saturated))
    }

    fn initial_command(&self, f_r: f32) -> Command {
        self.core.initial_command(f_r)
    }

    /// The impedance state re-based on the applied command (eq. C1 of
    /// [`crate::strategy::conditioning`]) and conditional integration of `bΦ` (eq. C4): the
    /// error of the limited sample, which the next step would integrate, is dropped when it
    /// pushes `bΦ` (and so `x_d`) further in the direction that was cut.
    fn command_limited(&self, state: &mut VicState, applied: &Applied) -> f32 {
        if state.last_df * applied.cut() < 0.0 {
            state.last_df = 0.0;
        }
        self.core.command_limited(&mut state.core, applied)
    }
}
