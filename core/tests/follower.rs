//! The bounded-velocity, bounded-acceleration follower (`foaic::safety::motion`) on its own:
//! the time-optimal approach to a still target without overshoot, the landing on a moving
//! one, the way back inside tighter limits, the unshaped tracking and the stopping point (the
//! square root from below is tested in `supervision.rs`). Written to kill the mutants that cargo-mutants found surviving the
//! closed-loop tests (ROBUSTNESS.md, "Mutation testing"): each test asserts what the module's
//! docs promise, sample by sample.

#![allow(clippy::unwrap_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic::safety::motion::{Follower, FollowerState};

const T: f32 = 2e-4;

fn follower(v: f32, a: f32) -> Follower {
    Follower::new(v, a, T, "v", "a").unwrap()
}

/// Relative slack for the f32 rounding of positions and velocities (a few ulps of the
/// quantities compared, far below any limit violation a wrong rule would make).
const ROUND: f32 = 1e-5;

#[test]
fn the_accessors_are_the_limits() {
    let f = follower(0.2, 2.0);
    assert_eq!(f.max_velocity(), 0.2);
    // a_max T = 2 m/s² · 0.2 ms.
    assert!(
        (f.max_velocity_step() - 4e-4).abs() < 1e-9,
        "{}",
        f.max_velocity_step()
    );
    assert_eq!(
        FollowerState::at_rest(0.25),
        FollowerState {
            x: 0.25,
            v: 0.0,
            target: 0.25
        }
    );
}

/// Steps toward a still target at `goal` from rest at `start`; returns (x, v) per sample.
fn approach(f: &Follower, start: f32, goal: f32, n: usize) -> Vec<(f32, f32)> {
    let mut st = FollowerState::at_rest(start);
    st.target = goal;
    (0..n)
        .map(|_| {
            let x = f.step(&mut st, goal);
            (x, st.v)
        })
        .collect()
}

/// Velocity and acceleration within the limits on every sample, and `x` never beyond `goal`.
fn check_limits(f: &Follower, start: f32, goal: f32, path: &[(f32, f32)]) {
    let (v_max, dv) = (f.max_velocity(), f.max_velocity_step());
    let dir = (goal - start).signum();
    let mut prev = (start, 0.0f32);
    for (k, &(x, v)) in path.iter().enumerate() {
        assert!(v.abs() <= v_max * (1.0 + ROUND), "sample {k}: v = {v}");
        assert!(
            (v - prev.1).abs() <= dv * (1.0 + 1e-3),
            "sample {k}: Δv = {}",
            v - prev.1
        );
        // The reported velocity is the position's change over T.
        assert!(((x - prev.0) / T - v).abs() <= 1e-3 * v_max, "sample {k}");
        assert!((goal - x) * dir >= -1e-7, "sample {k}: overshoot to {x}");
        prev = (x, v);
    }
}

/// Samples to the first arrival at `goal`.
fn arrival(path: &[(f32, f32)], goal: f32) -> usize {
    path.iter().position(|&(x, _)| x == goal).unwrap() + 1
}

#[test]
fn a_still_target_is_reached_in_the_time_optimal_time_without_overshoot() {
    // 0.2 m/s, 2 m/s²: 0.1 s to the speed (10 mm), then cruise, then 0.1 s of braking.
    for (start, goal) in [(0.3f32, 0.25f32), (0.25, 0.3), (0.3, 0.295), (0.3, 0.3002)] {
        let f = follower(0.2, 2.0);
        let path = approach(&f, start, goal, 5_000);
        check_limits(&f, start, goal, &path);
        let d = f64::from((goal - start).abs());
        let (v, a) = (0.2f64, 2.0f64);
        // Time-optimal: bang-bang, with or without a cruise at v_max.
        let t_opt = if d >= v * v / a {
            d / v + v / a
        } else {
            2.0 * (d / a).sqrt()
        };
        let optimal = (t_opt / f64::from(T)).ceil() as usize;
        let n = arrival(&path, goal);
        // The discrete profile (the velocity changes at the samples, the position moves by
        // v T) may lead the continuous one by a sample in each phase and by the landing sample
        // (measured: 3 samples on the 5 mm move); no faster, since every sample is within the
        // limits (checked above).
        assert!(
            n + 3 >= optimal && n <= optimal + 2,
            "{start} -> {goal}: arrived after {n} samples, optimal {optimal}"
        );
        // At rest there, and it stays.
        let (x, v_end) = *path.last().unwrap();
        assert_eq!((x, v_end), (goal, 0.0), "{start} -> {goal}");
    }
}

#[test]
fn the_approach_accelerates_at_the_limit_then_cruises_at_the_speed_limit() {
    let f = follower(0.2, 2.0);
    let path = approach(&f, 0.3, 0.25, 5_000);
    // The first samples gain exactly a_max T each, toward the goal (−x).
    for (k, &(_, v)) in path.iter().take(100).enumerate() {
        let want = -(k as f32 + 1.0) * f.max_velocity_step();
        assert!((v - want).abs() <= 1e-6, "sample {k}: v = {v}, want {want}");
    }
    // Half-way (25 mm: 10 mm accelerating, 15 mm of the 30 mm cruise) at the speed limit.
    let mid = path.iter().position(|&(x, _)| x <= 0.275).unwrap();
    assert!((path[mid].1 + 0.2).abs() <= 1e-6, "{}", path[mid].1);
}

#[test]
fn a_target_moving_within_the_limits_is_followed_exactly() {
    // A ramp at 0.1 m/s (half the speed limit): after the start-up (from rest it falls 2.5 mm
    // behind while reaching 0.1 m/s in 50 ms, then catches up) it lands on the target every
    // sample.
    let f = follower(0.2, 2.0);
    let mut st = FollowerState::at_rest(0.3);
    for k in 0..2_000 {
        let target = 0.3 - 0.1 * (k as f32 + 1.0) * T;
        let x = f.step(&mut st, target);
        if k >= 1_500 {
            assert_eq!(x, target, "sample {k}");
            assert!((st.v + 0.1).abs() < 1e-3, "sample {k}: v = {}", st.v);
        }
    }
}

#[test]
fn a_target_faster_than_the_limit_is_followed_at_the_limit() {
    // A ramp at 1 m/s against a 0.2 m/s limit: the follower falls behind at exactly 0.2 m/s.
    let f = follower(0.2, 2.0);
    let mut st = FollowerState::at_rest(0.3);
    let mut prev = 0.3f32;
    for k in 0..3_000 {
        let target = 0.3 - (k as f32 + 1.0) * T;
        let x = f.step(&mut st, target);
        assert!(x >= target, "sample {k}: passed the target");
        if k >= 600 {
            assert!(((prev - x) / T - 0.2).abs() < 1e-3, "sample {k}");
        }
        prev = x;
    }
}

#[test]
fn a_velocity_above_tighter_limits_is_brought_back_at_the_acceleration_limit() {
    // After a switch from the shaping's limits (1 m/s) to the retraction's (0.2 m/s, 2 m/s²),
    // the follower starts at −1 m/s: each sample removes a_max T until the speed limit.
    let f = follower(0.2, 2.0);
    let mut st = FollowerState {
        x: 0.3,
        v: -1.0,
        target: 0.25,
    };
    let mut v_prev = -1.0f32;
    for k in 0..1_000 {
        f.step(&mut st, 0.25);
        if v_prev < -0.2 - 1e-6 {
            assert!(
                (st.v - (v_prev + f.max_velocity_step())).abs() <= 1e-6,
                "sample {k}: v {v_prev} -> {}",
                st.v
            );
        } else {
            assert!(st.v.abs() <= 0.2 * (1.0 + ROUND), "sample {k}: {}", st.v);
        }
        v_prev = st.v;
    }
    // The same from +1 m/s toward a goal ahead.
    let mut st = FollowerState {
        x: 0.3,
        v: 1.0,
        target: 0.35,
    };
    f.step(&mut st, 0.35);
    assert!(
        (st.v - (1.0 - f.max_velocity_step())).abs() <= 1e-6,
        "{}",
        st.v
    );
}

#[test]
fn the_stopping_point_is_where_braking_at_the_limit_ends() {
    let f = follower(0.2, 2.0);
    // v²/(2a) = 0.04 / 4 = 10 mm, on the side the velocity points to.
    for (v, want) in [(-0.2f32, 0.29f32), (0.2, 0.31), (0.0, 0.3)] {
        let st = FollowerState {
            x: 0.3,
            v,
            target: 0.3,
        };
        assert!((f.stopping_point(&st) - want).abs() < 1e-6, "v = {v}");
    }
}

#[test]
fn tracking_an_unshaped_command_takes_its_position_and_velocity() {
    let f = follower(0.2, 2.0);
    let mut st = FollowerState::at_rest(0.3);
    f.track(&mut st, 0.3001);
    assert_eq!(st.x, 0.3001);
    // 0.1 mm in 0.2 ms, not clamped to the 0.2 m/s limit.
    assert!((st.v - 0.5).abs() < 1e-3, "{}", st.v);
    assert_eq!(
        st.target, 0.3,
        "tracking leaves the target to whoever steps next"
    );
}
