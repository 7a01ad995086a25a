//! Precomputed FOAIC coefficients, the design-off-target path: C mirrors of
//! `foaic::strategy::FoaicCoefficients<5>` and its parts. Produced on the host by
//! `foaic_foaic_coefficients` (from a controller designed with `foaic_foaic_new`), embedded as
//! a `const` in the firmware, and turned into a controller there by
//! `foaic_foaic_from_coefficients`, which checks them in f32 and links none of the f64 design
//! maths (matrix exponential, Tustin prewarp, Oustaloup corners). The round trip is exact.

use crate::config::{
    flag, law_from, law_to, realization_from, realization_to, FoaicEstimatorLaw,
    FoaicIntegralRealization, FoaicRange,
};
use crate::error::FoaicError;
use foaic::estimator::EstimatorCoefficients;
use foaic::impedance::ImpedanceCoefficients;
use foaic::strategy::FoaicCoefficients;
use foaic::{
    BranchCoefficients, FopidCoefficients, FractionalIntegralCoefficients, OustaloupCoefficients,
    SectionCoefficients,
};

/// Oustaloup sections per fractional operator of every FOAIC of the C API (the paper's N = 5,
/// eq. 32).
pub const FOAIC_SECTIONS: usize = 5;

/// One first-order low-pass section (`foaic::SectionCoefficients`, the derivative roll-off):
/// `y = a (u + s)`, `s ← s − d_p s + b u`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicSectionCoefficients {
    /// `g`, the high-frequency gain.
    pub a: f32,
    /// `e = d_z − d_p`.
    pub b: f32,
    /// Pole distance `d_p = 1 − p`, in (0, 2).
    pub pole_distance: f32,
}

/// One branch of an Oustaloup operator's parallel form (`foaic::BranchCoefficients`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicBranchCoefficients {
    /// `c_k` (high-pass form) or `e_k` (low-pass form), in the operator's gain unit.
    pub weight: f32,
    /// Pole distance `d_k = 1 − p_k`, in (0, 2).
    pub pole_distance: f32,
}

/// An Oustaloup operator of `s^α` in parallel form (eq. 32–33;
/// `foaic::OustaloupCoefficients<5>`): high-pass form `s_k ← s_k − d_k s_k + (u − u_prev)`,
/// `y = direct·u + Σ c_k s_k`, or low-pass form `y = direct·u + Σ s_k`,
/// `s_k ← s_k − d_k s_k + e_k u`, as `differentiating` says.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicOustaloupCoefficients {
    /// 1: the high-pass (α > 0) form; 0: the low-pass (α ≤ 0) form.
    pub differentiating: u8,
    /// 1: α = 0 (direct term 1, every weight 0); 0 otherwise.
    pub identity: u8,
    /// Sample period T, s (> 0).
    pub sample_period: f32,
    /// The direct term (`ω_b^α` in the high-pass form), gain unit.
    pub direct: f32,
    /// The branches.
    pub branches: [FoaicBranchCoefficients; FOAIC_SECTIONS],
}

/// The fractional integral `D^−λ` (`foaic::FractionalIntegralCoefficients<5>`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicIntegralCoefficients {
    /// The Oustaloup part: of s^−λ (literal) or s^(1−λ) (split).
    pub filter: FoaicOustaloupCoefficients,
    /// `FOAIC_INTEGRAL_LITERAL` or `FOAIC_INTEGRAL_SPLIT`.
    pub realization: FoaicIntegralRealization,
    /// T/2, s: half the filter's sample period.
    pub half_period: f32,
}

/// The fractional-order PID (`foaic::FopidCoefficients<5>`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicFopidCoefficients {
    /// Proportional gain k_p, ≥ 0.
    pub kp: f32,
    /// Integral gain k_i (1/s^λ), ≥ 0.
    pub ki: f32,
    /// Derivative gain k_d (s^μ), ≥ 0.
    pub kd: f32,
    /// The operator `D^−λ`.
    pub integral: FoaicIntegralCoefficients,
    /// The Oustaloup operator of `s^μ`.
    pub derivative: FoaicOustaloupCoefficients,
    /// 1: `rolloff` is the derivative roll-off (one low-pass section); 0: none (`rolloff` ignored).
    pub has_rolloff: u8,
    /// The derivative roll-off `ω_r/(s + ω_r)`, when `has_rolloff` = 1.
    pub rolloff: FoaicSectionCoefficients,
    /// Output limits, N (finite, lo < hi).
    pub output_limits: FoaicRange,
    /// Per-sample decay distance of the literal form's retuning offset, in [0, 2).
    pub offset_decay: f32,
}

/// The exact-ZOH impedance model (`foaic::impedance::ImpedanceCoefficients`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicImpedanceCoefficients {
    /// `Φ − I`, row-major (dimensionless, 1/s, s).
    pub phi_minus_i: [[f32; 2]; 2],
    /// `Γ`, m/N and m/(N·s).
    pub gamma: [f32; 2],
    /// Bound on `|Δx|`, m (> 0).
    pub max_displacement: f32,
    /// Bound on `|Δẋ|`, m/s (> 0).
    pub max_velocity: f32,
}

/// The environment estimator (`foaic::estimator::EstimatorCoefficients`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicEstimatorCoefficients {
    /// `T·η1`.
    pub t_eta1: f32,
    /// `T·η2`.
    pub t_eta2: f32,
    /// Initial stiffness estimate k̂_e(0), N/m (inside `k_e_bounds`).
    pub k_e_hat0: f32,
    /// Initial surface-position estimate x̂_e(0), m (inside `x_e_bounds`).
    pub x_e_hat0: f32,
    /// Projection bounds of k̂_e, N/m (lo ≥ 1, lo < hi).
    pub k_e_bounds: FoaicRange,
    /// Projection bounds of x̂_e, m (lo < hi).
    pub x_e_bounds: FoaicRange,
    /// 1: adapt only while `f_e > contact_threshold`; 0: no gating (`contact_threshold` ignored).
    pub contact_gating: u8,
    /// Contact threshold on the measured force, N (finite), used when `contact_gating` = 1.
    pub contact_threshold: f32,
    /// `FOAIC_ESTIMATOR_LAW_EQ23` or `FOAIC_ESTIMATOR_LAW_EQ25_PRINTED`.
    pub law: FoaicEstimatorLaw,
}

/// Precomputed coefficients of a FOAIC with N = 5 (`foaic::strategy::FoaicCoefficients<5>`),
/// for both `FoaicFoaic` and `FoaicFoaicMeas`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicFoaicCoefficients {
    /// The impedance model (eq. 37, left-hand side).
    pub impedance: FoaicImpedanceCoefficients,
    /// The environment estimator (Section 3.2).
    pub estimator: FoaicEstimatorCoefficients,
    /// The fractional-order PID (eq. 36 / 37, right-hand side).
    pub fopid: FoaicFopidCoefficients,
}

#[inline(always)]
fn section_from(c: &FoaicSectionCoefficients) -> SectionCoefficients {
    SectionCoefficients {
        a: c.a,
        b: c.b,
        pole_distance: c.pole_distance,
    }
}

fn section_to(c: &SectionCoefficients) -> FoaicSectionCoefficients {
    FoaicSectionCoefficients {
        a: c.a,
        b: c.b,
        pole_distance: c.pole_distance,
    }
}

#[inline(always)]
fn oustaloup_from(
    c: &FoaicOustaloupCoefficients,
) -> Result<OustaloupCoefficients<FOAIC_SECTIONS>, FoaicError> {
    Ok(OustaloupCoefficients {
        differentiating: flag(c.differentiating, "differentiating")?,
        direct: c.direct,
        branches: c.branches.map(|b| BranchCoefficients {
            weight: b.weight,
            pole_distance: b.pole_distance,
        }),
        identity: flag(c.identity, "identity")?,
        sample_period: c.sample_period,
    })
}

fn oustaloup_to(c: &OustaloupCoefficients<FOAIC_SECTIONS>) -> FoaicOustaloupCoefficients {
    FoaicOustaloupCoefficients {
        differentiating: u8::from(c.differentiating),
        identity: u8::from(c.identity),
        sample_period: c.sample_period,
        direct: c.direct,
        branches: c.branches.map(|b| FoaicBranchCoefficients {
            weight: b.weight,
            pole_distance: b.pole_distance,
        }),
    }
}

impl TryFrom<&FoaicFoaicCoefficients> for FoaicCoefficients<FOAIC_SECTIONS> {
    type Error = FoaicError;
    #[inline(always)]
    fn try_from(c: &FoaicFoaicCoefficients) -> Result<Self, FoaicError> {
        let (e, f) = (&c.estimator, &c.fopid);
        Ok(FoaicCoefficients {
            impedance: ImpedanceCoefficients {
                phi_minus_i: c.impedance.phi_minus_i,
                gamma: c.impedance.gamma,
                max_displacement: c.impedance.max_displacement,
                max_velocity: c.impedance.max_velocity,
            },
            estimator: EstimatorCoefficients {
                t_eta1: e.t_eta1,
                t_eta2: e.t_eta2,
                k_e_hat0: e.k_e_hat0,
                x_e_hat0: e.x_e_hat0,
                k_e_bounds: e.k_e_bounds.into(),
                x_e_bounds: e.x_e_bounds.into(),
                contact_threshold: flag(e.contact_gating, "contact_gating")?
                    .then_some(e.contact_threshold),
                law: law_from(e.law)?,
            },
            fopid: FopidCoefficients {
                kp: f.kp,
                ki: f.ki,
                kd: f.kd,
                integral: FractionalIntegralCoefficients {
                    filter: oustaloup_from(&f.integral.filter)?,
                    realization: realization_from(f.integral.realization, "realization")?,
                    half_period: f.integral.half_period,
                },
                derivative: oustaloup_from(&f.derivative)?,
                rolloff: flag(f.has_rolloff, "has_rolloff")?.then(|| section_from(&f.rolloff)),
                output_limits: f.output_limits.into(),
                offset_decay: f.offset_decay,
            },
        })
    }
}

impl From<&FoaicCoefficients<FOAIC_SECTIONS>> for FoaicFoaicCoefficients {
    fn from(c: &FoaicCoefficients<FOAIC_SECTIONS>) -> Self {
        let (e, f) = (&c.estimator, &c.fopid);
        FoaicFoaicCoefficients {
            impedance: FoaicImpedanceCoefficients {
                phi_minus_i: c.impedance.phi_minus_i,
                gamma: c.impedance.gamma,
                max_displacement: c.impedance.max_displacement,
                max_velocity: c.impedance.max_velocity,
            },
            estimator: FoaicEstimatorCoefficients {
                t_eta1: e.t_eta1,
                t_eta2: e.t_eta2,
                k_e_hat0: e.k_e_hat0,
                x_e_hat0: e.x_e_hat0,
                k_e_bounds: e.k_e_bounds.into(),
                x_e_bounds: e.x_e_bounds.into(),
                contact_gating: u8::from(e.contact_threshold.is_some()),
                contact_threshold: e.contact_threshold.unwrap_or(0.0),
                law: law_to(e.law),
            },
            fopid: FoaicFopidCoefficients {
                kp: f.kp,
                ki: f.ki,
                kd: f.kd,
                integral: FoaicIntegralCoefficients {
                    filter: oustaloup_to(&f.integral.filter),
                    realization: realization_to(f.integral.realization),
                    half_period: f.integral.half_period,
                },
                derivative: oustaloup_to(&f.derivative),
                has_rolloff: u8::from(f.rolloff.is_some()),
                rolloff: f.rolloff.as_ref().map(section_to).unwrap_or_default(),
                output_limits: f.output_limits.into(),
                offset_decay: f.offset_decay,
            },
        }
    }
}
