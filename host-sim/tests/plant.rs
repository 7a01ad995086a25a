//! Tests of the two-link arm model: energy conservation under RK4 (which fails if C0 is not
//! consistent with M0), Jacobian and J̇q̇ against finite differences, inverse kinematics, and the
//! workspace covering the contact axis, the rotated trigonometry of the integrator stages, and
//! the plant's three-stage integrator against a refined reference.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic_sim::arm::{mul2, ArmParams, Trig, TwoLinkArm, SMALL_ANGLE};
use foaic_sim::integrator::{kutta3_step, rk4_step};
use foaic_sim::servo::{ServoGains, TaskSpaceServo};

fn simulate_free(
    arm: &TwoLinkArm,
    q0: [f64; 2],
    qd0: [f64; 2],
    h: f64,
    steps: usize,
) -> Vec<[f64; 4]> {
    let mut s = [q0[0], q0[1], qd0[0], qd0[1]];
    let mut out = vec![s];
    let mut f = |_t: f64, s: &[f64; 4]| {
        let qdd = arm
            .forward_dynamics([s[0], s[1]], [s[2], s[3]], [0.0, 0.0])
            .unwrap_or([f64::NAN; 2]);
        [s[2], s[3], qdd[0], qdd[1]]
    };
    for k in 0..steps {
        s = rk4_step(&mut f, k as f64 * h, &s, h);
        out.push(s);
    }
    out
}

fn distributed() -> ArmParams {
    // A link with distributed mass exercises lc != l and I != 0 (values of the same order as
    // the Pelican arm of Kelly et al.; only consistency matters here).
    ArmParams {
        l1: 0.6,
        l2: 0.5,
        lc1: 0.25,
        lc2: 0.2,
        m1: 6.5,
        m2: 2.0,
        i1: 0.12,
        i2: 0.013,
        g: 0.0,
    }
}

#[test]
fn kinetic_energy_is_conserved_without_torque_or_gravity() {
    for params in [
        ArmParams {
            g: 0.0,
            ..ArmParams::lewis()
        },
        distributed(),
    ] {
        let arm = TwoLinkArm::new(params);
        // 2 s at the simulator's sub-step (50 us), joint rates of a few rad/s.
        let h = 5e-5;
        let traj = simulate_free(&arm, [0.3, 1.2], [1.5, -2.0], h, 40_000);
        let e0 = arm.kinetic_energy([0.3, 1.2], [1.5, -2.0]);
        let worst = traj
            .iter()
            .map(|s| (arm.kinetic_energy([s[0], s[1]], [s[2], s[3]]) - e0).abs() / e0)
            .fold(0.0, f64::max);
        println!("relative kinetic-energy drift over 2 s: {worst:.3e} (E0 = {e0:.4} J)");
        // RK4's global error is O((w h)^4) with w ~ 5 rad/s, h = 5e-5 s: ~4e-15 per unit time;
        // round-off over 40 000 steps adds ~1e-12 (measured: 3e-14). 1e-9 is far above both and
        // far below the 0.16 drift measured with the sign of the Coriolis term flipped.
        assert!(worst < 1e-9, "kinetic energy drifted by {worst:e}");
    }
}

#[test]
fn total_energy_is_conserved_with_gravity() {
    let arm = TwoLinkArm::new(ArmParams::lewis());
    let h = 5e-5;
    let traj = simulate_free(&arm, [-0.8, 1.9], [0.0, 0.0], h, 40_000);
    let e = |s: &[f64; 4]| {
        arm.kinetic_energy([s[0], s[1]], [s[2], s[3]]) + arm.potential_energy([s[0], s[1]])
    };
    let e0 = e(&traj[0]);
    // Scale: the largest kinetic energy reached, so a wrong gravity term (which converts
    // potential energy wrongly) is measured against the energy actually exchanged.
    let swing = traj
        .iter()
        .map(|s| arm.kinetic_energy([s[0], s[1]], [s[2], s[3]]))
        .fold(0.0, f64::max);
    let worst = traj.iter().map(|s| (e(s) - e0).abs()).fold(0.0, f64::max) / swing;
    println!("relative total-energy drift with gravity over 2 s: {worst:.3e} (swing {swing:.3} J)");
    assert!(swing > 1.0, "the arm should fall and gain kinetic energy");
    // Same reasoning as above; a falling 2 kg arm reaches ~10 rad/s, so allow 1e-8
    // (measured: 3e-14; with the Coriolis sign flipped: 0.96).
    assert!(worst < 1e-8, "total energy drifted by {worst:e}");
}

#[test]
fn jacobian_and_velocity_product_match_finite_differences() {
    let arm = TwoLinkArm::new(distributed());
    let q = [0.4, 1.1];
    let qd = [0.7, -1.3];
    let j = arm.jacobian(q);
    let eps = 1e-6;
    for i in 0..2 {
        let mut qp = q;
        let mut qm = q;
        qp[i] += eps;
        qm[i] -= eps;
        let (p, m) = (arm.forward(qp), arm.forward(qm));
        for r in 0..2 {
            let fd = (p[r] - m[r]) / (2.0 * eps);
            // Central difference error ~ eps^2 * |x'''| ~ 1e-12; 1e-8 covers round-off (1e-16/eps).
            assert!(
                (fd - j[r][i]).abs() < 1e-8,
                "J[{r}][{i}] = {} vs {fd}",
                j[r][i]
            );
        }
    }
    // d/dt (J q̇) at constant q̇ = J̇ q̇.
    let dt = 1e-6;
    let qa = [q[0] + qd[0] * dt, q[1] + qd[1] * dt];
    let qb = [q[0] - qd[0] * dt, q[1] - qd[1] * dt];
    let (va, vb) = (mul2(&arm.jacobian(qa), qd), mul2(&arm.jacobian(qb), qd));
    let jdqd = arm.jacobian_dot_qd(q, qd);
    for r in 0..2 {
        let fd = (va[r] - vb[r]) / (2.0 * dt);
        assert!(
            (fd - jdqd[r]).abs() < 1e-6,
            "Jdot qdot[{r}] = {} vs {fd}",
            jdqd[r]
        );
    }
}

#[test]
fn inverse_kinematics_round_trips_over_the_contact_axis() {
    let arm = TwoLinkArm::new(ArmParams::lewis());
    for i in 0..=35 {
        let x = 0.25 + 0.01 * f64::from(i);
        let q = arm
            .inverse([x, foaic_sim::plant::Y_HOLD], true)
            .expect("x in [0.25, 0.6] m is reachable");
        let p = arm.forward(q);
        // Pure trigonometry in f64: 1e-12 m is round-off level for unit-length links.
        assert!((p[0] - x).abs() < 1e-12 && (p[1] - foaic_sim::plant::Y_HOLD).abs() < 1e-12);
        // Away from both singularities (sin q2 = 0), so the Jacobian stays well conditioned.
        assert!(q[1].sin().abs() > 0.8, "elbow at {} rad for x = {x}", q[1]);
    }
}

#[test]
fn rotated_trig_matches_sincos() {
    // Trig::near rotates by series instead of calling sincos. Its error is rounding only: the
    // series are exact to half an ulp for |δ| ≤ SMALL_ANGLE and each rotation adds two
    // multiply-adds, so 4 ulps of 1 (≈ 9e-16) bound every entry; beyond SMALL_ANGLE it must be
    // Trig::new exactly (the fallback).
    let tol = 4.0 * f64::EPSILON;
    let bases = [[-1.9, 1.8], [-0.6, 2.1], [0.3, -1.2], [2.9, 3.1]];
    let deltas = [
        0.0,
        1e-9,
        -3e-6,
        1e-4,
        -2e-3,
        0.5 * SMALL_ANGLE,
        SMALL_ANGLE,
    ];
    for base in bases {
        let tb = Trig::new(base);
        for &d1 in &deltas {
            for &d2 in &deltas {
                for (s1, s2) in [(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0)] {
                    let q = [base[0] + s1 * d1, base[1] + s2 * d2];
                    let (near, exact) = (tb.near(base, q), Trig::new(q));
                    let pairs = [
                        (near.s1, exact.s1),
                        (near.c1, exact.c1),
                        (near.s2, exact.s2),
                        (near.c2, exact.c2),
                        (near.s12, exact.s12),
                        (near.c12, exact.c12),
                    ];
                    for (a, b) in pairs {
                        assert!((a - b).abs() <= tol, "q {q:?} from {base:?}: {a} vs {b}");
                    }
                }
            }
        }
        let far = [base[0] + 2.0 * SMALL_ANGLE, base[1]];
        assert_eq!(tb.near(base, far), Trig::new(far));
    }
    // At δ = 0 the stage-1 trigonometry is bit for bit the sub-step's own.
    assert_eq!(
        Trig::new([0.4, 1.9]).near([0.4, 1.9], [0.4, 1.9]),
        Trig::new([0.4, 1.9])
    );
}

/// The tip's x over `periods` control periods of 0.2 ms: the servo's torque recomputed every
/// 50 µs sub-step and held, the contact a spring of `k_e` N/m at x = 0.3 m, the set-point
/// `x_d(t)` stepping 1 mm into the surface at t = 0 and moving with a 0.5 mm, 5 Hz sine, each
/// sub-step integrated by `m` steps of h/m each of Kutta's third-order method (`kutta3`) or
/// of RK4.
fn servo_contact_run(k_e: f64, periods: usize, m: usize, kutta3: bool) -> Vec<f64> {
    let arm = TwoLinkArm::new(ArmParams::lewis());
    let servo = TaskSpaceServo {
        arm,
        gains: ServoGains::default(),
        y_hold: -1.0,
    };
    let q = arm.inverse([0.299, -1.0], true).unwrap();
    let mut s = [q[0], q[1], 0.0, 0.0];
    let (dt, n) = (2e-4, 4);
    let h = dt / n as f64;
    let mut xs = vec![arm.forward(q)[0]];
    let mut last = 0.299;
    for k in 0..periods {
        let t = k as f64 * dt;
        let x_d = 0.301 + 5e-4 * (2.0 * std::f64::consts::PI * 5.0 * t).sin();
        let v_d = ((x_d - last) / dt).clamp(-0.5, 0.5);
        last = x_d;
        for _ in 0..n {
            let (tau, _) = servo.torque([s[0], s[1]], [s[2], s[3]], x_d, v_d, 0.0);
            let mut f = |_t: f64, y: &[f64; 4]| {
                let (q, qd) = ([y[0], y[1]], [y[2], y[3]]);
                let f_e = k_e * (arm.forward(q)[0] - 0.3).max(0.0);
                let j = arm.jacobian(q);
                let qdd = arm
                    .forward_dynamics(q, qd, [tau[0] - j[0][0] * f_e, tau[1] - j[0][1] * f_e])
                    .unwrap();
                [y[2], y[3], qdd[0], qdd[1]]
            };
            for _ in 0..m {
                s = if kutta3 {
                    kutta3_step(&mut f, 0.0, &s, h / m as f64)
                } else {
                    rk4_step(&mut f, 0.0, &s, h / m as f64)
                };
            }
        }
        xs.push(arm.forward([s[0], s[1]])[0]);
    }
    xs
}

#[test]
fn three_stages_per_servo_sub_step_are_as_accurate_as_four() {
    // The plant integrates each 50 µs sub-step (torque held) with one step of Kutta's
    // third-order method instead of RK4. Reference: 16 RK4 steps per sub-step. Run: 0.2 s of a
    // 1 mm press into the surface with a moving set-point (the contact transient and the
    // tracking of the paper's scenarios). Inside a held sub-step only the contact spring
    // (ω h ≈ 0.01 at 50 000 N/m) and the arm's own motion act, so both truncation errors,
    // (ω h)⁴ and (ω h)⁵ relative per step, are tiny; what is left is the kink of the
    // unilateral contact inside the sub-step where the tip reaches the surface (t ≈ 2 ms),
    // where every explicit method drops to low order.
    let window = |xs: &[f64], reference: &[f64], from: usize| {
        xs.iter()
            .zip(reference)
            .skip(from)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    for k_e in [2000.0, 50_000.0] {
        let reference = servo_contact_run(k_e, 1000, 16, false);
        let rk4 = servo_contact_run(k_e, 1000, 1, false);
        let kutta = servo_contact_run(k_e, 1000, 1, true);
        let (e4, e3) = (window(&rk4, &reference, 0), window(&kutta, &reference, 0));
        let (s4, s3) = (
            window(&rk4, &reference, 250),
            window(&kutta, &reference, 250),
        );
        println!(
            "k_e = {k_e} N/m: max tip-x error vs 16 RK4 steps per sub-step: RK4 {e4:.2e} m, \
             Kutta-3 {e3:.2e} m; after 0.05 s: RK4 {s4:.2e} m, Kutta-3 {s3:.2e} m"
        );
        // At the contact's kink both errors are of one size: measured Kutta / RK4 = 1.09
        // (2000 N/m) and 1.24 (50 000 N/m); 1.5 separates "the same order" from a method that
        // loses an order there.
        assert!(
            e3 <= 1.5 * e4,
            "at contact: Kutta-3 {e3:e} m against RK4 {e4:e} m"
        );
        // In sustained contact the error is rounding: measured 8e-15 / 7.5e-14 m (RK4 7e-15 /
        // 6e-15 m). 1e-12 m is 5e-8 N at 50 000 N/m, 200x below the fixtures' printed
        // resolution (1e-5 N, 1e-9 m).
        assert!(s3 < 1e-12, "in contact: Kutta-3 off by {s3:e} m");
    }
}

#[test]
fn surface_samples_inside_a_steady_stretch_are_the_schedules_own() {
    // The plant looks the step schedules up once per control period (`steady_from`) and then
    // samples the surface at each stage time with `at_within`; that must be `at` bit for bit,
    // for stage times on either side of a step, with a moving surface and with damping.
    use foaic_sim::contact::Environment;
    use foaic_sim::scenario::Scenario;
    let env = |name: &str| -> Environment { Scenario::load(name).unwrap().environment };
    let damped = Environment {
        damping: 40.0,
        ..env("sine-constant")
    };
    let cases = [
        env("stiffness-step"),
        env("position-step"),
        env("complex-variable"),
        env("fault-contact-loss"),
        damped,
    ];
    let (dt, h) = (2e-4, 5e-5);
    for e in &cases {
        // Periods just before, at and after the steps of every schedule (2, 3, 4 and 8 s),
        // and ordinary ones.
        let mut starts: Vec<f64> = vec![0.0, 0.7, 1.2345];
        for s in e.position.steps.iter().chain(&e.stiffness.steps) {
            for k in -3..=2 {
                starts.push(s.t + f64::from(k) * 0.5 * dt);
            }
        }
        for &t in &starts {
            let steady = e.steady_from(t);
            let mut ts = t;
            for _ in 0..4 {
                for tt in [ts, ts + 0.5 * h, ts + h] {
                    let want = e.at(tt);
                    assert_eq!(e.at_within(&steady, tt), want, "t = {t}, stage time {tt}");
                    if let Some(fixed) = steady.fixed {
                        if tt < steady.until {
                            assert_eq!(
                                (fixed.x_e, fixed.k_e, fixed.x_e_rate),
                                (want.x_e, want.k_e, want.x_e_rate),
                                "fixed sample at {tt}"
                            );
                        }
                    }
                }
                ts += h;
            }
            // The stretch ends at the next step of either schedule.
            let next = e
                .position
                .steps
                .iter()
                .chain(&e.stiffness.steps)
                .map(|s| s.t)
                .filter(|&s| s > t)
                .fold(f64::INFINITY, f64::min);
            assert_eq!(steady.until, next, "t = {t}");
        }
    }
}
