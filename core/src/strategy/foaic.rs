//! FOAIC, the paper's fractional-order PID adaptive impedance control (Section 4, eq. 37):
//! `m Δẍ + b Δẋ + k Δx = kp Δf + ki D^−λ Δf + kd D^μ Δf`, around the adaptive reference of
//! eq. 24. The FOPID is [`crate::fopid::Fopid`] with `S` first-order sections per fractional
//! operator (the simulator and the firmware use `S = 5`, the Oustaloup order N of eq. 32).
//!
//! Convergence is algebraic, not exponential: the Oustaloup sections of `D^−λ` and `D^μ` have
//! poles down to ω_b (1e-3 rad/s by default, time constants up to 1000 s), the discrete image of
//! the fractional operators' power-law memory. On a plane, with the presets' derivative
//! roll-off, the force error after the contact transient decays within about 10 s to the floor
//! the f32 position sets (one ulp of x, 2^−25 m near 0.3 m, is a force step of k_e · 2^−25):
//! measured worst case on random planes 1.15e-4 f_r over [10, 20] s, at that floor, the slowest
//! case still falling (`core/tests/strategies.rs`). A contact impact that saturates the FOPID
//! leaves a longer tail (0.8 % of f_r for tens of seconds).
//!
//! The second parameter chooses at compile time what the derivative term differentiates:
//! `Foaic<S>` (= `Foaic<S, false>`) the force error Δf as in eq. 36/37, the paper's controller;
//! [`FoaicOnMeasurement<S>`] (= `Foaic<S, true>`) the measured force −f_e (derivative on the
//! measurement, not in the paper): then neither the error step at start-up nor a step of f_r
//! kicks the derivative, which removes the contact overshoot on stiff surfaces (`TUNING.md`).
//! A type parameter rather than a configuration field so that the paper's step carries no
//! branch for it (the firmware budgets count that step's instructions).

use crate::error::ConfigError;
use crate::estimator::{EnvironmentEstimator, EstimatorCoefficients, EstimatorConfig};
use crate::fopid::{Fopid, FopidCoefficients, FopidConfig, FopidState};
use crate::impedance::{ImpedanceCoefficients, ImpedanceConfig, ImpedanceModel};
use crate::strategy::loop_core::{LoopCore, LoopCoreState};
use crate::strategy::{Applied, Command, Sample, Strategy};

/// Configuration of [`Foaic`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FoaicConfig {
    /// The impedance model (eq. 37, left-hand side).
    pub impedance: ImpedanceConfig,
    /// The environment estimator (Section 3.2).
    pub estimator: EstimatorConfig,
    /// The fractional-order PID on `Δf` (eq. 36 / 37, right-hand side).
    pub fopid: FopidConfig,
}

/// Precomputed coefficients of [`Foaic`]: plain `Copy` data (f32, `bool`, enums, arrays),
/// constructible in a `const`, for the design-off-target path: produce them on the host with
/// `Foaic::<S>::new(&config)?.coefficients()` and build the controller on the target with
/// [`Foaic::from_coefficients`], which checks them in f32 and links none of the f64 design
/// maths (Tustin prewarp `tan`, Oustaloup corners `pow`, the impedance's matrix exponential,
/// soft-double arithmetic). `tests/firmware` embeds them as a generated Rust `const`.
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
pub struct FoaicCoefficients<const S: usize> {
    /// The impedance model (eq. 37, left-hand side).
    pub impedance: ImpedanceCoefficients,
    /// The environment estimator (Section 3.2).
    pub estimator: EstimatorCoefficients,
    /// The fractional-order PID on `Δf` (eq. 36 / 37, right-hand side).
    pub fopid: FopidCoefficients<S>,
}

/// Fractional-order PID adaptive impedance control. Coefficients: immutable, `Copy`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Foaic<const S: usize, const ON_MEASUREMENT: bool = false> {
    core: LoopCore<EnvironmentEstimator>,
    fopid: Fopid<S>,
}

/// FOAIC with the FOPID's derivative on the measured force: `kd D^μ (−f_e)` in place of eq.
/// 37's `kd D^μ Δf` (with constant f_r the two differ only by the derivative of the f_r step
/// at t = 0; P and I act on Δf as in the paper). Not in the paper.
pub type FoaicOnMeasurement<const S: usize> = Foaic<S, true>;

/// State of [`Foaic`]: estimator, impedance model and FOPID.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicState<const S: usize> {
    core: LoopCoreState,
    fopid: FopidState<S>,
}

impl<const S: usize> FoaicState<S> {
    /// Back to the initial estimates, at rest, operators cleared.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

impl<const S: usize, const ON_MEASUREMENT: bool> Foaic<S, ON_MEASUREMENT> {
    /// Validates the configuration (see [`ImpedanceModel::new`], [`EnvironmentEstimator::new`],
    /// [`Fopid::new`]).
    pub fn new(config: &FoaicConfig) -> Result<Self, ConfigError> {
        Ok(Self {
            core: LoopCore {
                reference: EnvironmentEstimator::new(&config.estimator)?,
                impedance: ImpedanceModel::new(&config.impedance)?,
            },
            fopid: Fopid::new(&config.fopid)?,
        })
    }

    /// Builds the controller from precomputed coefficients without the f64 design maths (see
    /// [`FoaicCoefficients`]): the checks of [`ImpedanceModel::from_coefficients`],
    /// [`EnvironmentEstimator::from_coefficients`] and [`Fopid::from_coefficients`], each
    /// error naming the bad field. `Foaic::from_coefficients(&f.coefficients())` equals `f`.
    pub fn from_coefficients(c: &FoaicCoefficients<S>) -> Result<Self, ConfigError> {
        Ok(Self {
            core: LoopCore {
                reference: EnvironmentEstimator::from_coefficients(&c.estimator)?,
                impedance: ImpedanceModel::from_coefficients(&c.impedance)?,
            },
            fopid: Fopid::from_coefficients(&c.fopid)?,
        })
    }

    /// The precomputed coefficients, for [`Foaic::from_coefficients`] (run on the host).
    pub fn coefficients(&self) -> FoaicCoefficients<S> {
        FoaicCoefficients {
            impedance: self.core.impedance.coefficients(),
            estimator: self.core.reference.coefficients(),
            fopid: self.fopid.coefficients(),
        }
    }

    /// The FOPID coefficients.
    pub fn fopid(&self) -> &Fopid<S> {
        &self.fopid
    }

    /// Bumpless retuning: switches `state` from `self`'s coefficients to `new`'s so that the next
    /// command does not jump. The impedance and estimator states carry over unchanged (their
    /// coefficients change the dynamics, not the stored `Δx`, `k̂_e`, `x̂_e`); the FOPID state is
    /// adjusted with the last force error `last_df` (N): by [`Fopid::retune`], or for
    /// [`FoaicOnMeasurement`] by [`Fopid::retune_with_derivative_input`] with the last accepted −f_e.
    pub fn retune(&self, new: &Self, state: &mut FoaicState<S>, last_df: f32) {
        let last_d_in = ON_MEASUREMENT.then(|| state.fopid.last_derivative_input());
        self.fopid
            .retune_with_derivative_input(&new.fopid, &mut state.fopid, last_df, last_d_in);
    }
}

impl<const S: usize, const ON_MEASUREMENT: bool> Strategy for Foaic<S, ON_MEASUREMENT> {
    type State = FoaicState<S>;

    /// The FOPID's output is finite for every input (clamped, or the last output held), and
    /// `x_d = x_r + Δx` with the impedance model's bounded `Δx`.
    const FINITE_WHEN_X_D_IS: bool = true;

    #[inline]
    fn step(&self, state: &mut FoaicState<S>, sample: Sample) -> Command {
        let fopid = &self.fopid;
        let fopid_state = &mut state.fopid;
        let d_in = if ON_MEASUREMENT {
            Some(-sample.f_e)
        } else {
            None
        };
        // The FOPID's output is finite for every input (clamped, or the last output held).
        self.core.step_finite_law(&mut state.core, sample, |df| {
            let out = fopid.step_with_derivative_input(fopid_state, df, d_in);
            (out.total, out.saturated)
        })
    }

    fn initial_command(&self, f_r: f32) -> Command {
        self.core.initial_command(f_r)
    }

    /// The impedance state re-based on the applied command (eq. C1 of
    /// [`crate::strategy::conditioning`]) and conditional integration of the FOPID's
    /// fractional integral (eq. C3, [`Fopid::command_limited`]).
    fn command_limited(&self, state: &mut FoaicState<S>, applied: &Applied) -> f32 {
        self.fopid.command_limited(&mut state.fopid, applied.cut());
        self.core.command_limited(&mut state.core, applied)
    }
}
