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

    /// The schedules evaluated at `t`, for any number of [`Self::force_at`] calls at that time.
    pub fn at(&self, t: f64) -> SurfaceSample {
        SurfaceSample {
            t,
            x_e: self.x_e(t),
            k_e: self.k_e(t),
            x_e_rate: if self.damping == 0.0 {
                0.0
            } else {
                self.x_e_rate(t)
            },
        }
    }

    /// True contact force f_e for the tool at `x` moving at `xd`, N (≥ 0).
    pub fn force(&self, t: f64, x: f64, xd: f64) -> f64 {
        self.force_at(&self.at(t), x, xd)
    }

    /// [`Self::force`] at the instant of `sample` (from [`Self::at`]).
    pub fn force_at(&self, sample: &SurfaceSample, x: f64, xd: f64) -> f64 {
        let pen = x - sample.x_e;
        if pen <= 0.0 {
            return 0.0;
        }
        let spring = sample.k_e * pen;
        let f = if self.damping == 0.0 {
            spring
        } else {
            spring + self.damping * (xd - sample.x_e_rate)
        };
        f.max(0.0)
    }
}

/// The environment's schedules at one instant (the integrator evaluates the force several times
/// at the same stage time; the trig and exp of the surface shapes are then done once).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceSample {
    /// Time, s.
    pub t: f64,
    /// Surface position x_e(t), m.
    pub x_e: f64,
    /// Stiffness k_e(t), N/m.
    pub k_e: f64,
    /// Surface velocity ẋ_e(t), m/s; evaluated only when the contact has damping (f_e depends
    /// on it only then), 0 otherwise.
    pub x_e_rate: f64,
}
