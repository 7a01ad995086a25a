//! `Plant::advance_lanes` against `Plant::advance`: plants stepped side by side must end every
//! control period exactly where each one's own `advance` leaves it, bit for bit, whatever
//! their scenarios, stiffnesses, commands and gains, and whichever branches their lanes take
//! (the rotated trigonometry's three cases, fixed and sampled surfaces, contact damping,
//! torque saturation, singular matrices, NaN states and commands), and when the lanes cannot
//! be computed together (different sub-steps or arms, an ideal plant).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic_sim::arm::{ArmParams, TwoLinkArm, SMALL_ANGLE};
use foaic_sim::contact::Environment;
use foaic_sim::plant::{Plant, PlantKind};
use foaic_sim::scenario::Scenario;
use foaic_sim::servo::ServoGains;

/// One run of a lane: its plant, environment, start time and command.
struct Case {
    plant: Plant,
    env: Environment,
    t0: f64,
    x_d: fn(usize, f64) -> f64,
}

fn env(name: &str) -> Environment {
    Scenario::load(name).unwrap().environment
}

fn plant(gains: ServoGains) -> Plant {
    Plant::new(PlantKind::TwoLink, 0.299, gains).unwrap()
}

fn case(name: &str, t0: f64, x_d: fn(usize, f64) -> f64) -> Case {
    Case {
        plant: plant(ServoGains::default()),
        env: env(name),
        t0,
        x_d,
    }
}

/// Into the surface at 0.3 m and out again: contact and free motion.
fn press(_k: usize, t: f64) -> f64 {
    0.302 + 0.004 * (20.0 * t).sin()
}

/// Steps of 5 cm every 10 ms: torque saturation and fast joints.
fn jumps(k: usize, _t: f64) -> f64 {
    if (k / 50).is_multiple_of(2) {
        0.29
    } else {
        0.34
    }
}

/// [`press`] with a NaN command every 97 periods.
fn press_nan(k: usize, t: f64) -> f64 {
    if k % 97 == 5 {
        f64::NAN
    } else {
        press(k, t)
    }
}

/// Steps of 20 cm every 10 periods (for the long periods of [`big_increments`]).
fn far_jumps(k: usize, _t: f64) -> f64 {
    if (k / 10).is_multiple_of(2) {
        0.25
    } else {
        0.45
    }
}

/// The bits of each value, every NaN as the one quiet NaN: Rust leaves the sign and payload of
/// an arithmetic NaN unspecified, and they do differ between builds of the same code (SSE's
/// default NaN is negative, a NaN folded at compile time positive; measured here when the
/// test build went from incremental to not), so only "is a NaN" is the plant's.
fn bits(v: &[f64]) -> Vec<u64> {
    v.iter()
        .map(|x| if x.is_nan() { f64::NAN } else { *x }.to_bits())
        .collect()
}

/// Everything a plant holds or shows, exactly (`Debug` prints every field, private ones
/// included, with round-trip digits; the bits catch what it does not, the sign of a zero).
fn snapshot(p: &Plant) -> (String, Vec<u64>) {
    let mut v = vec![p.x(), p.x_rate(), p.y()];
    v.extend(p.torques());
    if let Plant::TwoLink(p) = p {
        v.extend(p.state);
        v.push(f64::from(u8::from(p.torque_saturated)));
    }
    (format!("{p:?}"), bits(&v))
}

/// What the runs of [`check`] went through, for the callers' checks that a case was reached.
struct Seen {
    /// The largest joint rate per lane, rad/s.
    fastest: Vec<f64>,
    /// Per lane, whether a torque limit clipped the servo's command.
    saturated: Vec<bool>,
}

/// Steps `cases` side by side and each alone over `periods` periods of `dt`, comparing after
/// every period.
fn check<const L: usize>(cases: [Case; L], dt: f64, periods: usize) -> Seen {
    let mut lanes: Vec<Plant> = cases.iter().map(|c| c.plant.clone()).collect();
    let mut alone: Vec<Plant> = cases.iter().map(|c| c.plant.clone()).collect();
    let mut ts: [f64; L] = std::array::from_fn(|i| cases[i].t0);
    let mut seen = Seen {
        fastest: vec![0.0; L],
        saturated: vec![false; L],
    };
    for k in 0..periods {
        let x_d: [f64; L] = std::array::from_fn(|i| (cases[i].x_d)(k, ts[i]));
        let envs: [&Environment; L] = std::array::from_fn(|i| &cases[i].env);
        {
            let mut it = lanes.iter_mut();
            let plants: [&mut Plant; L] = std::array::from_fn(|_| it.next().unwrap());
            Plant::advance_lanes(plants, ts, dt, x_d, envs);
        }
        for i in 0..L {
            alone[i].advance(ts[i], dt, x_d[i], envs[i]);
            assert_eq!(
                snapshot(&lanes[i]),
                snapshot(&alone[i]),
                "lane {i} after period {k} (t = {})",
                ts[i]
            );
            if let Plant::TwoLink(p) = &alone[i] {
                seen.fastest[i] = seen.fastest[i].max(p.state[2].abs()).max(p.state[3].abs());
                seen.saturated[i] |= p.torque_saturated;
            }
            ts[i] += dt;
        }
    }
    seen
}

const DT: f64 = 2e-4;

#[test]
fn plane_and_damped_sine_side_by_side() {
    let mut damped = case("sine-constant", 1.0, press);
    damped.env.damping = 50.0;
    check([case("plane-constant", 0.0, press), damped], DT, 5000);
}

/// Into `sine-constant`'s surface (x_e = 0.3 + 0.01 sin(2πt/7) m) by 0–4 mm and out again.
fn press_sine(_k: usize, t: f64) -> f64 {
    0.3 + 0.01 * (2.0 * std::f64::consts::PI * t / 7.0).sin() + 0.002 * (1.0 + (20.0 * t).sin())
}

/// Into `complex-constant`'s surface (x_e = 0.3 + 0.015 t sin(πt/2) e^(−t/2) m) by 0–4 mm.
fn press_complex(_k: usize, t: f64) -> f64 {
    let x_e = 0.3 + 0.015 * t * (std::f64::consts::FRAC_PI_2 * t).sin() * (-0.5 * t).exp();
    x_e + 0.002 * (1.0 + (20.0 * t).sin())
}

/// `case` pressed by `x_d`, with the surface's stiffness set to `k_e` and its base position
/// moved by `dx0`.
fn shifted(name: &str, t0: f64, x_d: fn(usize, f64) -> f64, k_e: f64, dx0: f64) -> Case {
    let mut c = case(name, t0, x_d);
    c.env.stiffness.initial = k_e;
    c.env.position.initial += dx0;
    c
}

#[test]
fn lanes_of_one_surface_shape_share_its_offsets() {
    // The tuner's side by side runs: one surface at several stiffnesses (the shape's offset at
    // a common stage time computed once), beside a lane of the same shape at other times (no
    // offset to share) and one moved by 1 mm (the same offset on another base position).
    check(
        [
            shifted("sine-constant", 1.0, press_sine, 2000.0, 0.0),
            shifted("sine-constant", 1.0, press_sine, 50_000.0, 0.0),
            shifted("sine-constant", 1.5, press_sine, 5000.0, 0.0),
            shifted("sine-constant", 1.0, press_sine, 5000.0, 1e-3),
        ],
        DT,
        5000,
    );
    check(
        [
            shifted("complex-constant", 0.2, press_complex, 2000.0, 0.0),
            shifted("complex-constant", 0.2, press_complex, 50_000.0, -1e-3),
        ],
        DT,
        5000,
    );
}

#[test]
fn incline_and_complex_surfaces_with_nan_commands() {
    check(
        [
            case("incline-constant", 0.0, jumps),
            case("complex-variable", 0.3, press_nan),
        ],
        DT,
        5000,
    );
}

#[test]
fn four_lanes_across_steps_of_stiffness_and_position_with_saturation() {
    // From 3.99 s and 1.99 s: periods whose stage times straddle the schedules' steps at 4 s
    // and 2 s (the fixed surface sample of a plane then gives way to sampling).
    let mut weak = case("plane-constant", 0.5, jumps);
    weak.plant = plant(ServoGains {
        torque_limit: [30.0, 60.0],
        omega_n: 1500.0,
        zeta: 0.8,
        ..ServoGains::default()
    });
    let seen = check(
        [
            case("stiffness-step", 3.99, press),
            case("position-step", 3.99, jumps),
            case("fault-contact-loss", 1.99, press),
            weak,
        ],
        DT,
        4000,
    );
    // Every lane saturates (the first millimetres of the press, each jump), at different
    // periods: clipped lanes next to unclipped ones.
    assert_eq!(seen.saturated, [true; 4]);
}

#[test]
fn one_lane_is_the_scalar_plant() {
    check([case("fault-stiffness-jump", 1.9, press)], DT, 2000);
}

#[test]
fn big_increments_take_the_other_branches_of_the_rotated_trigonometry() {
    // Periods of 20 ms (5 ms sub-steps) under a slow servo: joint increments per stage from
    // below 1e-4 rad to beyond `SMALL_ANGLE`, in one lane while the other stays slow.
    let slow = ServoGains {
        omega_n: 40.0,
        torque_limit: [1e5, 1e5],
        max_feedforward_speed: 50.0,
        ..ServoGains::default()
    };
    let fast = || Case {
        plant: plant(slow),
        env: env("plane-constant"),
        t0: 0.0,
        x_d: far_jumps,
    };
    let still = || Case {
        plant: plant(slow),
        env: env("plane-constant"),
        t0: 0.0,
        x_d: |_, _| 0.299,
    };
    let dt = 2e-2;
    let h = dt / 4.0;
    // The fast run in each lane in turn.
    let seen = [
        check([fast(), still()], dt, 400).fastest,
        check([still(), fast()], dt, 400).fastest,
        check([still(), still(), fast(), still()], dt, 400).fastest,
    ];
    // The fast lane's increments h·q̇ went past SMALL_ANGLE (sincos) and so through the range
    // of the long series; the still lanes' stayed below TINY_ANGLE (1e-4 rad).
    for (fastest, lane) in seen.iter().zip([0, 1, 2]) {
        for (i, &w) in fastest.iter().enumerate() {
            if i == lane {
                assert!(w * h > SMALL_ANGLE, "lane {i}: fastest joint {w} rad/s");
            } else {
                assert!(w * h < 1e-4, "lane {i}: fastest joint {w} rad/s");
            }
        }
    }
}

#[test]
fn singular_and_nan_lanes_next_to_regular_ones() {
    // A NaN joint rate: that lane's trigonometry, Jacobian and inertia are NaN (the servo's
    // solve and the forward dynamics fail there only), the other lane runs on: beside a
    // moving surface (the per-lane contact) and beside a plane (the loop of fixed springs).
    let nan = || {
        let mut c = case("plane-constant", 0.0, press);
        if let Plant::TwoLink(p) = &mut c.plant {
            p.state[3] = f64::NAN;
        }
        c
    };
    check([case("sine-variable", 0.0, press), nan()], DT, 2000);
    check([case("plane-constant", 0.0, press), nan()], DT, 2000);

    // Link 2 of zero length: the Jacobian is singular everywhere (the servo falls back to
    // gravity compensation); no mass on link 2: the inertia matrix is singular (q̈ is NaN).
    for params in [
        ArmParams {
            l2: 0.0,
            ..ArmParams::lewis()
        },
        ArmParams {
            m2: 0.0,
            ..ArmParams::lewis()
        },
    ] {
        let degenerate = |name: &str| {
            let mut c = case(name, 0.0, press);
            if let Plant::TwoLink(p) = &mut c.plant {
                p.arm = TwoLinkArm::new(params);
                p.servo.arm = p.arm;
            }
            c
        };
        check(
            [degenerate("plane-constant"), degenerate("stiffness-step")],
            DT,
            500,
        );
    }
}

#[test]
fn lanes_that_cannot_go_together_fall_back_to_their_own_advance() {
    let eight = Case {
        plant: plant(ServoGains {
            substeps: 8,
            ..ServoGains::default()
        }),
        ..case("plane-constant", 0.0, press)
    };
    check([case("plane-constant", 0.0, press), eight], DT, 1000);

    let ideal = Case {
        plant: Plant::new(PlantKind::Ideal, 0.299, ServoGains::default()).unwrap(),
        ..case("plane-constant", 0.0, press)
    };
    check([ideal, case("sine-constant", 0.0, press_nan)], DT, 1000);

    // A different arm, and a servo whose model is not the plant's.
    let mut other_arm = case("plane-constant", 0.0, press);
    let mut other_model = case("plane-constant", 0.0, press);
    let heavier = TwoLinkArm::new(ArmParams {
        m2: 1.5,
        ..ArmParams::lewis()
    });
    if let Plant::TwoLink(p) = &mut other_arm.plant {
        p.arm = heavier;
        p.servo.arm = heavier;
    }
    if let Plant::TwoLink(p) = &mut other_model.plant {
        p.servo.arm = heavier;
    }
    check([case("plane-constant", 0.0, press), other_arm], DT, 1000);
    check([other_model, case("plane-constant", 0.0, press)], DT, 1000);
}
