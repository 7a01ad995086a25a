//! Cost per step of the fractional operators, with the accuracy each reaches on the analytic
//! oracles printed beside: the Oustaloup cascade (S = 5; literal `s^−½`, the split `D^−½` of the
//! FOPID, and `s^0.8`) against Grünwald–Letnikov with short memory (the core's
//! `GrunwaldLetnikov<L>`, L = 100, 500, 2000, plus the same sum over a mirrored ring buffer with
//! eight accumulators) and with full memory (the peers' approach, host-only, f32 vectorized and
//! f64 serial, timed at the last step of a 5 s run: n = 25 000).
//!
//! Run: `cargo bench -p foaic --bench fractional` (the accuracy table is printed first, then
//! criterion's timings). The accuracy needs no timing: it is deterministic.
// A bench whose setup fails must stop loudly; the configurations are fixed here.
#![allow(clippy::expect_used)]

mod support;

use criterion::measurement::Measurement;
use criterion::Criterion;
use foaic::{
    FractionalIntegral, FractionalIntegralConfig, GrunwaldLetnikov, GrunwaldState, Oustaloup,
    OustaloupConfig,
};
use std::hint::black_box;
use support::full_memory::{FullMemoryGl, MirroredGl};
use support::oracle::{max_relative_error, oracles, Oracle};
use support::signal::{waveform, Cycle, T};

/// Samples in 5 s at T = 0.2 ms (the oracles' horizon and the paper's run length).
const RUN: usize = 25_000;

/// An operator stepped on f64 samples (converted to the operator's precision and back).
type Op = Box<dyn FnMut(f64) -> f64>;

fn oustaloup(order: f64) -> Op {
    let op = Oustaloup::<5>::new(&OustaloupConfig::new(order as f32, T as f32)).expect("s^order");
    let mut st = Default::default();
    Box::new(move |u| f64::from(op.step(&mut st, u as f32)))
}

fn oustaloup_f64(order: f64) -> Op {
    let op = Oustaloup::<5>::new(&OustaloupConfig::new(order as f32, T as f32)).expect("s^order");
    let mut st = foaic::OustaloupStateF64::<5>::default();
    Box::new(move |u| op.step_f64(&mut st, u))
}

fn split_integral(order: f64) -> Option<Op> {
    if order >= 0.0 {
        return None;
    }
    let op = FractionalIntegral::<5>::new(&FractionalIntegralConfig::new(-order as f32, T as f32))
        .expect("split D^-lambda");
    let mut st = Default::default();
    Some(Box::new(move |u| f64::from(op.step(&mut st, u as f32))))
}

fn grunwald<const L: usize>(order: f64) -> Op {
    let op = GrunwaldLetnikov::<L>::new(order as f32, T as f32).expect("GL");
    let mut st = GrunwaldState::<L>::default();
    Box::new(move |u| f64::from(op.step(&mut st, u as f32)))
}

fn mirrored_500(order: f64) -> Op {
    let gl = GrunwaldLetnikov::<500>::new(order as f32, T as f32).expect("GL");
    let mut op = MirroredGl::<500>::from_core(&gl);
    Box::new(move |u| f64::from(op.step(u as f32)))
}

fn full_f32(order: f64) -> Op {
    let mut op = FullMemoryGl::<f32>::new(order, T, RUN + 1);
    Box::new(move |u| f64::from(op.step_lanes(u as f32)))
}

fn full_f64(order: f64) -> Op {
    let mut op = FullMemoryGl::<f64>::new(order, T, RUN + 1);
    Box::new(move |u| op.step_serial(u))
}

/// Prints the accuracy table: max relative error on each oracle, per operator.
fn accuracy() {
    type Make = fn(f64) -> Option<Op>;
    let rows: [(&str, Make); 9] = [
        ("Oustaloup S=5, f32 (literal s^α)", |o| Some(oustaloup(o))),
        ("Oustaloup S=5, same coefficients in f64", |o| {
            Some(oustaloup_f64(o))
        }),
        ("split D^-λ S=5, f32 (the FOPID's integral)", split_integral),
        ("GL short memory L=100, f32", |o| Some(grunwald::<100>(o))),
        ("GL short memory L=500, f32", |o| Some(grunwald::<500>(o))),
        ("GL short memory L=500, f32, mirrored + 8 lanes", |o| {
            Some(mirrored_500(o))
        }),
        ("GL short memory L=2000, f32", |o| Some(grunwald::<2000>(o))),
        ("GL full memory, f32", |o| Some(full_f32(o))),
        ("GL full memory, f64", |o| Some(full_f64(o))),
    ];
    let os: [Oracle; 3] = oracles();
    let order = |o: &Oracle| {
        if o.name.starts_with("D^0.8") {
            0.8
        } else {
            -0.5
        }
    };
    println!("\n## accuracy: max relative error on the analytic oracles (T = 0.2 ms)");
    println!("(and the time where it occurs; unit step applied at sample 0)\n");
    println!(
        "| operator | {} | {} | {} |",
        os[0].name, os[1].name, os[2].name
    );
    println!("|---|---:|---:|---:|");
    for (name, make) in rows.iter() {
        let cells: Vec<String> = os
            .iter()
            .map(|o| match make(order(o)) {
                Some(op) => {
                    let (err, at) = max_relative_error(o, op);
                    format!("{err:.2e} (t = {at:.2} s)")
                }
                None => "n/a".to_string(),
            })
            .collect();
        println!("| {name} | {} |", cells.join(" | "));
    }
    println!();
}

fn costs<M: Measurement>(c: &mut Criterion<M>) {
    let input = waveform(4096);
    let mut g = c.benchmark_group("fractional_step");

    macro_rules! timed {
        ($name:literal, $op:expr) => {{
            let mut op: Op = $op;
            let mut u = Cycle::new(input.clone());
            g.bench_function($name, |b| {
                b.iter(|| op(black_box(f64::from(u.next_sample()))))
            });
        }};
    }
    // Each operator is called through the same `Box<dyn FnMut>` shim, so all pay the same
    // indirect call (about 1-2 ns); the f32 operators below are also timed without it.
    timed!("dyn/oustaloup_s5_literal", oustaloup(-0.5));
    timed!("dyn/gl_l500", grunwald::<500>(-0.5));

    let lit = Oustaloup::<5>::new(&OustaloupConfig::new(-0.5, T as f32)).expect("s^-0.5");
    let mut lit_st = Default::default();
    let mut u = Cycle::new(input.clone());
    g.bench_function("oustaloup_s5_literal", |b| {
        b.iter(|| lit.step(&mut lit_st, black_box(u.next_sample())))
    });

    let split = FractionalIntegral::<5>::new(&FractionalIntegralConfig::new(0.5, T as f32))
        .expect("split D^-0.5");
    let mut split_st = Default::default();
    g.bench_function("split_integral_s5", |b| {
        b.iter(|| split.step(&mut split_st, black_box(u.next_sample())))
    });

    let der = Oustaloup::<5>::new(&OustaloupConfig::new(0.8, T as f32)).expect("s^0.8");
    let mut der_st = Default::default();
    g.bench_function("oustaloup_s5_derivative", |b| {
        b.iter(|| der.step(&mut der_st, black_box(u.next_sample())))
    });

    macro_rules! core_gl {
        ($name:literal, $l:literal) => {{
            let gl = GrunwaldLetnikov::<$l>::new(-0.5, T as f32).expect("GL");
            let mut st = GrunwaldState::<$l>::default();
            for _ in 0..$l {
                gl.step(&mut st, u.next_sample());
            }
            g.bench_function($name, |b| {
                b.iter(|| gl.step(&mut st, black_box(u.next_sample())))
            });
        }};
    }
    core_gl!("gl_l100", 100);
    core_gl!("gl_l500", 500);
    core_gl!("gl_l2000", 2000);

    let gl = GrunwaldLetnikov::<500>::new(-0.5, T as f32).expect("GL");
    let mut mirrored = MirroredGl::<500>::from_core(&gl);
    g.bench_function("gl_l500_mirrored_lanes", |b| {
        b.iter(|| mirrored.step(black_box(u.next_sample())))
    });

    // Full memory, timed at the last step of a 5 s run: the history is preloaded with
    // RUN − 1 samples, each timed iteration adds sample RUN, sums over all of them, and removes
    // it again (so every iteration costs exactly step RUN).
    let mut full32 = FullMemoryGl::<f32>::new(-0.5, T, RUN);
    full32.preload((0..RUN - 1).map(|_| u.next_sample()));
    g.bench_function("gl_full_f32_lanes_at_5s", |b| {
        b.iter(|| {
            let y = full32.step_lanes(black_box(u.next_sample()));
            full32.undo();
            y
        })
    });
    let mut full64 = FullMemoryGl::<f64>::new(-0.5, T, RUN);
    full64.preload((0..RUN - 1).map(|_| f64::from(u.next_sample())));
    g.bench_function("gl_full_f64_serial_at_5s", |b| {
        b.iter(|| {
            let y = full64.step_serial(black_box(f64::from(u.next_sample())));
            full64.undo();
            y
        })
    });
    g.finish();
}

fn main() {
    accuracy();
    run_benches!(costs);
}
