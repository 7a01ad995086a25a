//! What every probe binary of `src/bin` shares (included with `#[path]`): the semihosting exit
//! with the run's verdict, the panic handler (exit with failure), and stepping a strategy on
//! opaque samples so that LTO keeps its whole step.

use core::hint::black_box;
use cortex_m_semihosting::debug;
use foaic::{Sample, Strategy};

/// Ends the run under QEMU: exit status 0 when `ok`, 1 otherwise.
pub fn exit(ok: bool) -> ! {
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::nop();
    }
}

/// Steps `strategy` ten times on opaque default samples (the flash probes' workload; the
/// baseline and the counter cross-check do not use it).
#[allow(dead_code)]
pub fn exercise<S: Strategy>(strategy: &S) {
    let mut state = S::State::default();
    for _ in 0..black_box(10u32) {
        let sample: Sample = black_box(Sample::default());
        black_box(strategy.step(&mut state, sample));
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    exit(false)
}
