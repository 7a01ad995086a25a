//! Precomputed FOAIC coefficients, the design-off-target path: C mirrors of
//! `foaic::strategy::FoaicCoefficients<5>` and its parts. Produced on the host by
//! `foaic_foaic_coefficients` (from a controller designed with `foaic_foaic_new`), embedded as
//! a `const` in the firmware, and turned into a controller there by
//! `foaic_foaic_from_coefficients`, which checks them in f32 and links none of the f64 design
//! maths (matrix exponential, Tustin prewarp, Oustaloup corners). The round trip is exact.
//!
//! # Stored form: the core's layout, read in place
//!
//! The core's coefficient types are `#[repr(C)]` (its enums `#[repr(u8)]`), and each mirror
//! here has exactly their layout: the same fields in the same order, a `uint8_t` where the
//! core has a `bool` or an enum, and, where the core has an `Option`, its tag word
//! (`contact_gating`, `has_rolloff`: 0 = `None`, 1 = `Some`) followed by its payload. The
//! `const` assertions below check every offset, size and alignment, and the `Option`
//! encoding, against the compiled core.
//!
//! So `foaic_foaic_from_coefficients` does not convert: it checks the eight tag and flag
//! bytes (the only fields whose bit patterns are not all valid core values, each an
//! `OUT_OF_RANGE` error naming it) and then hands the C struct to the core's
//! `Foaic::from_coefficients` *as* a `&FoaicCoefficients<5>`, which checks every number. A
//! field-by-field copy into the core type cost 834 bytes of flash on the Cortex-M4F (measured
//! with `core/ffi/tests/run`'s size probe); the in-place check costs about 100.
#![allow(unsafe_code)]

use crate::config::{
    flag, law_to, realization_to, FoaicEstimatorLaw, FoaicIntegralRealization, FoaicRange,
    FOAIC_ESTIMATOR_LAW_EQ23, FOAIC_ESTIMATOR_LAW_EQ25_PRINTED, FOAIC_INTEGRAL_LITERAL,
    FOAIC_INTEGRAL_SPLIT,
};
use crate::error::{FoaicCode, FoaicError};
use core::mem::{align_of, offset_of, size_of, MaybeUninit};
use foaic::estimator::{EstimatorCoefficients, EstimatorLaw};
use foaic::impedance::ImpedanceCoefficients;
use foaic::strategy::FoaicCoefficients;
use foaic::{
    FopidCoefficients, FractionalIntegralCoefficients, IntegralRealization, OustaloupCoefficients,
    SectionCoefficients,
};

/// Oustaloup sections per fractional operator of every FOAIC of the C API (the paper's N = 5,
/// eq. 32).
pub const FOAIC_SECTIONS: usize = 5;

/// One first-order section (`foaic::SectionCoefficients`): low-pass form
/// `y = a (u + s)`, `s ← s − d_p s + b u`, or high-pass form `s ← s − d_p s + (u − u_prev)`,
/// `y = a u + b s`, as its operator's `differentiating` flag says.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicSectionCoefficients {
    /// `g` (low-pass form) or `c_0` (high-pass form), in the operator's gain unit.
    pub a: f32,
    /// `e = d_z − d_p` (low-pass form) or `c_1` (high-pass form).
    pub b: f32,
    /// Pole distance `d_p = 1 − p`, in (0, 2).
    pub pole_distance: f32,
}

/// An Oustaloup cascade of `s^α` (eq. 32–33; `foaic::OustaloupCoefficients<5>`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicOustaloupCoefficients {
    /// 1: every section in the high-pass (α > 0) form; 0: the low-pass (α ≤ 0) form.
    pub differentiating: u8,
    /// The sections in cascade order.
    pub sections: [FoaicSectionCoefficients; FOAIC_SECTIONS],
    /// 1: α = 0, every section an exact pass-through; 0 otherwise.
    pub identity: u8,
    /// Sample period T, s (> 0).
    pub sample_period: f32,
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
    /// 1: `rolloff` is the derivative roll-off (one low-pass section); 0: none (`rolloff`
    /// ignored). A 32-bit word: the tag of the core's `Option`.
    pub has_rolloff: u32,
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
    /// 1: adapt only while `f_e > contact_threshold`; 0: no gating (`contact_threshold`
    /// ignored). A 32-bit word: the tag of the core's `Option`.
    pub contact_gating: u32,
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

// ---- the layout identity, checked against the compiled core -------------------------------

type Core = FoaicCoefficients<FOAIC_SECTIONS>;
type Mirror = FoaicFoaicCoefficients;

/// `true` if the mirror field at `mirror` and the core field at `core` (byte offsets in the
/// top-level structs) start at the same byte and have the same size.
const fn same(mirror: usize, core: usize, mirror_size: usize, core_size: usize) -> bool {
    mirror == core && mirror_size == core_size
}

/// `size_of` of a field's type, from a never-called accessor.
const fn size_of_field<S, T>(_: fn(&S) -> &T) -> usize {
    size_of::<T>()
}

macro_rules! same_field {
    ($($m:tt).+ = $($c:tt).+) => {
        same(
            offset_of!(Mirror, $($m).+),
            offset_of!(Core, $($c).+),
            size_of_field(|m: &Mirror| &m.$($m).+),
            size_of_field(|c: &Core| &c.$($c).+),
        )
    };
}

/// An `Option`'s encoding as the mirrors spell it: a 32-bit tag, 0 for `None` and 1 for
/// `Some`, then the payload at offset 4.
const fn option_encoding_is_tag_word() -> bool {
    // SAFETY (compile time): transmutes between types of equal size (checked by
    // `transmute`); only initialised words are read (the payload of `None` is not).
    let some: [u32; 2] = unsafe { core::mem::transmute(Some(1.5f32)) };
    let none: [MaybeUninit<u32>; 2] = unsafe { core::mem::transmute(None::<f32>) };
    let section = SectionCoefficients {
        a: 1.5,
        b: 2.5,
        pole_distance: 0.5,
    };
    let some_section: [u32; 4] = unsafe { core::mem::transmute(Some(section)) };
    let none_section: [MaybeUninit<u32>; 4] =
        unsafe { core::mem::transmute(None::<SectionCoefficients>) };
    some[0] == 1
        && some[1] == 1.5f32.to_bits()
        && unsafe { none[0].assume_init() } == 0
        && some_section[0] == 1
        && some_section[1] == 1.5f32.to_bits()
        && some_section[3] == 0.5f32.to_bits()
        && unsafe { none_section[0].assume_init() } == 0
}

const _: () = assert!(
    size_of::<Mirror>() == size_of::<Core>()
        && align_of::<Mirror>() == align_of::<Core>()
        && option_encoding_is_tag_word()
        && size_of::<EstimatorLaw>() == 1
        && EstimatorLaw::Eq23 as u8 == FOAIC_ESTIMATOR_LAW_EQ23
        && EstimatorLaw::Eq25Printed as u8 == FOAIC_ESTIMATOR_LAW_EQ25_PRINTED
        && size_of::<IntegralRealization>() == 1
        && IntegralRealization::Literal as u8 == FOAIC_INTEGRAL_LITERAL
        && IntegralRealization::Split as u8 == FOAIC_INTEGRAL_SPLIT
        && same_field!(impedance.phi_minus_i = impedance.phi_minus_i)
        && same_field!(impedance.gamma = impedance.gamma)
        && same_field!(impedance.max_displacement = impedance.max_displacement)
        && same_field!(impedance.max_velocity = impedance.max_velocity)
        && same_field!(estimator.t_eta1 = estimator.t_eta1)
        && same_field!(estimator.t_eta2 = estimator.t_eta2)
        && same_field!(estimator.k_e_hat0 = estimator.k_e_hat0)
        && same_field!(estimator.x_e_hat0 = estimator.x_e_hat0)
        && same_field!(estimator.k_e_bounds.lo = estimator.k_e_bounds.0)
        && same_field!(estimator.k_e_bounds.hi = estimator.k_e_bounds.1)
        && same_field!(estimator.x_e_bounds.lo = estimator.x_e_bounds.0)
        && same_field!(estimator.x_e_bounds.hi = estimator.x_e_bounds.1)
        && offset_of!(Mirror, estimator.contact_gating)
            == offset_of!(Core, estimator.contact_threshold)
        && offset_of!(Mirror, estimator.contact_threshold)
            == offset_of!(Core, estimator.contact_threshold) + 4
        && same_field!(estimator.law = estimator.law)
        && same_field!(fopid.kp = fopid.kp)
        && same_field!(fopid.ki = fopid.ki)
        && same_field!(fopid.kd = fopid.kd)
        && same_field!(
            fopid.integral.filter.differentiating = fopid.integral.filter.differentiating
        )
        && same_field!(fopid.integral.filter.sections = fopid.integral.filter.sections)
        && same_field!(fopid.integral.filter.identity = fopid.integral.filter.identity)
        && same_field!(fopid.integral.filter.sample_period = fopid.integral.filter.sample_period)
        && same_field!(fopid.integral.realization = fopid.integral.realization)
        && same_field!(fopid.integral.half_period = fopid.integral.half_period)
        && same_field!(fopid.derivative.differentiating = fopid.derivative.differentiating)
        && same_field!(fopid.derivative.sections = fopid.derivative.sections)
        && same_field!(fopid.derivative.identity = fopid.derivative.identity)
        && same_field!(fopid.derivative.sample_period = fopid.derivative.sample_period)
        && offset_of!(Mirror, fopid.has_rolloff) == offset_of!(Core, fopid.rolloff)
        && offset_of!(Mirror, fopid.rolloff) == offset_of!(Core, fopid.rolloff) + 4
        && same_field!(fopid.output_limits.lo = fopid.output_limits.0)
        && same_field!(fopid.output_limits.hi = fopid.output_limits.1)
        && same_field!(fopid.offset_decay = fopid.offset_decay)
        && size_of::<FoaicSectionCoefficients>() == size_of::<SectionCoefficients>()
        && offset_of!(FoaicSectionCoefficients, a) == offset_of!(SectionCoefficients, a)
        && offset_of!(FoaicSectionCoefficients, b) == offset_of!(SectionCoefficients, b)
        && offset_of!(FoaicSectionCoefficients, pole_distance)
            == offset_of!(SectionCoefficients, pole_distance),
    "FoaicFoaicCoefficients must have the layout of foaic::strategy::FoaicCoefficients<5>"
);

/// `OUT_OF_RANGE(field)` unless the `Option` tag word `v` is 0 or 1.
fn tag(v: u32, field: &'static str) -> Result<(), FoaicError> {
    if v <= 1 {
        Ok(())
    } else {
        Err(FoaicError::new(FoaicCode::OutOfRange, field))
    }
}

impl FoaicFoaicCoefficients {
    /// These coefficients as the core's type, in place: after checking the bytes whose values
    /// are not all valid core values (the flags, the enums, the `Option` tags; each an
    /// `OUT_OF_RANGE` error naming it), every byte is a valid `FoaicCoefficients<5>` (see the
    /// module docs). The numbers are the core's to check (`Foaic::from_coefficients`).
    pub fn as_core(&self) -> Result<&FoaicCoefficients<FOAIC_SECTIONS>, FoaicError> {
        let (e, f) = (&self.estimator, &self.fopid);
        tag(e.contact_gating, "contact_gating")?;
        flag(e.law, "law")?;
        flag(f.integral.filter.differentiating, "differentiating")?;
        flag(f.integral.filter.identity, "identity")?;
        flag(f.integral.realization, "realization")?;
        flag(f.derivative.differentiating, "differentiating")?;
        flag(f.derivative.identity, "identity")?;
        tag(f.has_rolloff, "has_rolloff")?;
        // SAFETY: the layouts are identical (the const assertion above); every f32 bit pattern
        // is a valid f32; the `bool` and `#[repr(u8)]` enum bytes (two variants, 0 and 1) and
        // the `Option` tag words (0 = None, 1 = Some, checked encoding) were just checked to be
        // 0 or 1; a `None`'s payload is never read by the core. The reference keeps `self`'s
        // lifetime and is shared, as `self` is.
        Ok(unsafe { &*core::ptr::from_ref(self).cast::<FoaicCoefficients<FOAIC_SECTIONS>>() })
    }
}

fn section_to(c: &SectionCoefficients) -> FoaicSectionCoefficients {
    FoaicSectionCoefficients {
        a: c.a,
        b: c.b,
        pole_distance: c.pole_distance,
    }
}

fn oustaloup_to(c: &OustaloupCoefficients<FOAIC_SECTIONS>) -> FoaicOustaloupCoefficients {
    FoaicOustaloupCoefficients {
        differentiating: u8::from(c.differentiating),
        sections: c.sections.map(|s| section_to(&s)),
        identity: u8::from(c.identity),
        sample_period: c.sample_period,
    }
}

/// The host-side extraction (`foaic_foaic_coefficients`), field by field: a `None`'s payload
/// is written as 0 (it is uninitialised in the core value, so a byte copy could not be used).
impl From<&FoaicCoefficients<FOAIC_SECTIONS>> for FoaicFoaicCoefficients {
    fn from(c: &FoaicCoefficients<FOAIC_SECTIONS>) -> Self {
        let (e, f): (&EstimatorCoefficients, &FopidCoefficients<FOAIC_SECTIONS>) =
            (&c.estimator, &c.fopid);
        let i: &FractionalIntegralCoefficients<FOAIC_SECTIONS> = &f.integral;
        let z: &ImpedanceCoefficients = &c.impedance;
        FoaicFoaicCoefficients {
            impedance: FoaicImpedanceCoefficients {
                phi_minus_i: z.phi_minus_i,
                gamma: z.gamma,
                max_displacement: z.max_displacement,
                max_velocity: z.max_velocity,
            },
            estimator: FoaicEstimatorCoefficients {
                t_eta1: e.t_eta1,
                t_eta2: e.t_eta2,
                k_e_hat0: e.k_e_hat0,
                x_e_hat0: e.x_e_hat0,
                k_e_bounds: e.k_e_bounds.into(),
                x_e_bounds: e.x_e_bounds.into(),
                contact_gating: u32::from(e.contact_threshold.is_some()),
                contact_threshold: e.contact_threshold.unwrap_or(0.0),
                law: law_to(e.law),
            },
            fopid: FoaicFopidCoefficients {
                kp: f.kp,
                ki: f.ki,
                kd: f.kd,
                integral: FoaicIntegralCoefficients {
                    filter: oustaloup_to(&i.filter),
                    realization: realization_to(i.realization),
                    half_period: i.half_period,
                },
                derivative: oustaloup_to(&f.derivative),
                has_rolloff: u32::from(f.rolloff.is_some()),
                rolloff: f.rolloff.as_ref().map(section_to).unwrap_or_default(),
                output_limits: f.output_limits.into(),
                offset_decay: f.offset_decay,
            },
        }
    }
}
