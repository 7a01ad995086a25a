//! # foaic — adaptive fractional-order impedance control for robot force tracking
//!
//! A `no_std`, allocation-free, f32 implementation of the controller of *"Adaptive Impedance
//! Control for Force Tracking in Manipulators Based on Fractional-Order PID"* (FOAIC), with the
//! three strategies the paper compares it against (CIC, AIC, VIC).
//!
//! Design rules, as in quartiq's `idsp`: values live at run time, shapes live in types.
//! Every block has immutable `Copy` coefficients built once by a fallible constructor (design
//! maths in f64 at construction time, errors naming the bad field, see [`ConfigError`]) and a
//! separate state (`Default`, `reset`) stepped in f32 by a method that cannot fail, never
//! panics and runs in constant time. Transcendental functions go through `libm` explicitly.
//!
//! **Design off target.** The blocks a firmware embeds — [`Oustaloup`],
//! [`FractionalIntegral`], [`Fopid`], [`impedance::ImpedanceModel`],
//! [`estimator::EnvironmentEstimator`] and the strategy [`strategy::Foaic`] — also have a
//! `coefficients()` method returning plain `Copy` data (`…Coefficients`, f32 fields,
//! constructible in a `const`, holding what the step uses and nothing twice) and a
//! `from_coefficients` constructor that checks such data in f32 (finite values, stable poles,
//! ordered bounds; errors name the field) without linking the f64 design maths. A firmware
//! embeds coefficients generated on the host (e.g. [`strategy::FoaicCoefficients`]) and
//! carries only the step and the checks: see `tests/firmware/BENCHMARKS-firmware.md` for the
//! flash this saves. CIC, AIC, VIC and the Grünwald–Letnikov operator are built from their
//! configuration only.
#![cfg_attr(not(test), no_std)]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
// Negated comparisons such as `!(x <= limit)` are deliberate throughout: they send NaN down the
// safe branch, which `x > limit` would not.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod cartesian;
mod compensated;
pub mod complex;
pub mod error;
pub mod estimator;
pub mod fopid;
pub mod fractional;
pub mod guard;
pub mod impedance;
pub mod paper;
pub mod safety;
pub mod stability;
pub mod strategy;

pub use error::ConfigError;
pub use fopid::{Fopid, FopidCoefficients, FopidConfig, FopidOutput, FopidState};
pub use fractional::{
    BranchCoefficients, FractionalIntegral, FractionalIntegralCoefficients,
    FractionalIntegralConfig, FractionalIntegralState, GrunwaldLetnikov, GrunwaldState,
    IntegralRealization, Oustaloup, OustaloupCoefficients, OustaloupConfig, OustaloupForm,
    OustaloupState, OustaloupStateF64, SectionCoefficients,
};
pub use strategy::{Command, Rejection, Sample, Status, Strategy};
