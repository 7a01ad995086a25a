//! Analytic oracles of exact fractional calculus (Riemann–Liouville, lower terminal 0) for
//! unit steps and ramps switched on at t = 0.

/// `Γ(x)` (libm's `tgamma`).
pub fn gamma(x: f64) -> f64 {
    libm::tgamma(x)
}

/// `D^−λ` of the unit step: `t^λ / Γ(1+λ)`.
pub fn integral_of_step(lambda: f64, t: f64) -> f64 {
    t.powf(lambda) / gamma(1.0 + lambda)
}

/// `D^−λ` of the unit ramp `t`: `t^(1+λ) / Γ(2+λ)`.
pub fn integral_of_ramp(lambda: f64, t: f64) -> f64 {
    t.powf(1.0 + lambda) / gamma(2.0 + lambda)
}

/// `D^μ` of the unit step: `t^−μ / Γ(1−μ)` (0 < μ < 1).
pub fn derivative_of_step(mu: f64, t: f64) -> f64 {
    t.powf(-mu) / gamma(1.0 - mu)
}

/// `D^μ` of the unit ramp: `t^(1−μ) / Γ(2−μ)` (0 < μ < 1).
pub fn derivative_of_ramp(mu: f64, t: f64) -> f64 {
    t.powf(1.0 - mu) / gamma(2.0 - mu)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_of_half_is_sqrt_pi() {
        assert!((gamma(0.5) - std::f64::consts::PI.sqrt()).abs() < 1e-14);
        assert!((gamma(5.0) - 24.0).abs() < 1e-12);
    }

    #[test]
    fn orders_one_reduce_to_calculus() {
        // λ = 1: the integral of a step is t; μ → 1 of a ramp is 1.
        assert!((integral_of_step(1.0, 2.0) - 2.0).abs() < 1e-14);
        assert!((integral_of_ramp(1.0, 2.0) - 2.0).abs() < 1e-14);
        assert!((derivative_of_ramp(0.999_999, 3.0) - 1.0).abs() < 1e-5);
    }
}
