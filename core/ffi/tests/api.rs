//! Host tests of the C API from Rust (`cargo test -p foaic-ffi`): the exported functions give
//! the Rust core's commands bit for bit, reject bad input with the field's name, and the
//! precomputed-coefficient round trip is exact. The C, C++ and firmware tests are in
//! `tests/run`.
#![allow(unsafe_code)]
#![allow(clippy::expect_used)] // a failing test is meant to panic

use core::mem::MaybeUninit;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::Foaic;
use foaic::{Sample, Strategy};
use foaic_ffi::coefficients::FoaicFoaicCoefficients;
use foaic_ffi::config::FoaicFoaicConfig;
use foaic_ffi::controllers::*;
use foaic_ffi::objects::{FoaicFoaic, FoaicFoaicState};
use foaic_ffi::presets::{foaic_paper_foaic, FOAIC_PAPER_SINE};
use foaic_ffi::sample::{FoaicCommand, FoaicSample};
use foaic_ffi::{FoaicCode, FoaicError};

/// Zero-initialised storage, as the header asks C callers to declare it.
fn zeroed<T>() -> Box<T> {
    // SAFETY: every object type and plain struct of the C API is valid all-zero (opaque u32
    // arrays, floats, u8 flags, enums whose 0 is a variant).
    Box::new(unsafe { MaybeUninit::<T>::zeroed().assume_init() })
}

fn ok(e: FoaicError) {
    assert_eq!(e.code, FoaicCode::Ok, "field {}", e.field());
}

#[test]
fn c_step_equals_the_rust_core_bit_for_bit() {
    let mut config: Box<FoaicFoaicConfig> = zeroed();
    let mut ctl: Box<FoaicFoaic> = zeroed();
    let mut st: Box<FoaicFoaicState> = zeroed();
    // SAFETY: valid, exclusive pointers to zero-initialised storage of the right types.
    unsafe {
        ok(foaic_paper_foaic(FOAIC_PAPER_SINE, &mut *config));
        ok(foaic_foaic_new(&mut *ctl, &*config));
        ok(foaic_foaic_reset(&mut *st));
    }
    let rust = Foaic::<5>::new(&paper::foaic(PaperSurface::Sine)).expect("paper preset");
    let mut rust_state = Default::default();
    let mut cmd = FoaicCommand::default();
    for k in 0..2000u16 {
        let sample = Sample {
            f_e: f32::from(k % 97) * 0.25,
            x: 0.3 + f32::from(k % 13) * 1e-4,
            f_r: 12.0,
        };
        // SAFETY: as above.
        ok(unsafe { foaic_foaic_step(&*ctl, &mut *st, FoaicSample::from(sample), &mut cmd) });
        let expected = rust.step(&mut rust_state, sample);
        assert_eq!(cmd.x_d.to_bits(), expected.x_d.to_bits(), "sample {k}");
        assert_eq!(cmd.u.to_bits(), expected.u.to_bits(), "sample {k}");
        assert_eq!(cmd.status.saturated, expected.status.saturated);
    }
}

#[test]
fn errors_name_the_field() {
    let mut config: Box<FoaicFoaicConfig> = zeroed();
    let mut ctl: Box<FoaicFoaic> = zeroed();
    let mut st: Box<FoaicFoaicState> = zeroed();
    let mut cmd = FoaicCommand::default();
    // SAFETY: valid pointers or NULL, which the functions must reject.
    unsafe {
        let e = foaic_foaic_step(&*ctl, &mut *st, FoaicSample::default(), &mut cmd);
        assert_eq!(
            (e.code, e.field()),
            (FoaicCode::NotConstructed, "controller")
        );
        let e = foaic_foaic_new(core::ptr::null_mut(), &*config);
        assert_eq!((e.code, e.field()), (FoaicCode::NullPointer, "out"));
        ok(foaic_paper_foaic(FOAIC_PAPER_SINE, &mut *config));
        config.fopid.lambda = f32::NAN;
        let e = foaic_foaic_new(&mut *ctl, &*config);
        assert_eq!((e.code, e.field()), (FoaicCode::NonFinite, "lambda"));
        config.fopid.lambda = 0.8;
        config.estimator.k_e_bounds.lo = 2e6;
        let e = foaic_foaic_new(&mut *ctl, &*config);
        assert_eq!(
            (e.code, e.field()),
            (FoaicCode::InvertedRange, "k_e_bounds")
        );
    }
}

#[test]
fn precomputed_coefficients_round_trip_exactly() {
    let mut config: Box<FoaicFoaicConfig> = zeroed();
    let mut ctl: Box<FoaicFoaic> = zeroed();
    let mut rebuilt: Box<FoaicFoaic> = zeroed();
    let mut c1: Box<FoaicFoaicCoefficients> = zeroed();
    let mut c2: Box<FoaicFoaicCoefficients> = zeroed();
    // SAFETY: valid, exclusive pointers of the right types.
    unsafe {
        ok(foaic_paper_foaic(FOAIC_PAPER_SINE, &mut *config));
        ok(foaic_foaic_new(&mut *ctl, &*config));
        ok(foaic_foaic_coefficients(&*ctl, &mut *c1));
        ok(foaic_foaic_from_coefficients(&mut *rebuilt, &*c1));
        ok(foaic_foaic_coefficients(&*rebuilt, &mut *c2));
    }
    assert_eq!(*c1, *c2);
    let rust = Foaic::<5>::new(&paper::foaic(PaperSurface::Sine)).expect("paper preset");
    assert_eq!(*c1, FoaicFoaicCoefficients::from(&rust.coefficients()));
}

#[test]
fn guarded_step_and_missed_call_equal_the_rust_supervisor() {
    use foaic::guard::{GuardConfig, Guarded};
    use foaic_ffi::guard::FoaicGuardConfig;
    use foaic_ffi::objects::{FoaicFoaicGuarded, FoaicFoaicGuardedState};
    use foaic_ffi::presets::{foaic_paper_guard, foaic_paper_shaping};
    use foaic_ffi::status::FoaicMode;
    // The paper's supervision with shaping on, through the C struct and back: the same value.
    let mut guard: FoaicGuardConfig = foaic_paper_guard();
    guard.shaping_enabled = 1;
    guard.shaping = foaic_paper_shaping();
    let rust_guard = GuardConfig {
        shaping: Some(paper::shaping()),
        ..paper::guard()
    };
    assert_eq!(GuardConfig::try_from(&guard).expect("valid"), rust_guard);
    assert_eq!(FoaicGuardConfig::from(&rust_guard), guard);
    let mut config: Box<FoaicFoaicConfig> = zeroed();
    let mut ctl: Box<FoaicFoaicGuarded> = zeroed();
    let mut st: Box<FoaicFoaicGuardedState> = zeroed();
    // SAFETY: valid, exclusive pointers to zero-initialised storage of the right types.
    unsafe {
        ok(foaic_paper_foaic(FOAIC_PAPER_SINE, &mut *config));
        ok(foaic_foaic_guarded_new(&mut *ctl, &*config, &guard));
        ok(foaic_foaic_guarded_reset(&mut *st));
    }
    let rust = Guarded::new(
        Foaic::<5>::new(&paper::foaic(PaperSurface::Sine)).expect("paper preset"),
        &rust_guard,
    )
    .expect("paper guard");
    let mut rust_state = Default::default();
    let mut cmd = FoaicCommand::default();
    // Samples with runs of misses, one long enough (120 > retract_after = 100) to fault.
    for k in 0..3000u16 {
        let missed = (k % 50 >= 40) || (2000..2120).contains(&k);
        let expected = if missed {
            // SAFETY: as above.
            ok(unsafe { foaic_foaic_guarded_missed(&*ctl, &mut *st, &mut cmd) });
            rust.step_missed(&mut rust_state)
        } else {
            let sample = Sample {
                f_e: f32::from(k % 97) * 0.1,
                x: 0.3 + f32::from(k % 13) * 1e-4,
                f_r: 12.0,
            };
            // SAFETY: as above.
            ok(unsafe {
                foaic_foaic_guarded_step(&*ctl, &mut *st, FoaicSample::from(sample), &mut cmd)
            });
            rust.step(&mut rust_state, sample)
        };
        assert_eq!(cmd.x_d.to_bits(), expected.x_d.to_bits(), "sample {k}");
        assert_eq!(cmd.u.to_bits(), expected.u.to_bits(), "sample {k}");
        assert_eq!(
            cmd.status.safe_state,
            expected.status.safe_state(),
            "sample {k}"
        );
    }
    assert_eq!(cmd.status.mode, FoaicMode::Faulted);
}

/// FOAIC without the anti-windup: steps, starts and is finite as FOAIC, but keeps the trait's
/// default `command_limited` (do nothing), as the C interface's wrapper did before it forwarded
/// the method. The reference the C path must *differ* from, so that the test below can fail.
struct WithoutAntiWindup(Foaic<5>);

impl Strategy for WithoutAntiWindup {
    type State = <Foaic<5> as Strategy>::State;
    const FINITE_WHEN_X_D_IS: bool = <Foaic<5> as Strategy>::FINITE_WHEN_X_D_IS;
    fn step(&self, state: &mut Self::State, sample: Sample) -> foaic::Command {
        self.0.step(state, sample)
    }
    fn initial_command(&self, f_r: f32) -> foaic::Command {
        self.0.initial_command(f_r)
    }
}

#[test]
fn guarded_c_step_with_binding_shaping_keeps_the_anti_windup() {
    use foaic::guard::{GuardConfig, Guarded};
    use foaic::safety::ShapingConfig;
    use foaic_ffi::guard::FoaicGuardConfig;
    use foaic_ffi::objects::{FoaicFoaicGuarded, FoaicFoaicGuardedState};
    use foaic_ffi::presets::FOAIC_PAPER_PLANE;
    use foaic_loop1d::scenario::PLANE_CONSTANT as SCENARIO;
    // Shaping limits that bind on the approach and in contact: 0.25 m/s and 2.5 m/s² (the
    // paper's FOAIC asks for faster x_d; ROBUSTNESS.md measures these limits). The paper's
    // retraction (0.2 m/s, 2 m/s²) stays within them, as `Guarded::new` requires.
    let rust_guard = GuardConfig {
        shaping: Some(ShapingConfig {
            max_velocity: 0.25,
            max_acceleration: 2.5,
            ..paper::shaping()
        }),
        ..paper::guard()
    };
    let guard = FoaicGuardConfig::from(&rust_guard);
    let mut config: Box<FoaicFoaicConfig> = zeroed();
    let mut ctl: Box<FoaicFoaicGuarded> = zeroed();
    let mut st: Box<FoaicFoaicGuardedState> = zeroed();
    // SAFETY: valid, exclusive pointers to zero-initialised storage of the right types.
    unsafe {
        ok(foaic_paper_foaic(FOAIC_PAPER_PLANE, &mut *config));
        ok(foaic_foaic_guarded_new(&mut *ctl, &*config, &guard));
        ok(foaic_foaic_guarded_reset(&mut *st));
    }
    let foaic = Foaic::<5>::new(&paper::foaic(PaperSurface::Plane)).expect("paper preset");
    let rust = Guarded::new(foaic, &rust_guard).expect("valid guard");
    let without = Guarded::new(WithoutAntiWindup(foaic), &rust_guard).expect("valid guard");
    let (mut rust_state, mut without_state) = (Default::default(), Default::default());
    // The 1-D loop with an ideal position loop: x = the last x_d, f_e = k_e·max(x − x_e, 0).
    let mut cmd = FoaicCommand::default();
    // SAFETY: as above.
    ok(unsafe { foaic_foaic_guarded_initial_command(&*ctl, SCENARIO.f_r, &mut cmd) });
    let (mut x, mut x_without) = (cmd.x_d, cmd.x_d);
    let mut differs = 0u32;
    // 5 s at the paper's 0.2 ms: the approach, the contact transient and the settling.
    for k in 0..25_000u32 {
        let sample = Sample {
            f_e: SCENARIO.force(k, x),
            x,
            f_r: SCENARIO.f_r,
        };
        // SAFETY: as above.
        ok(unsafe {
            foaic_foaic_guarded_step(&*ctl, &mut *st, FoaicSample::from(sample), &mut cmd)
        });
        let expected = rust.step(&mut rust_state, sample);
        let bits = |c: &FoaicCommand| [c.x_d, c.x_r, c.k_e_hat, c.x_e_hat, c.u].map(f32::to_bits);
        let expected = FoaicCommand::from(expected);
        assert_eq!(bits(&cmd), bits(&expected), "sample {k}");
        assert_eq!(cmd.status, expected.status, "sample {k}");
        x = cmd.x_d;
        let w = without.step(
            &mut without_state,
            Sample {
                f_e: SCENARIO.force(k, x_without),
                x: x_without,
                f_r: SCENARIO.f_r,
            },
        );
        differs += u32::from(w.x_d.to_bits() != cmd.x_d.to_bits());
        x_without = w.x_d;
    }
    // The limits did bind and the anti-windup acted: without it the loop runs differently
    // (a C wrapper that dropped `command_limited` would give the `without` trace).
    assert!(
        differs > 1000,
        "only {differs} of 25000 samples differ from the run without anti-windup"
    );
}

#[test]
fn guarded_c_initial_state_equals_the_rust_one_and_the_reset_start() {
    use foaic::guard::{GuardConfig, Guarded};
    use foaic_ffi::guard::FoaicGuardConfig;
    use foaic_ffi::objects::{FoaicFoaicGuarded, FoaicFoaicGuardedState};
    use foaic_ffi::presets::FOAIC_PAPER_PLANE;
    use foaic_loop1d::scenario::PLANE_CONSTANT as SCENARIO;
    // The paper's supervision with shaping on: the start does the follower and the ramp.
    let rust_guard = GuardConfig {
        shaping: Some(paper::shaping()),
        ..paper::guard()
    };
    let guard = FoaicGuardConfig::from(&rust_guard);
    let mut config: Box<FoaicFoaicConfig> = zeroed();
    let mut ctl: Box<FoaicFoaicGuarded> = zeroed();
    let (mut started, mut reset): (Box<FoaicFoaicGuardedState>, Box<FoaicFoaicGuardedState>) =
        (zeroed(), zeroed());
    // SAFETY: valid, exclusive pointers to zero-initialised storage of the right types.
    unsafe {
        ok(foaic_paper_foaic(FOAIC_PAPER_PLANE, &mut *config));
        ok(foaic_foaic_guarded_new(&mut *ctl, &*config, &guard));
        ok(foaic_foaic_guarded_initial_state(
            &*ctl,
            SCENARIO.f_r,
            &mut *started,
        ));
        ok(foaic_foaic_guarded_reset(&mut *reset));
    }
    let foaic = Foaic::<5>::new(&paper::foaic(PaperSurface::Plane)).expect("paper preset");
    let rust = Guarded::new(foaic, &rust_guard).expect("valid guard");
    let mut rust_state = rust.initial_state(SCENARIO.f_r);
    let bits = |c: &FoaicCommand| [c.x_d, c.x_r, c.k_e_hat, c.x_e_hat, c.u].map(f32::to_bits);
    let (mut cmd, mut from_reset) = (FoaicCommand::default(), FoaicCommand::default());
    // SAFETY: as above.
    ok(unsafe { foaic_foaic_guarded_initial_command(&*ctl, SCENARIO.f_r, &mut cmd) });
    let mut x = cmd.x_d;
    // The approach and the contact transient (1 s at 0.2 ms).
    for k in 0..5_000u32 {
        let sample = Sample {
            f_e: SCENARIO.force(k, x),
            x,
            f_r: SCENARIO.f_r,
        };
        // SAFETY: as above.
        unsafe {
            ok(foaic_foaic_guarded_step(
                &*ctl,
                &mut *started,
                FoaicSample::from(sample),
                &mut cmd,
            ));
            ok(foaic_foaic_guarded_step(
                &*ctl,
                &mut *reset,
                FoaicSample::from(sample),
                &mut from_reset,
            ));
        }
        let expected = FoaicCommand::from(rust.step(&mut rust_state, sample));
        assert_eq!(bits(&cmd), bits(&expected), "sample {k}");
        assert_eq!(cmd.status, expected.status, "sample {k}");
        assert_eq!(bits(&from_reset), bits(&cmd), "sample {k}");
        assert_eq!(from_reset.status, cmd.status, "sample {k}");
        x = cmd.x_d;
    }
}
