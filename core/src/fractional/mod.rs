//! Fractional-order operators in f32: the Oustaloup approximation of `s^α` (paper eq. 32–33)
//! realized as a cascade of first-order sections, the fractional integral `D^−λ` in its
//! literal and split realizations, and the short-memory Grünwald–Letnikov operator (eq. 31).
//!
//! Every operator follows the core's pattern: immutable `Copy` coefficients designed in f64 by
//! a fallible constructor, a separate state with `Default` and `reset`, and an f32 `step`
//! that cannot fail and runs in constant time.
//!
//! - `section`: one first-order section, pole and zero stored as distances from 1.
//! - [`oustaloup`]: the design (Xue's N-term form of eq. 33, or FOMCON's 2N+1 form) and the
//!   Tustin discretization prewarped at the geometric band centre.
//! - [`integral`]: `D^−λ`, literal (`s^−λ`) or split (`(1/s)·s^(1−λ)`).
//! - [`grunwald`]: `D^α` by Grünwald–Letnikov over the last `L` samples.
//! - [`response`]: complex arithmetic, the ideal response `(jω)^α` and the Tustin warp.

pub mod grunwald;
pub mod integral;
pub mod oustaloup;
pub mod response;
pub(crate) mod section;

pub use grunwald::{GrunwaldLetnikov, GrunwaldState};
pub use integral::{
    FractionalIntegral, FractionalIntegralConfig, FractionalIntegralState, IntegralRealization,
};
pub use oustaloup::{Oustaloup, OustaloupConfig, OustaloupForm, OustaloupState};
pub use response::{ideal_response, Complex};
