//! Flash-size probe, baseline: the runtime (cortex-m-rt, semihosting exit) and a loop over
//! opaque samples, without any controller. `./run` subtracts its size from the other probes'
//! to get the flash the core adds. Built only, never run.
#![no_std]
#![no_main]

#[path = "../probe.rs"]
mod probe;

use core::hint::black_box;
use cortex_m_rt::entry;
use foaic::{Command, Sample};

#[entry]
fn main() -> ! {
    for _ in 0..black_box(10u32) {
        let sample: Sample = black_box(Sample::default());
        black_box(Command {
            x_d: sample.x,
            ..Command::default()
        });
    }
    probe::exit(true)
}
