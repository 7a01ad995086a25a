//! The classical fourth-order Runge–Kutta step for a fixed-size f64 state, used with several
//! sub-steps inside each control period (the control input is held, zero-order hold).

/// One RK4 step of `ẏ = f(t, y)` from `t` over `h`; returns y(t + h). Local error O(h⁵).
pub fn rk4_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    h: f64,
) -> [f64; N] {
    let add = |a: &[f64; N], k: &[f64; N], s: f64| -> [f64; N] {
        let mut out = *a;
        for (o, kk) in out.iter_mut().zip(k) {
            *o += s * kk;
        }
        out
    };
    let k1 = f(t, y);
    let k2 = f(t + 0.5 * h, &add(y, &k1, 0.5 * h));
    let k3 = f(t + 0.5 * h, &add(y, &k2, 0.5 * h));
    let k4 = f(t + h, &add(y, &k3, h));
    let mut out = *y;
    for (((o, a), (b, c)), d) in out.iter_mut().zip(&k1).zip(k2.iter().zip(&k3)).zip(&k4) {
        *o += h / 6.0 * (a + 2.0 * b + 2.0 * c + d);
    }
    out
}
