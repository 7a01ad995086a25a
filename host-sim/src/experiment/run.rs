//! The sampled-data closed loop, written once: a [`Controller`] (stepped in f32 every T)
//! drives a plant (f64) against the environment through the force sensor, with zero-order hold
//! on x_d. Returns a [`Trace`] with one row per control step. `run`, `compare`, `report`,
//! `tune`, the Python package and the processor-in-the-loop link all come through here.
//!
//! Per step k (t_k = k·T): the true force f_e(t_k) is computed from the plant state, the sensor
//! turns it into f_meas, the controller maps (f_meas, x, f_r) to x_d, and the plant advances to
//! t_{k+1} holding x_d. Start: at rest at x(0) = x_r(0) − approach_distance, where x_r(0) is the
//! controller's initial reference for f_r(0) (x̂_e(0) + f_r(0)/k̂_e(0), eq. 24).
//!
//! [`run`] keeps every row in a [`Trace`]; [`run_with`] hands each row to a [`RowSink`]
//! instead, which keeps what its caller needs (the tuner's figures, accumulated online) and may
//! end the run early. Both run the same loop, so a sink sees exactly the rows `run` records.

use super::controller::{Controller, ControllerError};
use super::trace::{Row, Trace};
use crate::plant::{Plant, PlantKind};
use crate::scenario::Scenario;
use crate::sensor::ForceSensor;
use foaic::Sample;
use std::ops::ControlFlow;

/// Why a run did not complete.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The run could not start: the plant cannot be placed where the controller's x_r(0) puts
    /// it, or the sensor model is not realizable at this sample period.
    #[error("scenario `{scenario}` ({controller}): {problem}")]
    Start {
        /// Scenario name.
        scenario: String,
        /// Controller label.
        controller: String,
        /// What is wrong.
        problem: String,
    },
    /// The controller failed; `partial` holds every row up to the failing step.
    #[error("scenario `{scenario}` ({controller}): the controller failed at step {step} (t = {t} s): {error}")]
    Controller {
        /// Scenario name.
        scenario: String,
        /// Controller label.
        controller: String,
        /// Index of the step that failed (0: the initial command or the first sample).
        step: usize,
        /// Its time, s.
        t: f64,
        /// The controller's error (a field, not an error `source`: the message already carries
        /// it, so an error chain printed with `{:#}` would repeat it).
        error: ControllerError,
        /// The trace up to (not including) the failing step.
        partial: Box<Trace>,
    },
}

impl RunError {
    /// The rows recorded before the controller failed (`None` when the run never started).
    pub fn partial_trace(&self) -> Option<&Trace> {
        match self {
            Self::Start { .. } => None,
            Self::Controller { partial, .. } => Some(partial),
        }
    }
}

/// Where the loop puts each step's [`Row`]: a trace ([`Vec<Row>`], as [`run`] does) or any
/// consumer that keeps only what it needs.
pub trait RowSink {
    /// Takes the row of step k (rows arrive in step order, one per step);
    /// [`ControlFlow::Break`] ends the run after this row.
    fn record(&mut self, row: &Row) -> ControlFlow<()>;
}

impl RowSink for Vec<Row> {
    #[inline]
    fn record(&mut self, row: &Row) -> ControlFlow<()> {
        self.push(*row);
        ControlFlow::Continue(())
    }
}

/// How a [`run_with`] ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ended {
    /// Every step of the scenario ran.
    Completed,
    /// The sink ended the run after the row of step `step`.
    Stopped {
        /// Index of the last step run.
        step: usize,
    },
}

/// Runs `controller` (named `label` in the trace) through `scenario` on `plant`.
///
/// # Errors
/// [`RunError::Start`] if the plant or sensor cannot start; [`RunError::Controller`], with the
/// partial trace, if the controller fails.
pub fn run<C: Controller + ?Sized>(
    controller: &mut C,
    label: &str,
    scenario: &Scenario,
    plant: PlantKind,
) -> Result<Trace, RunError> {
    let file = &scenario.file;
    let steps = (file.duration / file.sample_period).round() as usize;
    let mut rows = Vec::with_capacity(steps + 1);
    let result = run_with(controller, label, scenario, plant, &mut rows);
    let trace = Trace {
        scenario: file.name.clone(),
        strategy: label.to_owned(),
        plant,
        error_window: file.error_window,
        rows,
    };
    match result {
        Ok(_) => Ok(trace),
        Err(RunError::Controller {
            scenario,
            controller,
            step,
            t,
            error,
            ..
        }) => Err(RunError::Controller {
            scenario,
            controller,
            step,
            t,
            error,
            partial: Box::new(trace),
        }),
        Err(e) => Err(e),
    }
}

/// The loop of [`run`], each row handed to `sink` instead of kept.
///
/// # Errors
/// As [`run`]; the partial trace of [`RunError::Controller`] holds no rows (the sink has them).
pub fn run_with<C: Controller + ?Sized, S: RowSink + ?Sized>(
    controller: &mut C,
    label: &str,
    scenario: &Scenario,
    plant: PlantKind,
    sink: &mut S,
) -> Result<Ended, RunError> {
    let file = &scenario.file;
    let dt = file.sample_period;
    let steps = (file.duration / dt).round() as usize;
    let env = &scenario.environment;
    let start_error = |problem: String| RunError::Start {
        scenario: scenario.name().to_owned(),
        controller: label.to_owned(),
        problem,
    };
    let failed = |step: usize, error: ControllerError| RunError::Controller {
        scenario: scenario.name().to_owned(),
        controller: label.to_owned(),
        step,
        t: step as f64 * dt,
        error,
        partial: Box::new(Trace {
            scenario: file.name.clone(),
            strategy: label.to_owned(),
            plant,
            error_window: file.error_window,
            rows: Vec::new(),
        }),
    };
    let f_r0 = scenario.reference.at(0.0);
    let init = match controller.initial_command(f_r0 as f32) {
        Ok(c) => c,
        Err(e) => return Err(failed(0, e)),
    };
    let x0 = f64::from(init.x_r) - file.approach_distance;
    let mut plant_state = Plant::new(plant, x0, scenario.servo).map_err(start_error)?;
    let mut sensor = ForceSensor::new(file.sensor, &file.faults, dt).map_err(start_error)?;
    for k in 0..=steps {
        let t = k as f64 * dt;
        let x = plant_state.x();
        let surface = env.at(t);
        let f_e = env.force_at(&surface, x, plant_state.x_rate());
        let f_meas = sensor.read(t, f_e);
        let f_r = scenario.reference.at(t);
        // A silent sensor delivers no sample: the controller's missed-sample rule runs instead.
        let silent = sensor.silent(t);
        let result = if silent {
            controller.missed()
        } else {
            controller.step(Sample {
                f_e: f_meas as f32,
                x: x as f32,
                f_r: f_r as f32,
            })
        };
        let cmd = match result {
            Ok(c) => c,
            Err(e) => return Err(failed(k, e)),
        };
        let tau = plant_state.torques();
        let arm_saturated = matches!(&plant_state, Plant::TwoLink(p) if p.torque_saturated);
        let flow = sink.record(&Row {
            t,
            f_r,
            f_e,
            f_meas: if silent { f64::NAN } else { f_meas },
            x,
            x_d: f64::from(cmd.x_d),
            x_r: f64::from(cmd.x_r),
            x_e: surface.x_e,
            k_e: surface.k_e,
            k_e_hat: f64::from(cmd.k_e_hat),
            x_e_hat: f64::from(cmd.x_e_hat),
            u: f64::from(cmd.u),
            y: plant_state.y(),
            tau1: tau[0],
            tau2: tau[1],
            in_contact: cmd.status.in_contact,
            saturated: cmd.status.saturated || arm_saturated,
            rejected: cmd.status.rejected.is_some(),
            safe_state: cmd.status.safe_state(),
            mode: cmd.status.mode,
        });
        if flow.is_break() {
            return Ok(Ended::Stopped { step: k });
        }
        if k < steps {
            plant_state.advance(t, dt, f64::from(cmd.x_d), env);
        }
    }
    Ok(Ended::Completed)
}
