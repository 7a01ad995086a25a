//! One first-order discrete section `H(z) = g (1 − z_d z⁻¹)/(1 − p_d z⁻¹)`, with its pole
//! stored as its distance from 1 and its zero carried so that neither its DC gain nor its
//! high-frequency gain suffers cancellation; stepped in f32. The building block of every
//! Oustaloup cascade and of the derivative roll-off.
//!
//! # Why distances from 1
//!
//! The slow corners of an Oustaloup design sit extremely close to z = 1: ω_b = 1e-3 rad/s at
//! T = 0.2 ms gives `1 − p = 2e-7`, about 3 f32 ulps below 1. Storing `p` in f32 would move
//! such a pole by tens of percent of its distance, or onto z = 1. Stored as `d_p = 1 − p`
//! (computed in f64 from the corner frequency, never by subtracting), it keeps about 7
//! significant digits however slow the corner is. Likewise `d_z = 1 − z_d`.
//!
//! # Realized forms (chosen per section at design time)
//!
//! *Integrating* sections (`d_z ≥ d_p`, zero above the pole) use the high-frequency-gain +
//! low-pass split `H = g (1 + e z⁻¹/(1 − p_d z⁻¹))`, `e = d_z − d_p ≥ 0`:
//!
//! ```text
//! y[n] = g (u[n] + s[n]),   s[n+1] = s[n] − d_p s[n] + e u[n]
//! ```
//!
//! *Differentiating* sections (`d_z < d_p`) use the DC-gain + high-pass split
//! `H = c_0 + c_1 (1 − z⁻¹)/(1 − p_d z⁻¹)`, `c_0 = g d_z/d_p`, `c_1 = g (d_p − d_z)/d_p`:
//!
//! ```text
//! s[n] = s[n−1] − d_p s[n−1] + (u[n] − u[n−1]),   y[n] = c_0 u[n] + c_1 s[n]
//! ```
//!
//! In both, every stored coefficient is a sum of same-signed terms, so the realized zero
//! (`d_z = d_p + e`, resp. `c_0 d_p/(c_0 + c_1)`), the DC gain and the high-frequency gain
//! keep f32 relative precision. Three multiplies per sample, two f32 states (the second is
//! the previous input, used by the differentiating form only).
//!
//! Measured history: a single form `y = g (u + s)` for every section lost half the digits
//! of `d_z = d_p + e` when `e ≈ −d_p` (a differentiating section spanning 6.7 decades: low-
//! frequency gain 47 % off, found by the property tests); a direct form I on `(d_p, d_z)`
//! fixed that but drifted 1e-2 from its f64 twin over 10^6 samples of a step (the
//! systematic rounding of a constant input is re-injected every sample into a state of the
//! size of the output); the DC + high-pass form has zero state at DC and does not drift.

use crate::complex::Complex;
use crate::error::{finite_f32, pole_distance_f32, ConfigError};

/// How a [`Section`] is realized (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Form {
    /// `y = a (u + s)`, `s' = s − d_p s + b u` with a = g, b = e = d_z − d_p ≥ 0.
    LowPass,
    /// `s = s − d_p s + (u − u_prev)`, `y = a u + b s` with a = c_0, b = c_1.
    HighPass,
}

/// A first-order section (see the module docs). `Copy`, immutable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    pub(crate) form: Form,
    /// g (low-pass form) or c_0 (high-pass form).
    pub(crate) a: f32,
    /// e (low-pass form) or c_1 (high-pass form).
    pub(crate) b: f32,
    /// Pole distance `d_p = 1 − p_d`, in (0, 2) for a stable section.
    pub(crate) pole_distance: f32,
}

/// Precomputed coefficients of one first-order section: plain data for the design-off-target
/// path (see [`crate::fractional::OustaloupCoefficients`]). The operator holding them sets the
/// realized form: low-pass `y = a (u + s)`, `s ← s − d_p s + b u`, or high-pass
/// `s ← s − d_p s + (u − u_prev)`, `y = a u + b s`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// Layout-stable: the C interface (core/ffi) reads C-written coefficients as this type in place.
#[repr(C)]
pub struct SectionCoefficients {
    /// `g` (low-pass form) or `c_0` (high-pass form), in the operator's gain unit.
    pub a: f32,
    /// `e = d_z − d_p` (low-pass form, dimensionless) or `c_1` (high-pass form, gain unit).
    pub b: f32,
    /// Pole distance `d_p = 1 − p_d`, in (0, 2) (a stable real pole).
    pub pole_distance: f32,
}

/// State of one section: `[s, previous input]`.
pub(crate) type SectionState = [f32; 2];

impl Section {
    /// The identity section (pass-through). Used only to initialize arrays; an identity
    /// operator is stepped by a bypass, not through this section.
    pub(crate) const IDENTITY: Self = Self {
        form: Form::LowPass,
        a: 1.0,
        b: 0.0,
        pole_distance: 1.0,
    };

    /// The stored coefficients, for [`Section::from_coefficients`].
    pub(crate) fn coefficients(&self) -> SectionCoefficients {
        SectionCoefficients {
            a: self.a,
            b: self.b,
            pole_distance: self.pole_distance,
        }
    }

    /// A section in `form` from precomputed coefficients, checked in f32: `a`, `b` finite
    /// (`NonFinite(field)`), the pole distance in (0, 2) so that the section is stable
    /// (`OutOfRange(field)`).
    pub(crate) fn from_coefficients(
        form: Form,
        c: &SectionCoefficients,
        field: &'static str,
    ) -> Result<Self, ConfigError> {
        finite_f32(c.a, field)?;
        finite_f32(c.b, field)?;
        pole_distance_f32(c.pole_distance, field)?;
        Ok(Self::with_form(form, c))
    }

    /// The section in `form` with coefficients `c`, unchecked (see `from_coefficients`).
    pub(crate) fn with_form(form: Form, c: &SectionCoefficients) -> Self {
        Self {
            form,
            a: c.a,
            b: c.b,
            pole_distance: c.pole_distance,
        }
    }

    /// From the f64 design quantities in the given form (both are exact realizations of the
    /// same section; the other form only loses precision, see the module docs).
    fn from_design_in(form: Form, g: f64, dz: f64, dp: f64) -> Self {
        if form == Form::LowPass {
            Self {
                form: Form::LowPass,
                a: g as f32,
                b: (dz - dp) as f32,
                pole_distance: dp as f32,
            }
        } else {
            Self {
                form: Form::HighPass,
                a: (g * dz / dp) as f32,
                b: (g * (dp - dz) / dp) as f32,
                pole_distance: dp as f32,
            }
        }
    }

    /// Tustin image of `gain_share · (s + zero)/(s + pole)` under `s = κ (1 − z⁻¹)/(1 + z⁻¹)`
    /// (`zero`, `pole` in rad/s, > 0; `kappa` in 1/s, = 2/T for plain Tustin):
    /// `d_z = 2 zero/(κ + zero)`, `d_p = 2 pole/(κ + pole)`, `g = gain_share (κ + zero)/(κ + pole)`,
    /// and `d_z − d_p = 2κ (zero − pole)/((κ + zero)(κ + pole))`, all in f64 without cancellation.
    #[cfg(test)]
    pub(crate) fn tustin(zero: f64, pole: f64, kappa: f64, gain_share: f64) -> Self {
        let form = if zero >= pole {
            Form::LowPass
        } else {
            Form::HighPass
        };
        Self::tustin_in(form, zero, pole, kappa, gain_share)
    }

    /// [`Section::tustin`] in a given form (an Oustaloup cascade uses one form throughout).
    pub(crate) fn tustin_in(form: Form, zero: f64, pole: f64, kappa: f64, gain_share: f64) -> Self {
        let kz = kappa + zero;
        let kp = kappa + pole;
        let dz = 2.0 * zero / kz;
        let dp = 2.0 * pole / kp;
        let g = gain_share * kz / kp;
        let mut sec = Self::from_design_in(form, g, dz, dp);
        if sec.form == Form::LowPass {
            sec.b = (2.0 * kappa * (zero - pole) / (kz * kp)) as f32;
        }
        sec
    }

    /// Tustin image of the unit-DC-gain low-pass `ω_r/(s + ω_r)` (`corner` ω_r in rad/s): zero
    /// at z = −1 (`d_z = 2`), `g = ω_r/(κ + ω_r)`, `d_p = 2 ω_r/(κ + ω_r)`.
    pub(crate) fn tustin_lowpass(corner: f64, kappa: f64) -> Self {
        let kp = kappa + corner;
        Self::from_design_in(Form::LowPass, corner / kp, 2.0, 2.0 * corner / kp)
    }

    /// One sample (state `[s, previous input]`).
    #[inline(always)]
    pub(crate) fn step(&self, st: &mut SectionState, u: f32) -> f32 {
        match self.form {
            Form::LowPass => self.step_lowpass(st, u),
            Form::HighPass => self.step_highpass(st, u),
        }
    }

    /// One sample in the low-pass form, whatever `form` says (the caller knows the form).
    #[inline(always)]
    pub(crate) fn step_lowpass(&self, st: &mut SectionState, u: f32) -> f32 {
        let [s, _] = *st;
        *st = [s - self.pole_distance * s + self.b * u, u];
        self.a * (u + s)
    }

    /// One sample in the high-pass form, whatever `form` says (the caller knows the form).
    #[inline(always)]
    pub(crate) fn step_highpass(&self, st: &mut SectionState, u: f32) -> f32 {
        let [s, prev] = *st;
        let s = s - self.pole_distance * s + (u - prev);
        *st = [s, u];
        self.a * u + self.b * s
    }

    /// The same recursion in f64 on the same (f32-stored) coefficients: the reference the f32
    /// realization is tested against.
    #[inline(always)]
    pub(crate) fn step_f64(&self, st: &mut [f64; 2], u: f64) -> f64 {
        let [s, prev] = *st;
        let (a, b, dp) = (
            f64::from(self.a),
            f64::from(self.b),
            f64::from(self.pole_distance),
        );
        match self.form {
            Form::LowPass => {
                *st = [s - dp * s + b * u, u];
                a * (u + s)
            }
            Form::HighPass => {
                let s = s - dp * s + (u - prev);
                *st = [s, u];
                a * u + b * s
            }
        }
    }

    /// Realized (g, d_z) in f64 from the stored coefficients (no cancellation, see docs).
    fn realized(&self) -> (f64, f64) {
        let (a, b, dp) = (
            f64::from(self.a),
            f64::from(self.b),
            f64::from(self.pole_distance),
        );
        match self.form {
            Form::LowPass => (a, dp + b),
            Form::HighPass => (a + b, a * dp / (a + b)),
        }
    }

    /// Realized pole `p_d = 1 − d_p` (z-plane, real), computed in f64 from the stored distance.
    pub(crate) fn pole(&self) -> f64 {
        1.0 - f64::from(self.pole_distance)
    }

    /// Realized zero `z_d = 1 − d_z` (z-plane, real).
    pub(crate) fn zero(&self) -> f64 {
        1.0 - self.realized().1
    }

    /// Output at rest under the constant input `u` (`g d_z/d_p · u`), and the state there.
    pub(crate) fn equilibrium(&self, u: f64) -> (f64, [f64; 2]) {
        let (a, b, dp) = (
            f64::from(self.a),
            f64::from(self.b),
            f64::from(self.pole_distance),
        );
        match self.form {
            Form::LowPass => {
                let s = b * u / dp;
                (a * (u + s), [s, u])
            }
            Form::HighPass => (a * u, [0.0, u]),
        }
    }

    /// ℓ1 norm of the impulse response, `|g| (1 + |d_z − d_p|/(1 − |p_d|))`: the section's
    /// peak gain for bounded inputs.
    pub(crate) fn l1_norm(&self) -> f64 {
        let (g, dz) = self.realized();
        let dp = f64::from(self.pole_distance);
        libm::fabs(g) * (1.0 + libm::fabs(dz - dp) / (1.0 - libm::fabs(1.0 - dp)))
    }

    /// `H(e^{jθ})` of the realized section, θ = ω T in rad, evaluated in f64 with
    /// `1 − (1 − d) e^{−jθ} = 2 sin²(θ/2) + d cos θ + j (1 − d) sin θ` (no cancellation near θ = 0).
    pub(crate) fn response(&self, theta: f64) -> Complex {
        let s2 = 2.0 * libm::pow(libm::sin(0.5 * theta), 2.0);
        let (sin, cos) = (libm::sin(theta), libm::cos(theta));
        let (g, dz) = self.realized();
        let dp = f64::from(self.pole_distance);
        let num = Complex::new(s2 + dz * cos, (1.0 - dz) * sin);
        let den = Complex::new(s2 + dp * cos, (1.0 - dp) * sin);
        let d2 = den.re * den.re + den.im * den.im;
        Complex::new(
            g * (num.re * den.re + num.im * den.im) / d2,
            g * (num.im * den.re - num.re * den.im) / d2,
        )
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)]
mod tests {
    use super::*;

    /// The distance form agrees with the textbook Tustin pole/zero `(κ − a)/(κ + a)` where
    /// that is well conditioned (1e-7: f32 storage of values of order 1).
    #[test]
    fn tustin_matches_the_textbook_map() {
        let (kappa, zero, pole) = (2000.0, 30.0, 120.0);
        let s = Section::tustin(zero, pole, kappa, 1.5);
        assert!((s.pole() - (kappa - pole) / (kappa + pole)).abs() < 1e-7);
        assert!((s.zero() - (kappa - zero) / (kappa + zero)).abs() < 1e-7);
        // DC gain of the section = gain share × zero/pole (s = 0 ↔ z = 1).
        let dc = s.equilibrium(1.0).0;
        assert!((dc / (1.5 * zero / pole) - 1.0).abs() < 1e-6);
    }

    /// A slow corner keeps its distance from 1 to f32 relative precision, where storing the
    /// pole itself would round it onto z = 1.
    #[test]
    fn slow_corner_keeps_its_distance() {
        let (kappa, pole) = (2.0 / 2e-4, 1e-3);
        let s = Section::tustin(2e-3, pole, kappa, 1.0);
        let exact = 2.0 * pole / (kappa + pole);
        assert!((f64::from(s.pole_distance) / exact - 1.0).abs() < 1e-7);
        // The pole itself in f32: its distance from 1 is off by > 10 % (2e-7 is ~3 ulps).
        let p32 = ((kappa - pole) / (kappa + pole)) as f32;
        assert!(((1.0 - f64::from(p32)) / exact - 1.0).abs() > 0.1);
        // At T = 10 µs and ω = 1e-4 rad/s the f32 pole is exactly 1: marginally stable.
        let k2 = 2.0 / 1e-5;
        assert_eq!(((k2 - 1e-4) / (k2 + 1e-4)) as f32, 1.0);
        assert!(Section::tustin(2e-4, 1e-4, k2, 1.0).pole_distance > 0.0);
    }

    #[test]
    fn lowpass_has_unit_dc_gain_and_a_zero_at_nyquist() {
        let s = Section::tustin_lowpass(100.0, 2000.0);
        assert!((s.equilibrium(1.0).0 - 1.0).abs() < 1e-6);
        assert!((s.zero() + 1.0).abs() < 1e-7);
        assert!(s.response(core::f64::consts::PI).abs() < 1e-7);
    }

    /// The stored zero distance survives a large pole/zero ratio (the case that broke the
    /// `e = d_z − d_p` form): one section from 3.6e-4 to 1643 rad/s at T = 42.6 µs.
    #[test]
    fn wide_section_keeps_its_zero() {
        let (t, zero, pole) = (4.2583255e-5f64, 3.5662184e-4, 1643.2788);
        let s = Section::tustin(zero, pole, 2.0 / t, 1.0);
        let exact = 2.0 * zero / (2.0 / t + zero);
        assert!(((1.0 - s.zero()) / exact - 1.0).abs() < 1e-6);
    }
}
