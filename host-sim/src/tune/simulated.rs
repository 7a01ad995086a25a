//! The tuner's connection to the simulator: a scenario with other FOPID gains
//! ([`with_gains`]) or another stiffness ([`with_stiffness`]), FOAIC runs through
//! [`crate::experiment`] (exactly what `foaic-sim run --strategy foaic` simulates), optionally
//! with the environment estimator frozen ([`run_foaic`]), the [`Outcome`] of a trace, and
//! [`SimulatedCases`], the [`Evaluate`] whose every run is a full closed-loop simulation of one
//! scenario on one plant at one stiffness. The tuner's runs keep no trace: their
//! [`Outcome`] is accumulated while they run ([`OnlineOutcome`], the same figures bit for bit),
//! and a [`CaseCutoff`] may end them early.

use crate::experiment::run::{run_side_by_side, run_with, Ended, Loop, RowSink, RunError};
use crate::experiment::{
    self, build, build_with, configs, run_choice, BoxedController, Choice, Controller, Gains,
    LoopModel, StrategyKind, Trace, UseController,
};
use crate::plant::{PlantKind, LANES};
use crate::scenario::Scenario;
use crate::tune::cutoff::CaseCutoff;
use crate::tune::objective::{itae, Outcome};
use crate::tune::online::OnlineOutcome;
use crate::tune::search::{one_by_one, Evaluate};
use anyhow::{anyhow, Result};

/// `scenario` with `[controller.fopid]` set to `gains` ([`Scenario::edited`]: validated again).
///
/// # Errors
/// Gains the scenario schema rejects (an order outside (0, 1], a non-finite gain).
pub fn with_gains(scenario: &Scenario, gains: &Gains) -> Result<Scenario> {
    scenario
        .edited(&scenario.origin, |f| f.controller.fopid = *gains)
        .map_err(|e| anyhow!("{e}"))
}

/// Simulates FOAIC with `gains` through `scenario` on `plant`, as `foaic-sim run` would. With
/// `frozen_estimator` the environment estimates stay at their initial values (adaptation gated
/// by an unreachable contact threshold): the loop is then the linear one of Section 4.2 as long
/// as contact holds.
pub fn run_foaic(
    scenario: &Scenario,
    plant: PlantKind,
    gains: &Gains,
    frozen_estimator: bool,
) -> Result<Trace> {
    let s = with_gains(scenario, gains)?;
    if !frozen_estimator {
        return experiment::run_strategy(StrategyKind::Foaic, &s, plant);
    }
    let mut cfg = configs(&s);
    cfg.foaic.estimator.contact_threshold = Some(f32::MAX);
    let choice = Choice::of(&s, StrategyKind::Foaic);
    run_choice(&s, &cfg, choice, "foaic (estimator frozen)", plant)
}

/// [`UseController`] that runs the controller through the closed loop into a sink.
struct RunInto<'a, S: RowSink> {
    scenario: &'a Scenario,
    plant: PlantKind,
    sink: &'a mut S,
}

impl<S: RowSink> UseController for RunInto<'_, S> {
    type Output = Result<Ended, RunError>;
    fn apply<C: Controller + Send + 'static>(self, mut controller: C) -> Self::Output {
        run_with(
            &mut controller,
            StrategyKind::Foaic.name(),
            self.scenario,
            self.plant,
            self.sink,
        )
    }
}

/// Simulates FOAIC with `gains` through `scenario` on `plant`, as [`run_foaic`] does (estimator
/// live), and returns its [`Outcome`] (the same as [`outcome`] of its trace), or `None` if
/// `cutoff` ended it.
///
/// # Errors
/// As [`run_foaic`].
pub fn outcome_of_foaic(
    scenario: &Scenario,
    plant: PlantKind,
    gains: &Gains,
    cutoff: Option<CaseCutoff<'_>>,
) -> Result<Option<Outcome>> {
    let s = with_gains(scenario, gains)?;
    let mut sink = online_sink(&s, cutoff);
    let into = RunInto {
        scenario: &s,
        plant,
        sink: &mut sink,
    };
    let ended = build_with(&s, &configs(&s), Choice::of(&s, StrategyKind::Foaic), into)??;
    Ok(completed(ended, &sink))
}

/// The online figures of a run of `scenario` (a tuner's run keeps no trace), reporting to
/// `cutoff` if given.
fn online_sink<'a>(scenario: &Scenario, cutoff: Option<CaseCutoff<'a>>) -> OnlineOutcome<'a> {
    let file = &scenario.file;
    let steps = (file.duration / file.sample_period).round() as usize;
    OnlineOutcome::new(steps, file.sample_period, file.error_window, cutoff)
}

/// The outcome of a run that ended as `ended` into `sink`: `None` if its cutoff stopped it.
fn completed(ended: Ended, sink: &OnlineOutcome<'_>) -> Option<Outcome> {
    match ended {
        Ended::Completed => Some(sink.outcome()),
        Ended::Stopped { .. } => None,
    }
}

/// [`outcome_of_foaic`] of each of `cases` with `gains`, each under its own cutoff, the
/// closed loops run side by side ([`run_side_by_side`]: their plants advance in lockstep
/// lanes); each result is bit for bit the run's alone. `None` if a case cannot even start
/// (a gain set its scenario rejects, a plant that cannot be placed): the caller runs the
/// cases one by one then, and gets each case's own error.
fn outcomes_side_by_side<const L: usize>(
    cases: [&Case; L],
    gains: &Gains,
    cutoffs: [CaseCutoff<'_>; L],
) -> Option<[Result<Option<Outcome>>; L]> {
    let scenarios: [Scenario; L] = cases
        .iter()
        .map(|c| with_gains(&c.scenario, gains).ok())
        .collect::<Option<Vec<_>>>()?
        .try_into()
        .ok()?;
    let mut controllers: [BoxedController; L] = scenarios
        .iter()
        .map(|s| build(s, &configs(s), Choice::of(s, StrategyKind::Foaic)).ok())
        .collect::<Option<Vec<_>>>()?
        .try_into()
        .ok()?;
    let mut sinks: Vec<OnlineOutcome<'_>> = scenarios
        .iter()
        .zip(cutoffs)
        .map(|(s, cutoff)| online_sink(s, Some(cutoff)))
        .collect();
    let label = StrategyKind::Foaic.name();
    let loops: [Loop<'_, dyn Controller + Send, OnlineOutcome<'_>>; L] = controllers
        .iter_mut()
        .zip(&scenarios)
        .zip(&mut sinks)
        .zip(cases)
        .map(|(((controller, s), sink), case)| {
            Loop::start(&mut **controller, label, s, case.plant, sink).ok()
        })
        .collect::<Option<Vec<_>>>()?
        .try_into()
        .ok()?;
    let ended = run_side_by_side(loops);
    ended
        .into_iter()
        .zip(sinks)
        .map(|(ended, sink)| Ok(completed(ended?, &sink)))
        .collect::<Vec<_>>()
        .try_into()
        .ok()
}

/// `scenario` with its surface stiffness set to `k_e` (N/m) and its stiffness steps scaled by
/// the same factor; validated like a file.
pub fn with_stiffness(scenario: &Scenario, k_e: f64) -> Result<Scenario> {
    let origin = format!("{} at k_e = {k_e} N/m", scenario.origin);
    scenario
        .edited(&origin, |file| {
            let factor = k_e / file.surface.stiffness;
            file.surface.stiffness = k_e;
            for s in &mut file.surface.stiffness_steps {
                s.value *= factor;
            }
        })
        .map_err(|e| anyhow!("{e}"))
}

/// The tuner's figures of a trace: MSE and overshoot as the simulator's metrics define them,
/// ITAE of f_e − f_r over the run, and the share of samples with a limit active.
pub fn outcome(trace: &Trace) -> Outcome {
    let m = trace.metrics();
    let t = trace.column(|r| r.t);
    let e = trace.column(|r| r.f_e - r.f_r);
    let saturated = trace.rows.iter().filter(|r| r.saturated).count();
    Outcome {
        mse: m.mse,
        itae: itae(&t, &e),
        overshoot_pct: m.overshoot_pct,
        contact_overshoot_pct: m.contact_overshoot_pct,
        saturated_fraction: saturated as f64 / trace.rows.len().max(1) as f64,
    }
}

/// One case: a scenario on a plant (at the stiffness the scenario holds).
#[derive(Debug, Clone)]
pub struct Case {
    /// Index of the scenario among those given (the case's group).
    pub group: usize,
    /// The scenario (stiffness already applied).
    pub scenario: Scenario,
    /// The plant.
    pub plant: PlantKind,
}

/// Cases evaluated by full closed-loop simulations.
#[derive(Debug, Clone)]
pub struct SimulatedCases {
    /// The cases.
    pub cases: Vec<Case>,
}

impl SimulatedCases {
    /// Every scenario of `scenarios` on `plant`, at each stiffness of `stiffness` (or at its own
    /// if `stiffness` is empty).
    pub fn new(scenarios: &[Scenario], plant: PlantKind, stiffness: &[f64]) -> Result<Self> {
        let mut cases = Vec::new();
        for (group, s) in scenarios.iter().enumerate() {
            if stiffness.is_empty() {
                cases.push(Case {
                    group,
                    scenario: s.clone(),
                    plant,
                });
            }
            for &k in stiffness {
                cases.push(Case {
                    group,
                    scenario: with_stiffness(s, k)?,
                    plant,
                });
            }
        }
        Ok(Self { cases })
    }

    fn case(&self, i: usize) -> Result<&Case> {
        self.cases
            .get(i)
            .ok_or_else(|| anyhow!("no case {i} (of {})", self.cases.len()))
    }

    /// [`outcomes_side_by_side`] of `L` cases (`None`: not `L` of them, or one cannot start).
    fn side_by_side<const L: usize>(
        &self,
        cases: &[usize],
        gains: &Gains,
        cutoffs: &[CaseCutoff<'_>],
    ) -> Option<[Result<Option<Outcome>>; L]> {
        let c: Vec<&Case> = cases
            .iter()
            .map(|&i| self.case(i).ok())
            .collect::<Option<_>>()?;
        outcomes_side_by_side(c.try_into().ok()?, gains, cutoffs.to_vec().try_into().ok()?)
    }
}

impl Evaluate for SimulatedCases {
    fn cases(&self) -> usize {
        self.cases.len()
    }

    fn case_name(&self, case: usize) -> String {
        self.case(case).map_or_else(
            |e| e.to_string(),
            |c| {
                format!(
                    "{} {} {:.0}",
                    c.scenario.name(),
                    c.plant.name(),
                    c.scenario.file.surface.stiffness
                )
            },
        )
    }

    fn loop_model(&self, case: usize) -> LoopModel {
        self.case(case)
            .map_or(LoopModel::NAN, |c| LoopModel::of(&c.scenario))
    }

    fn stiffness(&self, case: usize) -> f64 {
        self.case(case)
            .map_or(f64::NAN, |c| c.scenario.file.surface.stiffness)
    }

    fn baseline(&self, case: usize) -> Gains {
        self.case(case)
            .map_or(Gains::NAN, |c| c.scenario.file.controller.fopid)
    }

    fn group(&self, case: usize) -> usize {
        self.case(case).map_or(case, |c| c.group)
    }

    fn run(&self, case: usize, gains: &Gains) -> Result<Outcome> {
        let c = self.case(case)?;
        outcome_of_foaic(&c.scenario, c.plant, gains, None)?
            .ok_or_else(|| anyhow!("a run without a cutoff stopped early"))
    }

    fn run_cut(
        &self,
        case: usize,
        gains: &Gains,
        cutoff: &CaseCutoff<'_>,
    ) -> Result<Option<Outcome>> {
        let c = self.case(case)?;
        outcome_of_foaic(&c.scenario, c.plant, gains, Some(*cutoff))
    }

    /// [`LANES`] on the two-link arm (the plant whose lockstep lanes pay), else 1.
    fn lanes(&self) -> usize {
        if self.cases.iter().all(|c| c.plant == PlantKind::TwoLink) {
            LANES
        } else {
            1
        }
    }

    /// The cases side by side, [`LANES`] at a time, then 2 at a time (`outcomes_side_by_side`:
    /// the plants' lane widths are 2 and 4), a last odd one alone.
    fn run_cut_each(
        &self,
        cases: &[usize],
        gains: &Gains,
        cutoffs: &[CaseCutoff<'_>],
    ) -> Vec<Result<Option<Outcome>>> {
        let mut outcomes = Vec::with_capacity(cases.len());
        let mut rest = (cases, cutoffs);
        while !rest.0.is_empty() {
            let width = [LANES, 2, 1]
                .into_iter()
                .find(|&w| w <= rest.0.len())
                .unwrap_or(1);
            let ((now, later), (cut_now, cut_later)) = (
                rest.0.split_at(width),
                rest.1.split_at(width.min(rest.1.len())),
            );
            let together = match width {
                4 => self.side_by_side::<4>(now, gains, cut_now).map(Vec::from),
                2 => self.side_by_side::<2>(now, gains, cut_now).map(Vec::from),
                _ => None,
            };
            outcomes.extend(together.unwrap_or_else(|| one_by_one(self, now, gains, cut_now)));
            rest = (later, cut_later);
        }
        outcomes
    }
}
