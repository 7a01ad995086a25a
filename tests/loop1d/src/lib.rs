//! # foaic-loop1d — the 1-D closed loop run identically on the host and on the target
//!
//! The arm is replaced by ideal position control (`x = x_d`, one sample late) pressing on a
//! unilateral spring surface, `f_e = k_e · max(x − x_e, 0)` (paper eq. 6), sampled at
//! T = 0.2 ms for 5 s. [`run`] steps a [`foaic::Strategy`] through this loop and returns an
//! [`Outcome`] holding a [`TraceChecksum`] of the bits of every f32 force sample, so that the
//! firmware (Cortex-M4F, Cortex-M0) and the host can prove they computed the same trace.
//!
//! `no_std`, no allocation, f32 only in the loop; the same source compiles for every target.
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod cases;
pub mod checksum;
pub mod integral;
pub mod scenario;

pub use cases::{for_each_case, Case, CaseVisitor};
pub use checksum::TraceChecksum;
pub use integral::IntegralForce;
pub use scenario::{Scenario, Surface, PLANE_CONSTANT, SCENARIOS, SINE_CONSTANT};

use foaic::{Command, Sample, Strategy};

/// Sample period of the loop, s (0.2 ms, the paper's 5 kHz control rate).
pub const SAMPLE_PERIOD: f32 = 0.2e-3;

/// Number of samples in one run: 5 s at [`SAMPLE_PERIOD`].
pub const STEPS: u32 = 25_000;

/// Samples in the final second of a run, over which the tracking error is judged.
pub const FINAL_WINDOW: u32 = 5_000;

/// What one closed-loop run produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Checksum of the bits of the measured force `f_e` at every sample, in order.
    pub checksum: TraceChecksum,
    /// Number of samples stepped.
    pub steps: u32,
    /// Measured force at the last sample, N.
    pub final_f_e: f32,
    /// Largest `|f_e − f_r|` over the last [`FINAL_WINDOW`] samples (the final second), N.
    /// NaN if any force sample of that window was NaN.
    pub final_max_error: f32,
    /// Largest `f_e` over the whole run, N (for the overshoot).
    pub peak_f_e: f32,
    /// Every force sample and every commanded position was finite.
    pub all_finite: bool,
}

impl Outcome {
    /// The run stayed finite and ended tracking `f_r` within `tolerance` newtons over the whole
    /// final second.
    pub fn converged(&self, tolerance: f32) -> bool {
        // A NaN error compares false, so it fails.
        self.all_finite && self.final_max_error <= tolerance
    }
}

/// The host's result line of one case, in the firmware's format:
/// `RESULT <strategy> <scenario> checksum=0x.. steps=.. final_f_e=.. final_max_error=..
/// peak_f_e=.. converged=..` (no trailing newline). `examples/trace_checksums.rs` prints it for
/// `tests/firmware/run`, and `tests/closed_loop.rs` compares it with the committed
/// `tests/expected-results.txt`.
#[derive(Debug, Clone, Copy)]
pub struct ResultLine<'a> {
    /// The case that ran.
    pub case: &'a Case,
    /// What it produced.
    pub outcome: &'a Outcome,
}

impl core::fmt::Display for ResultLine<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let (case, outcome) = (self.case, self.outcome);
        write!(
            f,
            "RESULT {} {} checksum={:#018x} steps={} final_f_e={:e} final_max_error={:e} peak_f_e={:e} converged={}",
            case.strategy,
            case.scenario.name,
            outcome.checksum.value(),
            outcome.steps,
            outcome.final_f_e,
            outcome.final_max_error,
            outcome.peak_f_e,
            outcome.converged(case.tolerance),
        )
    }
}

/// Runs `strategy` on `scenario` for [`STEPS`] samples, starting at rest at
/// `x(0) = x_d(0) = strategy.initial_command(f_r).x_d`, from `strategy.initial_state(f_r)`
/// (built in place by `init_state`).
///
/// At sample k (t = k·T): the surface is at `x_e(t)`, the sensor reads
/// `f_e = k_e · max(x_k − x_e, 0)`, the strategy is stepped with `(f_e, x_k, f_r)` through
/// `step`, and the ideal position loop puts the tool at `x_{k+1} = x_d` for the next sample.
/// `step` is normally `|s, st, sample| s.step(st, sample)`; the firmware passes a
/// non-inlined function instead so that it can count the instructions of one call.
pub fn run<S, F>(strategy: &S, scenario: &Scenario, mut step: F) -> Outcome
where
    S: Strategy,
    F: FnMut(&S, &mut S::State, Sample) -> Command,
{
    let f_r = scenario.f_r;
    // Built in place (`init_state`, the value of `initial_state`): the guard's state is
    // 236 B, and a returned copy would stay in this frame for the whole loop.
    let mut state = S::State::default();
    strategy.init_state(&mut state, f_r);
    let mut x = strategy.initial_command(f_r).x_d;
    let mut checksum = TraceChecksum::new();
    let mut outcome = Outcome {
        checksum,
        steps: 0,
        final_f_e: 0.0,
        final_max_error: 0.0,
        peak_f_e: 0.0,
        all_finite: x.is_finite(),
    };
    for k in 0..STEPS {
        let f_e = scenario.force(k, x);
        checksum.push(f_e);
        outcome.all_finite &= f_e.is_finite();
        if f_e > outcome.peak_f_e {
            outcome.peak_f_e = f_e;
        }
        if k >= STEPS - FINAL_WINDOW {
            let error = libm::fabsf(f_e - f_r);
            // NaN-propagating maximum: a NaN error makes the window's error NaN.
            if error > outcome.final_max_error || error.is_nan() {
                outcome.final_max_error = error;
            }
        }
        let command = step(strategy, &mut state, Sample { f_e, x, f_r });
        x = command.x_d;
        outcome.all_finite &= x.is_finite();
        outcome.final_f_e = f_e;
    }
    outcome.checksum = checksum;
    outcome.steps = STEPS;
    outcome
}
