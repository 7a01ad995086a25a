//! Criterion benches of one control step per strategy (CIC, AIC, VIC, FOAIC, guarded FOAIC), of
//! FOAIC per number of Oustaloup sections S = 1..12, and of FOAIC's components (estimator,
//! impedance, FOPID, one Oustaloup cascade, the split integral): the figures of the
//! "core step" and "floor" tables of BENCHMARKS.md.
//!
//! Every strategy step is timed inside the 1-D closed loop of `support::closed_loop` (ideal
//! position control on the paper's sine surface), so its branches behave as in a run; the
//! plant's own cost is timed as `plant_only` and reported beside. Run:
//! `cargo bench -p foaic --bench strategies`.
// A bench whose setup fails must stop loudly; the configurations are the paper's.
#![allow(clippy::expect_used)]

mod support;

use criterion::measurement::Measurement;
use criterion::{BenchmarkGroup, BenchmarkId, Criterion};
use foaic::estimator::EnvironmentEstimator;
use foaic::guard::Guarded;
use foaic::impedance::ImpedanceModel;
use foaic::paper::{self, PaperSurface, SAMPLE_PERIOD};
use foaic::strategy::{Aic, Cic, Foaic, Vic};
use foaic::{
    Fopid, FractionalIntegral, FractionalIntegralConfig, Oustaloup, OustaloupConfig, Strategy,
};
use std::hint::black_box;
use support::closed_loop::{ClosedLoop, PlantOnly};
use support::signal::Cycle;

/// Samples run before timing: 1 s, past the contact transient.
const WARM_UP: usize = 5_000;
/// The surface whose gains every FOAIC here uses (the paper's sine surface, as the loop).
const SURFACE: PaperSurface = PaperSurface::Sine;

fn foaic<const S: usize>() -> Foaic<S> {
    Foaic::<S>::new(&paper::foaic(SURFACE)).expect("paper FOAIC configuration")
}

/// Times `s.step` inside the closed loop, after printing the loop's tracking error (sanity: the
/// timed loop is a working force controller, not a diverged one taking other branches).
fn bench_loop<M: Measurement, S: Strategy>(
    g: &mut BenchmarkGroup<'_, M>,
    name: impl core::fmt::Display,
    s: S,
) {
    let mut lp = ClosedLoop::new(s, WARM_UP);
    let mae = lp.mean_abs_error(WARM_UP);
    eprintln!("{name}: mean |f_e - f_r| over the loop's second second = {mae:.3e} N");
    g.bench_function(BenchmarkId::from_parameter(name), |b| b.iter(|| lp.step()));
}

fn steps<M: Measurement>(c: &mut Criterion<M>) {
    let mut g = c.benchmark_group("step");
    bench_loop(&mut g, "plant_only", PlantOnly);
    bench_loop(&mut g, "cic", Cic::new(&paper::cic()).expect("paper CIC"));
    bench_loop(&mut g, "aic", Aic::new(&paper::aic()).expect("paper AIC"));
    bench_loop(&mut g, "vic", Vic::new(&paper::vic()).expect("paper VIC"));
    bench_loop(&mut g, "foaic_s5", foaic::<5>());
    // The same without the derivative roll-off the paper presets add (not in the paper): what
    // the roll-off section costs.
    let mut no_rolloff = paper::foaic(SURFACE);
    no_rolloff.fopid.derivative_rolloff = None;
    bench_loop(
        &mut g,
        "foaic_s5_no_rolloff",
        Foaic::<5>::new(&no_rolloff).expect("FOAIC without roll-off"),
    );
    bench_loop(
        &mut g,
        "guarded_foaic_s5",
        Guarded::new(foaic::<5>(), &paper::guard()).expect("paper guard"),
    );
    g.finish();
}

/// FOAIC with S sections for each listed S (const generics need a literal per size).
macro_rules! foaic_per_section_count {
    ($group:expr, $($s:literal),+) => {
        $(bench_loop(&mut $group, $s, foaic::<$s>());)+
    };
}

fn sections<M: Measurement>(c: &mut Criterion<M>) {
    let mut g = c.benchmark_group("foaic_sections");
    foaic_per_section_count!(g, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12);
    g.finish();
}

/// FOAIC (S = 5)'s parts, each stepped on the inputs it sees in the closed loop (recorded from
/// one period of the sine-surface run), for the flop-floor comparison.
fn components<M: Measurement>(c: &mut Criterion<M>) {
    let mut lp = ClosedLoop::new(foaic::<5>(), WARM_UP);
    let trace = lp.record(35_000);
    let mut g = c.benchmark_group("foaic_s5_parts");

    let est = EnvironmentEstimator::new(&paper::estimator()).expect("paper estimator");
    let mut est_state = Default::default();
    let mut inputs = Cycle::new(trace.iter().map(|(s, _)| (s.f_e, s.x)).collect());
    g.bench_function("estimator", |b| {
        b.iter(|| {
            let (f_e, x) = black_box(inputs.next_sample());
            est.step(&mut est_state, f_e, x)
        })
    });

    let imp = ImpedanceModel::new(&paper::impedance()).expect("paper impedance");
    let mut imp_state = Default::default();
    let mut u = Cycle::new(trace.iter().map(|(_, cmd)| cmd.u).collect());
    g.bench_function("impedance", |b| {
        b.iter(|| imp.step(&mut imp_state, black_box(u.next_sample())))
    });

    let df: Vec<f32> = trace.iter().map(|(s, _)| s.f_r - s.f_e).collect();
    let fopid = Fopid::<5>::new(&paper::fopid(SURFACE)).expect("paper FOPID");
    let mut fopid_state = Default::default();
    let mut e = Cycle::new(df.clone());
    g.bench_function("fopid", |b| {
        b.iter(|| fopid.step(&mut fopid_state, black_box(e.next_sample())))
    });

    let (_, _, _, lambda, mu) = paper::fopid_gains(SURFACE);
    let deriv = Oustaloup::<5>::new(&OustaloupConfig::new(mu, SAMPLE_PERIOD)).expect("s^mu");
    let mut deriv_state = Default::default();
    let mut e = Cycle::new(df.clone());
    g.bench_function("oustaloup_derivative", |b| {
        b.iter(|| deriv.step(&mut deriv_state, black_box(e.next_sample())))
    });

    let integ = FractionalIntegral::<5>::new(&FractionalIntegralConfig::new(lambda, SAMPLE_PERIOD))
        .expect("split D^-lambda");
    let mut integ_state = Default::default();
    let mut e = Cycle::new(df);
    g.bench_function("split_integral", |b| {
        b.iter(|| integ.step(&mut integ_state, black_box(e.next_sample())))
    });
    g.finish();
}

/// Clock calibration, in the same run: 1000 steps of `x = x · (x | 1)` on u64, a dependency
/// chain of one `or` (1 cycle latency) and one `imul` (3 cycles) per step on every Intel core
/// since Sandy Bridge, which the compiler cannot reassociate or shorten (unlike a linear
/// congruential step, whose unrolled iterations it folds). ns per step / 4 = ns per cycle,
/// i.e. the core clock the other figures ran at (the KVM guest only reports 2.6 GHz nominal).
fn calibration<M: Measurement>(c: &mut Criterion<M>) {
    let mut g = c.benchmark_group("calibration");
    g.bench_function("or_imul_chain_1000", |b| {
        b.iter(|| {
            let mut x = black_box(0x9e37_79b9_7f4a_7c15u64);
            for _ in 0..1000 {
                x = x.wrapping_mul(x | 1);
            }
            x
        })
    });
    g.finish();
}

fn main() {
    run_benches!(calibration, steps, sections, components);
}
