//! The inner position loop of the two-link arm: task-space computed torque that tracks the
//! commanded x_d along the contact axis and holds the line y = y_0, with joint torque limits.
//!
//! ```text
//! a   = [ẍ_d, 0] + K_d ([ẋ_d, 0] − ṗ) + K_p ([x_d, y_0] − p)       (desired tip acceleration)
//! q̈*  = J(q)⁻¹ (a − J̇ q̇)
//! τ   = clamp(M0(q) q̈* + C0(q, q̇) q̇ + G0(q), ±τ_max)
//! ```
//! With K_p = ω_n², K_d = 2 ζ ω_n each tip coordinate behaves as a critically damped
//! second-order system of natural frequency ω_n while the torques stay inside the limits. The
//! contact force is *not* fed forward (the loop does not trust the force sensor): it acts as a
//! disturbance that the stiffness K_p·Λ (Λ the task-space inertia, about 1–2 kg here) resists;
//! with ω_n = 800 rad/s that is ≈ 6·10⁵–1.3·10⁶ N/m against k_e = 5000 N/m, a tracking error
//! below 1 % of the penetration that the outer force loop removes.
//!
//! The law itself ([`ServoLaw`]) is generic over [`Lane`]: one servo on `f64`, or the servos of
//! several runs side by side on [`crate::lanes::F64x2`].

use crate::arm::{mul2, solve2_lanes, Trig, TwoLinkArm, Vec2};
use crate::lanes::Lane;

/// Gains and limits of the task-space computed-torque loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoGains {
    /// Natural frequency ω_n of the closed tip loop, rad/s. Default 2000 rad/s (≈ 320 Hz): the
    /// fast pole b/m of the paper's impedance model, 100× its dominant force-loop pole
    /// (k + k_e)/b ≈ 17 rad/s. Measured: at 800 rad/s the plane runs stay close to the ideal
    /// plant but the FOAIC derivative term (high-frequency gain k_d ω_h^μ ≈ 75) makes the loop
    /// ring far longer after a 10× stiffness jump.
    pub omega_n: f64,
    /// Damping ratio ζ (default 1, critically damped).
    pub zeta: f64,
    /// Joint torque limits |τ_i| ≤ τ_max,i, N·m; a command beyond them is scaled down as a
    /// whole. Default 2000 N·m: in steady contact the paper's scenarios need < 300 N·m (100 N at
    /// a ≈ 1 m lever plus ≈ 30 N·m of gravity); the limit binds only in the first milliseconds
    /// of FOAIC's derivative kick (up to ≈ 6000 N·m unlimited) and at reference steps.
    pub torque_limit: Vec2,
    /// Bound on the set-point velocity fed forward, m/s (default 0.5 m/s, a tool speed the arm
    /// can reach). A step of x_r (f_r steps change x_r = x̂_e + f_r/k̂_e in one sample) would
    /// otherwise feed forward an impulse of tens of m/s.
    pub max_feedforward_speed: f64,
    /// Servo updates (torque recomputed, then held, one step of the plant's integrator
    /// each) per control period
    /// (default 4: 20 kHz, ω_n h = 0.1). Measured against 8: every paper scenario's FOAIC
    /// metrics change by < 0.5 %, except force-step's MAE (2.6 %, torque-saturated transient).
    pub substeps: usize,
}

impl Default for ServoGains {
    fn default() -> Self {
        Self {
            omega_n: 2000.0,
            zeta: 1.0,
            torque_limit: [2000.0, 2000.0],
            max_feedforward_speed: 0.5,
            substeps: 4,
        }
    }
}

/// The computed-torque inner loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskSpaceServo {
    /// The arm model used by the loop (the same as the plant: exact model knowledge).
    pub arm: TwoLinkArm,
    /// Gains and limits.
    pub gains: ServoGains,
    /// The line y = y_0 held by the loop, m.
    pub y_hold: f64,
}

impl TaskSpaceServo {
    /// Joint torques for state (q, q̇) and the set-point x_d (m) moving at v_d (m/s) with
    /// acceleration a_d (m/s²); the flag is true when a torque limit clipped the command.
    pub fn torque(&self, q: Vec2, qd: Vec2, x_d: f64, v_d: f64, a_d: f64) -> (Vec2, bool) {
        self.torque_t(&Trig::new(q), qd, x_d, v_d, a_d)
    }

    /// [`Self::torque`] from the precomputed trigonometry of q.
    #[inline(always)]
    pub fn torque_t(&self, tr: &Trig, qd: Vec2, x_d: f64, v_d: f64, a_d: f64) -> (Vec2, bool) {
        self.torque_with(&self.arm, tr, qd, x_d, v_d, a_d)
    }

    /// [`Self::torque_t`] with the servo's arm model passed in (the plant passes its own copy
    /// when the two are equal, so that their common terms are computed once).
    #[inline(always)]
    pub fn torque_with(
        &self,
        arm: &TwoLinkArm,
        tr: &Trig,
        qd: Vec2,
        x_d: f64,
        v_d: f64,
        a_d: f64,
    ) -> (Vec2, bool) {
        self.law().torque(arm, tr, qd, x_d, v_d, a_d)
    }

    /// The gains and limits of the law as it evaluates them.
    #[inline(always)]
    pub fn law(&self) -> ServoLaw<f64> {
        ServoLaw {
            kp: self.gains.omega_n * self.gains.omega_n,
            kd: 2.0 * self.gains.zeta * self.gains.omega_n,
            y_hold: self.y_hold,
            torque_limit: self.gains.torque_limit,
        }
    }
}

/// The computed-torque law with its gains in [`Lane`] numbers (from [`TaskSpaceServo::law`],
/// or [`ServoLaw::lanes`] for several servos side by side).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoLaw<T> {
    /// Stiffness K_p = ω_n², 1/s².
    pub kp: T,
    /// Damping K_d = 2 ζ ω_n, 1/s.
    pub kd: T,
    /// The line y = y_0 held, m.
    pub y_hold: T,
    /// Joint torque limits, N·m.
    pub torque_limit: [T; 2],
}

impl ServoLaw<f64> {
    /// `v` in every gain and limit.
    pub const fn splat(v: f64) -> Self {
        Self {
            kp: v,
            kd: v,
            y_hold: v,
            torque_limit: [v, v],
        }
    }
}

impl<T: Lane> ServoLaw<T> {
    /// The laws `laws` side by side, lane i holding law i's (NaN in lanes beyond them).
    #[inline(always)]
    pub fn lanes(laws: &[ServoLaw<f64>]) -> Self {
        let lane = |i: usize| laws.get(i).copied().unwrap_or(ServoLaw::splat(f64::NAN));
        Self {
            kp: T::gather(|i| lane(i).kp),
            kd: T::gather(|i| lane(i).kd),
            y_hold: T::gather(|i| lane(i).y_hold),
            torque_limit: [
                T::gather(|i| lane(i).torque_limit[0]),
                T::gather(|i| lane(i).torque_limit[1]),
            ],
        }
    }

    /// [`TaskSpaceServo::torque_with`] lane by lane: the torques and, per lane, whether a
    /// torque limit clipped the command.
    #[inline(always)]
    pub fn torque(
        &self,
        arm: &TwoLinkArm,
        tr: &Trig<T>,
        qd: [T; 2],
        x_d: T,
        v_d: T,
        a_d: T,
    ) -> ([T; 2], T::Mask) {
        let (kp, kd) = (self.kp, self.kd);
        let tr = *tr;
        let p = arm.forward_t(&tr);
        let j = arm.jacobian_t(&tr);
        let pd = mul2(&j, qd);
        let a = [
            a_d + kd * (v_d - pd[0]) + kp * (x_d - p[0]),
            kd * (T::splat(0.0) - pd[1]) + kp * (self.y_hold - p[1]),
        ];
        let jdqd = arm.jacobian_dot_qd_t(&tr, qd);
        // Away from the singularities (the workspace keeps q2 within 100°–125°) J is invertible;
        // at a singularity the loop falls back to gravity compensation only.
        let qdd = solve2_lanes(&j, [a[0] - jdqd[0], a[1] - jdqd[1]], 0.0);
        let mq = mul2(&arm.inertia_t(&tr), qdd);
        let c = arm.coriolis_t(&tr, qd);
        let g = arm.gravity_t(&tr);
        let tau = [mq[0] + c[0] + g[0], mq[1] + c[1] + g[1]];
        // Scale the whole vector (not each joint alone) so a saturated command keeps its
        // direction in joint space: clipping one joint would trade x tracking for y drift.
        // max(1, |τ1|/lim1, |τ2|/lim2) by comparisons: a NaN ratio loses each of them, as it
        // would in `f64::max`.
        let [lim1, lim2] = self.torque_limit;
        let one = T::splat(1.0);
        let (r1, r2) = (tau[0].abs() / lim1, tau[1].abs() / lim2);
        let ratio = T::select(r1.gt(one), r1, one);
        let ratio = T::select(r2.gt(ratio), r2, ratio);
        let clipped = ratio.gt(one);
        let tau = T::where_else(clipped, || [tau[0] / ratio, tau[1] / ratio], tau);
        (tau, clipped)
    }
}
