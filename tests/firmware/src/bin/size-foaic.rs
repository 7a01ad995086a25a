//! Flash-size probe: the baseline plus FOAIC with 5 sections per operator, built on the target
//! from the paper's configuration (design maths included) and stepped on opaque samples.
//! `./run` reports its size minus the baseline's as the core's code for FOAIC. Built only.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::Foaic;
use foaic::{Sample, Strategy};

#[entry]
fn main() -> ! {
    let ok = match Foaic::<5>::new(black_box(&paper::foaic(PaperSurface::Plane))) {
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
