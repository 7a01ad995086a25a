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
//! The loop itself is [`Loop`] (one sample, then the plant's advance over one period):
//! [`run_with`] drives one to its end, [`run_side_by_side`] several at once, their plants
//! advanced together in SIMD lanes (the tuner's runs; each loop's rows bit for bit its own).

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
    let mut run = Loop::start(controller, label, scenario, plant, sink)?;
    loop {
        match run.sample()? {
            Next::Hold { t, x_d } => run.advance(t, x_d),
            Next::Ended(ended) => return Ok(ended),
        }
    }
}

/// Runs the loops of `runs` side by side, as [`run_with`] runs each: every loop samples, then
/// their plants advance together through [`Plant::advance_lanes`] (the tuner's lockstep runs;
/// each result is bit for bit that of the loop run alone). A loop that has ended waits for the
/// others; while some have ended, the rest advance one by one.
pub fn run_side_by_side<C: Controller + ?Sized, S: RowSink + ?Sized, const L: usize>(
    mut runs: [Loop<'_, C, S>; L],
) -> [Result<Ended, RunError>; L] {
    let mut ended: [Option<Result<Ended, RunError>>; L] = [const { None }; L];
    // The plants advance together only over one common period.
    let dt = runs.first().map_or(f64::NAN, Loop::sample_period);
    let same_period = runs
        .iter()
        .all(|r| r.sample_period().to_bits() == dt.to_bits());
    loop {
        let mut hold: [Option<(f64, f64)>; L] = [None; L];
        for ((run, ended), hold) in runs.iter_mut().zip(&mut ended).zip(&mut hold) {
            if ended.is_some() {
                continue;
            }
            match run.sample() {
                Ok(Next::Hold { t, x_d }) => *hold = Some((t, x_d)),
                Ok(Next::Ended(e)) => *ended = Some(Ok(e)),
                Err(e) => *ended = Some(Err(e)),
            }
        }
        if same_period && hold.iter().all(Option::is_some) {
            let t = hold.map(|h| h.map_or(f64::NAN, |(t, _)| t));
            let x_d = hold.map(|h| h.map_or(f64::NAN, |(_, x_d)| x_d));
            let envs = runs.each_ref().map(|r| &r.scenario.environment);
            for run in &mut runs {
                run.k += 1;
            }
            Plant::advance_lanes(runs.each_mut().map(|r| &mut r.plant), t, dt, x_d, envs);
        } else if hold.iter().any(Option::is_some) {
            for (run, hold) in runs.iter_mut().zip(hold) {
                if let Some((t, x_d)) = hold {
                    run.advance(t, x_d);
                }
            }
        } else {
            break;
        }
    }
    ended.map(|e| e.unwrap_or(Ok(Ended::Completed)))
}

/// What a [`Loop`] does after a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Next {
    /// Hold the command `x_d` (m) over the period from `t` (s): advance the plant.
    Hold {
        /// Time of the sample, s.
        t: f64,
        /// The command to hold, m.
        x_d: f64,
    },
    /// The run has ended.
    Ended(Ended),
}

/// One closed loop between two samples: what [`run_with`] drives from the first sample to the
/// last, and [`run_side_by_side`] drives next to others. Per step k: [`Loop::sample`] (the force,
/// the sensor, the controller, the row), then [`Loop::advance`] (the plant, holding x_d).
pub struct Loop<'a, C: Controller + ?Sized, S: RowSink + ?Sized> {
    controller: &'a mut C,
    label: &'a str,
    scenario: &'a Scenario,
    plant_kind: PlantKind,
    sink: &'a mut S,
    plant: Plant,
    sensor: ForceSensor,
    /// The control period T, s.
    dt: f64,
    /// The scenario's last step index (duration / T).
    steps: usize,
    /// The next step to sample.
    k: usize,
}

impl<'a, C: Controller + ?Sized, S: RowSink + ?Sized> Loop<'a, C, S> {
    /// The loop of `controller` (named `label`) through `scenario` on `plant`, its rows into
    /// `sink`, before its first sample: the initial command placed the plant.
    ///
    /// # Errors
    /// As [`run`].
    pub fn start(
        controller: &'a mut C,
        label: &'a str,
        scenario: &'a Scenario,
        plant: PlantKind,
        sink: &'a mut S,
    ) -> Result<Self, RunError> {
        let file = &scenario.file;
        let dt = file.sample_period;
        let start_error = |problem: String| RunError::Start {
            scenario: scenario.name().to_owned(),
            controller: label.to_owned(),
            problem,
        };
        let f_r0 = scenario.reference.at(0.0);
        let init = match controller.initial_command(f_r0 as f32) {
            Ok(c) => c,
            Err(e) => return Err(failed(scenario, label, plant, 0, e)),
        };
        let x0 = f64::from(init.x_r) - file.approach_distance;
        let plant_state = Plant::new(plant, x0, scenario.servo).map_err(start_error)?;
        let sensor = ForceSensor::new(file.sensor, &file.faults, dt).map_err(start_error)?;
        Ok(Self {
            controller,
            label,
            scenario,
            plant_kind: plant,
            sink,
            plant: plant_state,
            sensor,
            dt,
            steps: (file.duration / dt).round() as usize,
            k: 0,
        })
    }

    /// The control period T, s.
    fn sample_period(&self) -> f64 {
        self.dt
    }

    /// Samples step k: the true force from the plant, the sensor's reading, the controller's
    /// command, the row into the sink. Then either the command to hold over the next period or,
    /// after the last step or when the sink stopped the run, how the run ended.
    ///
    /// # Errors
    /// [`RunError::Controller`] if the controller fails.
    pub fn sample(&mut self) -> Result<Next, RunError> {
        let k = self.k;
        let t = k as f64 * self.dt;
        let env = &self.scenario.environment;
        let x = self.plant.x();
        let surface = env.at(t);
        // The tool's velocity enters the force only through the contact's damping.
        let x_rate = if env.damping == 0.0 {
            0.0
        } else {
            self.plant.x_rate()
        };
        let f_e = env.force_at(&surface, x, x_rate);
        let f_meas = self.sensor.read(t, f_e);
        let f_r = self.scenario.reference.at(t);
        // A silent sensor delivers no sample: the controller's missed-sample rule runs instead.
        let silent = self.sensor.silent(t);
        let result = if silent {
            self.controller.missed()
        } else {
            self.controller.step(Sample {
                f_e: f_meas as f32,
                x: x as f32,
                f_r: f_r as f32,
            })
        };
        let cmd = match result {
            Ok(c) => c,
            Err(e) => return Err(failed(self.scenario, self.label, self.plant_kind, k, e)),
        };
        let tau = self.plant.torques();
        let arm_saturated = matches!(&self.plant, Plant::TwoLink(p) if p.torque_saturated);
        let flow = self.sink.record(&Row {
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
            y: self.plant.y(),
            tau1: tau[0],
            tau2: tau[1],
            in_contact: cmd.status.in_contact,
            saturated: cmd.status.saturated || arm_saturated,
            rejected: cmd.status.rejected.is_some(),
            safe_state: cmd.status.safe_state(),
            mode: cmd.status.mode,
        });
        Ok(if flow.is_break() {
            Next::Ended(Ended::Stopped { step: k })
        } else if k < self.steps {
            Next::Hold {
                t,
                x_d: f64::from(cmd.x_d),
            }
        } else {
            Next::Ended(Ended::Completed)
        })
    }

    /// Advances the plant over the period from `t` holding `x_d` (what [`Loop::sample`]
    /// returned); the next sample is step k + 1.
    pub fn advance(&mut self, t: f64, x_d: f64) {
        self.plant
            .advance(t, self.dt, x_d, &self.scenario.environment);
        self.k += 1;
    }
}

/// The error of a controller that failed at step `step`, with an empty partial trace.
fn failed(
    scenario: &Scenario,
    label: &str,
    plant: PlantKind,
    step: usize,
    error: ControllerError,
) -> RunError {
    let file = &scenario.file;
    RunError::Controller {
        scenario: scenario.name().to_owned(),
        controller: label.to_owned(),
        step,
        t: step as f64 * file.sample_period,
        error,
        partial: Box::new(Trace {
            scenario: file.name.clone(),
            strategy: label.to_owned(),
            plant,
            error_window: file.error_window,
            rows: Vec::new(),
        }),
    }
}
