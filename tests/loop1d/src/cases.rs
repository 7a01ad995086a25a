//! The list of firmware check cases (strategy × scenario) with their acceptance tolerances,
//! built the same way on the host and on the target and handed to a visitor one at a time.

use crate::{IntegralForce, Scenario, SAMPLE_PERIOD, SCENARIOS};
use foaic::{ConfigError, Strategy};

/// One check case: a strategy name, the scenario, and how close the final second must track.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// Strategy name as printed (`integral`, `cic`, `aic`, `vic`, `foaic`).
    pub strategy: &'static str,
    /// The environment and task.
    pub scenario: Scenario,
    /// Largest `|f_e − f_r|` accepted over the final second, N (see [`crate::Outcome::converged`]).
    pub tolerance: f32,
}

/// Receives each case with its strategy, built from its configuration.
pub trait CaseVisitor {
    /// Called once per case, in order.
    fn visit<S: Strategy>(&mut self, case: &Case, strategy: &S);
}

/// Time constant of the [`IntegralForce`] baseline, s: 20 ms, 100 samples, far inside its
/// stability limit T/τ < 2.
const INTEGRAL_TAU: f32 = 0.02;

/// Builds every case and hands it to `visitor`. Fails with the first configuration error,
/// naming the strategy.
pub fn for_each_case<V: CaseVisitor>(visitor: &mut V) -> Result<(), (&'static str, ConfigError)> {
    for scenario in SCENARIOS {
        // The baseline starts touching the surface rest position, with no force, so it must
        // move to converge. Its tolerances: on the plane it is exact to f32 rounding of a
        // first-order loop after 50 time constants, 1e-3 N is 1e-4 of f_r; on the sine it lags
        // the surface velocity 2π·0.01/7 m/s by τ, i.e. k_e·τ·v ≈ 0.9 N, so 1.0 N.
        let integral = IntegralForce::new(INTEGRAL_TAU, scenario.k_e, scenario.x_e0, SAMPLE_PERIOD);
        let tolerance = match scenario.surface {
            crate::Surface::Plane => 1e-3,
            crate::Surface::Sine { .. } => 1.0,
        };
        visitor.visit(
            &Case {
                strategy: "integral",
                scenario,
                tolerance,
            },
            &integral,
        );
    }
    Ok(())
}
