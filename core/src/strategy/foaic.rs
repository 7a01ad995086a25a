//! FOAIC, the paper's fractional-order PID adaptive impedance control (Section 4, eq. 37):
//! `m Δẍ + b Δẋ + k Δx = kp Δf + ki D^−λ Δf + kd D^μ Δf`, around the adaptive reference of
//! eq. 24. The FOPID is [`crate::fopid::Fopid`] with `S` first-order sections per fractional
//! operator (the simulator and the firmware use `S = 5`, the Oustaloup order N of eq. 32).
//!
//! Convergence is algebraic, not exponential: the Oustaloup sections of `D^−λ` and `D^μ` have
//! poles down to ω_b (1e-3 rad/s by default, time constants up to 1000 s), the discrete image of
//! the fractional operators' power-law memory. On a plane the force error after the contact
//! transient falls quickly to ~1e-3 f_r and then slowly (measured worst case on random planes:
//! 1.3e-3 f_r at 20 s, 9.8e-4 at 90 s, 7.2e-4 at 200 s; `core/tests/strategies.rs`). A contact
//! impact that saturates the FOPID leaves a longer tail (0.8 % of f_r for tens of seconds).

use crate::error::ConfigError;
use crate::estimator::{EnvironmentEstimator, EstimatorConfig};
use crate::fopid::{Fopid, FopidConfig, FopidState};
use crate::impedance::{ImpedanceConfig, ImpedanceModel};
use crate::strategy::loop_core::{LoopCore, LoopCoreState, Reference};
use crate::strategy::{Command, Sample, Strategy};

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

/// Fractional-order PID adaptive impedance control. Coefficients: immutable, `Copy`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Foaic<const S: usize> {
    core: LoopCore,
    fopid: Fopid<S>,
}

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

impl<const S: usize> Foaic<S> {
    /// Validates the configuration (see [`ImpedanceModel::new`], [`EnvironmentEstimator::new`],
    /// [`Fopid::new`]).
    pub fn new(config: &FoaicConfig) -> Result<Self, ConfigError> {
        Ok(Self {
            core: LoopCore {
                reference: Reference::Adaptive(EnvironmentEstimator::new(&config.estimator)?),
                impedance: ImpedanceModel::new(&config.impedance)?,
            },
            fopid: Fopid::new(&config.fopid)?,
        })
    }

    /// The FOPID coefficients.
    pub fn fopid(&self) -> &Fopid<S> {
        &self.fopid
    }

    /// Bumpless retuning: switches `state` from `self`'s coefficients to `new`'s so that the next
    /// command does not jump. The impedance and estimator states carry over unchanged (their
    /// coefficients change the dynamics, not the stored `Δx`, `k̂_e`, `x̂_e`); the FOPID state is
    /// adjusted by [`Fopid::retune`] with the last force error `last_df` (N).
    pub fn retune(&self, new: &Self, state: &mut FoaicState<S>, last_df: f32) {
        self.fopid.retune(&new.fopid, &mut state.fopid, last_df);
    }
}

impl<const S: usize> Strategy for Foaic<S> {
    type State = FoaicState<S>;

    fn step(&self, state: &mut FoaicState<S>, sample: Sample) -> Command {
        let fopid = &self.fopid;
        let fopid_state = &mut state.fopid;
        self.core.step(&mut state.core, sample, |df| {
            let out = fopid.step(fopid_state, df);
            (out.total, out.saturated)
        })
    }

    fn initial_command(&self, f_r: f32) -> Command {
        self.core.initial_command(f_r)
    }
}
