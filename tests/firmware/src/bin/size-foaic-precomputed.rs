//! Flash-size probe: the baseline plus FOAIC with 5 sections per operator, built on the target
//! from the host's precomputed coefficients (`src/coefficients.rs`, `Foaic::from_coefficients`:
//! the f32 checks, no design maths) and stepped on opaque samples. `./run` reports its size
//! minus the baseline's as the core's code for FOAIC on the design-off-target path. Built only.
#![no_std]
#![no_main]

#[path = "../probe.rs"]
mod probe;

#[path = "../coefficients.rs"]
mod coefficients;

use core::hint::black_box;
use cortex_m_rt::entry;
use foaic::strategy::Foaic;

#[entry]
fn main() -> ! {
    // Opaque, so that LTO can neither fold the checks nor the coefficients into the step.
    let ok = match Foaic::<{ coefficients::SECTIONS }>::from_coefficients(black_box(
        &coefficients::FOAIC_PLANE,
    )) {
        Ok(foaic) => {
            probe::exercise(&foaic);
            true
        }
        Err(_) => false,
    };
    probe::exit(ok)
}
