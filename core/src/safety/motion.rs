//! A set-point follower with bounded velocity and acceleration: the commanded position moves
//! toward a target so that `|Δx/T| ≤ v_max` and `|Δ²x/T²| ≤ a_max` hold on every sample. The
//! set-point shaping of `x_d` and every protective retraction use it, so that the command stays
//! continuous in position and velocity when the supervisor switches from one to the other.
//!
//! # Rule (one sample, one approximate square root)
//!
//! With the follower at `x` moving at `v`, the target at `r` moving at `v_r` (its last change
//! over `T`, clamped to `±v_max`) and `e = r − x`:
//!
//! 1. the velocities reachable in one sample are `[v − a_max T, v + a_max T]`, intersected
//!    with `[−v_max, v_max]` (when `|v| > v_max`, after a switch to tighter limits, the range
//!    is the one step of `a_max T` back toward the bound);
//! 2. if `e/T` is reachable and within `a_max T` of `v_r` (the next sample can match the
//!    target's velocity), land: `x = r`, `v = e/T`;
//! 3. otherwise aim at the velocity relative to the target from which the discrete braking
//!    profile `w, w − a T, w − 2 a T, …` stops exactly within the remaining error
//!    `d = |e − v_r T|`: `w(d) = √((aT/2)² + 2 a d) − aT/2` (the root of `w²/(2a) + w T/2 = d`),
//!    but never more than `d/T`; `v = v_r ± w(d)`, clamped to `±v_max` and to the reachable range.
//!
//! The square root is [`sqrt_below`]: a bit-level first guess and one Newton step, then the
//! quotient `q / y`, which lies below `√q` (relative error under 1e-3): a braking speed a
//! little too low never overshoots, and it is some 10 instructions on a Cortex-M4F where
//! `libm::sqrtf` is software (about 150).
//!
//! A still target is reached in the time-optimal time (within a sample) without overshoot
//! beyond f32 rounding; a target moving slower than `v_max` with an acceleration below `a_max`
//! is followed with a lag of about one f32 ulp. (A square-root-free rule that compares
//! `w²/(2a)` with the error was tried first: near the goal, where a T² is a few ulps of the
//! position, it settles into a limit cycle of ±0.5 µm or stalls short of the goal.)

use super::{larger, smaller};
use crate::error::{positive, ConfigError};

/// Limits of a [`Follower`]: `v_max` (m/s) and `a_max` (m/s²), for sample period `T` (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Follower {
    v_max: f32,
    /// `a_max T`, the largest velocity change per sample, m/s.
    dv: f32,
    t: f32,
    inv_t: f32,
    /// `a_max T / 2`, m/s.
    half_dv: f32,
    /// `(a_max T / 2)²`, m²/s².
    half_dv_sq: f32,
    /// `2 a_max`, m/s².
    two_a: f32,
}

/// State of a [`Follower`]: position (m), velocity (m/s) and the last target (m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FollowerState {
    /// Position of the follower, m.
    pub x: f32,
    /// Velocity of the follower, m/s.
    pub v: f32,
    /// The target of the last sample, m.
    pub target: f32,
}

impl FollowerState {
    /// At rest at `x`, with the target there.
    pub fn at_rest(x: f32) -> Self {
        Self {
            x,
            v: 0.0,
            target: x,
        }
    }
}

impl Follower {
    /// Validates `v_max > 0`, `a_max > 0`, `sample_period > 0` (each error names the field it
    /// is given: `velocity_field`, `acceleration_field`, `"sample_period"`).
    pub fn new(
        v_max: f32,
        a_max: f32,
        sample_period: f32,
        velocity_field: &'static str,
        acceleration_field: &'static str,
    ) -> Result<Self, ConfigError> {
        let v = positive(v_max.into(), velocity_field)?;
        let a = positive(a_max.into(), acceleration_field)?;
        let t = positive(sample_period.into(), "sample_period")?;
        Ok(Self {
            v_max: v as f32,
            dv: (a * t) as f32,
            t: t as f32,
            inv_t: (1.0 / t) as f32,
            half_dv: (0.5 * a * t) as f32,
            half_dv_sq: (0.25 * a * a * t * t) as f32,
            two_a: (2.0 * a) as f32,
        })
    }

    /// The velocity limit, m/s.
    pub fn max_velocity(&self) -> f32 {
        self.v_max
    }

    /// The largest velocity change in one sample, `a_max T`, m/s.
    pub fn max_velocity_step(&self) -> f32 {
        self.dv
    }

    /// One sample toward `target` (m, finite): returns the new position.
    #[inline(always)]
    pub fn step(&self, st: &mut FollowerState, target: f32) -> f32 {
        self.step_landed(st, target).0
    }

    /// [`Follower::step`], also saying whether the follower landed on the target (rule 2:
    /// the new position is `target` exactly) or was limited (`false`; rule 3).
    #[inline(always)]
    pub fn step_landed(&self, st: &mut FollowerState, target: f32) -> (f32, bool) {
        let v_r = super::limit_magnitude((target - st.target) * self.inv_t, self.v_max);
        st.target = target;
        let e = target - st.x;
        let v = st.v;
        let hi = smaller(v + self.dv, larger(self.v_max, v - self.dv));
        let lo = larger(v - self.dv, smaller(-self.v_max, v + self.dv));
        let land = e * self.inv_t;
        if land >= lo && land <= hi && (land - v_r).abs() <= self.dv {
            st.x = target;
            st.v = land;
            return (target, true);
        }
        let ahead = e - v_r * self.t;
        let d = ahead.abs();
        let w = smaller(
            sqrt_below(self.half_dv_sq + self.two_a * d) - self.half_dv,
            d * self.inv_t,
        );
        let aim = if ahead >= 0.0 { v_r + w } else { v_r - w };
        let c = smaller(
            larger(smaller(larger(aim, -self.v_max), self.v_max), lo),
            hi,
        );
        st.v = c;
        st.x += c * self.t;
        (st.x, false)
    }

    /// Where the follower would stop if it braked at `a_max` from now, m.
    #[inline]
    pub fn stopping_point(&self, st: &FollowerState) -> f32 {
        st.x + st.v * st.v.abs() / self.two_a
    }

    /// Follows a command that is not shaped: `x = x_d`, `v` its change over `T` (not
    /// clamped: whoever switches to [`Follower::step`] from here clamps it to its limits, and
    /// sets the target), so that the follower starts from the command's own motion.
    #[inline(always)]
    pub fn track(&self, st: &mut FollowerState, x_d: f32) {
        st.v = (x_d - st.x) * self.inv_t;
        st.x = x_d;
    }
}

/// `√q` for `q ≥ 0`, from below: relative error under 1e-3 (0 for `q = 0`). A first guess
/// from the exponent bits (within 4 %), one Newton step (which lands above `√q`, by under
/// 1e-3), then `q / y`, which lies as far below. Never NaN for `q ≥ 0`; `q` is a sum of
/// non-negative terms here.
#[inline]
pub fn sqrt_below(q: f32) -> f32 {
    if !(q > 0.0) {
        return 0.0;
    }
    let y0 = f32::from_bits((q.to_bits() >> 1) + 0x1fbd_1df5);
    let y1 = 0.5 * (y0 + q / y0);
    q / y1
}
