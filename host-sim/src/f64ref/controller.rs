//! The sampled f64 reference controller: the continuous-time law of [`super::model`] run as a
//! controller on a real plant. Each sample holds the measured `f_e`, `x` and the desired `f_r`
//! (zero-order hold, as the core does) and integrates the controller's equations over the
//! period with Dop853, then commands `x_d = x̂_e + f_r/k̂_e + Δx` at the period's end. Used to
//! drive the simulator's two-link arm for the two-link fixtures.

use anyhow::{anyhow, Result};
use ode_solvers::{DVector, Dop853, OutputType};

use super::model::{ClosedLoop, Held, HeldSegment, DX, KE, TAU, XE};
use super::problem::ReferenceProblem;
use super::solve::SolverSettings;

/// The sampled f64 reference controller of one problem (its plant functions unused).
#[derive(Debug, Clone)]
pub struct SampledReference {
    lp: ClosedLoop,
    y: DVector<f64>,
    period: f64,
    settings: SolverSettings,
}

impl SampledReference {
    /// The controller of `problem`'s law at sample period `period` (s), at rest.
    ///
    /// # Errors
    /// An invalid operator design.
    pub fn new(problem: ReferenceProblem, period: f64) -> Result<Self> {
        let lp = ClosedLoop::new(problem)?;
        let mut y = lp.initial_state();
        if let Some(v) = y.get_mut(DX) {
            *v = 0.0;
        }
        Ok(Self {
            lp,
            y,
            period,
            settings: SolverSettings::default(),
        })
    }

    /// The initial reference `x_r(0) = x̂_e(0) + f_r/k̂_e(0)`, m.
    pub fn initial_reference(&self, f_r: f64) -> f64 {
        self.y.get(XE).copied().unwrap_or(f64::NAN)
            + f_r / self.y.get(KE).copied().unwrap_or(f64::NAN)
    }

    /// One sample at `t`: holds `(f_e, x, f_r)` over the period and returns `x_d`, m.
    ///
    /// # Errors
    /// An integrator failure.
    pub fn step(&mut self, t: f64, f_e: f64, x: f64, f_r: f64) -> Result<f64> {
        let held = Held { f_r, x, f_e };
        let seg = HeldSegment { lp: &self.lp, held };
        let mut y0 = self.y.clone();
        if let Some(v) = y0.get_mut(TAU) {
            *v = t;
        }
        let t1 = t + self.period;
        let mut solver = Dop853::from_param(
            seg,
            t,
            t1,
            self.period,
            y0,
            self.settings.rtol,
            self.settings.atol,
            0.9,
            0.0,
            0.333,
            6.0,
            self.period,
            0.0,
            100_000,
            u32::MAX,
            OutputType::Sparse,
        );
        solver
            .integrate()
            .map_err(|e| anyhow!("reference controller at t = {t}: {e}"))?;
        self.y = solver
            .y_out()
            .last()
            .cloned()
            .ok_or_else(|| anyhow!("reference controller at t = {t}: no output"))?;
        let obs = self
            .lp
            .evaluate(t1, &self.y, Default::default(), false, Some(held), None);
        Ok(obs.x_d)
    }
}
