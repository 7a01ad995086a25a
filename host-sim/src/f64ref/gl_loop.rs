//! FOAIC (eq. 37) with the *exact* fractional operators: Grünwald–Letnikov with full memory at
//! a fixed fine step, on the ideal plant. Compared with the Oustaloup reference it states the
//! closed-loop cost of the Oustaloup approximation as a number.

use anyhow::{bail, Result};

use super::gl::GrunwaldLetnikov;
use super::problem::{Law, ReferenceProblem};

/// One sample of the GL loop.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GlSample {
    /// Time, s.
    pub t: f64,
    /// Contact force, N.
    pub f_e: f64,
    /// Commanded position, m.
    pub x_d: f64,
}

/// Runs `problem` (must be FOAIC) with GL operators of step `h` (s), recording every
/// `record_every` steps.
///
/// Scheme per step `t_n → t_n + h`: the contact force and `Δf` at `t_n`; `D^−λ Δf` and
/// `D^μ Δf` by GL over the full history (the integral is GL of order −λ itself: the exact
/// operator, which the two Oustaloup realizations both approximate); `u` held over the step;
/// the impedance advanced exactly for held `u` (zero-order hold, 2×2 matrix exponential);
/// the estimator by explicit Euler; the derivative roll-off, if any, exact for held input
/// (one step behind, like every other first-order term here). First order in `h`: run two
/// steps and extrapolate.
///
/// # Errors
/// A law other than FOAIC, or a non-positive step.
pub fn run(problem: &ReferenceProblem, h: f64, record_every: usize) -> Result<Vec<GlSample>> {
    let Law::Foaic {
        gains,
        derivative_rolloff,
        derivative_on_measurement,
        ..
    } = problem.law
    else {
        bail!("the GL loop runs FOAIC only, not {}", problem.law.name());
    };
    if h.is_nan() || h <= 0.0 {
        bail!("step h = {h}: must be > 0");
    }
    let n = (problem.duration / h).round() as usize;
    let mut op_i = GrunwaldLetnikov::new(-gains.lambda, h, n + 1);
    let mut op_d = GrunwaldLetnikov::new(gains.mu, h, n + 1);
    let imp = problem.impedance;
    let est = problem.estimator;
    let zoh = Zoh::new(imp.m, imp.b, imp.k, h);
    let (mut dx, mut dv) = (0.0, 0.0);
    let (mut k_hat, mut x_hat) = (est.k_e0, est.x_e0);
    if let Some(x0) = problem.x0 {
        dx = x0 - (x_hat + problem.f_r.at(0.0) / k_hat);
    }
    let roll_decay = derivative_rolloff.map_or(0.0, |w| (-w * h).exp());
    let mut roll = 0.0;
    let mut out = Vec::with_capacity(n / record_every.max(1) + 1);
    for step in 0..=n {
        let t = step as f64 * h;
        let f_r = problem.f_r.at(t);
        let x = x_hat + f_r / k_hat + dx;
        let pen = x - problem.x_e.at(t);
        let f_e = if pen > 0.0 {
            problem.k_e.at(t) * pen
        } else {
            0.0
        };
        if step % record_every.max(1) == 0 {
            out.push(GlSample { t, f_e, x_d: x });
        }
        let df = f_r - f_e;
        let d_raw = op_d.push(if derivative_on_measurement { -f_e } else { df });
        let d_term = match derivative_rolloff {
            Some(_) => roll,
            None => d_raw,
        };
        let u = gains.kp * df + gains.ki * op_i.push(df) + gains.kd * d_term;
        // The roll-off ω_r/(s + ω_r), exact for a held input.
        roll = roll * roll_decay + (1.0 - roll_decay) * d_raw;
        let err = k_hat * (x - x_hat) - f_e;
        let dk = -est.eta1 * x * err;
        let dxe = err / k_hat * (est.eta1 * x * x_hat + est.eta2);
        k_hat += h * dk;
        x_hat += h * dxe;
        (dx, dv) = zoh.step(dx, dv, u);
    }
    Ok(out)
}

/// Exact zero-order-hold step of `m ẍ + b ẋ + k x = u` over `h` (two real poles).
#[derive(Debug, Clone, Copy)]
struct Zoh {
    phi: [[f64; 2]; 2],
    gamma: [f64; 2],
}

impl Zoh {
    fn new(m: f64, b: f64, k: f64, h: f64) -> Self {
        // Poles s1, s2 of m s² + b s + k (real and distinct for the paper's numbers; the
        // formula below is the exact exponential for that case).
        let disc = (b * b - 4.0 * m * k).max(0.0).sqrt();
        let s1 = (-b + disc) / (2.0 * m);
        let s2 = (-b - disc) / (2.0 * m);
        let (e1, e2) = ((s1 * h).exp(), (s2 * h).exp());
        let d = s1 - s2;
        // e^{Ah} for A = [[0, 1], [−k/m, −b/m]] via Sylvester's formula.
        let phi = [
            [(s1 * e2 - s2 * e1) / d, (e1 - e2) / d],
            [s1 * s2 * (e2 - e1) / d, (s1 * e1 - s2 * e2) / d],
        ];
        // ∫_0^h e^{Aτ} dτ · [0, 1/m]: position part (1/m)[(e1−1)/s1 − (e2−1)/s2]/d,
        // velocity part (1/m)(e1 − e2)/d.
        let gamma = [
            ((e1 - 1.0) / s1 - (e2 - 1.0) / s2) / (d * m),
            (e1 - e2) / (d * m),
        ];
        Self { phi, gamma }
    }

    fn step(&self, x: f64, v: f64, u: f64) -> (f64, f64) {
        let [[a, b], [c, d]] = self.phi;
        (
            a * x + b * v + self.gamma[0] * u,
            c * x + d * v + self.gamma[1] * u,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zoh_matches_the_static_gain_and_the_decay() {
        // Held u for a long time ends at u/k; the velocity decays.
        let z = Zoh::new(0.15, 300.0, 80.0, 1e-3);
        let (mut x, mut v) = (0.0, 0.0);
        for _ in 0..100_000 {
            (x, v) = z.step(x, v, 8.0);
        }
        assert!((x - 0.1).abs() < 1e-9 && v.abs() < 1e-9, "{x} {v}");
    }
}
