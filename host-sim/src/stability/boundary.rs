//! The stability boundary in the integral gain ki, by D-decomposition of the loop's
//! characteristic equation (eq. 40's denominator, with the derivative roll-off if any).
//!
//! With `P(s) = m s^{λ+2} + b s^{λ+1} + (k + kp k_e) s^λ + kd k_e s^{λ+μ} R(s)`, where
//! `R(s) = 1/(1 + s/ω_r)` is the FOPID's derivative roll-off (`R = 1` for the paper's bare
//! derivative), the characteristic equation divided by `1 + s/ω_r` is `P(s) + ki k_e = 0`
//! (`1 + jω/ω_r` never vanishes, so the division adds no root and removes none on the
//! imaginary axis). A root crosses the imaginary axis at `s = jω` exactly when
//! `ki k_e = −P(jω)`, which needs `Im P(jω) = 0` and `Re P(jω) < 0`; with
//! `(jω)^a = ω^a (cos aπ/2 + j sin aπ/2)` both are explicit. The smallest such ki is where the
//! loop, stable for small ki > 0, first loses stability, and ω is the frequency it then
//! oscillates at. Unlike [`foaic::stability::matignon`], this works for any real λ, μ in (0, 1],
//! not only commensurate ones; the two agree where both apply (tested).

use foaic::stability::LoopParameters;

/// Where the loop crosses the stability boundary as ki grows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// The critical integral gain, 1/s^λ.
    pub ki: f64,
    /// The frequency of the crossing root s = jω, rad/s.
    pub omega: f64,
}

/// Lowest and highest frequency scanned, rad/s, and scan points per decade. The band covers
/// every root of the paper's loops with k_e up to 1e6 N/m (the fastest pole sits near
/// (b + kd k_e)/m ≈ 2e6 rad/s); 200 points per decade resolve sign changes of Im P that are
/// closer than 1 % in ω.
const OMEGA_MIN: f64 = 1e-4;
const OMEGA_MAX: f64 = 1e8;
const POINTS_PER_DECADE: f64 = 200.0;

/// `P(jω)` of the module documentation as (re, im).
fn p_of_j_omega(p: &LoopParameters, omega: f64) -> (f64, f64) {
    let half_pi = std::f64::consts::FRAC_PI_2;
    let term = |coef: f64, a: f64| {
        let mag = coef * omega.powf(a);
        (mag * (a * half_pi).cos(), mag * (a * half_pi).sin())
    };
    // R(jω) = 1/(1 + jω/ω_r) = (1 − jω/ω_r)/(1 + (ω/ω_r)²).
    let (d_re, d_im) = term(p.kd * p.k_e, p.lambda + p.mu);
    let derivative = match p.derivative_rolloff {
        None => (d_re, d_im),
        Some(w) => {
            let x = omega / w;
            let den = 1.0 + x * x;
            ((d_re + d_im * x) / den, (d_im - d_re * x) / den)
        }
    };
    let terms = [
        term(p.m, p.lambda + 2.0),
        term(p.b, p.lambda + 1.0),
        term(p.k + p.kp * p.k_e, p.lambda),
        derivative,
    ];
    terms
        .iter()
        .fold((0.0, 0.0), |acc, t| (acc.0 + t.0, acc.1 + t.1))
}

/// The smallest positive critical ki of `p` (its own `ki` is ignored), or `None` if no ki > 0
/// destabilizes the loop in the scanned band [1e-4, 1e8] rad/s.
pub fn critical_ki(p: &LoopParameters) -> Option<Crossing> {
    if !(p.k_e > 0.0 && p.m > 0.0) {
        return None;
    }
    // Im P relative to |P|: a scale-free function whose sign changes mark Im P = 0.
    let rel_im = |w: f64| {
        let (re, im) = p_of_j_omega(p, w);
        im / re.hypot(im)
    };
    let decades = (OMEGA_MAX / OMEGA_MIN).log10();
    let n = (decades * POINTS_PER_DECADE) as usize;
    let omega_at = |i: usize| OMEGA_MIN * 10f64.powf(i as f64 / POINTS_PER_DECADE);
    let mut best: Option<Crossing> = None;
    let mut w0 = omega_at(0);
    let mut f0 = rel_im(w0);
    for i in 1..=n {
        let w1 = omega_at(i);
        let f1 = rel_im(w1);
        if f0.is_finite() && f1.is_finite() && (f0 <= 0.0) != (f1 <= 0.0) {
            // Bisection in log ω to 1e-12 relative width.
            let (mut a, mut b, mut fa) = (w0, w1, f0);
            while b / a - 1.0 > 1e-12 {
                let mid = (a * b).sqrt();
                let fm = rel_im(mid);
                if (fm <= 0.0) == (fa <= 0.0) {
                    a = mid;
                    fa = fm;
                } else {
                    b = mid;
                }
            }
            let omega = (a * b).sqrt();
            let (re, _) = p_of_j_omega(p, omega);
            let ki = -re / p.k_e;
            if ki > 0.0 && best.is_none_or(|c| ki < c.ki) {
                best = Some(Crossing { ki, omega });
            }
        }
        w0 = w1;
        f0 = f1;
    }
    best
}
