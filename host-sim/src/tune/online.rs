//! The tuner's figures of a run ([`Outcome`]) accumulated step by step: a [`RowSink`] that
//! keeps no trace. Every sum and maximum is formed in the same order and with the same
//! operations as [`crate::metrics::compute`], [`crate::tune::objective::itae`] and
//! [`crate::tune::simulated::outcome`] on the whole trace, so the outcome is bit-identical
//! (test `tune_engine.rs`, `the_online_outcome_is_the_traces`), without 25 000 rows of 128 B
//! written and read back per run. With a [`CaseCutoff`] it also reports the run's proven
//! violation and partial score to the candidate's [`crate::tune::cutoff::Cutoff`] and ends the
//! run once the candidate's cost is decided.

use crate::experiment::run::RowSink;
use crate::experiment::Row;
use crate::tune::constraints::{OvershootScope, Violation};
use crate::tune::cutoff::CaseCutoff;
use crate::tune::objective::{Objective, Outcome};
use std::ops::ControlFlow;

/// Steps between two reports of the partial score to the cutoff (a proven violation is
/// reported at once): 64 steps are 12.8 ms of a 0.2 ms-period run.
const REPORT_EVERY: u32 = 64;

/// The running sums of one run (module documentation).
#[derive(Debug)]
pub struct OnlineOutcome<'a> {
    window: [f64; 2],
    /// Rows the completed run has, for the saturated share.
    rows_total: usize,
    /// Samples inside the error window over the completed run, for the partial MSE.
    window_total: usize,
    rows: usize,
    force_not_finite: bool,
    overshoot: f64,
    contact_overshoot: f64,
    before_window: bool,
    square_sum: f64,
    in_window: usize,
    itae: f64,
    itae_finite: bool,
    previous: Option<(f64, f64)>,
    saturated: usize,
    cutoff: Option<CaseCutoff<'a>>,
    since_report: u32,
    reported_violation: f64,
}

impl<'a> OnlineOutcome<'a> {
    /// For a run of `steps + 1` rows at times k·`dt` with eq. 45's `window` [t0, t1] (s),
    /// reporting to `cutoff` if given.
    pub fn new(steps: usize, dt: f64, window: [f64; 2], cutoff: Option<CaseCutoff<'a>>) -> Self {
        let window_total = (0..=steps)
            .map(|k| k as f64 * dt)
            .filter(|t| *t >= window[0] && *t <= window[1])
            .count();
        Self {
            window,
            rows_total: steps + 1,
            window_total,
            rows: 0,
            force_not_finite: false,
            overshoot: 0.0,
            contact_overshoot: 0.0,
            before_window: true,
            square_sum: 0.0,
            in_window: 0,
            itae: 0.0,
            itae_finite: true,
            previous: None,
            saturated: 0,
            cutoff,
            since_report: 0,
            reported_violation: 0.0,
        }
    }

    /// The outcome of the rows recorded (those of the whole run, unless it was stopped).
    pub fn outcome(&self) -> Outcome {
        let diverged = self.force_not_finite || self.rows == 0;
        let mse = if self.in_window == 0 {
            f64::NAN
        } else {
            self.square_sum / self.in_window as f64
        };
        Outcome {
            mse: if diverged { f64::NAN } else { mse },
            itae: if self.itae_finite {
                self.itae
            } else {
                f64::NAN
            },
            overshoot_pct: if diverged { f64::NAN } else { self.overshoot },
            contact_overshoot_pct: if diverged {
                f64::NAN
            } else {
                self.contact_overshoot
            },
            saturated_fraction: self.saturated as f64 / self.rows.max(1) as f64,
        }
    }

    /// The largest violation cost the rows so far prove (0: none; module
    /// [`crate::tune::cutoff`]).
    fn proven_violation(&self, c: &CaseCutoff<'_>) -> f64 {
        if self.force_not_finite || !self.itae_finite {
            return Violation::Diverged.cost();
        }
        let constraints = c.constraints;
        if let Some(max) = constraints.max_saturated_fraction {
            let fraction = self.saturated as f64 / self.rows_total as f64;
            if fraction > max {
                return Violation::Saturated { fraction, max }.cost();
            }
        }
        let pct = match constraints.overshoot_scope {
            OvershootScope::Contact => self.contact_overshoot,
            OvershootScope::Run => self.overshoot,
        };
        match constraints.max_overshoot_pct {
            Some(max) if pct > max => Violation::Overshoot {
                pct,
                max,
                scope: constraints.overshoot_scope,
            }
            .cost(),
            _ => 0.0,
        }
    }

    /// The partial normalized score (≤ the final one).
    fn partial_score(&self, c: &CaseCutoff<'_>) -> f64 {
        let value = match c.objective {
            Objective::Mse if self.window_total > 0 => self.square_sum / self.window_total as f64,
            Objective::Mse => 0.0,
            Objective::Itae => self.itae,
        };
        value / c.normalizer
    }
}

impl RowSink for OnlineOutcome<'_> {
    fn record(&mut self, row: &Row) -> ControlFlow<()> {
        let (t, f_e, f_r) = (row.t, row.f_e, row.f_r);
        self.rows += 1;
        self.force_not_finite |= !f_e.is_finite();
        if f_r != 0.0 {
            let excess = 100.0 * (f_e - f_r) / f_r.abs();
            self.overshoot = self.overshoot.max(excess);
            self.before_window &= t < self.window[0];
            if self.before_window {
                self.contact_overshoot = self.contact_overshoot.max(excess);
            }
        } else {
            self.before_window &= t < self.window[0];
        }
        let e = f_e - f_r;
        if t >= self.window[0] && t <= self.window[1] {
            self.square_sum += e * e;
            self.in_window += 1;
        }
        if let Some((t0, e0)) = self.previous {
            self.itae += 0.5 * (t - t0) * (t0 * e0.abs() + t * e.abs());
        }
        self.previous = Some((t, e));
        self.itae_finite &= t.is_finite() && e.is_finite();
        self.saturated += usize::from(row.saturated);

        let Some(c) = self.cutoff else {
            return ControlFlow::Continue(());
        };
        if c.cutoff.stopped() {
            return ControlFlow::Break(());
        }
        self.since_report += 1;
        let violation = self.proven_violation(&c);
        if violation > self.reported_violation || self.since_report >= REPORT_EVERY {
            self.since_report = 0;
            self.reported_violation = self.reported_violation.max(violation);
            if c.cutoff.report(c.case, violation, self.partial_score(&c)) {
                return ControlFlow::Break(());
            }
        }
        ControlFlow::Continue(())
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::indexing_slicing)] // a failing test is meant to panic

    use crate::experiment::{Gains, LoopModel};
    use crate::plant::PlantKind;
    use crate::scenario::Scenario;
    use crate::tune::constraints::Constraints;
    use crate::tune::cutoff::Cutoff;
    use crate::tune::objective::{Aggregate, Objective, Outcome};
    use crate::tune::search::{tune, Evaluate, Normalization, Settings, TuneReport};
    use crate::tune::simulated::{
        outcome, outcome_of_foaic, run_foaic, with_stiffness, SimulatedCases,
    };
    use anyhow::Result;

    fn bits(o: &Outcome) -> [u64; 5] {
        [
            o.mse.to_bits(),
            o.itae.to_bits(),
            o.overshoot_pct.to_bits(),
            o.contact_overshoot_pct.to_bits(),
            o.saturated_fraction.to_bits(),
        ]
    }

    /// A gain set that overshoots and saturates (kp = 20 at 50 000 N/m).
    fn loud() -> Gains {
        Gains {
            kp: 20.0,
            ki: 50.0,
            kd: 0.005,
            lambda: 0.5,
            mu: 0.5,
        }
    }

    #[test]
    fn the_online_outcome_is_the_traces() {
        // The paper's gains and a set that overshoots and saturates (kp = 20 at 50000 N/m), on
        // both plants: every figure equal to the bit.
        let loud = loud();
        for (name, plant) in [
            ("plane-constant", PlantKind::Ideal),
            ("complex-constant", PlantKind::Ideal),
            ("sine-constant", PlantKind::TwoLink),
        ] {
            let s = Scenario::builtin(name).unwrap().unwrap();
            let stiff = with_stiffness(&s, 50_000.0).unwrap();
            for (sc, g) in [(&s, s.file.controller.fopid), (&stiff, loud)] {
                let from_trace = outcome(&run_foaic(sc, plant, &g, false).unwrap());
                let online = outcome_of_foaic(sc, plant, &g, None).unwrap().unwrap();
                assert_eq!(bits(&online), bits(&from_trace), "{name} {g:?}");
            }
        }
    }

    /// The simulator's cases without the cutoff: `run_cut` is the default (whole runs).
    struct Exact<'a>(&'a SimulatedCases);

    impl Evaluate for Exact<'_> {
        fn cases(&self) -> usize {
            self.0.cases()
        }
        fn case_name(&self, case: usize) -> String {
            self.0.case_name(case)
        }
        fn loop_model(&self, case: usize) -> LoopModel {
            self.0.loop_model(case)
        }
        fn stiffness(&self, case: usize) -> f64 {
            self.0.stiffness(case)
        }
        fn baseline(&self, case: usize) -> Gains {
            self.0.baseline(case)
        }
        fn group(&self, case: usize) -> usize {
            self.0.group(case)
        }
        fn run(&self, case: usize, gains: &Gains) -> Result<Outcome> {
            self.0.run(case, gains)
        }
    }

    /// The built-in scenarios `names`.
    fn builtins(names: &[&str]) -> Vec<Scenario> {
        names
            .iter()
            .map(|n| Scenario::builtin(n).unwrap().unwrap())
            .collect()
    }

    /// `tune` of `cases` as they run (cutoff, lanes) and of their [`Exact`] runs, asserted to
    /// find the same result: gains, cost to the bit, the start that found them, the
    /// normalizers and the per-case figures. Returns both reports.
    fn tuned_and_exact(cases: &SimulatedCases, settings: &Settings) -> (TuneReport, TuneReport) {
        let tuned = tune(cases, settings, None).unwrap();
        let exact = tune(&Exact(cases), settings, None).unwrap();
        assert_eq!(tuned.best, exact.best);
        assert_eq!(tuned.cost.to_bits(), exact.cost.to_bits());
        assert_eq!(tuned.found_by, exact.found_by);
        assert_eq!(tuned.normalizers, exact.normalizers);
        assert_eq!(tuned.cases, exact.cases);
        (tuned, exact)
    }

    #[test]
    fn the_cutoff_changes_no_result() {
        // Two surfaces over 2000–50000 N/m on the ideal plant, group-optimum normalization (so
        // the per-group searches run too), a small budget: with and without the cutoff the same
        // gains, cost and per-case figures, and the same runs asked for.
        let scenarios = builtins(&["plane-constant", "sine-constant"]);
        let cases = SimulatedCases::new(&scenarios, PlantKind::Ideal, &[2000.0, 50_000.0]).unwrap();
        let settings = Settings {
            particles: 6,
            iterations: 3,
            polish_iterations: 6,
            normalization: Normalization::PerGroupOptimum,
            ..Settings::default()
        };
        let (cut, exact) = tuned_and_exact(&cases, &settings);
        assert_eq!(
            cut.simulations + cut.skipped + cut.reused,
            exact.simulations + exact.reused
        );
        assert_eq!((exact.cut_short, exact.skipped), (0, 0));
        // And the cutoff did cut: otherwise this test would prove nothing.
        assert!(cut.cut_short + cut.skipped > 0, "{cut:?}");
    }

    #[test]
    fn runs_side_by_side_are_the_runs_alone() {
        // The tuner's lockstep lanes on the two-link arm: two surfaces at both ends of the
        // stiffness range, the paper's gains and a loud set; each outcome equal to the bit to
        // the run alone, and under a low threshold every run that completes equal to it too.
        let scenarios = builtins(&["plane-constant", "sine-constant"]);
        let cases =
            SimulatedCases::new(&scenarios, PlantKind::TwoLink, &[2000.0, 50_000.0]).unwrap();
        assert_eq!(cases.lanes(), crate::plant::LANES);
        let loud = loud();
        let constraints = Constraints::default();
        let lanes: Vec<usize> = (0..crate::plant::LANES).collect();
        let mut cut = 0;
        for g in [cases.baseline(0), loud] {
            for first in [0, 2] {
                let chunk: Vec<usize> = lanes.iter().map(|l| (first + l) % 4).collect();
                let alone: Vec<Outcome> =
                    chunk.iter().map(|&c| cases.run(c, &g).unwrap()).collect();
                for threshold in [f64::INFINITY, 1e-3] {
                    let cutoff = Cutoff::new(threshold, Aggregate::Worst, 4);
                    let cuts: Vec<_> = chunk
                        .iter()
                        .map(|&c| cutoff.case(c, Objective::Mse, 1e-3, &constraints))
                        .collect();
                    let together = cases.run_cut_each(&chunk, &g, &cuts);
                    for (t, a) in together.into_iter().zip(&alone) {
                        match t.unwrap() {
                            Some(o) => assert_eq!(bits(&o), bits(a), "{g:?} {chunk:?}"),
                            None => {
                                assert!(threshold.is_finite(), "an exact run was cut");
                                cut += 1;
                            }
                        }
                    }
                }
            }
        }
        // The low threshold did cut runs short: otherwise its half of the test proves nothing.
        assert!(cut > 0);
    }

    #[test]
    fn the_lanes_change_no_result() {
        // A small two-link search with the cases side by side and with each case alone and
        // whole: the same gains, cost and per-case figures.
        let scenarios = builtins(&["incline-constant"]);
        let cases =
            SimulatedCases::new(&scenarios, PlantKind::TwoLink, &[2000.0, 50_000.0]).unwrap();
        let settings = Settings {
            particles: 4,
            iterations: 2,
            polish_iterations: 4,
            ..Settings::default()
        };
        tuned_and_exact(&cases, &settings);
    }
}
