//! Tests of the surface profiles, schedules, contact law and desired-force profiles against the
//! paper's formulas (Section 5.2).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic_sim::contact::Environment;
use foaic_sim::scenario::Scenario;
use foaic_sim::surface::{Schedule, Step, SurfaceShape};
use std::f64::consts::PI;

fn env(name: &str) -> Environment {
    Scenario::load(name)
        .expect("built-in scenario loads")
        .environment
}

#[test]
fn built_in_surfaces_follow_the_paper() {
    for i in 0..=50 {
        let t = 0.1 * f64::from(i);
        // Each formula evaluated independently of the implementation; the two differ only by
        // the order of floating-point operations (1e-15 m level).
        let cases = [
            ("plane-constant", 0.3),
            ("incline-constant", 0.3 + 0.05 * t),
            ("sine-constant", 0.3 + 0.01 * (2.0 * PI * t / 7.0).sin()),
            (
                "complex-constant",
                0.3 + 0.015 * t * (PI * t / 2.0).sin() * (-t / 2.0).exp(),
            ),
        ];
        for (name, want) in cases {
            let got = env(name).x_e(t);
            assert!(
                (got - want).abs() < 1e-12,
                "{name} at t = {t}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn surface_rates_match_finite_differences() {
    let shapes = [
        SurfaceShape::Incline { rate: 0.05 },
        SurfaceShape::Sine {
            amplitude: 0.01,
            period: 7.0,
        },
        SurfaceShape::Complex {
            rate: 0.015,
            omega: PI / 2.0,
            decay: 0.5,
        },
    ];
    for s in shapes {
        for i in 0..50 {
            let t = 0.1 * f64::from(i) + 0.05;
            let h = 1e-5;
            let fd = (s.offset(t + h) - s.offset(t - h)) / (2.0 * h);
            // Central difference error h^2 |x'''|/6 < 1e-11 m/s for these smooth profiles.
            assert!((fd - s.rate_of_change(t)).abs() < 1e-9, "{s:?} at {t}");
        }
    }
}

#[test]
fn schedules_switch_at_their_times() {
    let s = Schedule::new(
        4000.0,
        &[
            Step {
                t: 4.0,
                value: 6000.0,
            },
            Step {
                t: 8.0,
                value: 8000.0,
            },
        ],
    )
    .unwrap();
    assert_eq!(s.at(0.0), 4000.0);
    assert_eq!(s.at(3.9999), 4000.0);
    assert_eq!(s.at(4.0), 6000.0);
    assert_eq!(s.at(7.9), 6000.0);
    assert_eq!(s.at(12.0), 8000.0);
    assert!(Schedule::new(
        0.0,
        &[Step { t: 2.0, value: 1.0 }, Step { t: 1.0, value: 2.0 }]
    )
    .is_err());
    let e = env("stiffness-step");
    assert_eq!(
        (e.k_e(1.0), e.k_e(5.0), e.k_e(9.0)),
        (4000.0, 6000.0, 8000.0)
    );
    let p = env("position-step");
    assert_eq!((p.x_e(1.0), p.x_e(5.0), p.x_e(9.0)), (0.3, 0.305, 0.315));
}

#[test]
fn contact_is_a_unilateral_spring() {
    let e = env("plane-constant");
    assert_eq!(e.force(0.0, 0.29, 0.0), 0.0, "no force out of contact");
    assert_eq!(e.force(0.0, 0.3, 1.0), 0.0, "no force at the surface");
    // 5000 N/m * 2.4 mm = 12 N (eq. 6); exact up to rounding of 0.3024 - 0.3.
    assert!((e.force(0.0, 0.3024, 0.0) - 12.0).abs() < 1e-9);
    let damped = Environment {
        damping: 100.0,
        ..e
    };
    // Damping adds c (xdot - xdot_e) but never pulls: moving out fast gives 0, not negative.
    assert!((damped.force(0.0, 0.3024, 0.01) - 13.0).abs() < 1e-9);
    assert_eq!(damped.force(0.0, 0.3024, -1.0), 0.0);
}

#[test]
fn desired_forces_follow_the_paper() {
    let c = Scenario::load("sine-constant").unwrap().reference;
    let v = Scenario::load("sine-variable").unwrap().reference;
    let f = Scenario::load("force-step").unwrap().reference;
    for i in 0..=120 {
        let t = 0.1 * f64::from(i);
        assert_eq!(c.at(t), 12.0);
        // 12 + 3 sin(pi t / 3): same formula, operation order differs (1e-15 N level).
        assert!((v.at(t) - (12.0 + 3.0 * (PI * t / 3.0).sin())).abs() < 1e-12);
        let want = if t < 4.0 {
            50.0
        } else if t < 8.0 {
            100.0
        } else {
            80.0
        };
        assert_eq!(f.at(t), want, "force-step at {t}");
    }
}
