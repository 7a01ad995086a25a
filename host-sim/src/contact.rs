//! The environment along the contact axis: a unilateral spring (optionally spring-damper, the
//! paper's eq. 5/6) whose position x_e(t) and stiffness k_e(t) follow schedules.
//!
//! f_e = k_e(t)·(x − x_e(t)) + c_e·(ẋ − ẋ_e(t)) while x > x_e(t), clamped at ≥ 0 (a surface
//! pushes, never pulls); f_e = 0 otherwise. Positive f_e presses the tool: the force on the arm
//! is −f_e along x.

use crate::lanes::Lane;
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
    #[inline]
    pub fn x_e(&self, t: f64) -> f64 {
        self.position.at(t) + self.shape.offset(t)
    }

    /// Surface velocity ẋ_e(t) between steps, m/s.
    #[inline]
    pub fn x_e_rate(&self, t: f64) -> f64 {
        self.shape.rate_of_change(t)
    }

    /// Stiffness k_e(t), N/m.
    #[inline]
    pub fn k_e(&self, t: f64) -> f64 {
        self.stiffness.at(t)
    }

    /// The schedules evaluated at `t`, for any number of [`Self::force_at`] calls at that time.
    #[inline]
    pub fn at(&self, t: f64) -> SurfaceSample {
        self.sample(t, self.position.at(t), self.k_e(t), self.shape.offset(t))
    }

    /// The sample at `t` given the position schedule's `x0`, the stiffness `k_e` and the
    /// shape's `offset` there (`x_e = x0 + offset`, as [`Self::x_e`] adds them).
    #[inline(always)]
    fn sample(&self, t: f64, x0: f64, k_e: f64, offset: f64) -> SurfaceSample {
        SurfaceSample {
            t,
            x_e: x0 + offset,
            k_e,
            x_e_rate: if self.damping == 0.0 {
                0.0
            } else {
                self.x_e_rate(t)
            },
        }
    }

    /// The schedules at `t` and the stretch of time from `t` on over which they hold (until
    /// the next step of either), for [`Self::at_within`].
    pub fn steady_from(&self, t: f64) -> SteadySchedules {
        let (x0, next_x0) = self.position.at_and_next(t);
        let (k_e, next_k_e) = self.stiffness.at_and_next(t);
        let fixed = matches!(self.shape, SurfaceShape::Plane) && self.damping == 0.0;
        SteadySchedules {
            from: t,
            until: next_x0.min(next_k_e),
            x0,
            k_e,
            fixed: fixed.then(|| self.sample(t, x0, k_e, self.shape.offset(t))),
        }
    }

    /// [`Self::at`] for a `t` inside the stretch of `steady` without looking the schedules up
    /// again (the surface's shape is still evaluated at `t`); outside it, looked up as
    /// [`Self::at`] does.
    /// The same sample bit for bit either way. The plant evaluates the surface at every stage
    /// time of its integrator, eight times per control period, while a step falls in a period
    /// only a few times per run.
    #[inline(always)]
    pub fn at_within(&self, steady: &SteadySchedules, t: f64) -> SurfaceSample {
        self.at_within_offset(steady, t, self.shape.offset(t))
    }

    /// [`Self::at_within`] given the shape's offset at `t` (`offset` = `self.shape.offset(t)`,
    /// computed once for the side-by-side plants whose surfaces have the same shape): the same
    /// sample bit for bit.
    #[inline(always)]
    pub fn at_within_offset(&self, steady: &SteadySchedules, t: f64, offset: f64) -> SurfaceSample {
        let (x0, k_e) = if steady.from <= t && t < steady.until {
            (steady.x0, steady.k_e)
        } else {
            (self.position.at(t), self.k_e(t))
        };
        self.sample(t, x0, k_e, offset)
    }

    /// True contact force f_e for the tool at `x` moving at `xd`, N (≥ 0).
    pub fn force(&self, t: f64, x: f64, xd: f64) -> f64 {
        self.force_at(&self.at(t), x, xd)
    }

    /// [`Self::force`] at the instant of `sample` (from [`Self::at`]).
    #[inline]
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
        // max(f, 0) by one comparison: a NaN gives 0, as `f64::max` would, and f is never −0
        // (a spring k_e·pen with pen > 0, plus a damping term), so no zero's sign differs.
        if f > 0.0 {
            f
        } else {
            0.0
        }
    }
}

/// [`Environment::force_at`] of contacts without damping, lane by lane: the surfaces at
/// `x_e` (m) of stiffness `k_e` (N/m) against tools at `x` (m); the same operations, so the
/// same bits in each lane.
#[inline(always)]
pub fn spring_force<T: Lane>(x_e: T, k_e: T, x: T) -> T {
    let zero = T::splat(0.0);
    let pen = x - x_e;
    let f = k_e * pen;
    T::select(pen.le(zero), zero, T::select(f.gt(zero), f, zero))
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

/// The step schedules of an [`Environment`] over a stretch of time in which neither steps
/// (from [`Environment::steady_from`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadySchedules {
    /// Start of the stretch, s.
    pub from: f64,
    /// End of the stretch (exclusive): the next step of either schedule, s (∞ if none).
    pub until: f64,
    /// Base position x0 of the surface over the stretch, m.
    pub x0: f64,
    /// Stiffness k_e over the stretch, N/m.
    pub k_e: f64,
    /// For a plane without contact damping, the one sample of the whole stretch (its `t` is
    /// `from`): only the time differs between the stretch's samples.
    pub fixed: Option<SurfaceSample>,
}
