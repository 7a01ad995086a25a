//! Criterion benches of the simulator through its library API: one 5 s scenario
//! (`plane-constant`, 25 000 control steps) × each strategy on the ideal plant and on the
//! two-link arm, and the simulation part of `compare` (every built-in scenario × strategy ×
//! both plants, `compare::run_all`) on one thread and on all cores. Group `scenario_5s_sinks`:
//! the same ideal-plant run with the trace (`run`) against the loop alone (`run_with` into a
//! sink that keeps one figure) and into the tuner's online outcome, to show what the trace
//! costs. The whole `compare`
//! command (with its CSV, Markdown and figures) is timed on the release binary by
//! `compare.sh` beside this file.
//!
//! Clocks: the single-run group uses the thread's CPU time (the machine is shared, see
//! `core/benches/support/cpu_clock.rs`); the `compare` groups use the wall clock, since their
//! work runs on rayon's threads (and wall time is what the goal is stated in).
//! Run: `cargo bench -p foaic-sim --bench simulator`.
// A bench whose setup fails must stop loudly; the scenarios are the built-in ones.
#![allow(clippy::expect_used)]

#[path = "../../core/benches/support/cpu_clock.rs"]
mod cpu_clock;

use criterion::measurement::{Measurement, WallTime};
use criterion::{BenchmarkId, Criterion};
use foaic_sim::compare::run_all;
use foaic_sim::experiment::run::{run_with, RowSink};
use foaic_sim::experiment::{
    build, configs, run, run_strategy, BuiltinScenario, Choice, Row, StrategyKind,
};
use foaic_sim::plant::PlantKind;
use foaic_sim::scenario::Scenario;
use foaic_sim::tune::online::OnlineOutcome;
use indicatif::ProgressBar;
use std::hint::black_box;
use std::time::Duration;

const PLANTS: [PlantKind; 2] = [PlantKind::Ideal, PlantKind::TwoLink];

fn scenario_5s<M: Measurement>(c: &mut Criterion<M>) {
    let sc = BuiltinScenario::PlaneConstant
        .load()
        .expect("valid plane-constant");
    let mut g = c.benchmark_group("scenario_5s");
    g.sample_size(20).measurement_time(Duration::from_secs(6));
    for plant in PLANTS {
        for kind in StrategyKind::ALL {
            let id = BenchmarkId::new(plant.name(), kind.name());
            g.bench_function(id, |b| {
                b.iter(|| run_strategy(kind, black_box(&sc), plant).expect("scenario runs"))
            });
        }
    }
    g.finish();
}

/// A sink that keeps the largest contact force only.
struct PeakForce(f64);

impl RowSink for PeakForce {
    fn record(&mut self, row: &Row) -> std::ops::ControlFlow<()> {
        self.0 = self.0.max(row.f_e);
        std::ops::ControlFlow::Continue(())
    }
}

fn scenario_5s_sinks<M: Measurement>(c: &mut Criterion<M>) {
    let sc = BuiltinScenario::PlaneConstant
        .load()
        .expect("valid plane-constant");
    let cfg = configs(&sc);
    let steps = (sc.file.duration / sc.file.sample_period).round() as usize;
    let mut g = c.benchmark_group("scenario_5s_sinks");
    g.sample_size(20).measurement_time(Duration::from_secs(6));
    for kind in [StrategyKind::Cic, StrategyKind::Foaic] {
        let choice = Choice::of(&sc, kind);
        let fresh = || build(&sc, &cfg, choice).expect("controller builds");
        g.bench_function(BenchmarkId::new("trace", kind.name()), |b| {
            b.iter(|| {
                run(&mut fresh(), "bench", black_box(&sc), PlantKind::Ideal)
                    .expect("scenario runs")
                    .rows
                    .len()
            })
        });
        g.bench_function(BenchmarkId::new("peak_force", kind.name()), |b| {
            b.iter(|| {
                let mut sink = PeakForce(0.0);
                run_with(
                    &mut fresh(),
                    "bench",
                    black_box(&sc),
                    PlantKind::Ideal,
                    &mut sink,
                )
                .expect("scenario runs");
                sink.0
            })
        });
        g.bench_function(BenchmarkId::new("online_outcome", kind.name()), |b| {
            b.iter(|| {
                let mut sink =
                    OnlineOutcome::new(steps, sc.file.sample_period, sc.file.error_window, None);
                run_with(
                    &mut fresh(),
                    "bench",
                    black_box(&sc),
                    PlantKind::Ideal,
                    &mut sink,
                )
                .expect("scenario runs");
                sink.outcome().mse
            })
        });
    }
    g.finish();
}

fn compare_runs(c: &mut Criterion<WallTime>) {
    let scenarios = Scenario::all_builtin().expect("valid built-in scenarios");
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut g = c.benchmark_group("compare_runs");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for threads in [1, cores] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("rayon pool");
        let id = BenchmarkId::new("threads", threads);
        g.bench_function(id, |b| {
            b.iter(|| {
                pool.install(|| run_all(&scenarios, &PLANTS, &ProgressBar::hidden()))
                    .expect("compare runs")
                    .len()
            })
        });
    }
    g.finish();
}

fn criterion<M: Measurement>(m: M) -> Criterion<M> {
    Criterion::default()
        .with_measurement(m)
        .warm_up_time(Duration::from_secs(1))
        .configure_from_args()
}

fn main() {
    eprintln!(
        "simulator: {} built-in scenarios x {} strategies x {} plants in compare",
        Scenario::all_builtin().map_or(0, |s| s.len()),
        StrategyKind::ALL.len(),
        PLANTS.len()
    );
    if cpu_clock::wall_clock() {
        let mut c = criterion(WallTime);
        scenario_5s(&mut c);
        scenario_5s_sinks(&mut c);
        c.final_summary();
    } else {
        let mut c = criterion(cpu_clock::ThreadCpuTime::default());
        scenario_5s(&mut c);
        scenario_5s_sinks(&mut c);
        c.final_summary();
    }
    let mut c = criterion(WallTime);
    compare_runs(&mut c);
    c.final_summary();
}
