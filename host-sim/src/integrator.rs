//! Explicit Runge–Kutta steps for a fixed-size f64 state, used with several sub-steps inside
//! each control period (the control input is held, zero-order hold): the classical
//! fourth-order method ([`rk4_step`], four evaluations of the right-hand side) and Kutta's
//! third-order method ([`kutta3_step`], three), which the two-link plant uses.
//!
//! Why three stages suffice for the plant: inside one servo sub-step the torque is held, so
//! the only dynamics the integrator resolves are the arm's own (joint rates of a few rad/s) and
//! the contact spring, ω_c = √(k_e / Λ) ≈ 180 rad/s at 50 000 N/m, i.e. ω_c h ≈ 0.01 at
//! h = 50 µs; the servo's 2000 rad/s loop closes *between* sub-steps. A local error of order
//! (ω_c h)⁴ against (ω_c h)⁵ is then far below every printed figure (measured: the tests of
//! `host-sim/tests/plant.rs` and the integrator section of BENCHMARKS.md).

/// One RK4 step of `ẏ = f(t, y)` from `t` over `h`; returns y(t + h). Local error O(h⁵).
pub fn rk4_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    h: f64,
) -> [f64; N] {
    let k1 = f(t, y);
    let k2 = f(t + 0.5 * h, &axpy(y, &k1, 0.5 * h));
    let k3 = f(t + 0.5 * h, &axpy(y, &k2, 0.5 * h));
    let k4 = f(t + h, &axpy(y, &k3, h));
    let mut out = *y;
    for (((o, a), (b, c)), d) in out.iter_mut().zip(&k1).zip(k2.iter().zip(&k3)).zip(&k4) {
        *o += h / 6.0 * (a + 2.0 * b + 2.0 * c + d);
    }
    out
}

/// One step of Kutta's third-order method (1901) of `ẏ = f(t, y)` from `t` over `h`; returns
/// y(t + h). Local error O(h⁴). Tableau: c = (0, ½, 1), k1 = f(t, y),
/// k2 = f(t + h/2, y + h/2 k1), k3 = f(t + h, y − h k1 + 2h k2),
/// y(t + h) = y + h/6 (k1 + 4 k2 + k3). The two-link plant writes the same operations out per
/// coordinate, in the same order (so bit for bit this step's result), to share its first
/// stage with the servo.
pub fn kutta3_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    h: f64,
) -> [f64; N] {
    let k1 = f(t, y);
    let k2 = f(t + 0.5 * h, &axpy(y, &k1, 0.5 * h));
    let k3 = f(t + h, &kutta3_third(y, &k1, &k2, h));
    kutta3_combine(y, &k1, &k2, &k3, h)
}

/// The third stage's state of Kutta's method, `y − h k1 + 2h k2`.
#[inline(always)]
fn kutta3_third<const N: usize>(y: &[f64; N], k1: &[f64; N], k2: &[f64; N], h: f64) -> [f64; N] {
    let mut y3 = *y;
    for ((o, a), b) in y3.iter_mut().zip(k1).zip(k2) {
        *o += h * (2.0 * b - a);
    }
    y3
}

/// The step of Kutta's method from its three slopes, `y + h/6 (k1 + 4 k2 + k3)`.
#[inline(always)]
fn kutta3_combine<const N: usize>(
    y: &[f64; N],
    k1: &[f64; N],
    k2: &[f64; N],
    k3: &[f64; N],
    h: f64,
) -> [f64; N] {
    let mut out = *y;
    for (((o, a), b), c) in out.iter_mut().zip(k1).zip(k2).zip(k3) {
        *o += h / 6.0 * (a + 4.0 * b + c);
    }
    out
}

/// `a + s·k`.
#[inline(always)]
fn axpy<const N: usize>(a: &[f64; N], k: &[f64; N], s: f64) -> [f64; N] {
    let mut out = *a;
    for (o, kk) in out.iter_mut().zip(k) {
        *o += s * kk;
    }
    out
}
