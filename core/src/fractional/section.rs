//! One first-order discrete section `H(z) = g (1 − z_d z⁻¹)/(1 − p_d z⁻¹)`, stored with its
//! pole and zero as distances from 1, and stepped in f32: the building block of every
//! Oustaloup cascade, of the split integral and of the derivative roll-off.
//!
//! # Why distances from 1
//!
//! The slow corners of an Oustaloup design sit extremely close to z = 1: ω_b = 1e-3 rad/s at
//! T = 0.2 ms gives `1 − p = 2e-7`, below half an f32 ulp of 1 (6e-8 relative). Storing `p` in
//! f32 would round such a pole onto (or beyond) the unit circle. Stored as `d_p = 1 − p`
//! (computed in f64 from the corner frequency, never by subtracting), it keeps about 7
//! significant digits however slow the corner is.
//!
//! # Realized form
//!
//! `H = g (1 + e z⁻¹/(1 − p_d z⁻¹))` with `e = d_z − d_p` (= p_d − z_d), i.e. per sample
//!
//! ```text
//! y[n]   = g (u[n] + x[n])
//! x[n+1] = x[n] − d_p x[n] + e u[n]
//! ```
//!
//! three multiplies and three adds, one f32 state. The state `x` stays of the order of the
//! input (its DC value is `e/d_p · u`, the pole/zero ratio of one section minus one), so there
//! is no large internal gain even when the whole cascade has a gain of 10^±3.

use super::response::Complex;

/// A first-order section in distance-from-1 form (see the module docs). `Copy`, immutable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Gain `g` (dimensionless, or the operator's units for the first section).
    pub(crate) gain: f32,
    /// Pole distance `d_p = 1 − p_d`, in (0, 2) for a stable section.
    pub(crate) pole_distance: f32,
    /// Feed coefficient `e = d_z − d_p` (zero distance minus pole distance).
    pub(crate) feed: f32,
}

impl Section {
    /// The identity section (g = 1, e = 0; the pole distance 1 places its unused pole at 0).
    pub(crate) const IDENTITY: Self = Self {
        gain: 1.0,
        pole_distance: 1.0,
        feed: 0.0,
    };

    /// Tustin image of `gain_share · (s + zero)/(s + pole)` under `s = κ (1 − z⁻¹)/(1 + z⁻¹)`
    /// (`zero`, `pole` in rad/s, ≥ 0 and > 0; `kappa` in 1/s, = 2/T for plain Tustin).
    ///
    /// `d_z = 2 zero/(κ + zero)`, `d_p = 2 pole/(κ + pole)`, `g = gain_share (κ + zero)/(κ + pole)`
    /// and `e = 2 κ (zero − pole)/((κ + zero)(κ + pole))`, all in f64 and without cancellation.
    pub(crate) fn tustin(zero: f64, pole: f64, kappa: f64, gain_share: f64) -> Self {
        let kz = kappa + zero;
        let kp = kappa + pole;
        Self {
            gain: (gain_share * kz / kp) as f32,
            pole_distance: (2.0 * pole / kp) as f32,
            feed: (2.0 * kappa * (zero - pole) / (kz * kp)) as f32,
        }
    }

    /// Tustin image of the unit-DC-gain low-pass `ω_r/(s + ω_r)` (`corner` ω_r in rad/s): zero
    /// at z = −1 (`d_z = 2`), `g = ω_r/(κ + ω_r)`, `d_p = 2 ω_r/(κ + ω_r)`.
    pub(crate) fn tustin_lowpass(corner: f64, kappa: f64) -> Self {
        let kp = kappa + corner;
        let dp = 2.0 * corner / kp;
        Self {
            gain: (corner / kp) as f32,
            pole_distance: dp as f32,
            feed: (2.0 - dp) as f32,
        }
    }

    /// One sample: returns `y[n]` and advances the state `x` (see the module docs).
    #[inline(always)]
    pub(crate) fn step(&self, x: &mut f32, u: f32) -> f32 {
        let y = self.gain * (u + *x);
        *x = *x - self.pole_distance * *x + self.feed * u;
        y
    }

    /// The same recursion in f64 on the same (f32-stored) coefficients: the reference the f32
    /// realization is tested against.
    #[inline(always)]
    pub(crate) fn step_f64(&self, x: &mut f64, u: f64) -> f64 {
        let y = f64::from(self.gain) * (u + *x);
        *x = *x - f64::from(self.pole_distance) * *x + f64::from(self.feed) * u;
        y
    }

    /// Realized pole `p_d = 1 − d_p` (z-plane, real), computed in f64 from the stored distance.
    pub(crate) fn pole(&self) -> f64 {
        1.0 - f64::from(self.pole_distance)
    }

    /// Realized zero `z_d = 1 − d_z = 1 − d_p − e` (z-plane, real).
    pub(crate) fn zero(&self) -> f64 {
        1.0 - f64::from(self.pole_distance) - f64::from(self.feed)
    }

    /// State `x` at rest under the constant input `u`, and the section's output there:
    /// `x = e u / d_p`, `y = g u d_z / d_p`.
    pub(crate) fn equilibrium(&self, u: f64) -> (f64, f64) {
        let dp = f64::from(self.pole_distance);
        let x = f64::from(self.feed) * u / dp;
        (x, f64::from(self.gain) * (u + x))
    }

    /// `H(e^{jθ})` of the realized section, θ = ω T in rad, evaluated in f64 with
    /// `1 − (1 − d) e^{−jθ} = 2 sin²(θ/2) + d cos θ + j (1 − d) sin θ` (no cancellation near θ = 0).
    pub(crate) fn response(&self, theta: f64) -> Complex {
        let s2 = 2.0 * libm::pow(libm::sin(0.5 * theta), 2.0);
        let (sin, cos) = (libm::sin(theta), libm::cos(theta));
        let dp = f64::from(self.pole_distance);
        let dz = dp + f64::from(self.feed);
        let num = Complex::new(s2 + dz * cos, (1.0 - dz) * sin);
        let den = Complex::new(s2 + dp * cos, (1.0 - dp) * sin);
        let g = f64::from(self.gain);
        // num/den, scaled by g.
        let d2 = den.re * den.re + den.im * den.im;
        Complex::new(
            g * (num.re * den.re + num.im * den.im) / d2,
            g * (num.im * den.re - num.re * den.im) / d2,
        )
    }
}
