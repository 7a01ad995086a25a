//! Flash-size probe: the baseline plus all four strategies (CIC, AIC, VIC, FOAIC with 5
//! sections) and the input guard around FOAIC, each built from the paper's configuration and
//! stepped on opaque samples. `./run` reports its size minus the baseline's. Built only.
#![no_std]
#![no_main]

#[path = "../probe.rs"]
mod probe;

use core::hint::black_box;
use cortex_m_rt::entry;
use foaic::guard::Guarded;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::{Aic, Cic, Foaic, Vic};
use foaic::ConfigError;

fn all() -> Result<(), ConfigError> {
    probe::exercise(&Cic::new(black_box(&paper::cic()))?);
    probe::exercise(&Aic::new(black_box(&paper::aic()))?);
    probe::exercise(&Vic::new(black_box(&paper::vic()))?);
    let foaic = Foaic::<5>::new(black_box(&paper::foaic(PaperSurface::Plane)))?;
    probe::exercise(&foaic);
    probe::exercise(&Guarded::new(foaic, black_box(&paper::guard()))?);
    Ok(())
}

#[entry]
fn main() -> ! {
    probe::exit(all().is_ok())
}
