//! The one run path: a controller that fails mid-run stops the loop with an error that
//! carries the trace up to the failing step; the builder's controller runs bit for bit like
//! the core strategy stepped by hand; loops run side by side (the tuner's lockstep lanes) give
//! each loop's rows bit for bit.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic::{Command, Rejection, Sample};

/// A sample in contact with the plane, below f_r.
const SAMPLE: Sample = Sample {
    f_e: 3.0,
    x: 0.297,
    f_r: 12.0,
};
use foaic_sim::experiment::run::{run_side_by_side, run_with, Loop, RowSink};
use foaic_sim::experiment::{
    build, configs, run, run_strategy, BoxedController, BuiltinScenario, Choice, Controller,
    ControllerError, Row, RunError, StrategyKind,
};
use foaic_sim::plant::PlantKind;
use foaic_sim::scenario::Scenario;
use std::ops::ControlFlow;

/// Passes everything to `inner` until `fail_at` samples have been stepped, then fails.
struct FailsAfter<C> {
    inner: C,
    stepped: usize,
    fail_at: usize,
}

impl<C: Controller> Controller for FailsAfter<C> {
    fn initial_command(&mut self, f_r: f32) -> Result<Command, ControllerError> {
        self.inner.initial_command(f_r)
    }
    fn step(&mut self, sample: Sample) -> Result<Command, ControllerError> {
        if self.stepped == self.fail_at {
            return Err(ControllerError::new("link timed out").with_last_acknowledged(41));
        }
        self.stepped += 1;
        self.inner.step(sample)
    }
    fn missed(&mut self) -> Result<Command, ControllerError> {
        self.inner.missed()
    }
}

#[test]
fn a_failing_controller_returns_the_partial_trace() {
    let sc = BuiltinScenario::PlaneConstant.load().unwrap();
    let inner = build(&sc, &configs(&sc), Choice::of(&sc, StrategyKind::Foaic)).unwrap();
    let full = run_strategy(StrategyKind::Foaic, &sc, PlantKind::Ideal).unwrap();
    let mut failing = FailsAfter {
        inner,
        stepped: 0,
        fail_at: 100,
    };
    let err = run(&mut failing, "foaic", &sc, PlantKind::Ideal).unwrap_err();
    let message = err.to_string();
    assert!(message.contains("plane-constant"), "{message}");
    assert!(message.contains("step 100"), "{message}");
    assert!(
        message.contains("last sequence number acknowledged: 41"),
        "{message}"
    );
    let RunError::Controller { partial, step, .. } = &err else {
        panic!("expected a controller error, got {err:?}");
    };
    assert_eq!(*step, 100);
    assert_eq!(partial.rows.len(), 100);
    // The rows before the failure are those of the complete run.
    assert_eq!(partial.rows[..], full.rows[..100]);
    assert_eq!(err.partial_trace().map(|t| t.rows.len()), Some(100));
}

#[test]
fn missed_holds_the_last_command_of_an_unguarded_strategy() {
    let sc = BuiltinScenario::PlaneConstant.load().unwrap();
    let choice = Choice {
        guarded: false,
        ..Choice::of(&sc, StrategyKind::Aic)
    };
    let mut c = build(&sc, &configs(&sc), choice).unwrap();
    c.initial_command(12.0).unwrap();
    let cmd = c.step(SAMPLE).unwrap();
    assert_eq!(c.missed().unwrap(), cmd);
    assert_eq!(c.missed().unwrap(), cmd);
}

#[test]
fn missed_runs_the_guards_missed_sample_rule() {
    let sc = BuiltinScenario::PlaneConstant.load().unwrap();
    let choice = Choice::of(&sc, StrategyKind::Aic);
    assert!(choice.guarded, "plane-constant runs behind the guard");
    let mut c = build(&sc, &configs(&sc), choice).unwrap();
    c.initial_command(12.0).unwrap();
    let cmd = c.step(SAMPLE).unwrap();
    assert_eq!(cmd.status.rejected, None);
    // The guard's rule, not a plain hold: the sample is reported missed, and the controller
    // stays out of its protective modes for the first misses.
    let missed = c.missed().unwrap();
    assert_eq!(missed.status.rejected, Some(Rejection::Missed));
    assert!(!missed.status.safe_state());
    assert!(missed.x_d.is_finite() && (missed.x_d - cmd.x_d).abs() < 1e-3);
}

/// Keeps the rows, and ends the run after `stop_after` of them if set.
struct Rows {
    rows: Vec<Row>,
    stop_after: Option<usize>,
}

impl Rows {
    fn new(stop_after: Option<usize>) -> Self {
        Self {
            rows: Vec::new(),
            stop_after,
        }
    }
}

impl RowSink for Rows {
    fn record(&mut self, row: &Row) -> ControlFlow<()> {
        self.rows.push(*row);
        if self.stop_after == Some(self.rows.len()) {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}

/// Each row's Debug form (equal strings: equal bits, NaN aside).
fn printed(rows: &[Row]) -> Vec<String> {
    rows.iter().map(|r| format!("{r:?}")).collect()
}

/// One lane of a side-by-side test: scenario, plant, whether its controller fails at step 100,
/// and where its sink ends the run.
type Lane = (&'static str, PlantKind, bool, Option<usize>);

/// Runs `lanes` side by side and each alone; every lane's rows and ending must be the same.
fn side_by_side_is_alone<const L: usize>(lanes: [Lane; L]) {
    let scenarios = lanes.map(|(name, ..)| Scenario::builtin(name).unwrap().unwrap());
    let controller = |s: &Scenario, fails: bool| -> BoxedController {
        let inner = build(s, &configs(s), Choice::of(s, StrategyKind::Foaic)).unwrap();
        if fails {
            Box::new(FailsAfter {
                inner,
                stepped: 0,
                fail_at: 100,
            })
        } else {
            inner
        }
    };
    let mut controllers: Vec<BoxedController> = scenarios
        .iter()
        .zip(&lanes)
        .map(|(s, l)| controller(s, l.2))
        .collect();
    let mut sinks: Vec<Rows> = lanes.iter().map(|l| Rows::new(l.3)).collect();
    let loops: Vec<Loop<'_, dyn Controller + Send, Rows>> = controllers
        .iter_mut()
        .zip(&scenarios)
        .zip(&mut sinks)
        .zip(&lanes)
        .map(|(((c, s), sink), l)| Loop::start(&mut **c, "foaic", s, l.1, sink).unwrap())
        .collect();
    let Ok(loops) = <[_; L]>::try_from(loops) else {
        unreachable!("one loop per lane")
    };
    let together = run_side_by_side(loops);
    for (((s, l), sink), ended) in scenarios.iter().zip(&lanes).zip(&sinks).zip(together) {
        let mut alone_sink = Rows::new(l.3);
        let mut c = controller(s, l.2);
        let alone = run_with(&mut *c, "foaic", s, l.1, &mut alone_sink);
        assert_eq!(format!("{ended:?}"), format!("{alone:?}"), "{}", l.0);
        assert_eq!(printed(&sink.rows), printed(&alone_sink.rows), "{}", l.0);
        assert!(!sink.rows.is_empty());
    }
}

#[test]
fn loops_side_by_side_are_the_loops_alone() {
    // Two-link lanes on every surface, the stiffness step and contact damping; a lane whose
    // sink ends it early, one whose controller fails, an ideal-plant lane among two-link ones.
    side_by_side_is_alone([
        ("plane-constant", PlantKind::TwoLink, false, None),
        ("sine-constant", PlantKind::TwoLink, false, None),
    ]);
    side_by_side_is_alone([
        ("complex-variable", PlantKind::TwoLink, false, Some(7_000)),
        ("stiffness-step", PlantKind::TwoLink, false, None),
    ]);
    side_by_side_is_alone([
        ("incline-constant", PlantKind::TwoLink, true, None),
        ("fault-contact-loss", PlantKind::TwoLink, false, None),
        ("position-step", PlantKind::Ideal, false, None),
    ]);
}
