//! The environment along the contact axis: a unilateral spring (optionally spring-damper, the
//! paper's eq. 5/6) whose position x_e(t) and stiffness k_e(t) follow schedules.
//!
//! f_e = k_e(t)·(x − x_e(t)) + c_e·(ẋ − ẋ_e(t)) while x > x_e(t), clamped at ≥ 0 (a surface
//! pushes, never pulls); f_e = 0 otherwise. Positive f_e presses the tool: the force on the arm
//! is −f_e along x.

use crate::surface::{Schedule, SurfaceShape};

/// A contact surface with its schedules.
#[derive(Debug, Clone, PartialEq)]
pub struct Environment {
    /// Base position x0 of the surface and its steps, m.
    pub position: Schedule,
    /// Time-varying offset added to the base position.
    pub shape: SurfaceShape,
    /// Stiffness k_e and its steps, N/m.
    pub stiffness: Schedule,
    /// Damping c_e of the contact, N·s/m (0 = the pure spring of eq. 6).
    pub damping: f64,
}

impl Environment {
    /// Surface position x_e(t), m.
    pub fn x_e(&self, t: f64) -> f64 {
        self.position.at(t) + self.shape.offset(t)
    }

    /// Surface velocity ẋ_e(t) between steps, m/s.
    pub fn x_e_rate(&self, t: f64) -> f64 {
        self.shape.rate_of_change(t)
    }

    /// Stiffness k_e(t), N/m.
    pub fn k_e(&self, t: f64) -> f64 {
        self.stiffness.at(t)
    }

    /// True contact force f_e for the tool at `x` moving at `xd`, N (≥ 0).
    pub fn force(&self, t: f64, x: f64, xd: f64) -> f64 {
        let pen = x - self.x_e(t);
        if pen <= 0.0 {
            return 0.0;
        }
        let f = self.k_e(t) * pen + self.damping * (xd - self.x_e_rate(t));
        f.max(0.0)
    }
}
