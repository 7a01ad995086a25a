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
