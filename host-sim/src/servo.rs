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

use crate::arm::{mul2, solve2, TwoLinkArm, Vec2};

/// Gains and limits of the task-space computed-torque loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoGains {
    /// Natural frequency ω_n of the closed tip loop, rad/s (default 800 rad/s ≈ 127 Hz, 40× the
    /// dominant force-loop pole (k + k_e)/b ≈ 17 rad/s of the paper's plane scenario).
    pub omega_n: f64,
    /// Damping ratio ζ (default 1, critically damped).
    pub zeta: f64,
    /// Joint torque limits |τ_i| ≤ τ_max,i, N·m (default 400 N·m: the 100 N of the robustness
    /// scenarios at a lever of ≈ 1 m plus gravity ≈ 30 N·m leave a wide margin).
    pub torque_limit: Vec2,
    /// Servo updates (torque recomputed, then held) per control period (default 4: 20 kHz).
    pub substeps: usize,
}

impl Default for ServoGains {
    fn default() -> Self {
        Self { omega_n: 800.0, zeta: 1.0, torque_limit: [400.0, 400.0], substeps: 4 }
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
        let arm = &self.arm;
        let kp = self.gains.omega_n * self.gains.omega_n;
        let kd = 2.0 * self.gains.zeta * self.gains.omega_n;
        let p = arm.forward(q);
        let j = arm.jacobian(q);
        let pd = mul2(&j, qd);
        let a = [
            a_d + kd * (v_d - pd[0]) + kp * (x_d - p[0]),
            kd * (0.0 - pd[1]) + kp * (self.y_hold - p[1]),
        ];
        let jdqd = arm.jacobian_dot_qd(q, qd);
        // Away from the singularities (the workspace keeps q2 within 100°–125°) J is invertible;
        // at a singularity the loop falls back to gravity compensation only.
        let qdd = solve2(&j, [a[0] - jdqd[0], a[1] - jdqd[1]]).unwrap_or([0.0, 0.0]);
        let mq = mul2(&arm.inertia(q), qdd);
        let c = arm.coriolis(q, qd);
        let g = arm.gravity(q);
        let mut tau = [mq[0] + c[0] + g[0], mq[1] + c[1] + g[1]];
        let mut clipped = false;
        for (t, lim) in tau.iter_mut().zip(self.gains.torque_limit) {
            if t.abs() > lim {
                *t = t.clamp(-lim, lim);
                clipped = true;
            }
        }
        (tau, clipped)
    }
}
