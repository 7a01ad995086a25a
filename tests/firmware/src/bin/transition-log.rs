//! The guard's transition log on the target: a supervised FOAIC<5> (the guard of the
//! `foaic-supervised` case, set-point shaping on, plus the paper's tare) driven through a
//! scripted sequence of samples, built with the core's `defmt-log` feature so that the guard's
//! step logs every transition of its state machine (`guard: FROM -> TO (EVENT)`, `INFO` between
//! Approach and Contact, `WARN` into a protective mode).
//!
//! The plant is the ideal 1-D loop of `foaic-loop1d`: a surface of stiffness 5000 N/m, the
//! sensor reads `k_e · max(x − x_e, 0)` plus a bias of 0.5 N (which the tare removes), the tool
//! is at the last command `x_d` on the next sample. Each segment starts from a reset (the only
//! way out of ReleasedHolding and Faulted), logs `SEGMENT <name>` and ends in the mode it
//! expects, within a sample budget:
//!
//! | segment | samples | expected transitions |
//! |---|---|---|
//! | `press-overload-release` | tare, contact, the surface jumps 30 mm toward the tool (162 N), one 5 N bump during the release count | Approach → Contact, Contact → Overload, Overload → Retracting, Retracting → Overload (the bump), Overload → Retracting, Retracting → ReleasedHolding |
//! | `dropout` | contact, 50 missed periods (10 ms: holds), contact again, 100 missed (20 ms: faults) | Approach → Contact, Contact → Faulted (MissedSamples) |
//! | `tare-refused` | free-space readings alternating 0.5 ± 1 N (σ = 1 N > 0.5 N) | Approach → Faulted (TareRefused) |
//! | `nan-burst` | contact, then NaN readings | Approach → Contact, Contact → Faulted (RejectedSamples) on the 100th |
//! | `push-exhausted` | contact, then 200 N whatever the position (a person pushing) | Approach → Contact, Contact → Overload, Overload → Faulted (RetractionExhausted) |
//!
//! Next to the guard's own lines the script logs `observed FROM -> TO at sample N` whenever the
//! mode in the command's status changes, and `CHECK <what> ok=<bool>` for the timing the
//! safety rules promise (the overload retracts on the second sample of the jump, the 10 ms
//! silence holds without a transition). `./run` compares the guard's lines and the segment
//! markers with `transitions.expected` (order, levels, events: a missing or an extra line is a
//! FAIL), checks that every guard line has its `observed` twin, and requires every `CHECK` to be
//! `ok=true` and the exit status 0 (every segment ended in its expected mode).
//!
//! Only this binary enables `defmt-log` (through this package's feature `transition-log`, which
//! it requires): the cost probes are built without it, so their instruction counts do not move.
#![no_std]
#![no_main]

#[path = "../probe.rs"]
mod probe;

use cortex_m_rt::entry;
use defmt_semihosting as _;
use foaic::guard::{GuardConfig, Guarded, GuardedState};
use foaic::paper::{self, PaperSurface};
use foaic::safety::Mode;
use foaic::strategy::{Foaic, FoaicState};
use foaic::{Sample, Strategy};

/// The guarded strategy of the script.
type Supervised = Guarded<Foaic<5>>;

/// Desired force, N (the paper's plane case).
const F_R: f32 = 12.0;
/// Surface stiffness, N/m.
const K_E: f32 = 5000.0;
/// Rest position of the surface, m.
const X_E0: f32 = 0.3;
/// Sensor bias, N: removed by the tare, so contact is seen only where the surface is.
const BIAS: f32 = 0.5;
/// Samples to settle in contact (1 s at 5 kHz, after the 0.1 s tare).
const SETTLE: u32 = 5_500;

/// What the sensor gives in one period.
enum Reading {
    /// A force reading, N.
    Force(f32),
    /// No sample arrived.
    Missed,
}

/// The script's state: the guard, its state, the tool's position and the last mode seen.
struct Script<'a> {
    guard: &'a Supervised,
    state: GuardedState<FoaicState<5>>,
    /// Tool position, m (the last command: the ideal position loop).
    x: f32,
    mode: Mode,
    /// Samples since the start of the segment.
    sample: u32,
    ok: bool,
}

impl<'a> Script<'a> {
    fn new(guard: &'a Supervised) -> Self {
        Self {
            guard,
            state: GuardedState::default(),
            x: guard.initial_command(F_R).x_d,
            mode: Mode::Approach,
            sample: 0,
            ok: true,
        }
    }

    /// Starts a segment: reset, back at the initial command.
    fn segment(&mut self, name: &str) {
        defmt::info!("SEGMENT {=str}", name);
        self.state.reset();
        self.x = self.guard.initial_command(F_R).x_d;
        self.mode = Mode::Approach;
        self.sample = 0;
    }

    /// The reading of the surface at `x_e` with the tool where it is, bias included.
    fn surface(&self, x_e: f32) -> Reading {
        let penetration = self.x - x_e;
        let f = if penetration > 0.0 {
            K_E * penetration
        } else {
            0.0
        };
        Reading::Force(f + BIAS)
    }

    /// One period: steps the guard (or tells it the sample was missed), moves the tool to the
    /// command, logs a change of the status's mode. Returns the mode.
    fn step(&mut self, reading: Reading) -> Mode {
        let cmd = match reading {
            Reading::Force(f_e) => self.guard.step(
                &mut self.state,
                Sample {
                    f_e,
                    x: self.x,
                    f_r: F_R,
                },
            ),
            Reading::Missed => self.guard.step_missed(&mut self.state),
        };
        self.x = cmd.x_d;
        let mode = cmd.status.mode.unwrap_or(Mode::Faulted);
        if mode != self.mode {
            defmt::info!(
                "observed {} -> {} at sample {=u32}",
                self.mode,
                mode,
                self.sample
            );
            self.mode = mode;
        }
        self.sample += 1;
        mode
    }

    /// Steps the surface at `x_e` until the mode is `until` or `limit` samples have passed.
    fn press_until(&mut self, x_e: f32, until: Mode, limit: u32) -> Mode {
        for _ in 0..limit {
            let r = self.surface(x_e);
            if self.step(r) == until {
                break;
            }
        }
        self.mode
    }

    /// Steps the surface at `x_e` for `n` samples.
    fn press(&mut self, x_e: f32, n: u32) {
        for _ in 0..n {
            let r = self.surface(x_e);
            self.step(r);
        }
    }

    /// A check of the script: logged, and failing the run when `ok` is false.
    fn check(&mut self, what: &str, ok: bool) {
        defmt::info!("CHECK {=str} ok={=bool}", what, ok);
        self.ok &= ok;
    }

    /// The segment must end in `mode`.
    fn expect_mode(&mut self, segment: &str, mode: Mode) {
        let ok = self.mode == mode;
        if !ok {
            defmt::error!(
                "segment {=str}: ended in {}, expected {}",
                segment,
                self.mode,
                mode
            );
        }
        self.ok &= ok;
    }

    /// Tare, approach, settle in contact.
    fn settle(&mut self) {
        self.press(X_E0, SETTLE);
    }

    /// Contact, the surface 30 mm closer (162 N at once), the release count interrupted by
    /// one 5 N reading, the release, the clearance.
    fn press_overload_release(&mut self) {
        let name = "press-overload-release";
        self.segment(name);
        self.settle();
        let jump = self.sample;
        let x_e = X_E0 - 0.03;
        self.press_until(x_e, Mode::Overload, 10);
        // The jump is held back one sample for confirmation, then retracts at once.
        self.check(
            "overload: retraction starts on the second sample of the jump",
            self.mode == Mode::Overload && self.sample - jump == 2,
        );
        self.press_until(x_e, Mode::Retracting, 2_000);
        self.press(x_e, 10);
        self.step(Reading::Force(5.0 + BIAS));
        self.press_until(x_e, Mode::ReleasedHolding, 2_000);
        self.press(x_e, 100);
        self.expect_mode(name, Mode::ReleasedHolding);
    }

    /// Contact, a 10 ms silence (held: no transition), contact again, a 20 ms silence (faults).
    fn dropout(&mut self) {
        let name = "dropout";
        self.segment(name);
        self.settle();
        let before = self.mode;
        for _ in 0..50 {
            self.step(Reading::Missed);
        }
        let held = self.mode == before;
        self.press(X_E0, 500);
        self.check(
            "dropout: 10 ms without samples holds, no transition",
            held && self.mode == Mode::Contact,
        );
        for _ in 0..100 {
            self.step(Reading::Missed);
        }
        self.expect_mode(name, Mode::Faulted);
        self.check(
            "dropout: faulted by the 100th missed period",
            self.guard_fault() == Some(foaic::safety::Fault::MissedSamples),
        );
    }

    /// Free-space readings that vary by ±1 N around the bias: the tare is refused.
    fn tare_refused(&mut self) {
        let name = "tare-refused";
        self.segment(name);
        for k in 0..600u32 {
            let noise = if k % 2 == 0 { 1.0 } else { -1.0 };
            self.step(Reading::Force(BIAS + noise));
            if self.mode == Mode::Faulted {
                break;
            }
        }
        self.expect_mode(name, Mode::Faulted);
        self.check(
            "tare-refused: faulted on the last tare sample (500)",
            self.sample == 500 && self.guard_fault() == Some(foaic::safety::Fault::TareRefused),
        );
    }

    /// Contact, then NaN readings: rejected and held, faulted on the 100th in a row.
    fn nan_burst(&mut self) {
        let name = "nan-burst";
        self.segment(name);
        self.settle();
        let start = self.sample;
        for _ in 0..200 {
            if self.step(Reading::Force(f32::NAN)) == Mode::Faulted {
                break;
            }
        }
        self.expect_mode(name, Mode::Faulted);
        self.check(
            "nan-burst: faulted on the 100th rejected sample",
            self.sample - start == 100,
        );
    }

    /// Contact, then 200 N whatever the position: the retraction never releases and stops at
    /// its maximum distance.
    fn push_exhausted(&mut self) {
        let name = "push-exhausted";
        self.segment(name);
        self.settle();
        for _ in 0..5_000 {
            if self.step(Reading::Force(200.0 + BIAS)) == Mode::Faulted {
                break;
            }
        }
        self.expect_mode(name, Mode::Faulted);
    }

    fn guard_fault(&self) -> Option<foaic::safety::Fault> {
        self.state.fault()
    }
}

#[entry]
fn main() -> ! {
    let config = GuardConfig {
        tare: Some(paper::tare()),
        ..foaic_loop1d::cases::supervised_guard()
    };
    let guard = Foaic::<5>::new(&paper::foaic(PaperSurface::Plane))
        .and_then(|foaic| Guarded::new(foaic, &config));
    let ok = match guard {
        Ok(guard) => {
            let mut script = Script::new(&guard);
            script.press_overload_release();
            script.dropout();
            script.tare_refused();
            script.nan_burst();
            script.push_exhausted();
            defmt::info!("DONE ok={=bool}", script.ok);
            script.ok
        }
        Err(e) => {
            defmt::error!("configuration: {}", e);
            false
        }
    };
    probe::exit(ok)
}
