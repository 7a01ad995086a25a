//! The simulator's two-link arm (eq. 44, computed-torque inner loop) driven by the sampled f64
//! reference controller, on a simulator scenario: the two-link fixtures.

use anyhow::{anyhow, Result};

use super::from_scenario;
use crate::experiment::StrategyKind;
use crate::f64ref::controller::SampledReference;
use crate::f64ref::fixture::Row;
use crate::plant::{Plant, PlantKind};
use crate::scenario::Scenario;

/// Runs `kind` as the f64 reference controller on the two-link plant through `scenario`
/// (sensor and faults ignored: the true force is measured), the loop of
/// [`crate::experiment::run()`] in f64: at `t_k = k·T` the plant's `x` and true `f_e` are read, the
/// controller commands `x_d`, the plant advances to `t_{k+1}` holding it. Rows every
/// `decimation` samples: `t`, `f_r`, true `f_e`, the command `x_d`.
///
/// # Errors
/// A scenario the reference cannot model, a plant that cannot start, an integrator failure.
pub fn run(scenario: &Scenario, kind: StrategyKind, decimation: usize) -> Result<Vec<Row>> {
    let problem = from_scenario(scenario, kind)?;
    let file = &scenario.file;
    let dt = file.sample_period;
    let steps = (file.duration / dt).round() as usize;
    let env = &scenario.environment;
    let mut ctrl = SampledReference::new(problem, dt)?;
    let x0 = ctrl.initial_reference(scenario.reference.at(0.0)) - file.approach_distance;
    let mut plant = Plant::new(PlantKind::TwoLink, x0, scenario.servo)
        .map_err(|e| anyhow!("two-link plant for `{}`: {e}", file.name))?;
    let mut rows = Vec::with_capacity(steps / decimation.max(1) + 1);
    for k in 0..=steps {
        let t = k as f64 * dt;
        let x = plant.x();
        let f_e = env.force(t, x, plant.x_rate());
        let f_r = scenario.reference.at(t);
        let x_d = ctrl.step(t, f_e, x, f_r)?;
        if k % decimation.max(1) == 0 {
            rows.push(Row { t, f_r, f_e, x_d });
        }
        if k < steps {
            plant.advance(t, dt, x_d, env);
        }
    }
    Ok(rows)
}
