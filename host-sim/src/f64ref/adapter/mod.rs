//! The half of [`crate::f64ref`] that knows the simulator: it maps the simulator's scenarios
//! to the independent reference's own [`ReferenceProblem`] and runs what needs the simulator.
//!
//! - [`from_scenario`] (here): any [`crate::scenario::Scenario`] (a TOML file or a built-in)
//!   as a reference problem on the ideal plant.
//! - [`catalog`]: the paper's Section 5 scenarios restated from the paper in the reference's
//!   types, keyed by [`crate::experiment::BuiltinScenario`]; the fixtures are computed from it.
//!   A test here checks that it and [`from_scenario`] of each built-in TOML give the same run,
//!   so the TOML files and the catalog, written independently, agree.
//! - [`two_link`]: the f64 reference controller on the simulator's two-link arm
//!   ([`crate::plant`]), for the two-link fixtures. The arm is shared with the f32 runs, so
//!   those fixtures check the controller, not the arm; the arm has its own energy test
//!   (`host-sim/tests/plant.rs`).
//! - [`bless`]: regenerates every fixture file.

use anyhow::{bail, Result};
use std::sync::Arc;

pub mod bless;
pub mod catalog;
pub mod two_link;

use crate::experiment::StrategyKind;
use crate::f64ref::oustaloup::OustaloupBand;
use crate::f64ref::problem::{
    Estimator, FopidGains, Impedance, IntegralRealization, Law, ReferenceProblem,
};
use crate::f64ref::signal::Signal;
use crate::scenario::{DerivativeInputChoice, IntegralChoice, Rolloff, Scenario};
use crate::surface::Schedule;
use catalog::{FOAIC_DERIVATIVE_ROLLOFF, VIC_SIGMA};

/// `Schedule` → (switch times, values before/after each switch).
fn pieces(schedule: &Schedule) -> (Vec<f64>, Vec<f64>) {
    let times = schedule.steps.iter().map(|s| s.t).collect();
    let values = std::iter::once(schedule.initial)
        .chain(schedule.steps.iter().map(|s| s.value))
        .collect();
    (times, values)
}

/// The reference problem of `scenario` for `kind`: its environment, desired force,
/// controller numbers and duration, on the ideal plant, starting at rest at
/// `x_r(0) − approach_distance` as the simulator does.
///
/// The reference models what the paper's equations hold; it ignores the scenario's sensor
/// model and fault list (it is the fault-free truth) and the servo section (ideal plant).
/// CIC runs with `k = 0` (paper, Fig. 9a), VIC with `k = 0` and the scenario's `vic_sigma`
/// (default [`VIC_SIGMA`]) at the scenario's sample period.
///
/// # Errors
/// A surface with contact damping (eq. 5): the reference holds eq. 6 only.
pub fn from_scenario(scenario: &Scenario, kind: StrategyKind) -> Result<ReferenceProblem> {
    let env = &scenario.environment;
    if env.damping != 0.0 {
        bail!(
            "scenario `{}`: surface damping {} N·s/m: the f64 reference models eq. 6 (no damping)",
            scenario.file.name,
            env.damping
        );
    }
    let c = &scenario.file.controller;
    let (x_times, x_values) = pieces(&env.position);
    let shape = env.shape;
    let x_e = Signal::SteppedPlus {
        times: x_times,
        values: x_values,
        smooth: Arc::new(move |t| shape.offset(t)),
    };
    let (k_times, k_values) = pieces(&env.stiffness);
    let k_e = Signal::Steps {
        times: k_times,
        values: k_values,
    };
    let reference = scenario.reference.clone();
    let (f_times, f_values) = pieces(&reference.base);
    let f_r = Signal::SteppedPlus {
        times: f_times,
        values: f_values,
        smooth: Arc::new(move |t| reference.at(t) - reference.base.at(t)),
    };
    let law = match kind {
        StrategyKind::Cic => Law::Cic,
        StrategyKind::Aic => Law::Aic,
        StrategyKind::Vic => Law::Vic {
            sigma: c.vic_sigma.unwrap_or(VIC_SIGMA),
            period: scenario.file.sample_period,
        },
        StrategyKind::Foaic => Law::Foaic {
            gains: FopidGains {
                kp: c.fopid.kp,
                ki: c.fopid.ki,
                kd: c.fopid.kd,
                lambda: c.fopid.lambda,
                mu: c.fopid.mu,
            },
            band: OustaloupBand {
                omega_b: c.omega_b,
                omega_h: c.omega_h,
                order: 5,
            },
            integral: match c.integral {
                Some(IntegralChoice::Literal) => IntegralRealization::Literal,
                Some(IntegralChoice::Split) | None => IntegralRealization::Split,
            },
            // Absent: the preset's corner (restated in `scenarios`, checked equal to the core's
            // by the conformance tests), as the simulator does.
            derivative_rolloff: match &c.derivative_rolloff {
                None => Some(FOAIC_DERIVATIVE_ROLLOFF),
                Some(Rolloff::Corner(w)) => Some(*w),
                Some(Rolloff::Off(_)) => None,
            },
            derivative_on_measurement: matches!(
                c.derivative_input,
                Some(DerivativeInputChoice::Measurement)
            ),
        },
    };
    let k = if matches!(kind, StrategyKind::Cic) {
        0.0
    } else {
        c.k
    };
    let estimator = Estimator {
        x_e0: c.x_e_hat0,
        k_e0: c.k_e_hat0,
        eta1: c.eta1,
        eta2: c.eta2,
    };
    let x_r0 = estimator.x_e0 + f_r.at(0.0) / estimator.k_e0;
    Ok(ReferenceProblem {
        impedance: Impedance { m: c.m, b: c.b, k },
        estimator,
        law,
        x_e,
        k_e,
        f_r,
        duration: scenario.file.duration,
        x0: Some(x_r0 - scenario.file.approach_distance),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::BuiltinScenario;
    use crate::f64ref::adapter::catalog;
    use crate::f64ref::solve::{solve, SolverSettings};

    #[test]
    fn builtin_scenarios_adapt_to_the_reference_s_own_catalog() -> Result<()> {
        // Every simulator built-in with a paper name, adapted, gives the same reference run as
        // this module's own catalog, apart from the start (the simulator may start short of
        // the surface: `approach_distance`), which is set equal here.
        for builtin in BuiltinScenario::paper() {
            let name = builtin.name();
            let scenario = builtin.load().map_err(|e| anyhow::anyhow!("{e}"))?;
            for kind in StrategyKind::ALL {
                let mut adapted = from_scenario(&scenario, kind)?;
                let own = catalog::problem(builtin, kind, IntegralRealization::Split)?;
                adapted.x0 = None;
                adapted.duration = 1.0;
                let mut own = own;
                own.duration = 1.0;
                let settings = SolverSettings::default();
                let (a, b) = (solve(&adapted, settings)?, solve(&own, settings)?);
                let worst = a.max_force_distance(&b);
                // Same numbers, same equations: only float evaluation order may differ.
                assert!(worst < 1e-9, "{name}.{}: {worst:e} N", kind.name());
            }
        }
        Ok(())
    }
}
