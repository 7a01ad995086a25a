//! The plant seen by the force controller: either the ideal position loop of the paper's
//! Sections 3–4 (x = x_d, held between samples) or the two-link arm of eq. 44 under its
//! computed-torque inner loop, integrated with one step of Kutta's third-order method per servo
//! sub-step inside each control period (`crate::integrator`: why three stages suffice).
//!
//! Sampled data: the command x_d computed at t_k is held (zero-order hold) over [t_k, t_k + T).
//! A non-finite x_d never reaches the servo: the drive keeps the last finite set-point (real
//! drives reject NaN set-points too); the trace still records what the controller commanded.

use crate::arm::{mul2, ArmParams, Trig, TwoLinkArm, Vec2};
use crate::contact::{spring_force, Environment, SteadySchedules, SurfaceSample};
use crate::lanes::{F64x2, F64x4, Lane};
use crate::servo::{ServoGains, ServoLaw, TaskSpaceServo};
use serde::{Deserialize, Serialize};

/// Which plant to simulate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum PlantKind {
    /// Perfect position control, x = x_d (the model of the paper's Sections 3–4).
    Ideal,
    /// The two-link arm in a vertical plane under task-space computed torque.
    TwoLink,
}

impl PlantKind {
    /// The CLI / CSV name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Ideal => "ideal",
            Self::TwoLink => "two-link",
        }
    }
}

/// How many runs the tuner advances side by side ([`Plant::advance_lanes`]; 2 or 4 are
/// computed in lanes). 2: the plants alone, 4 lanes take 0.52× the CPU time of one-by-one
/// runs and 2 lanes 0.57×, but the tuner's robust search took as long with 4 (57.4 s of CPU
/// against 55.8 s, BENCHMARKS.md, the simulator section): its cutoff decides a candidate
/// after fewer of its cases when they go two at a time (7092 runs against 7580).
pub const LANES: usize = 2;

/// Where the two-link arm works: the contact line y = `y_hold` and the elbow branch.
pub const Y_HOLD: f64 = -1.0;

/// The state of the two-link plant.
#[derive(Debug, Clone)]
pub struct TwoLinkPlant {
    /// The arm (plant dynamics).
    pub arm: TwoLinkArm,
    /// The inner loop.
    pub servo: TaskSpaceServo,
    /// Joint angles and rates [q1, q2, q̇1, q̇2], rad and rad/s.
    pub state: [f64; 4],
    /// Last joint torques applied, N·m.
    pub tau: Vec2,
    /// True when a torque limit clipped the command during the last period.
    pub torque_saturated: bool,
    last_x_d: f64,
    /// `Trig::new` of the joint angles of `state`, kept with it by `advance` (read by the
    /// position and velocity queries and by the servo's next update).
    trig: Trig,
}

/// The ideal plant: x follows the held x_d exactly.
#[derive(Debug, Clone, Copy)]
pub struct IdealPlant {
    /// Tool position, m.
    pub x: f64,
    /// Tool velocity over the last period (backward difference), m/s.
    pub xd: f64,
}

/// A plant of either kind.
#[derive(Debug, Clone)]
pub enum Plant {
    /// x = x_d.
    Ideal(IdealPlant),
    /// The two-link arm.
    TwoLink(Box<TwoLinkPlant>),
}

impl Plant {
    /// A plant at rest with its tool at x = `x0` (and y = [`Y_HOLD`] for the arm). `Err` if the
    /// arm cannot reach the start point.
    pub fn new(kind: PlantKind, x0: f64, gains: ServoGains) -> Result<Self, String> {
        match kind {
            PlantKind::Ideal => Ok(Self::Ideal(IdealPlant { x: x0, xd: 0.0 })),
            PlantKind::TwoLink => {
                let arm = TwoLinkArm::new(ArmParams::lewis());
                let q = arm
                    .inverse([x0, Y_HOLD], true)
                    .ok_or_else(|| format!("start point x = {x0} m is out of the arm's reach"))?;
                Ok(Self::TwoLink(Box::new(TwoLinkPlant {
                    arm,
                    servo: TaskSpaceServo {
                        arm,
                        gains,
                        y_hold: Y_HOLD,
                    },
                    state: [q[0], q[1], 0.0, 0.0],
                    tau: arm.gravity(q),
                    torque_saturated: false,
                    last_x_d: x0,
                    trig: Trig::new(q),
                })))
            }
        }
    }

    /// Tool position along the contact axis, m.
    pub fn x(&self) -> f64 {
        match self {
            Self::Ideal(p) => p.x,
            Self::TwoLink(p) => p.arm.forward_t(&p.trig)[0],
        }
    }

    /// Tool velocity along the contact axis, m/s.
    pub fn x_rate(&self) -> f64 {
        match self {
            Self::Ideal(p) => p.xd,
            Self::TwoLink(p) => mul2(&p.arm.jacobian_t(&p.trig), [p.state[2], p.state[3]])[0],
        }
    }

    /// Tool position across the contact axis (y), m (the ideal plant has none: 0).
    pub fn y(&self) -> f64 {
        match self {
            Self::Ideal(_) => 0.0,
            Self::TwoLink(p) => p.arm.forward_t(&p.trig)[1],
        }
    }

    /// Last joint torques (zero for the ideal plant), N·m.
    pub fn torques(&self) -> Vec2 {
        match self {
            Self::Ideal(_) => [0.0, 0.0],
            Self::TwoLink(p) => p.tau,
        }
    }

    /// Advances each plant of `plants` as [`Plant::advance`] does (plant i from `t[i]` over one
    /// control period `dt` holding `x_d[i]` against `envs[i]`), side by side: the lockstep runs
    /// of the tuner. Each plant's result is bit for bit that of its own `advance`.
    ///
    /// When every plant is a two-link arm with the same number of servo sub-steps and the same
    /// arm parameters (for the plant and its servo's model), the `L` runs are computed in the
    /// lanes of [`F64x2`] or [`F64x4`] (one packed operation for two runs; `L` = 2 or 4);
    /// otherwise each plant by its own `advance`.
    pub fn advance_lanes<const L: usize>(
        plants: [&mut Plant; L],
        t: [f64; L],
        dt: f64,
        x_d: [f64; L],
        envs: [&Environment; L],
    ) {
        if let Some((arm, n)) = Self::side_by_side(&plants) {
            let plants = plants.map(|p| match p {
                Self::TwoLink(p) => Some(&mut **p),
                Self::Ideal(_) => None,
            });
            // (`side_by_side` found no ideal plant: every lane is `Some`.)
            let args = (arm, plants, t, dt, n, x_d, envs);
            if L == 2 {
                TwoLinkPlant::advance_side_by_side::<F64x2, L>(args);
            } else {
                TwoLinkPlant::advance_side_by_side::<F64x4, L>(args);
            }
            return;
        }
        for (((p, t), x_d), env) in plants.into_iter().zip(t).zip(x_d).zip(envs) {
            p.advance(t, dt, x_d, env);
        }
    }

    /// The arm and the sub-steps per period common to `plants`, when there are 2 or 4 of them
    /// (the lane types' widths), all two-link plants with the same sub-steps and arm
    /// parameters (their own and their servos' models), bit for bit; `None` otherwise.
    fn side_by_side<const L: usize>(plants: &[&mut Plant; L]) -> Option<(TwoLinkArm, usize)> {
        if !(L == 2 || L == 4) {
            return None;
        }
        let mut common = None;
        for plant in plants {
            let Self::TwoLink(p) = &**plant else {
                return None;
            };
            let (arm, n) = *common.get_or_insert((p.arm, p.substeps()));
            if !(p.substeps() == n && p.arm.same_bits(&arm) && p.servo.arm.same_bits(&arm)) {
                return None;
            }
        }
        common
    }

    /// Advances from `t` over one control period `dt` holding the command `x_d`.
    pub fn advance(&mut self, t: f64, dt: f64, x_d: f64, env: &Environment) {
        match self {
            Self::Ideal(p) => {
                if x_d.is_finite() {
                    p.xd = (x_d - p.x) / dt;
                    p.x = x_d;
                } else {
                    p.xd = 0.0;
                }
            }
            Self::TwoLink(p) => p.advance(t, dt, x_d, env),
        }
    }
}

impl TwoLinkPlant {
    /// One control period: per servo sub-step the servo's torque (held over the sub-step), then
    /// one step of Kutta's third-order method ([`crate::integrator::kutta3_step`]), whose
    /// first stage shares the servo's trigonometry and kinematics.
    fn advance(&mut self, t: f64, dt: f64, x_d: f64, env: &Environment) {
        let (x_d, v_d) = self.set_point(dt, x_d);
        let n = self.substeps();
        let h = dt / n as f64;
        // The servo's model is the plant's (exact model knowledge, as `Plant::new` builds
        // them): then the servo and the integrator's stages read one copy of the arm, and the
        // compiler shares what the servo and the first stage compute at the same state (the
        // kinematics and M0, C0 q̇, G0). The same arithmetic either way.
        if self.servo.arm.same_bits(&self.arm) {
            self.substeps_f64::<true>(t, h, n, x_d, v_d, env);
        } else {
            self.substeps_f64::<false>(t, h, n, x_d, v_d, env);
        }
    }

    /// The servo sub-steps per control period.
    fn substeps(&self) -> usize {
        self.servo.gains.substeps.max(1)
    }

    /// The set-point held over the period starting now and its feed-forward velocity, for the
    /// command `x_d` (the last finite one if it is not finite).
    #[inline(always)]
    fn set_point(&mut self, dt: f64, x_d: f64) -> (f64, f64) {
        let x_d = if x_d.is_finite() { x_d } else { self.last_x_d };
        // Feed-forward velocity of the staircase set-point by a backward difference over one
        // control period. No acceleration feed-forward: the second difference of a staircase is
        // an impulse train, and for the paper's surfaces the lag it would remove is a_d/ω_n²
        // < 1e-7 m.
        let vmax = self.servo.gains.max_feedforward_speed;
        let v_d = ((x_d - self.last_x_d) / dt).clamp(-vmax, vmax);
        self.last_x_d = x_d;
        (x_d, v_d)
    }

    /// The `n` servo sub-steps of length `h` of one control period from `t`; `SAME_ARM` when
    /// the servo's arm model is the plant's, bit for bit.
    #[inline(always)]
    fn substeps_f64<const SAME_ARM: bool>(
        &mut self,
        t: f64,
        h: f64,
        n: usize,
        x_d: f64,
        v_d: f64,
        env: &Environment,
    ) {
        let arm = &self.arm;
        let servo_arm = if SAME_ARM { arm } else { &self.servo.arm };
        let end = kutta_substeps(
            Period {
                arm,
                servo_arm,
                law: self.servo.law(),
                t,
                h,
                n,
                x_d,
                v_d,
            },
            Contact::new(env, t, h, n),
            self.state,
            self.trig,
        );
        self.state = end.state;
        self.trig = end.trig;
        self.tau = end.tau;
        self.torque_saturated = end.saturated;
    }

    /// [`Self::advance`] of the `L` plants of `plants` side by side: the same arithmetic with
    /// each value holding the `L` runs' (`T`, of `L` lanes). The plants have the same number
    /// of sub-steps `n`, and their arms and their servos' arms the same parameters, bit for
    /// bit (so that the shared-arm path of `advance` is the one every lane takes).
    #[inline(always)]
    fn advance_side_by_side<T: Lane, const L: usize>(args: SideBySide<'_, '_, L>) {
        let (arm, plants, t, dt, n, x_d, envs) = args;
        let mut plants = plants;
        let mut x_d = x_d.into_iter();
        let set_points = plants.each_mut().map(|p| {
            let x_d = x_d.next().unwrap_or(f64::NAN);
            p.as_mut().map_or((x_d, 0.0), |p| p.set_point(dt, x_d))
        });
        let h = dt / n as f64;
        let mut t_lanes = t.into_iter();
        let contact = envs.map(|env| Contact::new(env, t_lanes.next().unwrap_or(f64::NAN), h, n));
        let lanes = |f: fn(&TwoLinkPlant) -> f64| {
            T::gather(|i| {
                plants
                    .get(i)
                    .and_then(Option::as_ref)
                    .map_or(f64::NAN, |p| f(p))
            })
        };
        let of = |v: [f64; L]| T::gather(|i| v.get(i).copied().unwrap_or(f64::NAN));
        let state = [
            lanes(|p| p.state[0]),
            lanes(|p| p.state[1]),
            lanes(|p| p.state[2]),
            lanes(|p| p.state[3]),
        ];
        let trig = Trig {
            s1: lanes(|p| p.trig.s1),
            s2: lanes(|p| p.trig.s2),
            c1: lanes(|p| p.trig.c1),
            c2: lanes(|p| p.trig.c2),
            s12: lanes(|p| p.trig.s12),
            c12: lanes(|p| p.trig.c12),
        };
        let laws = plants.each_ref().map(|p| {
            p.as_ref()
                .map_or(ServoLaw::splat(f64::NAN), |p| p.servo.law())
        });
        let contact = Lanes::new(contact);
        let period = Period {
            arm: &arm,
            servo_arm: &arm,
            law: ServoLaw::lanes(&laws),
            t: of(t),
            h,
            n,
            x_d: of(set_points.map(|sp| sp.0)),
            v_d: of(set_points.map(|sp| sp.1)),
        };
        // The usual period on its own loop: every lane a fixed spring (a plane without
        // damping and no step of its schedules in the period).
        let end = match contact.springs() {
            Some(springs) => kutta_substeps(period, springs, state, trig),
            None => kutta_substeps(period, contact, state, trig),
        };
        for (i, p) in plants.iter_mut().enumerate() {
            if let Some(p) = p {
                p.state = end.state.map(|v| v.lane(i));
                p.trig = end.trig.lane(i);
                p.tau = end.tau.map(|v| v.lane(i));
                p.torque_saturated = T::mask_lane(end.saturated, i);
            }
        }
    }
}

/// The arguments of [`TwoLinkPlant::advance_side_by_side`]: the common arm, the plants, their
/// start times, the period, the sub-steps per period, the commands and the environments.
type SideBySide<'p, 'e, const L: usize> = (
    TwoLinkArm,
    [Option<&'p mut TwoLinkPlant>; L],
    [f64; L],
    f64,
    usize,
    [f64; L],
    [&'e Environment; L],
);

/// What one control period of the sub-steps depends on, in [`Lane`] numbers `T` (one run on
/// `f64`, several side by side on [`F64x2`] or [`F64x4`]).
struct Period<'a, T: Lane> {
    /// The plant's arm.
    arm: &'a TwoLinkArm,
    /// The servo's model of it.
    servo_arm: &'a TwoLinkArm,
    /// The servo's law.
    law: ServoLaw<T>,
    /// Start of the period, s.
    t: T,
    /// Sub-step, s.
    h: f64,
    /// Sub-steps per period.
    n: usize,
    /// The set-point held over the period, m.
    x_d: T,
    /// Its feed-forward velocity, m/s.
    v_d: T,
}

/// Where one control period leaves the plant, in [`Lane`] numbers.
struct PeriodEnd<T: Lane> {
    state: [T; 4],
    trig: Trig<T>,
    tau: [T; 2],
    saturated: T::Mask,
}

/// The sub-steps of one control period from `state` (whose trigonometry is `trig`) against
/// `contact` (of each lane).
#[inline(always)]
fn kutta_substeps<T: Lane, C: Contacts<T>>(
    period: Period<'_, T>,
    contact: C,
    state: [T; 4],
    trig: Trig<T>,
) -> PeriodEnd<T> {
    let Period {
        arm,
        servo_arm,
        law,
        t,
        h,
        n,
        x_d,
        v_d,
    } = period;
    let mut stages = Stages {
        arm,
        contact,
        tau: [T::splat(0.0); 2],
    };
    let (mut state, mut trig) = (state, trig);
    let mut saturated = T::mask(false);
    let (half_h, sixth_h) = (0.5 * h, h / 6.0);
    let (half_h, sixth_h, h, two, four) = (
        T::splat(half_h),
        T::splat(sixth_h),
        T::splat(h),
        T::splat(2.0),
        T::splat(4.0),
    );
    // Stage times accumulate, so that a sub-step's last stage time is the next one's first
    // and the surface is evaluated once for both.
    let mut ts = t;
    for i in 0..n {
        let base = trig;
        let [q1, q2, w1, w2] = state;
        let q0 = [q1, q2];
        let (tau, clipped) = law.torque(servo_arm, &base, [w1, w2], x_d, v_d, T::splat(0.0));
        saturated = T::or(saturated, clipped);
        stages.tau = tau;
        // Kutta's third-order step ([`crate::integrator::kutta3_step`]) written out per
        // coordinate, the same operations in the same order (bit for bit the generic
        // step's result): k = (q̇, q̈) at each stage, y2 = y + h/2 k1,
        // y3 = y + h (2 k2 − k1), y + h/6 ((k1 + 4 k2) + k3). The joint-rate half of each
        // slope is the stage state's own rates; k1 + 4 k2 is formed as soon as k2 is known,
        // so that k1 and k2 need not stay live through the third stage.
        let a1 = stages.accel(ts, [w1, w2], &base);
        let y2 = [
            q1 + half_h * w1,
            q2 + half_h * w2,
            w1 + half_h * a1[0],
            w2 + half_h * a1[1],
        ];
        let t2 = base.near(q0, [y2[0], y2[1]]);
        let a2 = stages.accel(ts + half_h, [y2[2], y2[3]], &t2);
        let k14 = [
            w1 + four * y2[2],
            w2 + four * y2[3],
            a1[0] + four * a2[0],
            a1[1] + four * a2[1],
        ];
        let y3 = [
            q1 + h * (two * y2[2] - w1),
            q2 + h * (two * y2[3] - w2),
            w1 + h * (two * a2[0] - a1[0]),
            w2 + h * (two * a2[1] - a1[1]),
        ];
        let t3 = base.near(q0, [y3[0], y3[1]]);
        let a3 = stages.accel(ts + h, [y3[2], y3[3]], &t3);
        state = [
            q1 + sixth_h * (k14[0] + y3[2]),
            q2 + sixth_h * (k14[1] + y3[3]),
            w1 + sixth_h * (k14[2] + a3[0]),
            w2 + sixth_h * (k14[3] + a3[1]),
        ];
        // The next sub-step's trigonometry: rotated from this one's (the joints moved by
        // h·q̇ ≈ 1e-4 rad), except at the period's end, where `sincos` resets any drift.
        let q = [state[0], state[1]];
        trig = if i + 1 < n {
            base.near(q0, q)
        } else {
            Trig::exact(q)
        };
        ts = ts + h;
    }
    PeriodEnd {
        state,
        trig,
        tau: stages.tau,
        saturated,
    }
}

/// The contact force on the tip of one run during one control period: its environment and
/// the surface samples of the period's stage times.
struct Contact<'a> {
    env: &'a Environment,
    /// The environment's schedules over the control period (they step a few times per run).
    steady: SteadySchedules,
    /// The surface sample of the whole period when it does not change over it (a plane
    /// without contact damping and no step of the schedules inside the period).
    fixed: Option<SurfaceSample>,
    /// The contact has damping (then the force depends on the tip's velocity).
    damped: bool,
    /// The surface at the last stage time.
    surface: SurfaceSample,
    /// The shape's offset at that time, m (`surface.x_e` is the schedule's x0 plus it).
    offset: f64,
}

impl<'a> Contact<'a> {
    /// The contact of the period of `n` sub-steps of length `h` from `t`.
    #[inline(always)]
    fn new(env: &'a Environment, t: f64, h: f64, n: usize) -> Self {
        let steady = env.steady_from(t);
        // The last stage time of the period, accumulated as the loop does; the stage times
        // lie in [t, last] (h > 0), so one test here covers all of them.
        let last = (0..n).fold(t, |ts, _| ts + h);
        Self {
            env,
            steady,
            fixed: steady.fixed.filter(|_| h > 0.0 && last < steady.until),
            damped: env.damping != 0.0,
            // Sampled at the first stage time that needs it (a NaN time matches none).
            surface: SurfaceSample {
                t: f64::NAN,
                x_e: f64::NAN,
                k_e: f64::NAN,
                x_e_rate: f64::NAN,
            },
            offset: f64::NAN,
        }
    }

    /// The force f_e at stage time `tt` on the tip at `x` moving at `xd` (read only when the
    /// contact is damped).
    #[inline(always)]
    fn force(&mut self, tt: f64, x: f64, xd: f64) -> f64 {
        let env = self.env;
        env.force_at(self.surface_at(tt), x, xd)
    }

    /// The surface at stage time `tt`.
    #[inline(always)]
    fn surface_at(&mut self, tt: f64) -> &SurfaceSample {
        match self.fixed {
            Some(ref fixed) => fixed,
            _ => {
                if self.surface.t != tt {
                    self.surface = self.env.at_within(&self.steady, tt);
                }
                &self.surface
            }
        }
    }

    /// [`Self::surface_at`], with the shape's offset taken from `shared` (a time and the offset
    /// there of another lane's surface of the same shape) when its time is `tt`, bit for bit;
    /// returns the sample and, unless it is fixed, its time and offset for the next lanes.
    #[inline(always)]
    fn surface_shared(
        &mut self,
        tt: f64,
        shared: Option<(f64, f64)>,
    ) -> (SurfaceSample, Option<(f64, f64)>) {
        if let Some(fixed) = self.fixed {
            return (fixed, None);
        }
        if self.surface.t != tt {
            self.offset = match shared {
                Some((t, offset)) if t.to_bits() == tt.to_bits() => offset,
                _ => self.env.shape.offset(tt),
            };
            self.surface = self.env.at_within_offset(&self.steady, tt, self.offset);
        }
        (self.surface, Some((self.surface.t, self.offset)))
    }
}

/// The contact forces of the lanes of `T`.
trait Contacts<T: Lane> {
    /// True when some lane's contact is damped (the tip velocity is needed).
    fn damped(&self) -> bool;

    /// The forces f_e at stage times `tt` on the tips at `x` moving at `xd`.
    fn force(&mut self, tt: T, x: T, xd: T) -> T;
}

impl Contacts<f64> for Contact<'_> {
    #[inline(always)]
    fn damped(&self) -> bool {
        self.damped
    }

    #[inline(always)]
    fn force(&mut self, tt: f64, x: f64, xd: f64) -> f64 {
        Contact::force(self, tt, x, xd)
    }
}

/// The contacts of the lanes of a multi-lane [`Lane`] type `T`, lane i's the i-th.
struct Lanes<'a, const L: usize> {
    contacts: [Contact<'a>; L],
    /// Some lane's contact is damped.
    damped: bool,
    /// Per lane, the first lane before it whose surface has the same shape, bit for bit: the
    /// shape's offset (a `sin`, and an `exp` on the complex surface) at a stage time both
    /// share is computed once. The tuner's side-by-side runs are one surface at several
    /// stiffnesses.
    same_shape: [Option<usize>; L],
}

impl<'a, const L: usize> Lanes<'a, L> {
    /// The lanes of `contacts`.
    #[inline(always)]
    fn new(contacts: [Contact<'a>; L]) -> Self {
        let shape = |i: usize| contacts.get(i).map(|c| &c.env.shape);
        let same_shape = std::array::from_fn(|i| {
            (0..i).find(|&j| matches!((shape(i), shape(j)), (Some(a), Some(b)) if a.same_bits(b)))
        });
        Self {
            damped: contacts.iter().any(|c| c.damped),
            contacts,
            same_shape,
        }
    }

    /// The lanes' springs when every lane's sample is fixed over the period (a fixed sample
    /// has no damping).
    #[inline(always)]
    fn springs<T: Lane>(&self) -> Option<Springs<T>> {
        let lane = |i: usize| self.contacts.get(i).and_then(|c| c.fixed);
        self.contacts
            .iter()
            .all(|c| c.fixed.is_some())
            .then(|| Springs {
                x_e: T::gather(|i| lane(i).map_or(f64::NAN, |s| s.x_e)),
                k_e: T::gather(|i| lane(i).map_or(f64::NAN, |s| s.k_e)),
            })
    }
}

/// Every lane's contact an undamped spring fixed over the period.
struct Springs<T> {
    /// The surfaces' positions, m.
    x_e: T,
    /// Their stiffnesses, N/m.
    k_e: T,
}

impl<T: Lane> Contacts<T> for Springs<T> {
    #[inline(always)]
    fn damped(&self) -> bool {
        false
    }

    #[inline(always)]
    fn force(&mut self, _tt: T, x: T, _xd: T) -> T {
        spring_force(self.x_e, self.k_e, x)
    }
}

/// Lane by lane: each run's surface and force law are its own. Without damping the force law
/// is computed in the lanes, from each lane's surface sample.
impl<T: Lane, const L: usize> Contacts<T> for Lanes<'_, L> {
    #[inline(always)]
    fn damped(&self) -> bool {
        self.damped
    }

    #[inline(always)]
    fn force(&mut self, tt: T, x: T, xd: T) -> T {
        if self.damped {
            let mut f = x;
            for (i, c) in self.contacts.iter_mut().enumerate() {
                f.set_lane(i, c.force(tt.lane(i), x.lane(i), xd.lane(i)));
            }
            return f;
        }
        let (mut x_e, mut k_e) = (x, x);
        // Per lane, the time and shape offset of its sample at this stage.
        let mut offsets: [Option<(f64, f64)>; L] = [None; L];
        for (i, c) in self.contacts.iter_mut().enumerate() {
            let shared = self
                .same_shape
                .get(i)
                .copied()
                .flatten()
                .and_then(|j| offsets.get(j).copied().flatten());
            let (s, offset) = c.surface_shared(tt.lane(i), shared);
            if let Some(slot) = offsets.get_mut(i) {
                *slot = offset;
            }
            x_e.set_lane(i, s.x_e);
            k_e.set_lane(i, s.k_e);
        }
        spring_force(x_e, k_e, x)
    }
}

/// The right-hand side of the arm's equations of motion during one control period.
struct Stages<'a, T, C> {
    arm: &'a TwoLinkArm,
    /// The contact (of each lane).
    contact: C,
    /// The torque held over the current sub-step, N·m.
    tau: [T; 2],
}

impl<T: Lane, C: Contacts<T>> Stages<'_, T, C> {
    /// The joint accelerations q̈ at stage time `tt` for the joint rates `qd` and the
    /// trigonometry `tr` of the stage's joint angles, under the held torque and the tip's
    /// contact force (the joint-rate half of the state derivative is `qd` itself); NaN where
    /// the inertia matrix is singular.
    ///
    /// The contact force acts along x only, so its joint torque Jᵀ [−f_e, 0] needs J's first
    /// row alone: −f_e ∂x/∂q. (The full product adds ∂y/∂q · 0, which changes nothing but the
    /// sign of a zero: bit for bit the same accelerations.)
    #[inline(always)]
    fn accel(&mut self, tt: T, qd: [T; 2], tr: &Trig<T>) -> [T; 2] {
        let arm = self.arm;
        let x = arm.forward_t(tr)[0];
        let dx_dq = arm.jacobian_row_x_t(tr);
        // The contact's damping is the only use of the tip velocity.
        let xd = if self.contact.damped() {
            dx_dq[0] * qd[0] + dx_dq[1] * qd[1]
        } else {
            T::splat(0.0)
        };
        let fe = self.contact.force(tt, x, xd);
        let tau = self.tau;
        arm.forward_dynamics_lanes(tr, qd, [tau[0] + dx_dq[0] * -fe, tau[1] + dx_dq[1] * -fe])
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::indexing_slicing)] // a failing test is meant to panic
    use super::*;
    use crate::scenario::Scenario;

    #[test]
    fn the_shared_arm_path_is_the_general_one_bit_for_bit() {
        // `advance` takes `substeps_f64::<true>` when the servo's arm is the plant's; the general
        // path reads the servo's own copy. Both must compute the same numbers.
        let env = Scenario::load("stiffness-step").unwrap().environment;
        let Plant::TwoLink(mut shared) =
            Plant::new(PlantKind::TwoLink, 0.29, ServoGains::default()).unwrap()
        else {
            unreachable!("a two-link plant")
        };
        let mut general = shared.clone();
        let (dt, n) = (2e-4, 4_u32);
        let h = dt / f64::from(n);
        for k in 0..2000 {
            // From 3.8 s, across the stiffness step at 4 s (inside a period's stage times).
            let t = 3.8 + f64::from(k) * dt;
            // Into the surface at 0.3 m and out again: contact and free motion.
            let x_d = 0.302 + 0.004 * (20.0 * t).sin();
            shared.substeps_f64::<true>(t, h, n as usize, x_d, 0.0, &env);
            general.substeps_f64::<false>(t, h, n as usize, x_d, 0.0, &env);
            assert_eq!(
                shared.state.map(f64::to_bits),
                general.state.map(f64::to_bits)
            );
            assert_eq!(shared.tau.map(f64::to_bits), general.tau.map(f64::to_bits));
            assert_eq!(shared.trig, general.trig);
        }
        assert!(shared.state.iter().all(|v| v.is_finite()));
    }
}
