//! One first-order low-pass section `H(z) = g (1 − z_d z⁻¹)/(1 − p_d z⁻¹)` with its pole stored
//! as its distance from 1, stepped in f32: the FOPID's derivative roll-off `ω_r/(s + ω_r)`
//! (Tustin, zero at z = −1). Also the [`Form`] an Oustaloup operator is realized in.
//!
//! # Why distances from 1
//!
//! A slow corner sits extremely close to z = 1: ω = 1e-3 rad/s at T = 0.2 ms gives
//! `1 − p = 2e-7`, about 3 f32 ulps below 1. Storing `p` in f32 would move such a pole by tens
//! of percent of its distance, or onto z = 1. Stored as `d_p = 1 − p` (computed in f64 from
//! the corner frequency, never by subtracting), it keeps about 7 significant digits however
//! slow the corner is. The Oustaloup branches store their poles the same way.
//!
//! # Realized form
//!
//! The high-frequency-gain + low-pass split `H = g (1 + e z⁻¹/(1 − p_d z⁻¹))`,
//! `e = d_z − d_p ≥ 0` (the zero lies above the pole):
//!
//! ```text
//! y[n] = g (u[n] + s[n]),   s[n+1] = s[n] − d_p s[n] + e u[n]
//! ```
//!
//! Every stored coefficient is a sum of same-signed terms, so the realized zero
//! (`d_z = d_p + e`), the DC gain and the high-frequency gain keep f32 relative precision.
//! Three multiplies per sample, one f32 of state (`s`).

#[cfg(test)]
use crate::complex::Complex;
use crate::error::{finite_f32, pole_distance_f32, ConfigError};

/// How an Oustaloup operator is realized (see [`crate::fractional::Oustaloup`]): one form for
/// all its branches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Form {
    /// Integrating (α ≤ 0): `y = D u + Σ s_k`, `s_k' = s_k − d_k s_k + e_k u`.
    LowPass,
    /// Differentiating (α > 0): `s_k' = s_k − d_k s_k + (u − u_prev)`, `y = ω_b^α u + Σ c_k s_k'`.
    HighPass,
}

/// A first-order low-pass section (see the module docs). `Copy`, immutable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// g, the high-frequency gain.
    pub(crate) a: f32,
    /// e = d_z − d_p ≥ 0.
    pub(crate) b: f32,
    /// Pole distance `d_p = 1 − p_d`, in (0, 2) for a stable section.
    pub(crate) pole_distance: f32,
}

/// Precomputed coefficients of one first-order low-pass section (the FOPID's roll-off): plain
/// data for the design-off-target path: `y = a (u + s)`, `s ← s − d_p s + b u`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// Layout-stable: the C interface (core/ffi) reads C-written coefficients as this type in place.
#[repr(C)]
pub struct SectionCoefficients {
    /// `g`, the high-frequency gain (dimensionless for the roll-off).
    pub a: f32,
    /// `e = d_z − d_p` (dimensionless, ≥ 0 for a design).
    pub b: f32,
    /// Pole distance `d_p = 1 − p_d`, in (0, 2) (a stable real pole).
    pub pole_distance: f32,
}

impl Section {
    /// The stored coefficients, for [`Section::from_coefficients`].
    pub(crate) fn coefficients(&self) -> SectionCoefficients {
        SectionCoefficients {
            a: self.a,
            b: self.b,
            pole_distance: self.pole_distance,
        }
    }

    /// A section from precomputed coefficients, checked in f32: `a`, `b` finite
    /// (`NonFinite(field)`), the pole distance in (0, 2) so that the section is stable
    /// (`OutOfRange(field)`).
    pub(crate) fn from_coefficients(
        c: &SectionCoefficients,
        field: &'static str,
    ) -> Result<Self, ConfigError> {
        finite_f32(c.a, field)?;
        finite_f32(c.b, field)?;
        pole_distance_f32(c.pole_distance, field)?;
        Ok(Self {
            a: c.a,
            b: c.b,
            pole_distance: c.pole_distance,
        })
    }

    /// Tustin image of the unit-DC-gain low-pass `ω_r/(s + ω_r)` (`corner` ω_r in rad/s, `kappa`
    /// κ in 1/s, = 2/T for plain Tustin): zero at z = −1 (`d_z = 2`), `g = ω_r/(κ + ω_r)`,
    /// `d_p = 2 ω_r/(κ + ω_r)`, `e = 2 − d_p = 2κ/(κ + ω_r)` (computed without cancellation).
    pub(crate) fn tustin_lowpass(corner: f64, kappa: f64) -> Self {
        let kp = kappa + corner;
        Self {
            a: (corner / kp) as f32,
            b: (2.0 - 2.0 * corner / kp) as f32,
            pole_distance: (2.0 * corner / kp) as f32,
        }
    }

    /// One sample (state `s`).
    #[inline(always)]
    pub(crate) fn step(&self, st: &mut f32, u: f32) -> f32 {
        let s = *st;
        *st = s - self.pole_distance * s + self.b * u;
        self.a * (u + s)
    }

    /// Output at rest under the constant input `u` (`g d_z/d_p · u`), and the state there.
    pub(crate) fn equilibrium(&self, u: f64) -> (f64, f64) {
        let (a, b, dp) = (
            f64::from(self.a),
            f64::from(self.b),
            f64::from(self.pole_distance),
        );
        let s = b * u / dp;
        (a * (u + s), s)
    }

    /// `H(e^{jθ})` of the realized section, θ = ω T in rad, evaluated in f64 with
    /// `1 − (1 − d) e^{−jθ} = 2 sin²(θ/2) + d cos θ + j (1 − d) sin θ` (no cancellation near θ = 0).
    #[cfg(test)]
    pub(crate) fn response(&self, theta: f64) -> Complex {
        let s2 = 2.0 * libm::pow(libm::sin(0.5 * theta), 2.0);
        let (sin, cos) = (libm::sin(theta), libm::cos(theta));
        let dp = f64::from(self.pole_distance);
        let (g, dz) = (f64::from(self.a), dp + f64::from(self.b));
        let num = Complex::new(s2 + dz * cos, (1.0 - dz) * sin);
        let den = Complex::new(s2 + dp * cos, (1.0 - dp) * sin);
        Complex::new(g, 0.0) * num / den
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)]
mod tests {
    use super::*;

    #[test]
    fn lowpass_has_unit_dc_gain_and_a_zero_at_nyquist() {
        let s = Section::tustin_lowpass(100.0, 2000.0);
        assert!((s.equilibrium(1.0).0 - 1.0).abs() < 1e-6);
        assert!((f64::from(s.pole_distance) + f64::from(s.b) - 2.0).abs() < 1e-7);
        assert!(s.response(core::f64::consts::PI).abs() < 1e-7);
    }

    /// A slow corner keeps its distance from 1 to f32 relative precision, where storing the
    /// pole itself would round it onto z = 1.
    #[test]
    fn slow_corner_keeps_its_distance() {
        let (kappa, pole) = (2.0 / 2e-4, 1e-3);
        let s = Section::tustin_lowpass(pole, kappa);
        let exact = 2.0 * pole / (kappa + pole);
        assert!((f64::from(s.pole_distance) / exact - 1.0).abs() < 1e-7);
        // The pole itself in f32: its distance from 1 is off by > 10 % (2e-7 is ~3 ulps).
        let p32 = ((kappa - pole) / (kappa + pole)) as f32;
        assert!(((1.0 - f64::from(p32)) / exact - 1.0).abs() > 0.1);
        // At T = 10 µs and ω = 1e-4 rad/s the f32 pole is exactly 1: marginally stable.
        let k2 = 2.0 / 1e-5;
        assert_eq!(((k2 - 1e-4) / (k2 + 1e-4)) as f32, 1.0);
        assert!(Section::tustin_lowpass(1e-4, k2).pole_distance > 0.0);
    }
}
