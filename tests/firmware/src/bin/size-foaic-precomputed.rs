//! Flash-size probe: the baseline plus FOAIC with 5 sections per operator, built on the target
//! from the host's precomputed coefficients (`src/coefficients.rs`, `Foaic::from_coefficients`:
//! the f32 checks, no design maths) and stepped on opaque samples. `./run` reports its size
//! minus the baseline's as the core's code for FOAIC on the design-off-target path. Built only.
#![no_std]
#![no_main]

#[path = "../coefficients.rs"]
mod coefficients;

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use foaic::strategy::Foaic;
use foaic::{Sample, Strategy};

#[entry]
fn main() -> ! {
    // Opaque, so that LTO can neither fold the checks nor the coefficients into the step.
    let ok = match Foaic::<{ coefficients::SECTIONS }>::from_coefficients(black_box(
        &coefficients::FOAIC_PLANE,
    )) {
        Ok(foaic) => {
            let mut state = Default::default();
            for _ in 0..black_box(10u32) {
                let sample: Sample = black_box(Sample::default());
                black_box(foaic.step(&mut state, sample));
            }
            true
        }
        Err(_) => false,
    };
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::nop();
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::nop();
    }
}
