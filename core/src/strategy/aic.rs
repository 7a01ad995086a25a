//! AIC, "adaptive hybrid impedance control" (the paper's ref. [20], Zhou H et al.).
//!
//! **A reconstruction**: the paper does not give this law. We use the adaptive reference of
//! Section 3.2 (eqs. 23–24) with the plain impedance of eq. 4 (`u = Δf`), i.e. FOAIC without the
//! FOPID. In a 1-D check (ideal position control) this reproduces the paper's Table 3 AIC row
//! within about 1 % (`docs/numerics.md`; our own figures are in REPRODUCTION.md).

use crate::error::ConfigError;
use crate::estimator::{EnvironmentEstimator, EstimatorCoefficients, EstimatorConfig};
use crate::impedance::{ImpedanceCoefficients, ImpedanceConfig, ImpedanceModel};
use crate::strategy::loop_core::{LoopCore, LoopCoreState};
use crate::strategy::{Applied, Command, Sample, Strategy};

/// Configuration of [`Aic`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct AicConfig {
    /// The impedance model (eq. 4).
    pub impedance: ImpedanceConfig,
    /// The environment estimator (Section 3.2).
    pub estimator: EstimatorConfig,
}

/// Precomputed coefficients of [`Aic`]: plain `Copy` data for building it on a target without
/// the f64 design maths ([`Aic::from_coefficients`]); produced on the host by
/// [`Aic::coefficients`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AicCoefficients {
    /// The impedance model (eq. 4).
    pub impedance: ImpedanceCoefficients,
    /// The environment estimator (Section 3.2).
    pub estimator: EstimatorCoefficients,
}

/// Adaptive impedance control with plain impedance. Coefficients: immutable, `Copy`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aic {
    core: LoopCore<EnvironmentEstimator>,
}

/// State of [`Aic`]: estimator and impedance model.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AicState {
    core: LoopCoreState,
}

impl AicState {
    /// Back to the initial estimates, at rest.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

impl Aic {
    /// Validates the configuration (see [`ImpedanceModel::new`], [`EnvironmentEstimator::new`]).
    pub fn new(config: &AicConfig) -> Result<Self, ConfigError> {
        Ok(Self {
            core: LoopCore {
                reference: EnvironmentEstimator::new(&config.estimator)?,
                impedance: ImpedanceModel::new(&config.impedance)?,
            },
        })
    }
}

impl Aic {
    /// Builds the controller from precomputed coefficients, checked in f32 without the f64
    /// design maths ([`ImpedanceModel::from_coefficients`],
    /// [`EnvironmentEstimator::from_coefficients`]). `Aic::from_coefficients(&a.coefficients())`
    /// equals `a`.
    pub fn from_coefficients(c: &AicCoefficients) -> Result<Self, ConfigError> {
        Ok(Self {
            core: LoopCore {
                reference: EnvironmentEstimator::from_coefficients(&c.estimator)?,
                impedance: ImpedanceModel::from_coefficients(&c.impedance)?,
            },
        })
    }

    /// The precomputed coefficients, for [`Aic::from_coefficients`] (run on the host).
    pub fn coefficients(&self) -> AicCoefficients {
        AicCoefficients {
            impedance: self.core.impedance.coefficients(),
            estimator: self.core.reference.coefficients(),
        }
    }
}

impl Strategy for Aic {
    type State = AicState;

    fn step(&self, state: &mut AicState, sample: Sample) -> Command {
        self.core.step(&mut state.core, sample, |df| (df, false))
    }

    fn initial_command(&self, f_r: f32) -> Command {
        self.core.initial_command(f_r)
    }

    /// The impedance state re-based on the applied command (eq. C1 of
    /// [`crate::strategy::conditioning`]); the impedance is the only integrator.
    fn command_limited(&self, state: &mut AicState, applied: &Applied) -> f32 {
        self.core.command_limited(&mut state.core, applied)
    }
}
