//! The impedance (admittance) model of eq. 4 / 37, `m Δẍ + b Δẋ + k Δx = u`, discretized by an
//! exact zero-order hold, with displacement and velocity limits on the commanded correction.
//!
//! Discretization: the state `z = [Δx, Δẋ]` obeys `ż = A z + B u` with
//! `A = [[0, 1], [−k/m, −b/m]]`, `B = [0, 1/m]`. With `u` held over a sample period `T`,
//! `z[n+1] = Φ z[n] + Γ u[n]`, `Φ = e^{AT}`, `Γ = ∫₀ᵀ e^{As} ds · B`, computed once at
//! construction in f64 from the exponential of the augmented matrix `[[A, B], [0, 0]]`
//! (scaling and squaring with a Taylor series). The map is exact for piecewise-constant `u`,
//! so it is stable for every `T > 0` whenever `m, b > 0, k ≥ 0` — unlike explicit Euler, which
//! needs `T < 2m/b` (1 ms for the paper's m = 0.15, b = 300, whose fast pole is near −2000 rad/s).
//! `Φ − I` is stored instead of `Φ` so that the slow pole (≈ −0.27 rad/s, `Φ₁₁ ≈ 1 − 5e-5`)
//! keeps its full f32 precision.

use crate::compensated::KahanSum;
use crate::error::{finite_f32, non_negative_f32, positive_f32, ConfigError};

/// Physical parameters of the impedance model (eq. 4 / 37) and its safety bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ImpedanceConfig {
    /// Desired inertia `m_r`, kg (> 0). Paper: 0.15.
    pub m: f32,
    /// Desired damping `b_r`, N·s/m (> 0). Paper: 300.
    pub b: f32,
    /// Desired stiffness `k_r`, N/m (≥ 0; 0 removes the steady-state error of CIC, eq. 13). Paper: 80.
    pub k: f32,
    /// Sample period `T`, s (> 0).
    pub sample_period: f32,
    /// Bound on `|Δx|`, the commanded correction around the reference, m (> 0).
    pub max_displacement: f32,
    /// Bound on `|Δẋ|`, m/s (> 0).
    pub max_velocity: f32,
}

/// Exact-ZOH coefficients of the impedance model. Immutable and `Copy`: exactly the stored
/// form below, so that `from_coefficients(&m.coefficients())` equals `m` and nothing is held
/// twice. The physical parameters `m`, `b`, `k`, `T` are not kept: the step needs only `Φ − I`
/// and `Γ`, into which they were designed ([`ImpedanceConfig`] stays the caller's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpedanceModel {
    c: ImpedanceCoefficients,
}

/// Precomputed coefficients of an [`ImpedanceModel`], what its step uses and nothing else:
/// plain `Copy` data for building it on a target without the f64 matrix exponential
/// ([`ImpedanceModel::from_coefficients`]); produced on the host by
/// [`ImpedanceModel::coefficients`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
// Layout-stable: the C interface (core/ffi) reads C-written coefficients as this type in place.
#[repr(C)]
pub struct ImpedanceCoefficients {
    /// `Φ − I`, row-major, dimensionless / 1/s / s.
    pub phi_minus_i: [[f32; 2]; 2],
    /// `Γ = [Γ₁, Γ₂]`, m/N and m/(N·s).
    pub gamma: [f32; 2],
    /// Bound on `|Δx|`, m (> 0), as [`ImpedanceConfig::max_displacement`].
    pub max_displacement: f32,
    /// Bound on `|Δẋ|`, m/s (> 0), as [`ImpedanceConfig::max_velocity`].
    pub max_velocity: f32,
}

/// State of the impedance model: the correction `Δx = x_d − x_r` (m) and its rate (m/s).
///
/// `Δx` is accumulated with Kahan compensation (`KahanSum`, `compensated.rs`): near equilibrium the
/// per-sample increment of the slow mode (`(1 − e^{−0.27 T}) · error` ≈ 5e-5 · error) falls
/// below half an f32 ulp of `Δx`, and a plain sum stalls 7e-4 short of the static gain `u/k`
/// (measured, see the tests).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ImpedanceState {
    /// `Δx`, m, with its compensation.
    dx: KahanSum,
    /// `Δẋ`, m/s.
    dv: f32,
}

impl ImpedanceState {
    /// Back to rest (`Δx = Δẋ = 0`).
    pub fn reset(&mut self) {
        *self = Self::default();
    }

    /// The correction `Δx = x_d − x_r`, m.
    pub fn dx(&self) -> f32 {
        self.dx.value()
    }

    /// Its rate `Δẋ`, m/s.
    pub fn dv(&self) -> f32 {
        self.dv
    }
}

/// Output of one impedance step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ImpedanceOutput {
    /// `Δx` after the step, m.
    pub dx: f32,
    /// `true` if a displacement or velocity bound was active.
    pub saturated: bool,
}

impl ImpedanceModel {
    /// Designs the exact-ZOH model. Rejects non-finite or non-positive `m`, `b`,
    /// `sample_period`, `max_displacement`, `max_velocity`, and negative `k`.
    pub fn new(config: &ImpedanceConfig) -> Result<Self, ConfigError> {
        validate(config)?;
        let (m, b, k, t) = (
            f64::from(config.m),
            f64::from(config.b),
            f64::from(config.k),
            f64::from(config.sample_period),
        );
        let (phi, gamma) = zoh(m, b, k, t);
        let f = |v: f64| v as f32;
        Ok(Self::from_checked(ImpedanceCoefficients {
            phi_minus_i: [
                [f(phi[0][0] - 1.0), f(phi[0][1])],
                [f(phi[1][0]), f(phi[1][1] - 1.0)],
            ],
            gamma: [f(gamma[0]), f(gamma[1])],
            max_displacement: config.max_displacement,
            max_velocity: config.max_velocity,
        }))
    }

    /// Builds the model from precomputed coefficients, checked in f32 without the f64 design
    /// maths: `max_displacement` and `max_velocity` finite and > 0 (as in
    /// [`ImpedanceModel::new`]); `phi_minus_i` and `gamma` finite (`NonFinite`); `Φ` stable by
    /// Jury's test on `P = Φ − I`, evaluated without the cancellation of forming `Φ`
    /// (`OutOfRange("phi_minus_i")`): `det P ≥ 0` (the slow pole may sit at z = 1 exactly,
    /// k = 0), `|det Φ| < 1` and `1 + tr Φ + det Φ > 0`.
    pub fn from_coefficients(c: &ImpedanceCoefficients) -> Result<Self, ConfigError> {
        positive_f32(c.max_displacement, "max_displacement")?;
        positive_f32(c.max_velocity, "max_velocity")?;
        for v in c.phi_minus_i.iter().flatten() {
            finite_f32(*v, "phi_minus_i")?;
        }
        for v in &c.gamma {
            finite_f32(*v, "gamma")?;
        }
        let [[p11, p12], [p21, p22]] = c.phi_minus_i;
        let det_p = p11 * p22 - p12 * p21;
        // det Φ − 1 = tr P + det P; 1 + tr Φ + det Φ = 4 + 2 tr P + det P.
        let stable = det_p >= 0.0
            && p11 + p22 + det_p < 0.0
            && 2.0 + p11 + p22 + det_p > 0.0
            && 4.0 + 2.0 * (p11 + p22) + det_p > 0.0;
        if !stable {
            return Err(ConfigError::OutOfRange("phi_minus_i"));
        }
        Ok(Self::from_checked(*c))
    }

    /// The model holding checked coefficients.
    fn from_checked(c: ImpedanceCoefficients) -> Self {
        Self { c }
    }

    /// The precomputed coefficients, for [`ImpedanceModel::from_coefficients`].
    pub fn coefficients(&self) -> ImpedanceCoefficients {
        self.c
    }

    /// Advances one period with the force input `u` (N) held: `z ← z + (Φ − I) z + Γ u`,
    /// then clamps `|Δẋ| ≤ max_velocity` and `|Δx| ≤ max_displacement` (at the displacement
    /// bound the velocity pushing outward is zeroed, so the state does not wind up).
    /// A non-finite `u` is treated as 0 (documented safe behaviour: the model coasts).
    #[inline(always)]
    pub fn step(&self, state: &mut ImpedanceState, u: f32) -> ImpedanceOutput {
        let u = if u.is_finite() { u } else { 0.0 };
        self.step_finite(state, u)
    }

    /// Conditions the state on a command the guard applied in place of the requested one
    /// (anti-windup, eq. C1 of [`crate::strategy::conditioning`]), right after the step that
    /// produced it: `Δx ← Δx + cut` (`cut = x_d − x_d^req`, m), so that `x_r + Δx` is the
    /// applied `x_d` (eq. 3). `Δẋ` is kept (eq. C2 there says why). The compensation of `Δx`
    /// is cleared (it belonged to the overwritten value); the displacement bound is applied
    /// by the next step. Returns the shift of the command, `cut`, m.
    #[inline]
    pub fn condition(&self, state: &mut ImpedanceState, cut: f32) -> f32 {
        state.dx.set(state.dx.value() + cut);
        cut
    }

    /// [`ImpedanceModel::step`] for an input the caller guarantees finite (FOAIC: the FOPID's
    /// output always is), without the test.
    #[inline(always)]
    pub(crate) fn step_finite(&self, state: &mut ImpedanceState, u: f32) -> ImpedanceOutput {
        let c = &self.c;
        let [[a11, a12], [a21, a22]] = c.phi_minus_i;
        let dx0 = state.dx.value();
        let ddx = a11 * dx0 + a12 * state.dv + c.gamma[0] * u;
        let ddv = a21 * dx0 + a22 * state.dv + c.gamma[1] * u;
        state.dx.add(ddx);
        let dx = state.dx.value();
        let dv = state.dv + ddv;
        // The common case, both inside their bounds: two compares.
        if dv.abs() <= c.max_velocity && dx.abs() <= c.max_displacement {
            state.dv = dv;
            return ImpedanceOutput {
                dx,
                saturated: false,
            };
        }
        self.saturate(state, dx, dv)
    }

    /// The bounds of [`ImpedanceModel::step`] on a velocity or displacement beyond them (or
    /// not finite). Out of line and cold: inlined, its sign selects were computed on every
    /// step (measured on the Cortex-M4F).
    #[cold]
    #[inline(never)]
    fn saturate(&self, state: &mut ImpedanceState, dx: f32, dv: f32) -> ImpedanceOutput {
        let c = &self.c;
        let (mut dx, mut dv) = (dx, dv);
        let mut saturated = false;
        if !(dv.abs() <= c.max_velocity) {
            dv = if dv > 0.0 {
                c.max_velocity
            } else {
                -c.max_velocity
            };
            saturated = true;
        }
        if !(dx.abs() <= c.max_displacement) {
            dx = if dx > 0.0 {
                c.max_displacement
            } else {
                -c.max_displacement
            };
            if dv * dx > 0.0 {
                dv = 0.0;
            }
            state.dx.set(dx);
            saturated = true;
        }
        state.dv = dv;
        ImpedanceOutput { dx, saturated }
    }
}

/// The checks of [`ImpedanceModel::new`] on the configuration, in f32 (no f64 code).
fn validate(config: &ImpedanceConfig) -> Result<(), ConfigError> {
    positive_f32(config.m, "m")?;
    positive_f32(config.b, "b")?;
    non_negative_f32(config.k, "k")?;
    positive_f32(config.sample_period, "sample_period")?;
    positive_f32(config.max_displacement, "max_displacement")?;
    positive_f32(config.max_velocity, "max_velocity")?;
    Ok(())
}

type M3 = [[f64; 3]; 3];

fn mat_mul(a: &M3, b: &M3) -> M3 {
    let mut c = [[0.0; 3]; 3];
    for (ci, ai) in c.iter_mut().zip(a.iter()) {
        for (j, cij) in ci.iter_mut().enumerate() {
            *cij = ai
                .iter()
                .zip(b.iter())
                .map(|(aik, bk)| aik * bk.get(j).copied().unwrap_or(0.0))
                .sum();
        }
    }
    c
}

/// `(Φ, Γ)` of the exact ZOH of `m ẍ + b ẋ + k x = u` at period `t`, in f64.
fn zoh(m: f64, b: f64, k: f64, t: f64) -> ([[f64; 2]; 2], [f64; 2]) {
    // Augmented matrix M = [[A, B], [0, 0]] · t; e^M = [[Φ, Γ], [0, 1]].
    let a: M3 = [
        [0.0, t, 0.0],
        [-k / m * t, -b / m * t, t / m],
        [0.0, 0.0, 0.0],
    ];
    let norm = a
        .iter()
        .map(|r| r.iter().map(|v| libm::fabs(*v)).sum::<f64>())
        .fold(0.0, f64::max);
    // Scale so that ‖M / 2^s‖ ≤ 0.5, sum 20 Taylor terms (error < 0.5^21 / 21!), square s times.
    let mut s = 0u32;
    let mut scale = 1.0;
    while norm * scale > 0.5 && s < 200 {
        scale *= 0.5;
        s += 1;
    }
    let a_s = a.map(|r| r.map(|v| v * scale));
    let mut e: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut term = e;
    for n in 1..=20 {
        term = mat_mul(&term, &a_s).map(|r| r.map(|v| v / f64::from(n)));
        for (er, tr) in e.iter_mut().zip(term.iter()) {
            for (ev, tv) in er.iter_mut().zip(tr.iter()) {
                *ev += tv;
            }
        }
    }
    for _ in 0..s {
        e = mat_mul(&e, &e);
    }
    let [[p11, p12, g1], [p21, p22, g2], _] = e;
    ([[p11, p12], [p21, p22]], [g1, g2])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper(t: f32) -> ImpedanceConfig {
        ImpedanceConfig {
            m: 0.15,
            b: 300.0,
            k: 80.0,
            sample_period: t,
            max_displacement: 1.0,
            max_velocity: 10.0,
        }
    }

    #[test]
    fn zoh_matches_the_closed_form_of_a_pure_damper() {
        // m ẍ + b ẋ = u: Φ12 = (m/b)(1 − e^{−bT/m}), Γ1 = (T − Φ12)/b exactly.
        let (m, b, t) = (0.15, 300.0, 2e-4);
        let (phi, gamma) = zoh(m, b, 0.0, t);
        let e = libm::exp(-b * t / m);
        let p12 = m / b * (1.0 - e);
        assert!((phi[0][1] - p12).abs() < 1e-15, "{} vs {}", phi[0][1], p12);
        assert!((phi[1][1] - e).abs() < 1e-14);
        assert!((gamma[0] - (t - p12) / b).abs() < 1e-16);
        assert!((gamma[1] - (1.0 - e) / b).abs() < 1e-15);
    }

    #[test]
    fn static_gain_is_one_over_k() {
        // Constant u: Δx → u/k. 50 s at T = 0.2 ms reaches it to within e^{−0.27·50} ≈ 1.4e-6.
        let model = ImpedanceModel::new(&paper(2e-4)).unwrap();
        let mut st = ImpedanceState::default();
        for _ in 0..250_000 {
            model.step(&mut st, 8.0);
        }
        // Without compensation this stalls at 0.09993 (7e-4 short). With it the residue is the
        // f32 rounding of the coefficients, Φ−I and Γ (≈1e-7 relative each): 1e-6 m is 1e-5
        // relative, an order above that and 70× below the uncompensated stall.
        assert!((st.dx() - 0.1).abs() < 1e-6, "dx = {}", st.dx());
    }

    #[test]
    fn stable_for_periods_far_beyond_the_euler_limit() {
        // Explicit Euler diverges for T > 2m/b = 1 ms; the exact ZOH must not, even at 50 ms.
        for t in [1e-3, 5e-3, 5e-2] {
            let model = ImpedanceModel::new(&paper(t)).unwrap();
            let mut st = ImpedanceState::default();
            for _ in 0..10_000 {
                model.step(&mut st, 1.0);
            }
            assert!(
                st.dx().is_finite() && (st.dx() - 1.0 / 80.0).abs() < 1e-3,
                "T={t}: {}",
                st.dx()
            );
        }
    }

    #[test]
    fn bounds_clamp_and_do_not_wind_up() {
        let mut cfg = paper(2e-4);
        cfg.max_displacement = 0.01;
        let model = ImpedanceModel::new(&cfg).unwrap();
        let mut st = ImpedanceState::default();
        let mut sat = false;
        for _ in 0..100_000 {
            sat |= model.step(&mut st, 100.0).saturated;
        }
        assert!(sat && st.dx() == 0.01 && st.dv() == 0.0);
        let out = model.step(&mut st, f32::NAN);
        assert!(out.dx.is_finite());
    }

    #[test]
    fn rejects_bad_fields_by_name() {
        let mut c = paper(2e-4);
        c.m = 0.0;
        assert_eq!(ImpedanceModel::new(&c), Err(ConfigError::NotPositive("m")));
        let mut c = paper(2e-4);
        c.k = -1.0;
        assert_eq!(ImpedanceModel::new(&c), Err(ConfigError::Negative("k")));
        let mut c = paper(2e-4);
        c.b = f32::NAN;
        assert_eq!(ImpedanceModel::new(&c), Err(ConfigError::NonFinite("b")));
    }
}
