//! Prints the Rust host's reference line of every closed-loop case that the C, C++ and
//! firmware tests of the C API run (`core/ffi/tests/run` compares them), computed with the
//! Rust core directly through `foaic_loop1d::run`:
//!
//! ```text
//! RESULT <strategy> <scenario> checksum=0x<FNV-1a 64 of the f32 force trace>
//! ```
//!
//! Strategies: `cic`, `aic`, `vic`, `foaic`, `foaic-meas` (FOAIC on the measurement), each
//! also `-guarded` (behind `paper::guard()`), `foaic-supervised` (behind the guard with the
//! set-point shaping on, `foaic_loop1d::cases::supervised_guard`), `foaic-retuned` /
//! `foaic-meas-retuned` (start with the other surface's gains, bumpless retune to this
//! surface's at [`RETUNE_AT`]) and the same behind the supervised guard,
//! `foaic-supervised-retuned` / `foaic-meas-supervised-retuned` (`Guarded::retune`). The names shared with `foaic-loop1d`'s `trace_checksums` example (cic, aic,
//! vic, foaic, foaic-guarded, foaic-supervised) are the same cases: `tests/run` checks that their checksums
//! agree with it.
use foaic::guard::Guarded;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::{Aic, Cic, Foaic, FoaicOnMeasurement, Vic};
use foaic::{ConfigError, Strategy};
use foaic_loop1d::{run, Scenario, Surface, SCENARIOS};
use std::process::ExitCode;

/// Sample at which the `-retuned` cases switch gains: half-way through the 5 s run.
const RETUNE_AT: u32 = foaic_loop1d::STEPS / 2;

fn print<S: Strategy>(name: &str, scenario: &Scenario, strategy: &S) {
    let outcome = run(strategy, scenario, |s, st, sample| s.step(st, sample));
    println!(
        "RESULT {name} {} checksum={:#018x}",
        scenario.name,
        outcome.checksum.value()
    );
}

fn surfaces(scenario: &Scenario) -> (PaperSurface, PaperSurface) {
    match scenario.surface {
        Surface::Plane => (PaperSurface::Plane, PaperSurface::Sine),
        Surface::Sine { .. } => (PaperSurface::Sine, PaperSurface::Plane),
    }
}

fn main() -> ExitCode {
    match cases() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("reference_checksums: a paper configuration was rejected: {e}");
            ExitCode::FAILURE
        }
    }
}

fn cases() -> Result<(), ConfigError> {
    let guard = paper::guard();
    for scenario in &SCENARIOS {
        let (own, other) = surfaces(scenario);
        let cic = Cic::new(&paper::cic())?;
        let aic = Aic::new(&paper::aic())?;
        let vic = Vic::new(&paper::vic())?;
        let foaic = Foaic::<5>::new(&paper::foaic(own))?;
        let meas = FoaicOnMeasurement::<5>::new(&paper::foaic(own))?;
        print("cic", scenario, &cic);
        print("cic-guarded", scenario, &Guarded::new(cic, &guard)?);
        print("aic", scenario, &aic);
        print("aic-guarded", scenario, &Guarded::new(aic, &guard)?);
        print("vic", scenario, &vic);
        print("vic-guarded", scenario, &Guarded::new(vic, &guard)?);
        print("foaic", scenario, &foaic);
        print("foaic-guarded", scenario, &Guarded::new(foaic, &guard)?);
        print(
            "foaic-supervised",
            scenario,
            &Guarded::new(foaic, &foaic_loop1d::cases::supervised_guard())?,
        );
        print("foaic-meas", scenario, &meas);
        print("foaic-meas-guarded", scenario, &Guarded::new(meas, &guard)?);
        retuned(
            "foaic-retuned",
            scenario,
            &Foaic::<5>::new(&paper::foaic(other))?,
            &foaic,
        );
        retuned(
            "foaic-meas-retuned",
            scenario,
            &FoaicOnMeasurement::<5>::new(&paper::foaic(other))?,
            &meas,
        );
        let supervised = foaic_loop1d::cases::supervised_guard();
        retuned_guarded(
            "foaic-supervised-retuned",
            scenario,
            &Guarded::new(Foaic::<5>::new(&paper::foaic(other))?, &supervised)?,
            &Guarded::new(foaic, &supervised)?,
        );
        retuned_guarded(
            "foaic-meas-supervised-retuned",
            scenario,
            &Guarded::new(
                FoaicOnMeasurement::<5>::new(&paper::foaic(other))?,
                &supervised,
            )?,
            &Guarded::new(meas, &supervised)?,
        );
    }
    Ok(())
}

/// [`retuned`] behind the guard: `Guarded::retune` takes the force error from the guard's state.
fn retuned_guarded<const M: bool>(
    name: &str,
    scenario: &Scenario,
    first: &Guarded<Foaic<5, M>>,
    then: &Guarded<Foaic<5, M>>,
) {
    let mut k = 0u32;
    let outcome = run(first, scenario, |_, state, sample| {
        if k == RETUNE_AT {
            first.retune(then, state);
        }
        k += 1;
        if k <= RETUNE_AT {
            first.step(state, sample)
        } else {
            then.step(state, sample)
        }
    });
    println!(
        "RESULT {name} {} checksum={:#018x}",
        scenario.name,
        outcome.checksum.value()
    );
}

/// Runs `first` until [`RETUNE_AT`], retunes to `then` with the last force error, runs `then`.
fn retuned<const M: bool>(
    name: &str,
    scenario: &Scenario,
    first: &Foaic<5, M>,
    then: &Foaic<5, M>,
) {
    let mut k = 0u32;
    let mut last_df = 0.0f32;
    let outcome = run(first, scenario, |_, state, sample| {
        if k == RETUNE_AT {
            first.retune(then, state, last_df);
        }
        let command = if k < RETUNE_AT {
            first.step(state, sample)
        } else {
            then.step(state, sample)
        };
        last_df = sample.f_r - sample.f_e;
        k += 1;
        command
    });
    println!(
        "RESULT {name} {} checksum={:#018x}",
        scenario.name,
        outcome.checksum.value()
    );
}
