//! Flash-size probe: the baseline plus FOAIC with 5 sections per operator, built on the target
//! from the paper's configuration (design maths included) and stepped on opaque samples.
//! `./run` reports its size minus the baseline's as the core's code for FOAIC. Built only.
#![no_std]
#![no_main]

#[path = "../probe.rs"]
mod probe;

use core::hint::black_box;
use cortex_m_rt::entry;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::Foaic;

#[entry]
fn main() -> ! {
    let ok = match Foaic::<5>::new(black_box(&paper::foaic(PaperSurface::Plane))) {
        Ok(foaic) => {
            probe::exercise(&foaic);
            true
        }
        Err(_) => false,
    };
    probe::exit(ok)
}
