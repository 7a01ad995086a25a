//! foaic firmware checks: every strategy of the core closes the 1-D loop of `foaic-loop1d` on
//! the target (Cortex-M4F on QEMU mps2-an386, Cortex-M0 on QEMU microbit). For each case it
//! prints one `RESULT` line (checksum of the f32 force trace, convergence, stack use) through
//! defmt, and exits through semihosting with success only if every case converged.
//!
//! Every control step goes through [`measured_step`], which is never inlined, so the
//! instruction-counting QEMU plugin (`plugin/insn_count.c`) can count each call from its entry
//! to its return site; [`phase_marker`] tells it which case is running.
#![no_std]
#![no_main]

mod coefficients;
mod components;
mod stack;

use core::mem::size_of;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use defmt_semihosting as _;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::Foaic;
use foaic::{Command, Sample, Strategy};
use foaic_loop1d::{for_each_case, run, Case, CaseVisitor};

/// One control step of `strategy`, kept out of line: the unit the instruction counter counts.
#[inline(never)]
fn measured_step<S: Strategy>(strategy: &S, state: &mut S::State, sample: Sample) -> Command {
    strategy.step(state, sample)
}

/// Marks the start of the next measured part (a case or a component): the instruction counter
/// starts a new phase at each call, so counts are attributed to the `CASE`/`COMPONENT` lines in
/// order even where the compiler folded two strategies' identical step code into one function
/// (CIC and AIC share theirs). Called exactly once per `CASE` and per `COMPONENT` line.
#[inline(never)]
pub(crate) fn phase_marker() {
    // Inline assembly is a side effect, so the call is never optimised away.
    // SAFETY: a single `nop`.
    unsafe { core::arch::asm!("nop", options(nomem, nostack, preserves_flags)) };
}

/// Runs each case and logs its result.
struct Runner {
    cases: u32,
    failed: u32,
}

impl CaseVisitor for Runner {
    fn visit<S: Strategy>(&mut self, case: &Case, strategy: &S) {
        self.cases += 1;
        phase_marker();
        // Opaque to the optimiser, as coefficients computed at start-up are on a real device:
        // without this, LTO could fold the constant paper parameters into the step.
        let strategy = core::hint::black_box(strategy);
        let name = case.strategy;
        let scenario = case.scenario.name;
        defmt::info!(
            "CASE {=str} {=str} type={=str} size_of coefficients={=usize} B state={=usize} B",
            name,
            scenario,
            core::any::type_name::<S>(),
            size_of::<S>(),
            size_of::<S::State>()
        );
        // Stack of one step call: paint below the current stack pointer, call once, scan.
        // The first sample of the loop, computed outside the measurement.
        let mut state = strategy.initial_state(case.scenario.f_r);
        let x = strategy.initial_command(case.scenario.f_r).x_d;
        let sample = core::hint::black_box(Sample {
            f_e: case.scenario.force(0, x),
            x,
            f_r: case.scenario.f_r,
        });
        let step_stack = stack::depth_of(|| {
            core::hint::black_box(measured_step(strategy, &mut state, sample));
        });
        // Stack of the whole loop (the loop's own frame, its state and the step calls).
        let mut outcome = None;
        let loop_stack = stack::depth_of(|| {
            outcome = Some(run(strategy, &case.scenario, measured_step::<S>));
        });
        let Some(outcome) = outcome else {
            defmt::error!("FAIL {=str} {=str}: the loop did not run", name, scenario);
            self.failed += 1;
            return;
        };
        let converged = outcome.converged(case.tolerance);
        if !converged {
            self.failed += 1;
        }
        defmt::info!(
            "RESULT {=str} {=str} checksum={=u64:#x} steps={=u32} converged={=bool} final_f_e={=f32} final_max_error={=f32} tolerance={=f32} peak_f_e={=f32} stack_step={=usize} stack_loop={=usize}",
            name,
            scenario,
            outcome.checksum.value(),
            outcome.steps,
            converged,
            outcome.final_f_e,
            outcome.final_max_error,
            case.tolerance,
            outcome.peak_f_e,
            step_stack,
            loop_stack
        );
    }
}

#[entry]
fn main() -> ! {
    stack::paint_all();
    defmt::info!(
        "foaic-firmware on {=str}",
        if cfg!(target_arch = "arm") && cfg!(target_abi = "eabihf") {
            "thumbv7em-none-eabihf (Cortex-M4F)"
        } else {
            "thumbv6m-none-eabi (Cortex-M0)"
        }
    );
    // The floating-point mode the checksums depend on: flush-to-zero (FZ, bit 24) and
    // default-NaN (DN, bit 25) must be off for IEEE-754 results identical to the host's.
    #[cfg(target_abi = "eabihf")]
    {
        let fpscr = cortex_m::register::fpscr::read().bits();
        let ieee = fpscr & (0b11 << 24) == 0;
        defmt::info!(
            "CHECK fpu FPSCR={=u32:#x} flush-to-zero={=bool} default-nan={=bool} ok={=bool}",
            fpscr,
            fpscr & (1 << 24) != 0,
            fpscr & (1 << 25) != 0,
            ieee
        );
    }
    // Pipeline check: a value computed by the core's code on the target.
    let error = foaic::ConfigError::NotPositive("k_e");
    let pipeline_ok = error.field() == "k_e";
    defmt::info!(
        "CHECK pipeline foaic::ConfigError::field ok={=bool}",
        pipeline_ok
    );

    // The design-off-target path: the host's precomputed coefficients (src/coefficients.rs)
    // must build, on the target and without the design maths, the very controller that the
    // target's own design of the same configuration gives.
    let mut precomputed_ok = true;
    for (name, coefficients, surface) in [
        ("plane", &coefficients::FOAIC_PLANE, PaperSurface::Plane),
        ("sine", &coefficients::FOAIC_SINE, PaperSurface::Sine),
    ] {
        let rebuilt = Foaic::<{ coefficients::SECTIONS }>::from_coefficients(coefficients);
        let designed = Foaic::<{ coefficients::SECTIONS }>::new(&paper::foaic(surface));
        let ok = matches!((rebuilt, designed), (Ok(r), Ok(d)) if r == d);
        defmt::info!(
            "CHECK precomputed surface={=str} Foaic::from_coefficients == Foaic::new ok={=bool}",
            name,
            ok
        );
        precomputed_ok &= ok;
    }

    let mut runner = Runner {
        cases: 0,
        failed: 0,
    };
    if let Err((strategy, error)) = for_each_case(&mut runner) {
        defmt::error!("FAIL cannot build strategy {=str}: {}", strategy, error);
        runner.failed += 1;
    }
    let components_ok = components::run_all();
    let high_water = stack::high_water_mark();
    defmt::info!(
        "STACK high_water_mark={=usize} B (of {=usize} B painted)",
        high_water.used,
        high_water.painted
    );
    let ok = pipeline_ok
        && precomputed_ok
        && components_ok
        && runner.failed == 0
        && runner.cases > 0
        && !high_water.overflowed;
    defmt::info!(
        "DONE cases={=u32} failed={=u32} ok={=bool}",
        runner.cases,
        runner.failed,
        ok
    );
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
fn panic(info: &core::panic::PanicInfo) -> ! {
    if let Some(location) = info.location() {
        defmt::error!("PANIC at {=str}:{=u32}", location.file(), location.line());
    } else {
        defmt::error!("PANIC");
    }
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::nop();
    }
}
