//! The Oustaloup approximation of `s^α` (paper eq. 32–33, Xue's N-term form) as a
//! continuous-time state-space cascade, in f64, for the ODE reference.

use anyhow::{ensure, Result};

/// The band and order of an Oustaloup approximation (paper eq. 32–33).
///
/// The paper does not state them; the defaults are FOMCON's: `ω_b = 1e-3 rad/s`,
/// `ω_h = 1e3 rad/s`, `N = 5`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OustaloupBand {
    /// Lower corner `ω_b`, rad/s.
    pub omega_b: f64,
    /// Upper corner `ω_h`, rad/s.
    pub omega_h: f64,
    /// Number of pole/zero pairs `N`.
    pub order: usize,
}

impl Default for OustaloupBand {
    fn default() -> Self {
        Self {
            omega_b: 1e-3,
            omega_h: 1e3,
            order: 5,
        }
    }
}

/// `s^α ≈ K ∏_{k=1..N} (s + ω'_k)/(s + ω_k)` (eq. 32) with, per eq. 33,
/// `ω_u = sqrt(ω_h/ω_b)`, zeros `ω'_k = ω_b ω_u^((2k−1−α)/N)`, poles
/// `ω_k = ω_b ω_u^((2k−1+α)/N)`, `K = ω_h^α`.
///
/// Realized as a cascade of first-order sections, each `(s+z)/(s+p) = 1 + (z−p)/(s+p)` with
/// one state `w' = −p w + v_in`, `v_out = v_in + (z − p) w`; the output is `K v_N`. Each state
/// has the units of the input × s.
#[derive(Debug, Clone, PartialEq)]
pub struct OustaloupContinuous {
    /// Order `α` of the approximated operator `s^α` (negative: integral).
    pub alpha: f64,
    /// Gain `K = ω_h^α`.
    pub gain: f64,
    /// Zeros `ω'_k`, rad/s (positive numbers: the zero sits at `s = −ω'_k`).
    pub zeros: Vec<f64>,
    /// Poles `ω_k`, rad/s (the pole sits at `s = −ω_k`).
    pub poles: Vec<f64>,
}

impl OustaloupContinuous {
    /// Designs the approximation of `s^alpha` over `band`.
    ///
    /// # Errors
    /// A non-finite `alpha`, `|alpha| ≥ 2`, `ω_b ≤ 0`, `ω_h ≤ ω_b` or `N = 0`.
    pub fn new(alpha: f64, band: OustaloupBand) -> Result<Self> {
        ensure!(
            alpha.is_finite() && alpha.abs() < 2.0,
            "alpha = {alpha}: need |alpha| < 2"
        );
        ensure!(
            band.omega_b.is_finite() && band.omega_b > 0.0,
            "omega_b = {}: must be > 0",
            band.omega_b
        );
        ensure!(
            band.omega_h.is_finite() && band.omega_h > band.omega_b,
            "omega_h = {}: must exceed omega_b = {}",
            band.omega_h,
            band.omega_b
        );
        ensure!(band.order > 0, "order N must be >= 1");
        let n = band.order as f64;
        let omega_u = (band.omega_h / band.omega_b).sqrt();
        let corner = |k: usize, sign: f64| {
            band.omega_b * omega_u.powf((2.0 * k as f64 - 1.0 + sign * alpha) / n)
        };
        Ok(Self {
            alpha,
            gain: band.omega_h.powf(alpha),
            zeros: (1..=band.order).map(|k| corner(k, -1.0)).collect(),
            poles: (1..=band.order).map(|k| corner(k, 1.0)).collect(),
        })
    }

    /// Number of states (= `N`).
    pub fn states(&self) -> usize {
        self.poles.len()
    }

    /// Output `K v_N` for the input `v_in` and the cascade states `w` (length `N`).
    pub fn output(&self, input: f64, w: &[f64]) -> f64 {
        let mut v = input;
        for ((z, p), wk) in self.zeros.iter().zip(&self.poles).zip(w) {
            v += (z - p) * wk;
        }
        self.gain * v
    }

    /// Writes `dw/dt` for the input `v_in` and states `w` into `dw`; returns the output.
    pub fn derivative(&self, input: f64, w: &[f64], dw: &mut [f64]) -> f64 {
        let mut v = input;
        for (((z, p), wk), dwk) in self.zeros.iter().zip(&self.poles).zip(w).zip(dw.iter_mut()) {
            *dwk = v - p * wk;
            v += (z - p) * wk;
        }
        self.gain * v
    }

    /// Exact response at `t ≥ 0` to a unit step (`ramp = false`) or unit ramp (`ramp = true`)
    /// applied at t = 0 from rest, by partial fractions of `G(s)/s`:
    /// `K [r_0 + Σ r_k e^(−ω_k t)]`, `r_0 = Π ω'_j/ω_j`,
    /// `r_k = Π_j (ω'_j − ω_k) / (−ω_k Π_{j≠k} (ω_j − ω_k))`; the ramp integrates it.
    /// Needs distinct poles (always true for eq. 33).
    pub fn response_to(&self, t: f64, ramp: bool) -> f64 {
        let r0: f64 = self
            .zeros
            .iter()
            .zip(&self.poles)
            .map(|(z, p)| z / p)
            .product();
        let mut y = if ramp { r0 * t } else { r0 };
        for (k, pk) in self.poles.iter().enumerate() {
            let num: f64 = self.zeros.iter().map(|z| z - pk).product();
            let den: f64 = -pk
                * self
                    .poles
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != k)
                    .map(|(_, pj)| pj - pk)
                    .product::<f64>();
            let rk = num / den;
            y += if ramp {
                rk * (1.0 - (-pk * t).exp()) / pk
            } else {
                rk * (-pk * t).exp()
            };
        }
        self.gain * y
    }

    /// Frequency response `G(jω)` as (magnitude, phase in rad).
    pub fn response(&self, omega: f64) -> (f64, f64) {
        let mut mag = self.gain.abs();
        let mut phase = 0.0;
        for (z, p) in self.zeros.iter().zip(&self.poles) {
            mag *= (omega * omega + z * z).sqrt() / (omega * omega + p * p).sqrt();
            phase += (omega / z).atan() - (omega / p).atan();
        }
        (mag, phase)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mid_band_response_matches_s_to_the_alpha() -> Result<()> {
        for alpha in [-0.5, -0.2, 0.2, 0.5, 0.8] {
            let op = OustaloupContinuous::new(alpha, OustaloupBand::default())?;
            for omega in [0.1, 1.0, 10.0] {
                let (mag, phase) = op.response(omega);
                let db = 20.0 * (mag / omega.powf(alpha)).log10();
                let deg = (phase - alpha * std::f64::consts::FRAC_PI_2).to_degrees();
                // numerics.md: N = 5 over six decades ripples by about 0.5 dB / 5 degrees.
                assert!(db.abs() < 0.6, "alpha {alpha} omega {omega}: {db} dB");
                assert!(deg.abs() < 6.0, "alpha {alpha} omega {omega}: {deg} deg");
            }
        }
        Ok(())
    }

    #[test]
    fn state_space_matches_transfer_function_at_dc() -> Result<()> {
        // At DC each state settles at w = v_in / p, and the output is K prod(z/p).
        let op = OustaloupContinuous::new(0.8, OustaloupBand::default())?;
        let mut w = vec![0.0; op.states()];
        let mut v = 1.0;
        for ((wk, p), z) in w.iter_mut().zip(&op.poles).zip(&op.zeros) {
            *wk = v / p;
            v += (z - p) * *wk;
        }
        let mut dw = vec![0.0; op.states()];
        let y = op.derivative(1.0, &w, &mut dw);
        assert!(dw.iter().all(|d| d.abs() < 1e-9), "{dw:?}");
        let dc: f64 = op.gain
            * op.zeros
                .iter()
                .zip(&op.poles)
                .map(|(z, p)| z / p)
                .product::<f64>();
        assert!((y - dc).abs() < 1e-12 * dc.abs(), "{y} vs {dc}");
        Ok(())
    }
}
