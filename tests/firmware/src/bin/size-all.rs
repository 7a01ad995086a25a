//! Flash-size probe: the baseline plus all four strategies (CIC, AIC, VIC, FOAIC with 5
//! sections) and the input guard around FOAIC, each built from the paper's configuration and
//! stepped on opaque samples. `./run` reports its size minus the baseline's. Built only.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use foaic::guard::Guarded;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::{Aic, Cic, Foaic, Vic};
use foaic::{ConfigError, Sample, Strategy};

fn exercise<S: Strategy>(strategy: &S) {
    let mut state = S::State::default();
    for _ in 0..black_box(10u32) {
        let sample: Sample = black_box(Sample::default());
        black_box(strategy.step(&mut state, sample));
    }
}

fn all() -> Result<(), ConfigError> {
    exercise(&Cic::new(black_box(&paper::cic()))?);
    exercise(&Aic::new(black_box(&paper::aic()))?);
    exercise(&Vic::new(black_box(&paper::vic()))?);
    let foaic = Foaic::<5>::new(black_box(&paper::foaic(PaperSurface::Plane)))?;
    exercise(&foaic);
    exercise(&Guarded::new(foaic, black_box(&paper::guard()))?);
    Ok(())
}

#[entry]
fn main() -> ! {
    debug::exit(if all().is_ok() {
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
