//! Steps one strategy in the benches' 1-D closed loop a given number of times, with no timing
//! and no criterion, so that `valgrind --tool=cachegrind` can count the instructions (and
//! simulated branch mispredictions) per step deterministically, free of the machine's noise.
//! `instructions.sh` beside this file runs it twice per strategy (0 and N steps after the same
//! warm-up) and prints the difference divided by N.
//!
//! Usage: `instructions STRATEGY STEPS` with STRATEGY one of plant_only, cic, aic, vic,
//! foaic_s5, foaic_s5_no_rolloff, guarded_foaic_s5, fopid_s5, oustaloup_s5. Under `cargo bench` (no such arguments)
//! it steps every strategy 1000 times and prints a checksum, so it cannot rot.
// A bench whose setup fails must stop loudly; the configurations are the paper's.
#![allow(clippy::expect_used)]

mod support;

use foaic::guard::Guarded;
use foaic::paper::{self, PaperSurface, SAMPLE_PERIOD};
use foaic::strategy::{Aic, Cic, Foaic, Vic};
use foaic::{Fopid, Oustaloup, OustaloupConfig, Strategy};
use std::hint::black_box;
use support::closed_loop::{ClosedLoop, PlantOnly};
use support::signal::{waveform, Cycle};

/// Warm-up before the counted steps, as in the timing benches: 1 s.
const WARM_UP: usize = 5_000;

fn run_loop<S: Strategy>(s: S, steps: usize) -> f64 {
    let mut lp = ClosedLoop::new(s, WARM_UP);
    let mut sum = 0.0f64;
    for _ in 0..steps {
        sum += f64::from(lp.step().x_d);
    }
    sum
}

fn run(name: &str, steps: usize) -> Option<f64> {
    let foaic = || Foaic::<5>::new(&paper::foaic(PaperSurface::Sine)).expect("paper FOAIC");
    Some(match name {
        "plant_only" => run_loop(PlantOnly, steps),
        "cic" => run_loop(Cic::new(&paper::cic()).expect("paper CIC"), steps),
        "aic" => run_loop(Aic::new(&paper::aic()).expect("paper AIC"), steps),
        "vic" => run_loop(Vic::new(&paper::vic()).expect("paper VIC"), steps),
        "foaic_s5" => run_loop(foaic(), steps),
        "foaic_s5_no_rolloff" => {
            let mut cfg = paper::foaic(PaperSurface::Sine);
            cfg.fopid.derivative_rolloff = None;
            run_loop(
                Foaic::<5>::new(&cfg).expect("FOAIC without roll-off"),
                steps,
            )
        }
        "guarded_foaic_s5" => run_loop(
            Guarded::new(foaic(), &paper::guard()).expect("paper guard"),
            steps,
        ),
        // Open-loop operator runs on a force-error-like waveform (the loop would add the plant).
        "fopid_s5" => {
            let f = Fopid::<5>::new(&paper::fopid(PaperSurface::Sine)).expect("paper FOPID");
            let mut st = Default::default();
            let mut e = Cycle::new(waveform(4096));
            (0..steps)
                .map(|_| f64::from(f.step(&mut st, black_box(e.next_sample())).total))
                .sum()
        }
        "oustaloup_s5" => {
            let o = Oustaloup::<5>::new(&OustaloupConfig::new(0.8, SAMPLE_PERIOD)).expect("s^0.8");
            let mut st = Default::default();
            let mut e = Cycle::new(waveform(4096));
            (0..steps)
                .map(|_| f64::from(o.step(&mut st, black_box(e.next_sample()))))
                .sum()
        }
        _ => return None,
    })
}

const ALL: [&str; 9] = [
    "plant_only",
    "cic",
    "aic",
    "vic",
    "foaic_s5",
    "foaic_s5_no_rolloff",
    "guarded_foaic_s5",
    "fopid_s5",
    "oustaloup_s5",
];

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let named = args.first().and_then(|n| {
        let steps = args.get(1)?.parse::<usize>().ok()?;
        Some((n.as_str(), steps))
    });
    match named {
        Some((name, steps)) => match run(name, steps) {
            Some(sum) => println!("{name}: {steps} steps, checksum {sum:.6e}"),
            None => {
                eprintln!("instructions: unknown strategy {name:?}; one of {ALL:?}");
                std::process::exit(2);
            }
        },
        None => {
            for name in ALL {
                let sum = run(name, 1000).unwrap_or(f64::NAN);
                println!("{name}: 1000 steps, checksum {sum:.6e}");
            }
        }
    }
}
