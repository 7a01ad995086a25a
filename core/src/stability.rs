//! Stability checks of the FOAIC loop with ideal position control (Section 4.2), callable from
//! firmware and host. No allocation: polynomials live in fixed arrays.
//!
//! - [`routh_hurwitz`]: the integer-order loop (λ = μ = 1), characteristic polynomial eq. 42,
//!   `m s³ + (b + kd k_e) s² + (k + kp k_e) s + ki k_e`. Routh–Hurwitz: all coefficients > 0 and
//!   `(b + kd k_e)(k + kp k_e) > m ki k_e`. Eq. 43 is the same inequality with `m = 1`; here `m`
//!   is kept (the paper normalises it away, which is only exact for m = 1).
//! - [`matignon`]: the fractional loop, denominator of eq. 40,
//!   `m s^{λ+2} + b s^{λ+1} + (k + kp k_e) s^λ + kd k_e s^{λ+μ} + ki k_e`. With the orders
//!   rational, `λ = a/L`, `μ = c/L`, it is a polynomial in `w = s^q`, `q = 1/L`; Matignon's
//!   theorem (the paper's Lemma 1): stable iff every root `w_i` has `|arg w_i| > qπ/2`. The
//!   margin reported is `min |arg w_i| − qπ/2` (rad; > 0 stable). A root at `w = 0` (ki = 0) is
//!   the marginal case and reported as not stable.

use crate::error::{finite, non_negative, positive, ConfigError};

/// Loop parameters shared by both checks. SI units: `m` kg, `b` N·s/m, `k` and `k_e` N/m,
/// `kp` dimensionless (N/N), `ki` 1/s^λ, `kd` s^μ.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LoopParameters {
    /// Impedance inertia `m`, kg.
    pub m: f64,
    /// Impedance damping `b`, N·s/m.
    pub b: f64,
    /// Impedance stiffness `k`, N/m.
    pub k: f64,
    /// Environment stiffness `k_e`, N/m.
    pub k_e: f64,
    /// Proportional gain `kp`.
    pub kp: f64,
    /// Integral gain `ki`.
    pub ki: f64,
    /// Derivative gain `kd`.
    pub kd: f64,
    /// Integral order `λ` in (0, 1].
    pub lambda: f64,
    /// Derivative order `μ` in (0, 1].
    pub mu: f64,
}

/// Result of a stability check.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Verdict {
    /// The loop is asymptotically stable.
    pub stable: bool,
    /// Routh–Hurwitz: `(b + kd k_e)(k + kp k_e) − m ki k_e` (N²/m²·…; > 0 stable).
    /// Matignon: `min |arg w_i| − qπ/2`, rad (> 0 stable).
    pub margin: f64,
}

fn validate(p: &LoopParameters) -> Result<(), ConfigError> {
    positive(p.m, "m")?;
    positive(p.b, "b")?;
    non_negative(p.k, "k")?;
    positive(p.k_e, "k_e")?;
    non_negative(p.kp, "kp")?;
    non_negative(p.ki, "ki")?;
    non_negative(p.kd, "kd")?;
    for (v, name) in [(p.lambda, "lambda"), (p.mu, "mu")] {
        if !(finite(v, name)? > 0.0 && v <= 1.0) {
            return Err(ConfigError::OutOfRange(name));
        }
    }
    Ok(())
}

/// Routh–Hurwitz on eq. 42 (the integer-order loop, λ = μ = 1; `lambda`, `mu` are ignored).
pub fn routh_hurwitz(p: &LoopParameters) -> Result<Verdict, ConfigError> {
    validate(p)?;
    let a2 = p.b + p.kd * p.k_e;
    let a1 = p.k + p.kp * p.k_e;
    let a0 = p.ki * p.k_e;
    let margin = a2 * a1 - p.m * a0;
    Ok(Verdict {
        stable: a2 > 0.0 && a1 > 0.0 && a0 > 0.0 && margin > 0.0,
        margin,
    })
}

/// Largest denominator accepted for the commensurate order: λ and μ must be multiples of 1/L
/// for some L ≤ this (e.g. 0.5, 0.8, 0.25, 0.05 all are).
pub const MAX_COMMENSURATE_DENOMINATOR: u32 = 20;

/// Highest degree of the polynomial in `w`: `(λ + 2) L ≤ 3 · 20`.
const MAX_DEGREE: usize = 3 * MAX_COMMENSURATE_DENOMINATOR as usize;

/// Smallest `L` with `λ L` and `μ L` integers, to within 1e-6 of the order: the orders usually
/// come from an f32 configuration (0.8f32 is 0.800000011920929 in f64, 1.5e-8 off 4/5), and an
/// order in (0, 1] carries at most 6e-8 of f32 rounding. The test then runs on the rounded
/// orders `a/L`, `c/L`.
fn commensurate_denominator(lambda: f64, mu: f64) -> Option<u32> {
    (1..=MAX_COMMENSURATE_DENOMINATOR).find(|&l| {
        let l = f64::from(l);
        let near = |v: f64| libm::fabs(v * l - libm::round(v * l)) < 1e-6 * l;
        near(lambda) && near(mu)
    })
}

#[derive(Clone, Copy, PartialEq, Debug)]
struct C {
    re: f64,
    im: f64,
}

impl C {
    const fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    fn div(self, o: Self) -> Self {
        let d = o.re * o.re + o.im * o.im;
        Self::new(
            (self.re * o.re + self.im * o.im) / d,
            (self.im * o.re - self.re * o.im) / d,
        )
    }
    fn abs(self) -> f64 {
        libm::hypot(self.re, self.im)
    }
}

/// Roots of the monic polynomial `w^n + c[n−1] w^{n−1} + … + c[0]` (Aberth–Ehrlich iteration).
/// Returns `None` if it did not converge.
fn roots(c: &[f64; MAX_DEGREE + 1], n: usize) -> Option<[C; MAX_DEGREE]> {
    let mut z = [C::new(0.0, 0.0); MAX_DEGREE];
    // Cauchy bound for the starting circle.
    let bound = 1.0 + c.iter().take(n).map(|v| libm::fabs(*v)).fold(0.0, f64::max);
    let radius = libm::fmin(bound, 1e6);
    for (i, zi) in z.iter_mut().take(n).enumerate() {
        let th = 2.0 * core::f64::consts::PI * (i as f64 + 0.25) / n as f64 + 0.4;
        *zi = C::new(radius * 0.5 * libm::cos(th), radius * 0.5 * libm::sin(th));
    }
    let eval = |w: C| -> (C, C) {
        // Horner for p and p'.
        let mut p = C::new(1.0, 0.0);
        let mut dp = C::new(0.0, 0.0);
        for k in (0..n).rev() {
            dp = dp.mul(w).add(p);
            p = p.mul(w).add(C::new(c.get(k).copied().unwrap_or(0.0), 0.0));
        }
        (p, dp)
    };
    for _ in 0..2000 {
        let mut max_step: f64 = 0.0;
        for i in 0..n {
            let zi = z.get(i).copied().unwrap_or(C::new(0.0, 0.0));
            let (p, dp) = eval(zi);
            if p.abs() == 0.0 {
                continue;
            }
            let ratio = p.div(dp);
            let mut sum = C::new(0.0, 0.0);
            for (j, zj) in z.iter().take(n).enumerate() {
                if j != i {
                    sum = sum.add(C::new(1.0, 0.0).div(zi.sub(*zj)));
                }
            }
            let step = ratio.div(C::new(1.0, 0.0).sub(ratio.mul(sum)));
            if !(step.re.is_finite() && step.im.is_finite()) {
                return None;
            }
            if let Some(slot) = z.get_mut(i) {
                *slot = zi.sub(step);
            }
            max_step = libm::fmax(max_step, step.abs() / libm::fmax(zi.abs(), 1e-300));
        }
        if max_step < 1e-14 {
            return Some(z);
        }
    }
    None
}

/// Matignon's test on the denominator of eq. 40. Errors: invalid parameters (named), or
/// `OutOfRange("lambda")` when λ, μ have no common denominator ≤
/// [`MAX_COMMENSURATE_DENOMINATOR`], or `OutOfRange("roots")` if the root finder did not converge.
pub fn matignon(p: &LoopParameters) -> Result<Verdict, ConfigError> {
    validate(p)?;
    let l = commensurate_denominator(p.lambda, p.mu).ok_or(ConfigError::OutOfRange("lambda"))?;
    let lf = f64::from(l);
    let e = |v: f64| libm::round(v * lf) as usize;
    let (el, em) = (e(p.lambda), e(p.mu));
    let n = el + 2 * l as usize;
    // Coefficients by power of w; lowest power: ki k_e at w^0.
    let mut c = [0.0f64; MAX_DEGREE + 1];
    let mut add = |pow: usize, v: f64| {
        if let Some(slot) = c.get_mut(pow) {
            *slot += v;
        }
    };
    add(n, p.m);
    add(el + l as usize, p.b);
    add(el, p.k + p.kp * p.k_e);
    add(el + em, p.kd * p.k_e);
    add(0, p.ki * p.k_e);
    // Monic, and drop zero roots (ki = 0 makes w = 0 a root: marginal).
    let lead = p.m;
    for v in c.iter_mut() {
        *v /= lead;
    }
    let q_half_pi = core::f64::consts::FRAC_PI_2 / lf;
    if c.first().copied().unwrap_or(0.0) == 0.0 {
        return Ok(Verdict {
            stable: false,
            margin: -q_half_pi,
        });
    }
    let z = roots(&c, n).ok_or(ConfigError::OutOfRange("roots"))?;
    let min_arg = z
        .iter()
        .take(n)
        .map(|w| libm::fabs(libm::atan2(w.im, w.re)))
        .fold(f64::INFINITY, f64::min);
    let margin = min_arg - q_half_pi;
    Ok(Verdict {
        stable: margin > 0.0,
        margin,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plane() -> LoopParameters {
        crate::paper::loop_parameters(crate::paper::PaperSurface::Plane, 5000.0)
    }

    #[test]
    fn routh_hurwitz_boundary_is_where_the_inequality_says() {
        // (b + kd ke)(k + kp ke) = m ki ke at the boundary: solve for ki.
        let mut p = plane();
        let ki_crit = (p.b + p.kd * p.k_e) * (p.k + p.kp * p.k_e) / (p.m * p.k_e);
        p.ki = ki_crit * 0.99;
        assert!(routh_hurwitz(&p).unwrap().stable);
        p.ki = ki_crit * 1.01;
        assert!(!routh_hurwitz(&p).unwrap().stable);
    }

    #[test]
    fn matignon_integer_orders_agree_with_routh_hurwitz() {
        // λ = μ = 1: the polynomial in w = s is eq. 42 times s (the s^λ factor): compare verdicts.
        let mut p = plane();
        p.lambda = 1.0;
        p.mu = 1.0;
        let ki_crit = (p.b + p.kd * p.k_e) * (p.k + p.kp * p.k_e) / (p.m * p.k_e);
        for f in [0.5, 0.9, 1.1, 2.0] {
            p.ki = ki_crit * f;
            assert_eq!(
                matignon(&p).unwrap().stable,
                routh_hurwitz(&p).unwrap().stable,
                "factor {f}"
            );
        }
    }

    #[test]
    fn the_papers_gain_sets_are_stable() {
        for (kp, ki, kd, lambda, mu) in [
            (0.85, 0.1, 0.3, 0.5, 0.8),
            (0.95, 0.15, 0.3, 0.5, 0.8),
            (0.9, 0.23, 0.25, 0.8, 0.8),
            (0.96, 0.3, 0.3, 0.6, 0.8),
        ] {
            let p = LoopParameters {
                kp,
                ki,
                kd,
                lambda,
                mu,
                ..plane()
            };
            let v = matignon(&p).unwrap();
            assert!(v.stable && v.margin > 0.0, "{p:?}: {v:?}");
        }
    }

    #[test]
    fn orders_from_an_f32_configuration_are_accepted() {
        // The paper's presets are f32: μ = 0.8f32 is 1.5e-8 off 4/5 in f64. It must be read as
        // 4/5, not rejected as incommensurate.
        let p = crate::paper::loop_parameters(crate::paper::PaperSurface::Sine, 5000.0);
        assert_ne!(p.mu, 0.8);
        assert!(matignon(&p).unwrap().stable);
    }

    #[test]
    fn rejects_incommensurate_orders_and_bad_fields() {
        let p = LoopParameters {
            lambda: 0.123_456,
            ..plane()
        };
        assert_eq!(matignon(&p), Err(ConfigError::OutOfRange("lambda")));
        let p = LoopParameters { mu: 1.5, ..plane() };
        assert_eq!(matignon(&p), Err(ConfigError::OutOfRange("mu")));
        let p = LoopParameters {
            k_e: -1.0,
            ..plane()
        };
        assert_eq!(routh_hurwitz(&p), Err(ConfigError::NotPositive("k_e")));
    }
}
