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
//! compares only with it), each final candidate at the best cost so far, each of Nelder–Mead's
//! points at the cost above which its move is the same (`Simplex`); the swarm's first
//! generation and Nelder–Mead's vertices get exact costs. The search visits the same points and
//! returns the same result as without the cutoff.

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
    /// How many runs of one candidate [`Evaluate::run_cut_each`] takes at once to its
    /// advantage (the simulator's lockstep lanes). Default: 1.
    fn lanes(&self) -> usize {
        1
    }
    /// [`Evaluate::run_cut`] of each case of `cases` with `gains`, each under its own entry of
    /// `cutoffs` (one per case, in order): the same results, possibly computed side by side.
    /// Default: one after the other.
    fn run_cut_each(
        &self,
        cases: &[usize],
        gains: &Gains,
        cutoffs: &[CaseCutoff<'_>],
    ) -> Vec<Result<Option<Outcome>>> {
        one_by_one(self, cases, gains, cutoffs)
    }
}

/// [`Evaluate::run_cut`] of each case of `cases` in turn, under its entry of `cutoffs`: what
/// [`Evaluate::run_cut_each`] does by default.
pub fn one_by_one<E: Evaluate + ?Sized>(
    eval: &E,
    cases: &[usize],
    gains: &Gains,
    cutoffs: &[CaseCutoff<'_>],
) -> Vec<Result<Option<Outcome>>> {
    cases
        .iter()
        .zip(cutoffs)
        .map(|(&case, cutoff)| eval.run_cut(case, gains, cutoff))
        .collect()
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
    fn lanes(&self) -> usize {
        self.inner.lanes()
    }
    fn run_cut_each(
        &self,
        cases: &[usize],
        gains: &Gains,
        cutoffs: &[CaseCutoff<'_>],
    ) -> Vec<Result<Option<Outcome>>> {
        let inner: Vec<usize> = cases.iter().map(|&i| self.at(i)).collect();
        self.inner.run_cut_each(&inner, gains, cutoffs)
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

    /// Runs every case with `g` in parallel under `cutoff`, [`Evaluate::lanes`] cases side by
    /// side: `None` for a run it ended or never started.
    fn run_all_cut(&self, g: &Gains, cutoff: &Cutoff) -> Result<Vec<Option<Outcome>>> {
        let cases: Vec<usize> = (0..self.eval.cases()).collect();
        let lanes = self.eval.lanes().max(1);
        let chunks: Vec<Vec<Option<Outcome>>> = cases
            .par_chunks(lanes)
            .map(|chunk| {
                if let Some(p) = &self.progress {
                    p.inc(chunk.len() as u64);
                }
                if cutoff.stopped() {
                    self.skipped.fetch_add(chunk.len(), Ordering::Relaxed);
                    return Ok(vec![None; chunk.len()]);
                }
                self.simulations.fetch_add(chunk.len(), Ordering::Relaxed);
                let cuts: Vec<CaseCutoff<'_>> = chunk
                    .iter()
                    .map(|&c| {
                        let norm = self.norm.get(c).copied().unwrap_or(1.0);
                        cutoff.case(c, self.settings.objective, norm, &self.settings.constraints)
                    })
                    .collect();
                chunk
                    .iter()
                    .zip(self.eval.run_cut_each(chunk, g, &cuts))
                    .map(|(&c, o)| {
                        let o = o.with_context(|| format!("case `{}`", self.eval.case_name(c)))?;
                        if o.is_none() {
                            self.cut_short.fetch_add(1, Ordering::Relaxed);
                        }
                        Ok(o)
                    })
                    .collect()
            })
            .collect::<Result<_>>()?;
        Ok(chunks.into_iter().flatten().collect())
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

/// Nelder–Mead's view: (log kp, log ki, log kd) with the orders fixed, each point cut off at
/// the cost at or above which argmin's Nelder–Mead makes the same move ([`Simplex`]).
struct Polish<'a, 'b, E: Evaluate + ?Sized> {
    inner: &'b Problem<'a, E>,
    orders: (f64, f64),
    simplex: Mutex<Simplex>,
}

/// A mirror of the costs of argmin's Nelder–Mead simplex (argmin 0.11, `NelderMead::init`
/// and `next_iter`), kept in the same order by the same operations, and the step whose point
/// is costed next. It gives each point its threshold: the cost at or above which the exact
/// cost is not needed, because argmin's move is the same for every value above it.
///
/// | point | argmin's use of its cost `c` | threshold |
/// |---|---|---|
/// | initial vertex, shrink | stored in the simplex | +∞ (exact) |
/// | reflection `x_r` | `best ≤ c < second worst`: replaces the worst; `c < best`: expansion; `second worst ≤ c < worst`: outside contraction (compared with `c`); `c ≥ worst`: inside contraction (`c` unused) | `worst` |
/// | expansion | `c < c_r`: replaces the worst, else `x_r` does | `c_r` |
/// | outside contraction | `c ≤ c_r`: replaces the worst, else shrink | the next float above `c_r` |
/// | inside contraction | `c < worst`: replaces the worst, else shrink | `worst` |
///
/// A cut-off cost (≥ its threshold) therefore never enters the simplex, and every comparison
/// argmin makes has the same outcome as with the exact cost: the polish visits the same points
/// and ends at the same point and cost (tests: `nelder_mead_takes_the_same_steps_with_costs_cut_off_at_the_mirrors_thresholds`
/// below, against argmin itself with the lowest and a far higher cut-off value; the whole
/// search: `the_cutoff_changes_no_result` in [`crate::tune::online`]).
#[derive(Debug)]
struct Simplex {
    costs: Vec<f64>,
    next: NextPoint,
}

/// The Nelder–Mead step whose point argmin costs next.
#[derive(Debug, Clone, Copy)]
enum NextPoint {
    /// Initial vertex `i`.
    Vertex(usize),
    Reflection,
    /// The expansion after a reflection of cost `c_r`.
    Expansion(f64),
    /// The outside contraction after a reflection of cost `c_r`.
    OutsideContraction(f64),
    InsideContraction,
    /// Shrunk vertex `i` (the best, vertex 0, stays).
    Shrunk(usize),
}

impl Simplex {
    fn new(vertices: usize) -> Self {
        Self {
            costs: vec![f64::NAN; vertices],
            next: NextPoint::Vertex(0),
        }
    }

    /// argmin's `sort_param_vecs` (a stable sort, NaN as equal).
    fn sort(&mut self) {
        self.costs
            .sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    }

    fn best(&self) -> f64 {
        self.costs.first().copied().unwrap_or(f64::NAN)
    }

    fn worst(&self) -> f64 {
        self.costs.last().copied().unwrap_or(f64::NAN)
    }

    fn second_worst(&self) -> f64 {
        self.costs.iter().rev().nth(1).copied().unwrap_or(f64::NAN)
    }

    /// The threshold of the next point (NaN and +∞: exact).
    fn threshold(&self) -> f64 {
        match self.next {
            NextPoint::Vertex(_) | NextPoint::Shrunk(_) => f64::INFINITY,
            NextPoint::Reflection | NextPoint::InsideContraction => self.worst(),
            NextPoint::Expansion(c_r) => c_r,
            NextPoint::OutsideContraction(c_r) => c_r.next_up(),
        }
    }

    /// Replaces the worst vertex's cost by `c`, sorts, and the next iteration begins.
    fn replace_worst(&mut self, c: f64) {
        if let Some(w) = self.costs.last_mut() {
            *w = c;
        }
        self.sort();
        self.next = NextPoint::Reflection;
    }

    /// Takes the cost `c` of the point just costed and moves to the next one, as argmin does.
    fn costed(&mut self, c: f64) {
        let last = self.costs.len().saturating_sub(1);
        self.next = match self.next {
            NextPoint::Vertex(i) | NextPoint::Shrunk(i) => {
                if let Some(slot) = self.costs.get_mut(i) {
                    *slot = c;
                }
                if i < last {
                    match self.next {
                        NextPoint::Vertex(_) => NextPoint::Vertex(i + 1),
                        _ => NextPoint::Shrunk(i + 1),
                    }
                } else {
                    self.sort();
                    NextPoint::Reflection
                }
            }
            NextPoint::Reflection => {
                if c < self.second_worst() && c >= self.best() {
                    return self.replace_worst(c);
                } else if c < self.best() {
                    NextPoint::Expansion(c)
                } else if c < self.worst() {
                    NextPoint::OutsideContraction(c)
                } else {
                    NextPoint::InsideContraction
                }
            }
            NextPoint::Expansion(c_r) => return self.replace_worst(if c < c_r { c } else { c_r }),
            NextPoint::OutsideContraction(c_r) => {
                if c <= c_r {
                    return self.replace_worst(c);
                }
                NextPoint::Shrunk(1)
            }
            NextPoint::InsideContraction => {
                if c < self.worst() {
                    return self.replace_worst(c);
                }
                NextPoint::Shrunk(1)
            }
        };
    }
}

impl<E: Evaluate + ?Sized> CostFunction for Polish<'_, '_, E> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        let mut simplex = self
            .simplex
            .lock()
            .map_err(|_| anyhow!("the simplex's cost mirror was poisoned by a panic"))?;
        let full = [x.as_slice(), &[self.orders.0, self.orders.1]].concat();
        let c = self.inner.cost_at(&full, simplex.threshold())?;
        simplex.costed(c);
        Ok(c)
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
        // The groups' searches are independent: run side by side (each is parallel inside, but
        // its Nelder–Mead and the ends of its swarm generations leave a core idle), then taken
        // in group order, so the result does not depend on which finished first.
        let reports: Vec<(Vec<usize>, Result<TuneReport>)> = groups
            .into_par_iter()
            .map(|cases| {
                let subset = Subset {
                    inner: eval,
                    cases: cases.clone(),
                };
                let r = tune_dyn(&subset, &sub, None);
                (cases, r)
            })
            .collect();
        for (cases, r) in reports {
            let r = r.with_context(|| {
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

    // Global stage: particle swarms, one per start; the best goes on. The swarms are
    // independent: run side by side (each generation waits for its slowest particle, and a
    // candidate's runs go two at a time in one task, so one swarm alone leaves a core idle at
    // its generations' ends), then taken in start order, so the result does not depend on which
    // finished first.
    let sb = &settings.search_box;
    let starts = settings.starts.max(1);
    let swarms: Vec<Result<(Gains, f64, u64)>> = (0..starts)
        .into_par_iter()
        .map(|start| {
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
            Ok((g, state.get_best_cost(), seed))
        })
        .collect();
    let mut global: Option<(Gains, f64, String)> = None;
    for swarm in swarms {
        let (g, c, seed) = swarm?;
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
            simplex: Mutex::new(Simplex::new(simplex.len())),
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

#[cfg(test)]
mod tests {
    use super::{Mutex, Simplex};
    use argmin::core::{CostFunction, Executor, State};
    use argmin::solver::neldermead::NelderMead;

    /// What a cut-off cost is replaced by (a cutoff may return any value at or above the
    /// threshold): the threshold itself (where `≤` and `<` differ) or a value far above it.
    #[derive(Clone, Copy)]
    enum CutTo {
        Threshold,
        FarAbove,
    }

    /// Rosenbrock's function in three dimensions plus a pseudo-random term in [0, 0.5), so that
    /// every move of the method occurs (rejected contractions and shrinks too), recording every
    /// point argmin asks for; with a mirror, a cost at or above the mirror's threshold is
    /// replaced as `CutTo` says.
    struct Recorded {
        mirror: Option<(Mutex<Simplex>, CutTo)>,
        asked: Mutex<Vec<Vec<f64>>>,
        cut: Mutex<usize>,
    }

    impl CostFunction for Recorded {
        type Param = Vec<f64>;
        type Output = f64;

        fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
            self.asked.lock().unwrap().push(x.clone());
            let rosenbrock: f64 = x
                .windows(2)
                .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
                .sum();
            let hash = (x
                .iter()
                .zip([12.9898, 78.233, 37.719])
                .map(|(v, k)| v * k)
                .sum::<f64>())
            .sin()
                * 43_758.545;
            let exact = rosenbrock + 0.5 * (hash - hash.floor());
            let Some((m, cut_to)) = &self.mirror else {
                return Ok(exact);
            };
            let mut simplex = m.lock().unwrap();
            let threshold = simplex.threshold();
            let c = if exact >= threshold {
                *self.cut.lock().unwrap() += 1;
                match cut_to {
                    CutTo::Threshold => threshold,
                    CutTo::FarAbove => 2.0 * threshold + 1.0 + exact,
                }
            } else {
                exact
            };
            simplex.costed(c);
            Ok(c)
        }
    }

    fn polish(mirror: Option<CutTo>) -> (Vec<Vec<f64>>, Vec<f64>, f64, usize) {
        let start = vec![
            vec![-1.2, 1.0, 0.5],
            vec![-1.0, 1.0, 0.5],
            vec![-1.2, 1.2, 0.5],
            vec![-1.2, 1.0, 0.7],
        ];
        let problem = Recorded {
            mirror: mirror.map(|c| (Mutex::new(Simplex::new(start.len())), c)),
            asked: Mutex::new(Vec::new()),
            cut: Mutex::new(0),
        };
        let nm = NelderMead::new(start).with_sd_tolerance(1e-12).unwrap();
        let res = Executor::new(problem, nm)
            .configure(|s| s.max_iters(300))
            .run()
            .unwrap();
        let best = res.state().get_best_param().unwrap().clone();
        let cost = res.state().get_best_cost();
        let problem = res.problem.problem.unwrap();
        let cut = problem.cut.into_inner().unwrap();
        (problem.asked.into_inner().unwrap(), best, cost, cut)
    }

    #[test]
    fn nelder_mead_takes_the_same_steps_with_costs_cut_off_at_the_mirrors_thresholds() {
        let (exact_points, exact_best, exact_cost, _) = polish(None);
        assert!(
            exact_points.len() > 200,
            "too short a polish: {}",
            exact_points.len()
        );
        for cut_to in [CutTo::Threshold, CutTo::FarAbove] {
            let (points, best, cost, cut) = polish(Some(cut_to));
            assert_eq!(points, exact_points);
            assert_eq!(best, exact_best);
            assert_eq!(cost.to_bits(), exact_cost.to_bits());
            // Otherwise this test would prove nothing: about a third of the points are cut.
            assert!(cut * 4 > points.len(), "{cut} of {}", points.len());
        }
    }
}
