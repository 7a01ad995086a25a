//! The search: argmin's particle swarm over the [`SearchBox`] (each generation's particles are
//! simulated in parallel through argmin's rayon-backed `bulk_cost`); the best of the swarm's
//! best, the per-case optima (if computed) and the cases' own hand-tuned gains when they lie in
//! the box (so the result is never worse than the starting point, and never outside the box);
//! then argmin's Nelder–Mead on (log kp, log ki, log kd) from there with the orders fixed.
//!
//! The simulator plugs in through [`Evaluate`]: a list of cases (a scenario on a plant at one
//! stiffness), each with its loop model (impedance and derivative roll-off), stiffness and
//! hand-tuned gains, and a `run` that simulates one case with given gains. Cost of a gain set
//! (see [`crate::tune::objective`] and [`crate::tune::constraints`]): Matignon at every case's
//! stiffness and the extra ones, on the loop with the FOPID's roll-off as simulated (so a
//! rejection predicts an instability of the simulated controller's continuous-time loop, not of
//! the paper's bare-derivative one; the Oustaloup band and sampling are not modelled, and the
//! simulation stays the judge of what passes), else the runs of all cases (in parallel), else
//! the aggregate of the normalized scores.
//!
//! Runs of a candidate whose cost is already decided stop early ([`crate::tune::cutoff`]): each
//! swarm particle's candidate is cut off at that particle's best cost so far (argmin's swarm
//! compares only with it), each final candidate at the best cost so far; the swarm's first
//! generation and Nelder–Mead get exact costs. The search visits the same points and returns
//! the same result as without the cutoff.

use crate::experiment::{Gains, LoopModel};
use crate::tune::constraints::{
    run_violation, stability_violation, Constraints, Violation, INFEASIBLE,
};
use crate::tune::cutoff::{CaseCutoff, Cutoff};
use crate::tune::gains::SearchBox;
use crate::tune::objective::{Aggregate, Objective, Outcome};
use crate::tune::reuse::Reuse;
use anyhow::{anyhow, Context, Result};
use argmin::core::{CostFunction, Executor, SendAlias, State, SyncAlias};
use argmin::solver::neldermead::NelderMead;
use argmin::solver::particleswarm::ParticleSwarm;
use indicatif::ProgressBar;
use rand_xoshiro::rand_core::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// The closed loop the tuner drives: a fixed list of cases.
pub trait Evaluate: Sync {
    /// Number of cases (≥ 1).
    fn cases(&self) -> usize;
    /// A short label of case `case` (scenario, plant, stiffness).
    fn case_name(&self, case: usize) -> String;
    /// The loop of case `case` apart from gains and stiffness (impedance and derivative
    /// roll-off), for the stability check.
    fn loop_model(&self, case: usize) -> LoopModel;
    /// The environment stiffness of case `case`, N/m.
    fn stiffness(&self, case: usize) -> f64;
    /// The hand-tuned gains of case `case` (its scenario's), the reference of the normalization.
    fn baseline(&self, case: usize) -> Gains;
    /// The group of case `case` (cases of one scenario at several stiffnesses share a group);
    /// used by [`Normalization::PerGroupOptimum`]. Default: every case its own group.
    fn group(&self, case: usize) -> usize {
        case
    }
    /// Simulates case `case` with `gains`. `Err` only for a case that cannot run at all (it
    /// aborts the tuning); a diverging run is an `Ok` outcome with non-finite scores. Must be
    /// deterministic (the same case and gains, the same outcome): a tuning run reuses outcomes
    /// ([`crate::tune::reuse`]).
    fn run(&self, case: usize, gains: &Gains) -> Result<Outcome>;
    /// [`Evaluate::run`], reporting to `cutoff` while it runs; `None` if the cutoff ended the
    /// run (the candidate's cost is decided without it). Default: the whole run.
    fn run_cut(
        &self,
        case: usize,
        gains: &Gains,
        cutoff: &CaseCutoff<'_>,
    ) -> Result<Option<Outcome>> {
        let _ = cutoff;
        self.run(case, gains).map(Some)
    }
}

/// Settings of a tuning run.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Score of one run.
    pub objective: Objective,
    /// How cases combine.
    pub aggregate: Aggregate,
    /// What is rejected.
    pub constraints: Constraints,
    /// Where to search.
    pub search_box: SearchBox,
    /// Swarm size.
    pub particles: usize,
    /// Swarm generations after the initial one.
    pub iterations: u64,
    /// Nelder–Mead iterations of the polish (0: no polish).
    pub polish_iterations: u64,
    /// Seed of the swarm's random numbers (runs are reproducible for a given seed).
    pub seed: u64,
    /// Independent swarms (seeds `seed`, `seed + 1`, …), the best of which goes on; the
    /// per-group optima of the normalization are searched the same way. Measured: the robust
    /// four-surface search finds results from 1.19× to none acceptable depending on the seed
    /// (TUNING.md). 0 is taken as 1.
    pub starts: u64,
    /// What each case's score is divided by.
    pub normalization: Normalization,
}

/// What each case's score is divided by before the cases are combined.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Normalization {
    /// The score of the case's own hand-tuned gains (the paper's for the built-ins): a cost of
    /// 0.8 is 20 % better than the paper.
    #[default]
    HandTuned,
    /// The score of the case's own optimum, found first by tuning each case alone with the
    /// same settings: a worst-case cost of 2 means "within 2× of every per-case optimum". The
    /// per-case optima also start the search. Costs about `cases + 1` tuning runs.
    PerCaseOptimum,
    /// The score, on that case, of the best gain set for the case's group alone (e.g. one
    /// surface over the whole stiffness range), found first with the same settings: a worst-case
    /// cost of 2 means "within 2× of what a gain set tuned for this surface alone achieves".
    PerGroupOptimum,
}

impl std::str::FromStr for Normalization {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "hand-tuned" => Ok(Self::HandTuned),
            "optimum" => Ok(Self::PerCaseOptimum),
            "group-optimum" => Ok(Self::PerGroupOptimum),
            _ => Err(format!(
                "unknown normalization `{s}`: expected hand-tuned, optimum or group-optimum"
            )),
        }
    }
}

/// Some cases of another evaluator, as an evaluator of their own (per-case and per-group optima).
struct Subset<'a> {
    inner: &'a dyn Evaluate,
    cases: Vec<usize>,
}

impl Subset<'_> {
    /// The inner case index (an out-of-range index maps past the end, which `inner` rejects).
    fn at(&self, i: usize) -> usize {
        self.cases.get(i).copied().unwrap_or(usize::MAX)
    }
}

impl Evaluate for Subset<'_> {
    fn cases(&self) -> usize {
        self.cases.len()
    }
    fn case_name(&self, i: usize) -> String {
        self.inner.case_name(self.at(i))
    }
    fn loop_model(&self, i: usize) -> LoopModel {
        self.inner.loop_model(self.at(i))
    }
    fn stiffness(&self, i: usize) -> f64 {
        self.inner.stiffness(self.at(i))
    }
    fn baseline(&self, i: usize) -> Gains {
        self.inner.baseline(self.at(i))
    }
    fn run(&self, i: usize, gains: &Gains) -> Result<Outcome> {
        self.inner.run(self.at(i), gains)
    }
    fn run_cut(&self, i: usize, gains: &Gains, cutoff: &CaseCutoff<'_>) -> Result<Option<Outcome>> {
        self.inner.run_cut(self.at(i), gains, cutoff)
    }
}

impl Default for Settings {
    /// MSE, worst case, the default constraints and box, 12 particles × 10 generations and a
    /// 20-iteration polish: about 175 gain sets; measured 2 s for one case on the ideal plant and
    /// 25 s on the two-link arm (release build, 2 cores).
    fn default() -> Self {
        Self {
            objective: Objective::Mse,
            aggregate: Aggregate::Worst,
            constraints: Constraints::default(),
            search_box: SearchBox::default(),
            particles: 12,
            iterations: 10,
            polish_iterations: 20,
            seed: 1,
            starts: 1,
            normalization: Normalization::HandTuned,
        }
    }
}

/// One case's figures before and after tuning.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// Case label.
    pub name: String,
    /// The case's hand-tuned gains.
    pub baseline_gains: Gains,
    /// The run with the hand-tuned gains.
    pub baseline: Outcome,
    /// Why the hand-tuned gains break the constraints, if they do.
    pub baseline_violation: Option<Violation>,
    /// The run with the tuned gains.
    pub tuned: Outcome,
    /// Why the tuned gains break the constraints on this case, if they do.
    pub tuned_violation: Option<Violation>,
}

impl CaseResult {
    /// Tuned score / hand-tuned score for `objective` (< 1: the tuning improved the case).
    pub fn ratio(&self, objective: Objective) -> f64 {
        objective.of(&self.tuned) / objective.of(&self.baseline)
    }
}

/// The result of a tuning run.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneReport {
    /// The best gain set found.
    pub best: Gains,
    /// Its cost (aggregate of normalized scores; ≥ [`crate::tune::constraints::INFEASIBLE`]
    /// if no acceptable gain set was found).
    pub cost: f64,
    /// Where `best` came from: `swarm`, `per-case optimum` or `hand-tuned`, with
    /// ` + Nelder-Mead` if the polish improved it.
    pub found_by: String,
    /// Per-case normalizers used in the cost (the hand-tuned or the per-case optimal score).
    pub normalizers: Vec<f64>,
    /// Per-case figures.
    pub cases: Vec<CaseResult>,
    /// Closed-loop simulations started (all cases, all candidates, including the baselines).
    pub simulations: usize,
    /// Of those, the runs the cutoff ended before their last step.
    pub cut_short: usize,
    /// Runs answered from an identical run made earlier in the same tuning
    /// ([`crate::tune::reuse`]), not simulated again.
    pub reused: usize,
    /// Runs not started because their candidate's cost was already decided (with
    /// `simulations`: the runs a search without the cutoff makes).
    pub skipped: usize,
    /// Gain sets rejected by the stability check before simulation.
    pub rejected_unstable: usize,
    /// Wall time of the whole run.
    pub wall_time: Duration,
}

/// The cost function handed to argmin.
struct Problem<'a, E: Evaluate + ?Sized> {
    eval: &'a E,
    settings: &'a Settings,
    /// Per-case normalizer: the hand-tuned score (1.0 where that is not finite and positive).
    norm: Vec<f64>,
    /// Stiffnesses of the stability check: every case's and the extra ones.
    stiffness: Vec<f64>,
    simulations: AtomicUsize,
    cut_short: AtomicUsize,
    skipped: AtomicUsize,
    rejected: AtomicUsize,
    progress: Option<ProgressBar>,
}

impl<E: Evaluate + ?Sized> Problem<'_, E> {
    /// Runs every case with `g` in parallel, to the end.
    fn run_all(&self, g: &Gains) -> Result<Vec<Outcome>> {
        (0..self.eval.cases())
            .into_par_iter()
            .map(|c| {
                let o = self
                    .eval
                    .run(c, g)
                    .with_context(|| format!("case `{}`", self.eval.case_name(c)));
                self.simulations.fetch_add(1, Ordering::Relaxed);
                if let Some(p) = &self.progress {
                    p.inc(1);
                }
                o
            })
            .collect()
    }

    /// Runs every case with `g` in parallel under `cutoff`: `None` for a run it ended or never
    /// started.
    fn run_all_cut(&self, g: &Gains, cutoff: &Cutoff) -> Result<Vec<Option<Outcome>>> {
        (0..self.eval.cases())
            .into_par_iter()
            .map(|c| {
                if let Some(p) = &self.progress {
                    p.inc(1);
                }
                if cutoff.stopped() {
                    self.skipped.fetch_add(1, Ordering::Relaxed);
                    return Ok(None);
                }
                self.simulations.fetch_add(1, Ordering::Relaxed);
                let norm = self.norm.get(c).copied().unwrap_or(1.0);
                let case =
                    cutoff.case(c, self.settings.objective, norm, &self.settings.constraints);
                let o = self
                    .eval
                    .run_cut(c, g, &case)
                    .with_context(|| format!("case `{}`", self.eval.case_name(c)))?;
                if o.is_none() {
                    self.cut_short.fetch_add(1, Ordering::Relaxed);
                }
                Ok(o)
            })
            .collect()
    }

    /// The cost of `g` (module documentation), exact below `threshold`; at or above it, any
    /// value ≥ `threshold` ([`crate::tune::cutoff`]).
    fn cost_below(&self, g: &Gains, threshold: f64) -> Result<f64> {
        // Every case shares the controller's loop model in practice; check each case's own.
        for c in 0..self.eval.cases() {
            let model = self.eval.loop_model(c);
            if let Some(v) = stability_violation(g, &model, self.stiffness.iter().copied()) {
                self.rejected.fetch_add(1, Ordering::Relaxed);
                if let Some(p) = &self.progress {
                    p.inc(self.eval.cases() as u64);
                }
                return Ok(v.cost());
            }
        }
        let cutoff = Cutoff::new(threshold, self.settings.aggregate, self.eval.cases());
        let Some(outcomes) = self
            .run_all_cut(g, &cutoff)?
            .into_iter()
            .collect::<Option<Vec<Outcome>>>()
        else {
            return Ok(cutoff.lower_bound());
        };
        let mut worst: Option<Violation> = None;
        for o in &outcomes {
            if let Some(v) = run_violation(o, &self.settings.constraints) {
                if worst.as_ref().is_none_or(|w| v.cost() > w.cost()) {
                    worst = Some(v);
                }
            }
        }
        if let Some(v) = worst {
            return Ok(v.cost());
        }
        let scores: Vec<f64> = outcomes
            .iter()
            .zip(&self.norm)
            .map(|(o, n)| self.settings.objective.of(o) / n)
            .collect();
        Ok(self.settings.aggregate.combine(&scores))
    }

    /// The cost of the optimizer's point `x`, exact below `threshold`.
    fn cost_at(&self, x: &[f64], threshold: f64) -> Result<f64, argmin::core::Error> {
        let g = self
            .settings
            .search_box
            .decode(x)
            .ok_or_else(|| anyhow!("the optimizer proposed a non-finite point {x:?}"))?;
        self.cost_below(&g, threshold)
    }
}

impl<E: Evaluate + ?Sized> CostFunction for Problem<'_, E> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        self.cost_at(x, f64::INFINITY)
    }
}

/// The swarm's view: all five coordinates (argmin takes the problem by value), and the best
/// cost of each particle so far, mirrored from argmin's swarm to cut each particle's next
/// candidate off at it.
struct Full<'a, 'b, E: Evaluate + ?Sized> {
    problem: &'b Problem<'a, E>,
    /// `None` before the first generation; then one entry per particle, in the swarm's order.
    particle_best: Mutex<Option<Vec<f64>>>,
}

impl<'a, 'b, E: Evaluate + ?Sized> Full<'a, 'b, E> {
    fn new(problem: &'b Problem<'a, E>) -> Self {
        Self {
            problem,
            particle_best: Mutex::new(None),
        }
    }
}

impl<E: Evaluate + ?Sized> CostFunction for Full<'_, '_, E> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        self.problem.cost_at(x, f64::INFINITY)
    }

    /// One generation of the swarm (argmin calls it with the particles in its population's
    /// order). The first generation is costed exactly, and argmin then sorts its particles by
    /// cost (a stable sort, `partial_cmp` with NaN as equal): the mirror sorts the costs the same
    /// way. Later generations: particle i's candidate is cut off at particle i's best cost, and
    /// the best cost is lowered exactly where argmin lowers it (`cost < best`).
    fn bulk_cost<P>(&self, params: &[P]) -> Result<Vec<f64>, argmin::core::Error>
    where
        P: std::borrow::Borrow<Vec<f64>> + SyncAlias,
        f64: SendAlias,
        Self: SyncAlias,
    {
        let mut best = self
            .particle_best
            .lock()
            .map_err(|_| anyhow!("the swarm's cost mirror was poisoned by a panic"))?;
        let thresholds: Vec<f64> = (0..params.len())
            .map(|i| {
                best.as_ref()
                    .and_then(|b| b.get(i).copied())
                    .unwrap_or(f64::INFINITY)
            })
            .collect();
        let costs: Vec<f64> = params
            .par_iter()
            .zip(thresholds)
            .map(|(x, th)| self.problem.cost_at(x.borrow(), th))
            .collect::<Result<_, _>>()?;
        match best.as_mut() {
            None => {
                let mut sorted = costs.clone();
                sorted.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
                *best = Some(sorted);
            }
            Some(b) => {
                for (slot, c) in b.iter_mut().zip(&costs) {
                    if *c < *slot {
                        *slot = *c;
                    }
                }
            }
        }
        Ok(costs)
    }
}

/// Nelder–Mead's view: (log kp, log ki, log kd) with the orders fixed.
struct Polish<'a, 'b, E: Evaluate + ?Sized> {
    inner: &'b Problem<'a, E>,
    orders: (f64, f64),
}

impl<E: Evaluate + ?Sized> CostFunction for Polish<'_, '_, E> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        let full = [x.as_slice(), &[self.orders.0, self.orders.1]].concat();
        self.inner.cost_at(&full, f64::INFINITY)
    }
}

/// Tunes the gains for `eval`'s cases under `settings`. `progress`, if given, advances once per
/// simulated case (its length is set here to the planned number of simulations).
pub fn tune<E: Evaluate>(
    eval: &E,
    settings: &Settings,
    progress: Option<ProgressBar>,
) -> Result<TuneReport> {
    let reuse = Reuse::new(eval);
    let mut report = tune_dyn(&reuse, settings, progress)?;
    report.reused = reuse.reused();
    report.simulations -= report.reused.min(report.simulations);
    Ok(report)
}

/// [`tune`] behind a trait object (the per-case sub-runs recurse through it).
fn tune_dyn(
    eval: &dyn Evaluate,
    settings: &Settings,
    progress: Option<ProgressBar>,
) -> Result<TuneReport> {
    let start = Instant::now();
    settings
        .search_box
        .validate()
        .map_err(|e| anyhow!("tune: {e}"))?;
    let n = eval.cases();
    if n == 0 {
        return Err(anyhow!("tune: no case to tune for"));
    }
    if settings.particles < 2 {
        return Err(anyhow!("tune: the swarm needs at least 2 particles"));
    }
    if let Some(p) = &progress {
        let candidates =
            settings.particles as u64 * (settings.iterations + 1) * settings.starts.max(1)
                + 2 * settings.polish_iterations
                + 2;
        p.set_length((candidates + 2) * n as u64);
    }
    let mut stiffness: Vec<f64> = (0..n).map(|c| eval.stiffness(c)).collect();
    stiffness.extend(&settings.constraints.stability_stiffness);
    stiffness.sort_by(f64::total_cmp);
    stiffness.dedup();
    let mut problem = Problem {
        eval,
        settings,
        norm: vec![1.0; n],
        stiffness,
        simulations: AtomicUsize::new(0),
        cut_short: AtomicUsize::new(0),
        skipped: AtomicUsize::new(0),
        rejected: AtomicUsize::new(0),
        progress,
    };

    // Baselines: every case with its own hand-tuned gains; their scores normalize the cost.
    let baselines: Vec<(Gains, Outcome)> = (0..n)
        .into_par_iter()
        .map(|c| {
            let g = eval.baseline(c);
            let o = eval
                .run(c, &g)
                .with_context(|| format!("case `{}` with its own gains", eval.case_name(c)))?;
            problem.simulations.fetch_add(1, Ordering::Relaxed);
            if let Some(p) = &problem.progress {
                p.inc(1);
            }
            Ok((g, o))
        })
        .collect::<Result<_>>()?;
    problem.norm = baselines
        .iter()
        .map(|(_, o)| {
            let s = settings.objective.of(o);
            if s.is_finite() && s > 0.0 {
                s
            } else {
                1.0
            }
        })
        .collect();

    // Per-case or per-group optima (normalization by them): each group tuned alone with the
    // same settings; its tuned score on each of its cases becomes that case's normalizer.
    let mut optima: Vec<Gains> = Vec::new();
    let (mut sub_simulations, mut sub_cut_short, mut sub_skipped) = (0, 0, 0);
    let groups: Vec<Vec<usize>> = match settings.normalization {
        Normalization::HandTuned => Vec::new(),
        Normalization::PerCaseOptimum => (0..n).map(|c| vec![c]).collect(),
        Normalization::PerGroupOptimum => {
            let mut g: Vec<(usize, Vec<usize>)> = Vec::new();
            for c in 0..n {
                let id = eval.group(c);
                match g.iter_mut().find(|(k, _)| *k == id) {
                    Some((_, v)) => v.push(c),
                    None => g.push((id, vec![c])),
                }
            }
            g.into_iter().map(|(_, v)| v).collect()
        }
    };
    if groups.len() > 1 || groups.first().is_some_and(|g| g.len() < n) {
        let sub = Settings {
            normalization: Normalization::HandTuned,
            ..settings.clone()
        };
        for cases in groups {
            let subset = Subset {
                inner: eval,
                cases: cases.clone(),
            };
            let r = tune_dyn(&subset, &sub, None).with_context(|| {
                format!(
                    "optimum of `{}`",
                    cases.first().map_or(String::new(), |c| eval.case_name(*c))
                )
            })?;
            sub_simulations += r.simulations;
            sub_cut_short += r.cut_short;
            sub_skipped += r.skipped;
            if r.cost >= INFEASIBLE {
                continue;
            }
            optima.push(r.best);
            for (c, cr) in cases.iter().zip(&r.cases) {
                let sc = settings.objective.of(&cr.tuned);
                if let (true, Some(slot)) = (sc.is_finite() && sc > 0.0, problem.norm.get_mut(*c)) {
                    *slot = sc;
                }
            }
        }
    }

    // Global stage: particle swarms, one per start; the best goes on.
    let sb = &settings.search_box;
    let starts = settings.starts.max(1);
    let mut global: Option<(Gains, f64, String)> = None;
    for start in 0..starts {
        let seed = settings.seed.wrapping_add(start);
        let swarm = ParticleSwarm::new((sb.lower(), sb.upper()), settings.particles)
            .with_rng_generator(Xoshiro256PlusPlus::seed_from_u64(seed));
        let res = Executor::new(Full::new(&problem), swarm)
            .configure(|s| s.max_iters(settings.iterations))
            .run()
            .context("particle swarm")?;
        let state = res.state();
        let swarm_x = state
            .get_best_param()
            .map(|p| p.position.clone())
            .ok_or_else(|| anyhow!("particle swarm returned no best point"))?;
        let g = sb
            .decode(&swarm_x)
            .ok_or_else(|| anyhow!("the swarm's best point {swarm_x:?} is not finite"))?;
        let c = state.get_best_cost();
        if global.as_ref().is_none_or(|(_, best, _)| c < *best) {
            let origin = if starts > 1 {
                format!("swarm (seed {seed})")
            } else {
                "swarm".to_owned()
            };
            global = Some((g, c, origin));
        }
    }
    let (mut best, mut best_cost, mut found_by) =
        global.ok_or_else(|| anyhow!("particle swarm returned no best point"))?;

    // Other starting points: the per-case or per-group optima and the cases' own hand-tuned gains (so the
    // result is never worse than what the cases came with), those inside the search box only (a
    // `--bounds` box may exclude the hand-tuned gains; the result must stay inside it).
    let mut candidates: Vec<(Gains, String)> = optima
        .iter()
        .map(|g| (*g, "a per-case or per-group optimum".to_owned()))
        .collect();
    for (g, _) in &baselines {
        if !candidates.iter().any(|(c, _)| c == g) {
            candidates.push((*g, "hand-tuned".to_owned()));
        }
    }
    for (g, origin) in candidates.into_iter().filter(|(g, _)| sb.contains(g)) {
        let c = problem.cost_below(&g, best_cost)?;
        if c < best_cost {
            (best, best_cost, found_by) = (g, c, origin);
        }
    }

    // Local stage: Nelder–Mead on the three gains from the best point, orders fixed.
    if settings.polish_iterations > 0 {
        let x0 = vec![best.kp.log10(), best.ki.log10(), best.kd.log10()];
        // Initial simplex: x0 and x0 + 0.1 decade (26 %) along each gain.
        let mut simplex = vec![x0.clone()];
        for i in 0..3 {
            let mut v = x0.clone();
            if let Some(c) = v.get_mut(i) {
                *c += 0.1;
            }
            simplex.push(v);
        }
        let polish = Polish {
            inner: &problem,
            orders: (best.lambda, best.mu),
        };
        let nm = NelderMead::new(simplex)
            .with_sd_tolerance(1e-4)
            .context("Nelder-Mead settings")?;
        let res = Executor::new(polish, nm)
            .configure(|s| s.max_iters(settings.polish_iterations))
            .run()
            .context("Nelder-Mead polish")?;
        let st = res.state();
        if let Some(p) = st.get_best_param() {
            let c = st.get_best_cost();
            let x = [p.as_slice(), &[best.lambda, best.mu]].concat();
            if let (true, Some(g)) = (c < best_cost, sb.decode(&x)) {
                (best, best_cost) = (g, c);
                found_by = format!("{found_by} + Nelder-Mead");
            }
        }
    }

    let tuned = problem.run_all(&best)?;
    let cases = baselines
        .into_iter()
        .zip(tuned)
        .enumerate()
        .map(|(c, ((bg, bo), to))| CaseResult {
            name: eval.case_name(c),
            baseline_gains: bg,
            baseline: bo,
            baseline_violation: stability_violation(&bg, &eval.loop_model(c), [eval.stiffness(c)])
                .or_else(|| run_violation(&bo, &settings.constraints)),
            tuned: to,
            tuned_violation: stability_violation(&best, &eval.loop_model(c), [eval.stiffness(c)])
                .or_else(|| run_violation(&to, &settings.constraints)),
        })
        .collect();
    if let Some(p) = &problem.progress {
        p.finish_and_clear();
    }
    Ok(TuneReport {
        best,
        cost: best_cost,
        found_by,
        normalizers: problem.norm.clone(),
        cases,
        simulations: problem.simulations.load(Ordering::Relaxed) + sub_simulations,
        cut_short: problem.cut_short.load(Ordering::Relaxed) + sub_cut_short,
        skipped: problem.skipped.load(Ordering::Relaxed) + sub_skipped,
        reused: 0,
        rejected_unstable: problem.rejected.load(Ordering::Relaxed),
        wall_time: start.elapsed(),
    })
}
