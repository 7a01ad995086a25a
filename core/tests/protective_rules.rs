//! Rules of the guard's supervision stated exactly, where the transition tests of
//! `supervision.rs` only bound them: where the release comes to rest, the configuration
//! boundaries the docs state as inclusive. Written to kill the mutants that cargo-mutants found
//! surviving the other tests (ROBUSTNESS.md, "Mutation testing"); each asserts a documented
//! behaviour.

#![allow(clippy::unwrap_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic::guard::{GuardConfig, Guarded, GuardedState};
use foaic::paper;
use foaic::safety::{Mode, TareConfig, TareState, TareStep};
use foaic::{Command, Sample, Status, Strategy};

const T: f32 = paper::SAMPLE_PERIOD;

/// A probe strategy: a constant command at 0.3 m, contact when the force is positive.
#[derive(Debug, Clone, Copy)]
struct Still;

impl Strategy for Still {
    type State = ();
    fn step(&self, _: &mut (), s: Sample) -> Command {
        Command {
            x_d: 0.3,
            status: Status {
                in_contact: s.f_e > 0.0,
                ..Status::default()
            },
            ..Command::default()
        }
    }
    fn initial_command(&self, _f_r: f32) -> Command {
        Command {
            x_d: 0.3,
            ..Command::default()
        }
    }
}

fn sample(f_e: f32) -> Sample {
    Sample {
        f_e,
        x: 0.3,
        f_r: 12.0,
    }
}

fn guard(cfg: &GuardConfig) -> Guarded<Still> {
    Guarded::new(Still, cfg).unwrap()
}

#[test]
fn the_release_comes_to_rest_the_clearance_beyond_its_stopping_point() {
    // retraction.rs: once the release is confirmed, the command moves `clearance` beyond the
    // point where the follower would stop braking at the retraction's acceleration, and holds
    // there (unless the maximum distance is nearer).
    let cfg = paper::guard();
    let r = cfg.retraction;
    let g = guard(&cfg);
    let mut st = GuardedState::default();
    g.step(&mut st, sample(11.0));
    // A build-up to 416 N: an overload on the first sample above the 148 N threshold.
    let mut f = 11.0;
    while !st.in_safe_state() {
        f += 9.0;
        g.step(&mut st, sample(f));
    }
    assert_eq!(st.mode(), Mode::Overload);
    let samples = (r.release_time / T).round() as usize; // 100 below 1 N confirm the release
    let mut xs = vec![0.3f32];
    while st.mode() != Mode::ReleasedHolding {
        xs.push(g.step(&mut st, sample(0.0)).x_d);
        assert!(xs.len() < 100_000, "never released");
    }
    // The release is confirmed on the `samples`-th reading below 1 N, from the follower's
    // position and velocity after the reading before it.
    let (x, x_prev) = (f64::from(xs[samples - 1]), f64::from(xs[samples - 2]));
    let v = (x - x_prev) / f64::from(T);
    let stop = x + v * v.abs() / (2.0 * f64::from(r.acceleration));
    let want = stop - f64::from(r.clearance);
    let held = f64::from(*xs.last().unwrap());
    // 20 ms at 2 m/s² from rest: 0.4 mm retracted, at 0.04 m/s, stopping 0.4 mm further.
    assert!((v + 0.04).abs() < 1e-3, "v at the release {v}");
    // Tolerance: v from two f32 positions (an ulp of 0.3 m over T is 1.5e-4 m/s) moves the
    // stopping point by v·δv/a ≈ 3e-6 m; the follower lands on its goal exactly.
    assert!(
        (held - want).abs() < 2e-5,
        "held at {held}, expected the stopping point {stop} minus the clearance: {want}"
    );
    // The mode changes once the follower is at rest on its goal: the first released-holding
    // command is the previous one again (the sample that landed on the goal still moved).
    assert_eq!(
        xs[xs.len() - 1],
        xs[xs.len() - 2],
        "released before coming to rest"
    );
    // Far from the maximum distance's goal (0.3 − 50 mm): the clearance rule decided.
    assert!(held > 0.3 - f64::from(r.max_distance) + 0.04, "{held}");
}

#[test]
fn a_tare_of_two_samples_is_valid() {
    // TareConfig: "Readings averaged, ≥ 2": 2 is the smallest valid count, 1 is not.
    let two = TareConfig {
        samples: 2,
        max_std: 0.5,
    };
    assert_eq!(two.validate(), Ok(()));
    let one = TareConfig { samples: 1, ..two };
    assert!(one.validate().is_err());
    let cfg = GuardConfig {
        tare: Some(two),
        ..paper::guard()
    };
    let g = guard(&cfg);
    let mut st = GuardedState::default();
    g.step(&mut st, sample(0.4));
    g.step(&mut st, sample(0.6));
    assert!((st.bias() - 0.5).abs() < 1e-6, "bias {}", st.bias());
}

#[test]
fn the_tare_refuses_a_sample_standard_deviation_just_above_max_std() {
    // tare.rs: refused when the *sample* standard deviation (divisor n − 1) exceeds max_std.
    // 500 readings alternating 10 ± 0.5 N: the population deviation is exactly 0.5 N, the
    // sample one 0.5 · √(500/499) = 0.5005 N > 0.5 N: refused. At ±0.499 N (sample deviation
    // 0.4995 N) accepted, with the mean as the bias. The mean of 10 N makes any error in the
    // squared-deviation update show (it would add terms in the mean).
    let c = TareConfig {
        samples: 500,
        max_std: 0.5,
    };
    let run = |s: f32| {
        let mut t = TareState::default();
        let mut last = TareStep::Collecting;
        for k in 0..500 {
            let f = if k % 2 == 0 { 10.0 + s } else { 10.0 - s };
            last = t.add(&c, f);
            if k < 499 {
                assert_eq!(last, TareStep::Collecting, "reading {k}");
            }
        }
        last
    };
    assert_eq!(run(0.5), TareStep::Refused);
    match run(0.499) {
        TareStep::Bias(b) => assert!((b - 10.0).abs() < 1e-5, "bias {b}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_force_ramp_limits_a_falling_set_point_too() {
    // shaping.rs: f_r moves toward the set-point by at most force_rate · T per sample, down as
    // well as up (force-step's 100 → 80 N).
    let cfg = GuardConfig {
        shaping: Some(paper::shaping()),
        ..paper::guard()
    };
    let g = guard(&cfg);
    let step = paper::shaping().force_rate * T; // 0.02 N
    let mut st = GuardedState::default();
    let with = |f_r: f32| Sample {
        f_e: 11.0,
        x: 0.3,
        f_r,
    };
    g.step(&mut st, with(100.0));
    let mut last = g.last_force_error(&st) + 11.0;
    assert_eq!(last, 100.0);
    let mut reached = None;
    for k in 1..=1_500 {
        g.step(&mut st, with(80.0));
        let f_r = g.last_force_error(&st) + 11.0;
        if last > 80.0 + step {
            // One full step down (to the f32 rounding of a 0.02 N step near 100 N: 4e-6 N,
            // and of the force error the step is read back from).
            assert!(
                (last - f_r - step).abs() <= 2e-5,
                "sample {k}: {last} -> {f_r}"
            );
        } else {
            assert!(f_r >= 80.0 && f_r <= last, "sample {k}: {last} -> {f_r}");
        }
        if f_r == 80.0 && reached.is_none() {
            reached = Some(k);
        }
        last = f_r;
    }
    // 20 N at 100 N/s: 1 s, 1000 samples (± the rounding of the steps' sum).
    let reached = reached.unwrap();
    assert!(
        (999..=1001).contains(&reached),
        "reached 80 N on sample {reached}"
    );
}

#[test]
fn the_last_force_error_is_of_the_tared_reading() {
    // Guarded::last_force_error: f_r (after the ramp) − f_e (after the tare and the low-pass),
    // what a bumpless retune needs. A two-sample tare at 0.5 N, then a reading of 10.5 N: the
    // strategy saw 10 N, the error is 12 − 10 = 2 N.
    let cfg = GuardConfig {
        tare: Some(TareConfig {
            samples: 2,
            max_std: 0.5,
        }),
        ..paper::guard()
    };
    let g = guard(&cfg);
    let mut st = GuardedState::default();
    assert_eq!(
        g.last_force_error(&st),
        0.0,
        "0 before the first accepted sample"
    );
    g.step(&mut st, sample(0.5));
    g.step(&mut st, sample(0.5));
    assert_eq!(st.bias(), 0.5);
    g.step(&mut st, sample(10.5));
    assert_eq!(g.last_force_error(&st), 2.0);
}

/// A probe whose initial command depends on the desired force: x_d = 0.2 m + f_r · 0.1 mm/N.
#[derive(Debug, Clone, Copy)]
struct Initial;

impl Strategy for Initial {
    type State = ();
    fn step(&self, _: &mut (), s: Sample) -> Command {
        self.initial_command(s.f_r)
    }
    fn initial_command(&self, f_r: f32) -> Command {
        Command {
            x_d: 0.2 + f_r * 1e-4,
            ..Command::default()
        }
    }
}

#[test]
fn a_first_sample_with_an_inadmissible_reference_starts_from_the_lowest_admissible_one() {
    // The guard's first command is the strategy's initial command for the first f_r if it is
    // admissible, else for the lowest admissible f_r (force_ref_bounds.0 = 0 N): a rejected
    // reference must not shape the command.
    let cfg = paper::guard();
    let g = Guarded::new(Initial, &cfg).unwrap();
    for bad in [600.0f32, -5.0, f32::NAN, f32::INFINITY] {
        let mut st = GuardedState::default();
        let c = g.step(
            &mut st,
            Sample {
                f_e: 0.0,
                x: 0.2,
                f_r: bad,
            },
        );
        assert!(c.status.rejected.is_some(), "f_r = {bad}");
        assert_eq!(c.x_d, 0.2, "f_r = {bad}: the initial command of 0 N");
    }
    // An admissible first reference is the one the initial command is built for.
    let mut st = GuardedState::default();
    let c = g.step(
        &mut st,
        Sample {
            f_e: 0.0,
            x: 0.2,
            f_r: 500.0,
        },
    );
    assert_eq!(c.status.rejected, None);
    assert!((c.x_d - 0.25).abs() < 1e-6, "{}", c.x_d);
}

/// A probe whose command moves toward the surface at 0.5 m/s: x_d = 0.2 m + 0.5 m/s · n T.
#[derive(Debug, Clone, Copy)]
struct Advancing;

impl Strategy for Advancing {
    type State = u32;
    fn step(&self, n: &mut u32, s: Sample) -> Command {
        *n += 1;
        Command {
            x_d: 0.2 + 0.5 * T * *n as f32,
            status: Status {
                in_contact: s.f_e > 0.0,
                ..Status::default()
            },
            ..Command::default()
        }
    }
    fn initial_command(&self, _f_r: f32) -> Command {
        Command {
            x_d: 0.2,
            ..Command::default()
        }
    }
}

#[test]
fn an_unshaped_retraction_starts_from_the_command_velocity_clamped_to_the_retraction_speed() {
    // safety/mod.rs: protective modes start from the last command's position and velocity,
    // the velocity clamped to the retraction speed when the commands were not shaped. The
    // command advances at 0.5 m/s when the overload comes: the first protective sample moves
    // at 0.2 m/s (clamped) minus one acceleration step, a_max T = 0.4 mm/s, still inward.
    let cfg = paper::guard();
    let g = Guarded::new(Advancing, &cfg).unwrap();
    let mut st = GuardedState::default();
    let mut f = 11.0;
    let mut last = g.step(&mut st, sample(f)).x_d;
    let first = loop {
        f += 9.0;
        let c = g.step(&mut st, sample(f));
        if c.status.safe_state() {
            break c.x_d;
        }
        last = c.x_d;
    };
    assert_eq!(st.mode(), Mode::Overload);
    let v = (f64::from(first) - f64::from(last)) / f64::from(T);
    let dv = f64::from(cfg.retraction.acceleration * T);
    let want = f64::from(cfg.retraction.speed) - dv;
    // An f32 ulp of 0.2 m over T is 7.5e-5 m/s.
    assert!(
        (v - want).abs() < 2e-4,
        "first protective velocity {v} m/s, want {want}"
    );
}

#[test]
fn a_jump_is_confirmed_only_by_a_reading_within_max_force_step_of_it() {
    // guard.rs, jump confirmation: a reading that jumps by more than max_force_step (10 N) is
    // held back; the next one confirms the new level only if it lies within max_force_step of
    // the held reading, else it is held back in turn.
    use foaic::Rejection;
    let g = guard(&paper::guard());
    let mut st = GuardedState::default();
    assert_eq!(g.step(&mut st, sample(11.0)).status.rejected, None);
    let jump = Some(Rejection::ForceJump);
    assert_eq!(g.step(&mut st, sample(100.0)).status.rejected, jump);
    // 40 N from the held 100 N (and 49 N from the last accepted 11 N): not a confirmation.
    assert_eq!(g.step(&mut st, sample(60.0)).status.rejected, jump);
    // 2 N from the held 60 N: the new level is real.
    let c = g.step(&mut st, sample(62.0));
    assert_eq!(c.status.rejected, None);
    assert_eq!(g.last_force_error(&st), 12.0 - 62.0);
}

#[test]
fn an_inward_retraction_start_brakes_through_zero_and_runs_to_the_maximum_distance() {
    // The unshaped command advances at 0.5 m/s when a force that never falls below the release
    // threshold arrives: the retraction first brakes the inward 0.2 m/s (its velocity passes
    // through 0), then retracts to max_distance behind the point where it started, and only
    // there faults (RetractionExhausted): a retraction ends at its goal, at rest, not where
    // its velocity crosses zero.
    let cfg = paper::guard();
    let g = Guarded::new(Advancing, &cfg).unwrap();
    let mut st = GuardedState::default();
    let mut f = 11.0;
    g.step(&mut st, sample(f));
    let mut xs = Vec::new();
    while !st.in_safe_state() {
        f += 9.0;
        xs.push(g.step(&mut st, sample(f)).x_d);
    }
    let start = xs[xs.len() - 2];
    let mut samples = 0;
    while st.mode() != Mode::Faulted {
        xs.push(g.step(&mut st, sample(200.0)).x_d);
        samples += 1;
        assert!(samples < 100_000, "never exhausted");
    }
    let end = *xs.last().unwrap();
    // The goal is max_distance behind the follower's position when the overload started.
    assert!(
        (f64::from(start) - f64::from(end) - f64::from(cfg.retraction.max_distance)).abs() < 1e-4,
        "retracted {} m",
        start - end
    );
    assert_eq!(st.fault(), Some(foaic::safety::Fault::RetractionExhausted));
    // At rest on the goal when it faults: the faulted command repeats the one before.
    assert_eq!(
        xs[xs.len() - 1],
        xs[xs.len() - 2],
        "faulted before coming to rest"
    );
}

/// Steps `g` from `from` to `to` N in increments of at most 9 N (below max_force_step), the
/// last reading exactly `to`; returns the mode after each reading.
fn ramp_to(
    g: &Guarded<Still>,
    st: &mut GuardedState<()>,
    from: f32,
    to: f32,
    f_r: f32,
) -> Vec<Mode> {
    let mut modes = Vec::new();
    let mut f = from;
    loop {
        f = (f + 9.0).min(to);
        g.step(
            st,
            Sample {
                f_e: f,
                x: 0.3,
                f_r,
            },
        );
        modes.push(st.mode());
        if f == to {
            return modes;
        }
    }
}

#[test]
fn a_reading_at_the_overload_threshold_is_not_an_overload_one_above_it_is() {
    // overload.rs: an overload is a plausible reading that *exceeds* the threshold
    // min(400 N, 4 f_r + 100 N): 148 N at f_r = 12 N, exact in f32.
    let g = guard(&paper::guard());
    let mut st = GuardedState::default();
    g.step(&mut st, sample(11.0));
    let modes = ramp_to(&g, &mut st, 11.0, 148.0, 12.0);
    assert!(modes.iter().all(|m| !m.is_protective()), "{modes:?}");
    g.step(&mut st, sample(148.5));
    assert_eq!(st.mode(), Mode::Overload);
}

#[test]
fn a_raw_reading_above_force_limit_is_an_overload_even_when_the_tared_one_is_not() {
    // guard.rs: a confirmed reading above force_limit is an overload, whatever the tare
    // removes. With force_limit 500 N, an absolute threshold of 400 N and a 150 N bias, the
    // raw 500 N (tared 350 N) is below both; the raw 501 N (tared 351 N) exceeds force_limit.
    let cfg = GuardConfig {
        force_limit: 500.0,
        overload: foaic::safety::OverloadConfig {
            absolute: 400.0,
            relative: 4.0,
            margin: 100.0,
        },
        tare: Some(TareConfig {
            samples: 2,
            max_std: 0.5,
        }),
        ..paper::guard()
    };
    let g = guard(&cfg);
    let mut st = GuardedState::default();
    let f_r = 100.0;
    for _ in 0..2 {
        g.step(
            &mut st,
            Sample {
                f_e: 150.0,
                x: 0.3,
                f_r,
            },
        );
    }
    assert_eq!(st.bias(), 150.0);
    let modes = ramp_to(&g, &mut st, 150.0, 500.0, f_r);
    assert!(modes.iter().all(|m| !m.is_protective()), "{modes:?}");
    g.step(
        &mut st,
        Sample {
            f_e: 501.0,
            x: 0.3,
            f_r,
        },
    );
    assert_eq!(st.mode(), Mode::Overload);
}

/// A probe whose impedance input echoes the force: u = f_e.
#[derive(Debug, Clone, Copy)]
struct EchoU;

impl Strategy for EchoU {
    type State = ();
    fn step(&self, _: &mut (), s: Sample) -> Command {
        Command {
            x_d: 0.3,
            u: s.f_e,
            status: Status {
                in_contact: s.f_e > 0.0,
                ..Status::default()
            },
            ..Command::default()
        }
    }
    fn initial_command(&self, _f_r: f32) -> Command {
        Command {
            x_d: 0.3,
            ..Command::default()
        }
    }
}

#[test]
fn protective_commands_have_no_impedance_input() {
    // safety/mod.rs: protective modes ignore the strategy: u = 0, whatever the last command's.
    let g = Guarded::new(EchoU, &paper::guard()).unwrap();
    let mut st = GuardedState::default();
    let mut f = 11.0;
    assert_eq!(g.step(&mut st, sample(f)).u, 11.0);
    loop {
        f += 9.0;
        let c = g.step(&mut st, sample(f));
        if c.status.safe_state() {
            assert_eq!(c.u, 0.0, "the overload sample");
            break;
        }
        assert_eq!(c.u, f);
    }
    for _ in 0..100 {
        assert_eq!(g.step(&mut st, sample(f)).u, 0.0);
    }
}

#[test]
fn the_release_is_judged_on_the_tared_reading() {
    // guard.rs: in Overload and Retracting the release rule sees `f_e − bias`, as every other
    // rule does. A 0.8 N bias; after an overload, raw readings of 1.5 N (tared 0.7 N, below
    // the 1 N release force) release, raw readings of 2.0 N (tared 1.2 N) do not: that
    // retraction runs to its maximum distance (50 mm, within the 1 s held) and faults.
    let cfg = GuardConfig {
        tare: Some(TareConfig {
            samples: 2,
            max_std: 0.5,
        }),
        ..paper::guard()
    };
    let release_force = cfg.retraction.release_force;
    let g = guard(&cfg);
    let overloaded = |raw_after: f32| {
        let mut st = GuardedState::default();
        g.step(&mut st, sample(0.8));
        g.step(&mut st, sample(0.8));
        assert!((st.bias() - 0.8).abs() < 1e-6, "bias {}", st.bias());
        let mut f = 0.8;
        while !st.in_safe_state() {
            f += 9.0;
            g.step(&mut st, sample(f));
            assert!(f < 1000.0, "no overload");
        }
        assert_eq!(st.mode(), Mode::Overload);
        // Down to the raw level in steps below the jump limit, then held there for 1 s.
        while f > raw_after {
            f = (f - 9.0).max(raw_after);
            g.step(&mut st, sample(f));
        }
        for _ in 0..(1.0 / T) as usize {
            g.step(&mut st, sample(raw_after));
        }
        st.mode()
    };
    assert!(1.5 - 0.8 < release_force && 2.0 - 0.8 >= release_force);
    assert_eq!(overloaded(1.5), Mode::ReleasedHolding);
    assert_eq!(overloaded(2.0), Mode::Faulted);
}

#[test]
fn a_jump_across_zero_is_held_back_like_any_other() {
    // guard.rs: the jump test is on the change |f_e − f_prev| > max_force_step (10 N), whatever
    // the signs: 6 N → −5 N is an 11 N jump, held back (its sum, 1 N, is no measure of it); the
    // common-case fast path must not accept it.
    use foaic::Rejection;
    let g = guard(&paper::guard());
    let mut st = GuardedState::default();
    assert_eq!(g.step(&mut st, sample(6.0)).status.rejected, None);
    assert_eq!(
        g.step(&mut st, sample(-5.0)).status.rejected,
        Some(Rejection::ForceJump)
    );
    // 6 N → −4 N is a change of exactly 10 N: accepted.
    let mut st = GuardedState::default();
    g.step(&mut st, sample(6.0));
    assert_eq!(g.step(&mut st, sample(-4.0)).status.rejected, None);
}

/// A probe that always asks for 0.31 m (10 mm from its start) and, when `CONDITIONS`, takes
/// the whole cut into its state as the built-in strategies do (`command_limited` returns it).
#[derive(Debug, Clone, Copy)]
struct FarRequest<const CONDITIONS: bool>;

impl<const CONDITIONS: bool> Strategy for FarRequest<CONDITIONS> {
    type State = ();
    fn step(&self, _: &mut (), _: Sample) -> Command {
        Command {
            x_d: 0.31,
            ..Command::default()
        }
    }
    fn initial_command(&self, _f_r: f32) -> Command {
        Command {
            x_d: 0.3,
            ..Command::default()
        }
    }
    fn command_limited(&self, _: &mut (), applied: &foaic::strategy::Applied) -> f32 {
        if CONDITIONS {
            applied.cut()
        } else {
            0.0
        }
    }
}

#[test]
fn a_conditioned_limited_command_is_the_one_a_rejected_sample_holds() {
    // conditioning.rs, C5: when the strategy takes the cut into its state, the guard takes the
    // applied x_d as the strategy's command, so a rejected sample right after holds that
    // position; without conditioning it keeps following the request (10 mm away).
    let cfg = GuardConfig {
        shaping: Some(foaic::safety::ShapingConfig {
            max_velocity: 0.25,
            max_acceleration: 2.5,
            force_rate: 100.0,
        }),
        ..paper::guard()
    };
    let hold_after_limited = |conditions: bool| {
        let (applied, held) = if conditions {
            let g = Guarded::new(FarRequest::<true>, &cfg).unwrap();
            let mut st = GuardedState::default();
            let a = g.step(&mut st, sample(1.0)).x_d;
            (a, g.step(&mut st, sample(f32::NAN)))
        } else {
            let g = Guarded::new(FarRequest::<false>, &cfg).unwrap();
            let mut st = GuardedState::default();
            let a = g.step(&mut st, sample(1.0)).x_d;
            (a, g.step(&mut st, sample(f32::NAN)))
        };
        assert_eq!(held.status.rejected, Some(foaic::Rejection::ForceNotFinite));
        assert!(applied > 0.3 && applied < 0.3001, "limited: {applied}");
        (applied, held.x_d)
    };
    let (applied, held) = hold_after_limited(true);
    assert_eq!(
        held, applied,
        "conditioned: the hold stays on the applied x_d"
    );
    let (applied, held) = hold_after_limited(false);
    assert!(
        held > applied,
        "unconditioned: still moving toward the request"
    );
}
