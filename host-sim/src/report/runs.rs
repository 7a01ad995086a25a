//! The runs behind the reproduction report: which controller (the simulator's four strategies,
//! FOAIC with N = 9 Oustaloup sections, or AIC with eq. 25's printed sign), scenario variants
//! made by editing a built-in scenario's keys, and the parallel runner that keeps every run's
//! metrics (and, when asked, its trace) under a key.
//!
//! Every run goes through the simulator's one builder and closed loop
//! ([`crate::experiment::run_choice`]) and its metrics (`Trace::metrics`): no second loop, no
//! second metric.

use crate::experiment::{
    configs, run_choice, BuiltinScenario, Choice, FoaicSections, StrategyKind, Trace,
};
use crate::metrics::Metrics;
use crate::plant::PlantKind;
use crate::scenario::{Scenario, ScenarioFile};
use anyhow::{Context, Result};
use foaic::estimator::EstimatorLaw;
use rayon::prelude::*;
use std::collections::HashMap;

/// Oustaloup sections of the "N = 9" sensitivity runs (Xue's FOTF default).
pub const SECTIONS_N9: usize = 9;

/// What drives the plant in one run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Controller {
    /// One of the simulator's four strategies as the scenario asks for it (FOAIC with N = 5).
    Strategy(StrategyKind),
    /// FOAIC with [`SECTIONS_N9`] sections per fractional operator, from the same configuration
    /// (`experiment::configs`) as the N = 5 runs.
    FoaicN9,
    /// AIC with the estimator law of eq. 25 exactly as printed (`EstimatorLaw::Eq25Printed`),
    /// otherwise the configuration of `experiment::configs`.
    AicEq25Printed,
}

impl Controller {
    /// Short name used in keys and traces.
    pub fn name(self) -> &'static str {
        match self {
            Self::Strategy(k) => k.name(),
            Self::FoaicN9 => "foaic-n9",
            Self::AicEq25Printed => "aic-eq25-printed",
        }
    }
}

/// Runs `controller` through `scenario` on `plant` (behind the guard when the scenario asks
/// for it, as every run does): the builder and the closed loop of [`crate::experiment`].
pub fn run_controller(
    controller: Controller,
    scenario: &Scenario,
    plant: PlantKind,
) -> Result<Trace> {
    let mut cfg = configs(scenario);
    let choice = match controller {
        Controller::Strategy(kind) => Choice::of(scenario, kind),
        Controller::FoaicN9 => Choice {
            sections: FoaicSections::Nine,
            ..Choice::of(scenario, StrategyKind::Foaic)
        },
        Controller::AicEq25Printed => {
            cfg.aic.estimator.law = EstimatorLaw::Eq25Printed;
            Choice::of(scenario, StrategyKind::Aic)
        }
    };
    run_choice(scenario, &cfg, choice, controller.name(), plant)
}

/// A copy of `base` with `edit` applied to its keys ([`Scenario::edited`]), so every variant
/// passes the same validation as a user's file. Its origin reads `report:BASE:LABEL`.
pub fn variant(
    base: &Scenario,
    label: &str,
    edit: impl FnOnce(&mut ScenarioFile),
) -> Result<Scenario> {
    base.edited(&format!("report:{}:{label}", base.name()), edit)
        .with_context(|| format!("variant `{label}` of `{}`", base.name()))
}

/// What identifies a run: the variant label (`base` for the built-in itself), the built-in
/// scenario it varies, what drives the plant and the plant. Shown as
/// `variant|scenario|controller|plant`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct RunKey {
    /// The variant label ([`variant`]'s `label`, or `base`).
    pub variant: String,
    /// The built-in scenario the variant is made from.
    pub scenario: BuiltinScenario,
    /// What drives the plant.
    pub controller: Controller,
    /// The plant.
    pub plant: PlantKind,
}

impl std::fmt::Display for RunKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}|{}|{}|{}",
            self.variant,
            self.scenario.name(),
            self.controller.name(),
            self.plant.name()
        )
    }
}

/// One run to perform.
#[derive(Debug, Clone)]
pub struct Job {
    /// Key under which the outcome is stored (see [`key`]).
    pub key: RunKey,
    /// The scenario (built-in or a [`variant`]).
    pub scenario: Scenario,
    /// What drives the plant.
    pub controller: Controller,
    /// The plant.
    pub plant: PlantKind,
    /// Keep the full trace (for figures and time samples), not only the metrics.
    pub keep_trace: bool,
}

/// The key of a run.
pub fn key(
    variant: &str,
    scenario: BuiltinScenario,
    controller: Controller,
    plant: PlantKind,
) -> RunKey {
    RunKey {
        variant: variant.to_owned(),
        scenario,
        controller,
        plant,
    }
}

impl Job {
    /// A job running `scenario` (`of` itself or a [`variant`] of it labelled `variant`).
    pub fn new(
        variant: &str,
        of: BuiltinScenario,
        scenario: &Scenario,
        controller: Controller,
        plant: PlantKind,
    ) -> Self {
        Self {
            key: key(variant, of, controller, plant),
            scenario: scenario.clone(),
            controller,
            plant,
            keep_trace: false,
        }
    }

    /// The same job, keeping its trace.
    pub fn with_trace(mut self) -> Self {
        self.keep_trace = true;
        self
    }
}

/// The outcome of one run.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// `Trace::metrics()` of the run.
    pub metrics: Metrics,
    /// The full trace, if the job asked for it.
    pub trace: Option<Trace>,
}

/// Every outcome, by key.
#[derive(Debug, Default)]
pub struct Runs {
    map: HashMap<RunKey, Outcome>,
}

impl Runs {
    /// Runs `jobs` in parallel (rayon). Fails on the first run that fails, naming it.
    pub fn perform(jobs: &[Job]) -> Result<Self> {
        let done: Vec<(RunKey, Outcome)> = jobs
            .par_iter()
            .map(|j| {
                let trace = run_controller(j.controller, &j.scenario, j.plant)
                    .with_context(|| format!("report run `{}`", j.key))?;
                let metrics = trace.metrics();
                Ok((
                    j.key.clone(),
                    Outcome {
                        metrics,
                        trace: j.keep_trace.then_some(trace),
                    },
                ))
            })
            .collect::<Result<_>>()?;
        Ok(Self {
            map: done.into_iter().collect(),
        })
    }

    /// Number of runs held.
    pub fn len(&self) -> usize {
        self.map.len()
    }

    /// True when no run is held.
    pub fn is_empty(&self) -> bool {
        self.map.is_empty()
    }

    /// The outcome stored under `key`; `Err` naming the key if that run was not planned.
    pub fn get(&self, key: &RunKey) -> Result<&Outcome> {
        self.map
            .get(key)
            .with_context(|| format!("report: no run `{key}` was planned"))
    }

    /// The metrics stored under `key`.
    pub fn metrics(&self, key: &RunKey) -> Result<Metrics> {
        self.get(key).map(|o| o.metrics)
    }
}
