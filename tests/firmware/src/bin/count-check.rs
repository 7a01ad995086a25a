//! Cross-check of the instruction counter: builds FOAIC<5> from the paper's plane
//! configuration, steps it three times through a non-inlined function and exits. `./run`
//! counts each call with the TCG plugin and, independently, from QEMU's one-instruction-per-
//! block execution trace (`-singlestep -d exec,nochain`); the counts must agree.
#![no_std]
#![no_main]

#[path = "../probe.rs"]
mod probe;

use core::hint::black_box;
use cortex_m_rt::entry;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::Foaic;
use foaic::{Command, Sample, Strategy};

/// The counted call.
#[inline(never)]
fn measured_step<S: Strategy>(strategy: &S, state: &mut S::State, sample: Sample) -> Command {
    strategy.step(state, sample)
}

#[entry]
fn main() -> ! {
    let ok = match Foaic::<5>::new(black_box(&paper::foaic(PaperSurface::Plane))) {
        Ok(foaic) => {
            let foaic = black_box(&foaic);
            let mut state = Default::default();
            let mut x = foaic.initial_command(12.0).x_d;
            for _ in 0..3 {
                let f_e = 5000.0 * (x - 0.3);
                x = measured_step(foaic, &mut state, black_box(Sample { f_e, x, f_r: 12.0 })).x_d;
            }
            x.is_finite()
        }
        Err(_) => false,
    };
    probe::exit(ok)
}
