//! What the four strategies share: a reference trajectory (fixed for CIC, adaptive for the
//! others), the impedance model of eq. 4 / 37 driven by a force law `u(Δf)`, and the assembly of
//! the [`Command`](crate::Command). One sample, in order:
//!
//! 1. update the estimates from the measured `f_e`, `x` (adaptive strategies, eq. 23);
//! 2. reference `x_r = x̂_e + f_r / k̂_e` (eq. 24; eq. 14 with the fixed estimates for CIC);
//! 3. force error `Δf = f_r − f_e` and the strategy's force law `u = law(Δf)`;
//! 4. impedance step with `u` held over the next period (exact ZOH) → `Δx`;
//! 5. `x_d = x_r + Δx` (eq. 3), the position the inner loop should reach by the next sample.
//!
//! When the guard's set-point shaping applies another `x_d` than step 5's, the impedance state
//! is re-based on it ([`LoopCore::command_limited`], [`crate::strategy::conditioning`]).

use crate::estimator::{EnvironmentEstimator, Estimate, EstimatorState};
use crate::impedance::{ImpedanceModel, ImpedanceState};
use crate::strategy::{Applied, Command, Sample, Status};

/// The fixed estimates `(k̂_e, x̂_e)` of CIC's reference (eq. 14): no state, no update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FixedReference {
    /// `k̂_e`, N/m (≥ [`crate::estimator::MIN_STIFFNESS_BOUND`]).
    pub(crate) k_e_hat: f32,
    /// `x̂_e`, m.
    pub(crate) x_e_hat: f32,
}

/// Where the estimates of the reference come from, chosen at compile time by the strategy's
/// type: [`FixedReference`] (CIC) or the [`EnvironmentEstimator`] of Section 3.2 (AIC, VIC,
/// FOAIC). No strategy's step carries a branch on its reference.
pub(crate) trait ReferenceSource {
    /// The source's state (the estimator's, or none).
    type State: Default + Clone + Copy + PartialEq + core::fmt::Debug;
    /// Updates the estimates from the sample and returns them.
    fn estimate(&self, state: &mut Self::State, sample: &Sample) -> Estimate;
    /// The estimates at the current state, without an update.
    fn current(&self, state: &Self::State) -> Estimate;
}

impl ReferenceSource for EnvironmentEstimator {
    type State = EstimatorState;

    #[inline(always)]
    fn estimate(&self, state: &mut EstimatorState, sample: &Sample) -> Estimate {
        self.step(state, sample.f_e, sample.x)
    }

    fn current(&self, state: &EstimatorState) -> Estimate {
        EnvironmentEstimator::estimate(self, state)
    }
}

impl ReferenceSource for FixedReference {
    type State = ();

    /// The fixed estimates; in contact while the measured force is positive (the convention
    /// of an estimator without gating).
    #[inline(always)]
    fn estimate(&self, _: &mut (), sample: &Sample) -> Estimate {
        Estimate {
            k_e_hat: self.k_e_hat,
            x_e_hat: self.x_e_hat,
            projected: false,
            in_contact: sample.f_e > 0.0,
        }
    }

    fn current(&self, _: &()) -> Estimate {
        Estimate {
            k_e_hat: self.k_e_hat,
            x_e_hat: self.x_e_hat,
            ..Estimate::default()
        }
    }
}

/// Reference source + impedance model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LoopCore<R> {
    pub(crate) reference: R,
    pub(crate) impedance: ImpedanceModel,
}

/// State of [`LoopCore`]: the reference source's (estimator state, or none) and the
/// impedance model's.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct LoopCoreState<E = EstimatorState> {
    pub(crate) reference: E,
    pub(crate) impedance: ImpedanceState,
}

impl<R: ReferenceSource> LoopCore<R> {
    /// The estimates at the current state, without an update.
    pub(crate) fn current(&self, state: &LoopCoreState<R::State>) -> Estimate {
        self.reference.current(&state.reference)
    }

    /// One sample with the force law `law(Δf) -> (u, saturated)`.
    #[inline(always)]
    pub(crate) fn step(
        &self,
        state: &mut LoopCoreState<R::State>,
        sample: Sample,
        law: impl FnOnce(f32) -> (f32, bool),
    ) -> Command {
        self.step_with::<false>(state, sample, law)
    }

    /// [`LoopCore::step`] with a force law whose `u` is finite for every input (FOAIC's
    /// FOPID), so that the impedance model can skip its test of `u`.
    #[inline(always)]
    pub(crate) fn step_finite_law(
        &self,
        state: &mut LoopCoreState<R::State>,
        sample: Sample,
        law: impl FnOnce(f32) -> (f32, bool),
    ) -> Command {
        self.step_with::<true>(state, sample, law)
    }

    #[inline(always)]
    fn step_with<const FINITE_LAW: bool>(
        &self,
        state: &mut LoopCoreState<R::State>,
        sample: Sample,
        law: impl FnOnce(f32) -> (f32, bool),
    ) -> Command {
        let est = self.reference.estimate(&mut state.reference, &sample);
        let x_r = est.reference(sample.f_r);
        let (u, law_saturated) = law(sample.f_r - sample.f_e);
        let out = if FINITE_LAW {
            self.impedance.step_finite(&mut state.impedance, u)
        } else {
            self.impedance.step(&mut state.impedance, u)
        };
        Command {
            x_d: x_r + out.dx,
            x_r,
            k_e_hat: est.k_e_hat,
            x_e_hat: est.x_e_hat,
            u,
            status: Status {
                in_contact: est.in_contact,
                saturated: out.saturated || law_saturated || est.projected,
                rejected: None,
                mode: None,
            },
        }
    }

    /// The guard applied `applied` in place of the last command: the impedance state
    /// conditioned on it ([`ImpedanceModel::condition`], eq. C1 of
    /// [`crate::strategy::conditioning`]). Returns the shift of the command, m.
    #[inline]
    pub(crate) fn command_limited(
        &self,
        state: &mut LoopCoreState<R::State>,
        applied: &Applied,
    ) -> f32 {
        self.impedance
            .condition(&mut state.impedance, applied.cut())
    }

    /// The command at rest at t = 0: `x_d = x_r(0)`.
    pub(crate) fn initial_command(&self, f_r: f32) -> Command {
        let est = self.current(&LoopCoreState::default());
        let x_r = est.reference(f_r);
        Command {
            x_d: x_r,
            x_r,
            k_e_hat: est.k_e_hat,
            x_e_hat: est.x_e_hat,
            ..Command::default()
        }
    }
}
