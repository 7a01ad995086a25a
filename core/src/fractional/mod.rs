//! Fractional-order operators in f32: the Oustaloup approximation of `s^α` (paper eq. 32–33)
//! realized in parallel (its partial fractions: a direct term and one first-order branch per
//! pole, every weight positive), the fractional integral `D^−λ` in its
//! literal and split realizations, and the short-memory Grünwald–Letnikov operator (eq. 31).
//!
//! Every operator follows the core's pattern: immutable `Copy` coefficients designed in f64 by
//! a fallible constructor, a separate state with `Default` and `reset`, and an f32 `step`
//! that cannot fail and runs in constant time.
//!
//! - `section`: one first-order low-pass section, its pole stored as a distance from 1 (the
//!   derivative roll-off), and the realized form of an Oustaloup operator.
//! - [`oustaloup`]: the design (Xue's N-term form of eq. 33, or FOMCON's 2N+1 form) and the
//!   Tustin discretization prewarped at the geometric band centre, realized in parallel.
//! - [`integral`]: `D^−λ`, literal (`s^−λ`) or split (`(1/s)·s^(1−λ)`).
//! - [`grunwald`]: `D^α` by Grünwald–Letnikov over the last `L` samples.
//! - [`response`]: the ideal response `(jω)^α` and the Tustin warp.
//!
//! # Measured accuracy (asserted by `core/tests/`)
//!
//! **Band ripple** (gain vs |jω|^α, phase vs απ/2), a decade inside the band, as a function
//! of the section spacing δ = log10(ω_h/ω_b)/S, over |α| ≤ 1 (`oustaloup_response.rs`):
//!
//! | δ (decades/section) | ≤ 1.0 | ≤ 1.2 | ≤ 1.3 | ≤ 1.4 | ≤ 1.5 |
//! |---|---|---|---|---|---|
//! | gain ripple, dB | 0.24 | 0.49 | 0.65 | 0.82 | 1.01 |
//! | phase error, ° | 6.3 | 6.3 | 5.8 | 6.3 | 8.0 |
//!
//! The phase error a decade inside is dominated by the band edges, not by the spacing.
//! Sparser designs leave a staircase: δ = 2 / 3 / 5 / 7.5 measured 2.1 / 4.5 / 9.5 / 15.7 dB
//! and 14 / 26 / 43 / 55° (asserted per spacing too).
//! Default design (S = N = 5 over [1e-3, 1e3] rad/s, δ = 1.2) on [1e-2, 1e2] rad/s:
//! α = ±0.5: 0.49 dB, 4.74°; α = 0.8: 0.29 dB, 5.05°. Discretization adds a pure frequency
//! warp, (κ tan(ωT/2)/ω)^α, ≤ 0.08 dB at ω = ω_h/10 even with ω_h at Nyquist
//! (20 log10(tan(π/20)/(π/20)) = 0.072). Separately tested: the discrete response equals the analog eq. 32–33 at the warped frequency to within
//! the f32 coefficient rounding (≲ 1e-6 relative), and the DC gain is ω_b^α.
//!
//! **Analytic oracles** (`oracles.rs`; default band, S = 5, T = 1 ms and 0.2 ms, λ, μ in
//! {0.2, 0.5, 0.8, 1}): D^−λ of a step (t^λ/Γ(1+λ)) and of a ramp (t^(1+λ)/Γ(2+λ)), D^μ of
//! a ramp (t^(1−μ)/Γ(2−μ)): relative error ≤ 2.00 % on [0.1, 5] s and ≤ 1.64 % on [1, 5] s
//! (asserted: 2.5 % and 1.7 %). Worst cases: λ = 1 literal ramp at 0.1 s; λ = ½ step.
//!
//! **Literal vs split integral** (λ = ½, step input, T = 1 ms): on [0.1, 5] s both are within
//! 1.9 % of t^λ/Γ(1+λ) (split 1.7–1.8 %, literal 1.8–1.9 %; at λ = 0.8 split 0.8 %, literal
//! 1.1–1.3 %). Over long runs they part: at t = 1000 s the literal form is 21 % low (it
//! settles at its DC gain ω_b^−λ), the split form 24 % high; at 2000 s −38 % vs +51 %. The
//! decisive difference is structural: only the split form has a pole at z = 1, so only it
//! removes a constant error in closed loop. **Default: split.**
//!
//! **f32 vs f64** on the same coefficients: ≤ 1.3e-5 of the peak output over 20 000 random
//! samples (asserted 1e-4); after 10^6 samples of a step at T = 1 ms (1000 s): 8.4e-8 for
//! the literal integral (its integrating branches carry a state of the size of the output and
//! are Kahan-compensated; the cascade of sections this replaced, uncompensated, drifted 1.5e-3)
//! and 6.8e-7 for the split one (Kahan-compensated accumulator; its differentiating branches
//! have zero state at DC; 8e-7 with the cascade). Without compensation the split drift
//! measured 1.6e-2.
//! Known f32 limit: a pole distance below half an ulp (≈ 6e-8, e.g. ω_b = 1e-4 rad/s at
//! T = 10 µs) no longer decays in f32; such a state stalls instead of decaying, stays
//! bounded, and matters only after ~1/ω_b seconds.
//!
//! **Grünwald–Letnikov** (`grunwald.rs`), step oracle at T = 1 ms: with a memory covering the
//! horizon (L = 5001, 5 s) max error 0.37 % (λ = ½), 0.72 % (λ = 0.8), at 5001 multiply-adds
//! and 20 kB of state per operator per sample; with L = 1000 (1 s) the error at 5 s is 55 %
//! (it forgets). The Oustaloup operator (S = 5, parallel): 11 multiplies, 44 bytes of state, ≤ 2 %.

pub mod grunwald;
pub mod integral;
pub mod oustaloup;
pub mod response;
pub(crate) mod section;

pub use grunwald::{GrunwaldLetnikov, GrunwaldState};
pub use integral::FractionalIntegralCoefficients;
pub use integral::{
    FractionalIntegral, FractionalIntegralConfig, FractionalIntegralState, IntegralRealization,
};
pub use oustaloup::{
    BranchCoefficients, Oustaloup, OustaloupCoefficients, OustaloupConfig, OustaloupForm,
    OustaloupState, OustaloupStateF64,
};
pub use response::ideal_response;
pub use section::SectionCoefficients;
