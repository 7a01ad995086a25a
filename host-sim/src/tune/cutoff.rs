//! Early termination of hopeless candidates without changing the search: a [`Cutoff`] holds
//! one candidate gain set's *threshold* (the cost at or above which its exact cost is not
//! needed) and a lower bound of its cost, raised while its cases run; once the bound reaches
//! the threshold every run of the candidate stops and the bound is its cost.
//!
//! Why the search is unchanged. The optimizers only compare costs. argmin's particle swarm
//! compares a particle's new cost with that particle's best cost (`cost < best`; only then with
//! the swarm's best, which is lower), and the tuner's final candidates are compared with the best
//! cost so far (`cost < best`). With that best cost as the threshold θ, any value ≥ θ gives the
//! same answer as the exact cost ≥ θ, so the trajectory of the swarm, its random numbers
//! included, and the result are the same (test `tune_engine.rs`,
//! `the_cutoff_changes_no_result`; TUNING.md compares the robust search before and after). The
//! swarm's first generation (sorted by cost) gets θ = +∞: exact costs. Nelder–Mead ranks its
//! simplex, whose vertices therefore get exact costs; each trial point (reflection, expansion,
//! contraction) gets the cost at or above which argmin makes the same move, the worst vertex's
//! or the reflection's (`tune::search`, `Simplex`), so no cut-off cost enters the simplex.
//!
//! The lower bound of a candidate's cost (module [`crate::tune::constraints`] for the costs):
//! - if some case has a *proven* violation: the largest proven violation cost, since the
//!   candidate's cost is the largest violation cost of its cases. Proven while running: a
//!   non-finite force (the run diverges: cost [`Violation::Diverged`], the largest a run can
//!   have, so the candidate's cost is then known exactly whatever θ); more samples with a limit
//!   active than the bound allows, counted against the whole run ([`Violation::Saturated`] or
//!   worse); the running peak overshoot above the bound ([`Violation::Overshoot`] at that peak
//!   or worse: the peak can only grow, and the cost grows with it);
//! - otherwise min([`INFEASIBLE`], the aggregate of the cases' partial scores): a violation
//!   found later costs ≥ [`INFEASIBLE`], and without one the cost is the aggregate of the final
//!   scores, each ≥ its partial score (a sum of non-negative terms, rounded, never decreases;
//!   dividing by the run's fixed sample count and by the normalizer keeps the order).
//!
//! Each case only raises its own entries and the bound is monotone in every entry, so a stale
//! read by another thread can only give a lower bound, never a wrong stop.

use crate::tune::constraints::{Constraints, Violation, INFEASIBLE};
use crate::tune::objective::{Aggregate, Objective};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// One candidate's threshold and the lower bounds of its cases (module documentation).
#[derive(Debug)]
pub struct Cutoff {
    threshold: f64,
    aggregate: Aggregate,
    /// Per case: the largest violation cost proven so far (0: none), f64 bits.
    violation: Vec<AtomicU64>,
    /// Per case: the partial normalized score, f64 bits.
    score: Vec<AtomicU64>,
    stopped: AtomicBool,
}

impl Cutoff {
    /// A cutoff for `cases` cases at `threshold` (+∞ or NaN: exact costs, except that a
    /// diverged case still ends the others: the cost is then known exactly).
    pub fn new(threshold: f64, aggregate: Aggregate, cases: usize) -> Self {
        let zeros = || {
            (0..cases)
                .map(|_| AtomicU64::new(0.0_f64.to_bits()))
                .collect()
        };
        Self {
            threshold: if threshold.is_nan() {
                f64::INFINITY
            } else {
                threshold
            },
            aggregate,
            violation: zeros(),
            score: zeros(),
            stopped: AtomicBool::new(false),
        }
    }

    /// True once the candidate's cost is decided: its runs may stop.
    pub fn stopped(&self) -> bool {
        self.stopped.load(Ordering::Relaxed)
    }

    /// The lower bound of the candidate's cost from what the cases have reported.
    pub fn lower_bound(&self) -> f64 {
        let load = |a: &AtomicU64| f64::from_bits(a.load(Ordering::Relaxed));
        let violation = self.violation.iter().map(load).fold(0.0, f64::max);
        if violation > 0.0 {
            return violation;
        }
        let scores: Vec<f64> = self.score.iter().map(load).collect();
        self.aggregate.combine(&scores).min(INFEASIBLE)
    }

    /// Case `case` reports its proven violation cost (0: none) and partial score; returns true
    /// if the candidate's cost is now decided (then every run of it may stop).
    pub fn report(&self, case: usize, violation: f64, score: f64) -> bool {
        let raise = |slot: Option<&AtomicU64>, v: f64| {
            if let Some(a) = slot {
                if v > f64::from_bits(a.load(Ordering::Relaxed)) {
                    a.store(v.to_bits(), Ordering::Relaxed);
                }
            }
        };
        raise(self.violation.get(case), violation);
        raise(self.score.get(case), score);
        let bound = self.lower_bound();
        let decided = bound >= self.threshold || bound >= Violation::Diverged.cost();
        if decided {
            self.stopped.store(true, Ordering::Relaxed);
        }
        decided
    }

    /// The handle a run of case `case` reports through.
    pub fn case<'a>(
        &'a self,
        case: usize,
        objective: Objective,
        normalizer: f64,
        constraints: &'a Constraints,
    ) -> CaseCutoff<'a> {
        CaseCutoff {
            cutoff: self,
            case,
            objective,
            normalizer,
            constraints,
        }
    }
}

/// What one case's run needs to report to its candidate's [`Cutoff`].
#[derive(Debug, Clone, Copy)]
pub struct CaseCutoff<'a> {
    /// The candidate's cutoff.
    pub cutoff: &'a Cutoff,
    /// The case's index.
    pub case: usize,
    /// The score the cost aggregates.
    pub objective: Objective,
    /// The case's normalizer (its score is divided by it).
    pub normalizer: f64,
    /// What is rejected.
    pub constraints: &'a Constraints,
}
