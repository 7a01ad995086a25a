//! CIC, traditional impedance control (Section 3.1): the plain impedance of eq. 4 with `u = Δf`
//! around the fixed reference of eq. 14 built from the *initial* estimates,
//! `x_r = x̂_e(0) + f_r / k̂_e(0)`. By eq. 13 its steady-state error on a plane is
//! `k_r/(k_r + k_e) · (f_r − k_e (x_r − x_e))`, zero only for `k_r = 0` (which the paper uses
//! for CIC, see [`crate::paper::cic`]).

use crate::error::{finite_f32, positive_f32, ConfigError};
use crate::impedance::{ImpedanceCoefficients, ImpedanceConfig, ImpedanceModel};
use crate::strategy::loop_core::{FixedReference, LoopCore, LoopCoreState};
use crate::strategy::{Applied, Command, Sample, Strategy};

/// Configuration of [`Cic`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CicConfig {
    /// The impedance model (eq. 4).
    pub impedance: ImpedanceConfig,
    /// Fixed stiffness estimate used in the reference, N/m (> 0).
    pub k_e_hat: f32,
    /// Fixed surface-position estimate used in the reference, m.
    pub x_e_hat: f32,
}

/// Precomputed coefficients of [`Cic`]: plain `Copy` data for building it on a target without
/// the f64 design maths ([`Cic::from_coefficients`]); produced on the host by
/// [`Cic::coefficients`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CicCoefficients {
    /// The impedance model (eq. 4).
    pub impedance: ImpedanceCoefficients,
    /// Fixed stiffness estimate used in the reference, N/m.
    pub k_e_hat: f32,
    /// Fixed surface-position estimate used in the reference, m.
    pub x_e_hat: f32,
}

/// Traditional impedance control. Coefficients: immutable, `Copy`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cic {
    core: LoopCore<FixedReference>,
}

/// State of [`Cic`]: the impedance model's.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CicState {
    core: LoopCoreState<()>,
}

impl CicState {
    /// Back to rest.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

impl Cic {
    /// Validates the configuration (see [`ImpedanceModel::new`]; `k_e_hat` ≥
    /// [`MIN_STIFFNESS_BOUND`](crate::estimator::MIN_STIFFNESS_BOUND), `x_e_hat` finite).
    pub fn new(config: &CicConfig) -> Result<Self, ConfigError> {
        if positive_f32(config.k_e_hat, "k_e_hat")? < crate::estimator::MIN_STIFFNESS_BOUND {
            return Err(ConfigError::OutOfRange("k_e_hat"));
        }
        finite_f32(config.x_e_hat, "x_e_hat")?;
        Ok(Self {
            core: LoopCore {
                reference: FixedReference {
                    k_e_hat: config.k_e_hat,
                    x_e_hat: config.x_e_hat,
                },
                impedance: ImpedanceModel::new(&config.impedance)?,
            },
        })
    }
}

impl Cic {
    /// Builds the controller from precomputed coefficients, checked in f32 without the f64
    /// design maths: [`ImpedanceModel::from_coefficients`], and `k_e_hat`, `x_e_hat` as in
    /// [`Cic::new`]. `Cic::from_coefficients(&c.coefficients())` equals `c`.
    pub fn from_coefficients(c: &CicCoefficients) -> Result<Self, ConfigError> {
        if positive_f32(c.k_e_hat, "k_e_hat")? < crate::estimator::MIN_STIFFNESS_BOUND {
            return Err(ConfigError::OutOfRange("k_e_hat"));
        }
        finite_f32(c.x_e_hat, "x_e_hat")?;
        Ok(Self {
            core: LoopCore {
                reference: FixedReference {
                    k_e_hat: c.k_e_hat,
                    x_e_hat: c.x_e_hat,
                },
                impedance: ImpedanceModel::from_coefficients(&c.impedance)?,
            },
        })
    }

    /// The precomputed coefficients, for [`Cic::from_coefficients`] (run on the host).
    pub fn coefficients(&self) -> CicCoefficients {
        CicCoefficients {
            impedance: self.core.impedance.coefficients(),
            k_e_hat: self.core.reference.k_e_hat,
            x_e_hat: self.core.reference.x_e_hat,
        }
    }
}

impl Strategy for Cic {
    type State = CicState;

    fn step(&self, state: &mut CicState, sample: Sample) -> Command {
        self.core.step(&mut state.core, sample, |df| (df, false))
    }

    fn initial_command(&self, f_r: f32) -> Command {
        self.core.initial_command(f_r)
    }

    /// The impedance state re-based on the applied command (eq. C1 of
    /// [`crate::strategy::conditioning`]); the impedance is the only integrator.
    fn command_limited(&self, state: &mut CicState, applied: &Applied) -> f32 {
        self.core.command_limited(&mut state.core, applied)
    }
}
