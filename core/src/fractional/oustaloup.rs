//! The Oustaloup approximation of `s^α` (paper eq. 32–33), designed in f64 and realized in
//! parallel (a direct term and `S` first-order Tustin branches, the partial fractions of the
//! design) stepped in f32.

use super::section::{Form, Section};
use crate::complex::Complex;
use crate::error::{finite_f32, ordered_f32, pole_distance_f32, positive_f32, ConfigError};
use core::f64::consts::PI;

/// Which indexing of the Oustaloup corner frequencies to use.
///
/// Both place the corners at `ω_b (ω_h/ω_b)^((j + ½ ∓ α/2)/S)`, j = 0..S−1 (zeros with −,
/// poles with +), and both use `K = ω_h^α`: with `S` sections the two forms give *the same*
/// filter. They differ in what "N" means: Xue's N is `S`, FOMCON's N is `(S − 1)/2`, so the
/// FOMCON form only exists for odd `S`. The variant exists so that a configuration written
/// against either toolbox maps onto `S` without surprises (tested to coincide).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum OustaloupForm {
    /// The paper's eq. 32–33 (Xue's `ousta_fod`): `ω_u = sqrt(ω_h/ω_b)`,
    /// zeros `ω'_k = ω_b ω_u^((2k−1−α)/N)`, poles `ω_k = ω_b ω_u^((2k−1+α)/N)`, `K = ω_h^α`,
    /// k = 1..N with N = S. The default.
    #[default]
    Xue,
    /// FOMCON's `oustafod`: 2N+1 pairs, k = −N..N,
    /// zeros `ω_b (ω_h/ω_b)^((k+N+(1−α)/2)/(2N+1))`, poles with `(1+α)`, `K = ω_h^α`.
    /// Needs `S = 2N + 1` odd; an even `S` is rejected with `OutOfRange("form")`.
    Fomcon,
}

/// Settings of one Oustaloup operator `s^α` (paper eq. 32–33), in physical units.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct OustaloupConfig {
    /// Order α, in [−1, 1]: > 0 differentiates, < 0 integrates, 0 is the identity.
    pub order: f32,
    /// Lower band edge ω_b, rad/s (> 0, < `omega_h`).
    pub omega_b: f32,
    /// Upper band edge ω_h, rad/s (> `omega_b`, < π/T, the Nyquist limit).
    pub omega_h: f32,
    /// Sample period T, s (> 0).
    pub sample_period: f32,
    /// Indexing of the corners (both give the same filter, see [`OustaloupForm`]).
    pub form: OustaloupForm,
}

impl OustaloupConfig {
    /// Default lower band edge ω_b, rad/s (FOMCON's default; the paper states none).
    pub const DEFAULT_OMEGA_B: f32 = 1e-3;
    /// Default upper band edge ω_h, rad/s (FOMCON's default; the paper states none).
    pub const DEFAULT_OMEGA_H: f32 = 1e3;

    /// `s^order` at sample period `sample_period` (s) with the documented defaults
    /// ω_b = 1e-3 rad/s, ω_h = 1e3 rad/s (FOMCON's; the paper states none) and the
    /// [`OustaloupForm::Xue`] form of eq. 32–33. The number of sections is the `S` of
    /// [`Oustaloup<S>`] (5 is FOMCON's default N).
    pub fn new(order: f32, sample_period: f32) -> Self {
        Self {
            order,
            omega_b: Self::DEFAULT_OMEGA_B,
            omega_h: Self::DEFAULT_OMEGA_H,
            sample_period,
            form: OustaloupForm::Xue,
        }
    }
}

/// Validated design quantities shared by every operator built on an Oustaloup band.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Band {
    pub(crate) omega_b: f64,
    pub(crate) omega_h: f64,
    pub(crate) t: f64,
    /// Tustin constant κ (1/s), prewarped at the geometric band centre.
    pub(crate) kappa: f64,
}

impl Band {
    /// Validates `0 < ω_b < ω_h < π/T`, `T > 0`, and computes the prewarped Tustin constant
    /// `κ = ω_c / tan(ω_c T/2)` at the geometric centre `ω_c = sqrt(ω_b ω_h)`.
    pub(crate) fn new(omega_b: f32, omega_h: f32, sample_period: f32) -> Result<Self, ConfigError> {
        let t = f64::from(positive_f32(sample_period, "sample_period")?);
        let wb = positive_f32(omega_b, "omega_b")?;
        let wh = positive_f32(omega_h, "omega_h")?;
        ordered_f32(wb, wh, "omega_b..omega_h")?;
        let (wb, wh) = (f64::from(wb), f64::from(wh));
        // π/T is a derived design limit: computed, and compared, in f64.
        if wh >= PI / t {
            return Err(ConfigError::AboveNyquist("omega_h"));
        }
        let wc = libm::sqrt(wb * wh);
        let kappa = wc / libm::tan(0.5 * wc * t);
        Ok(Self {
            omega_b: wb,
            omega_h: wh,
            t,
            kappa,
        })
    }
}

/// The Oustaloup filter of `s^α` (paper eq. 32–33), realized in parallel: a direct term and `S`
/// first-order branches, one per pole of the design.
///
/// # Design
///
/// Discretization: **Tustin, prewarped at the geometric band centre** `ω_c = sqrt(ω_b ω_h)`,
/// `s = κ (1 − z⁻¹)/(1 + z⁻¹)`, `κ = ω_c/tan(ω_c T/2)`. Why:
/// - Tustin maps every left-half-plane corner strictly inside the unit circle for *any* T and
///   any corner up to Nyquist (forward Euler goes unstable for corners above 2/T; the matched
///   z-transform is stable too, but needs a gain fix-up and bends the power law near Nyquist),
///   and maps s = 0 to z = 1, so the DC gain of the design (ω_b^α) is kept exactly (tested);
/// - the realized response at ω equals the analog design at `κ tan(ωT/2)`, so the power-law
///   shape survives the warping as a pure frequency rescaling; prewarping at ω_c makes it exact
///   at the centre of the band, where the approximation is best. For the default band at the
///   paper's T the prewarp differs from plain Tustin (κ = 2/T) by (ω_c T)²/12 ≈ 3e-9.
///
/// # Realization: partial fractions with same-signed terms
///
/// The zeros `ω'_j` and poles `ω_j` of eq. 33 interlace (for α > 0 the lowest corner is a zero,
/// for α < 0 a pole), and an interlaced rational function expands into partial fractions whose
/// residues all have one sign (the Foster forms of RL and RC impedances). With
/// `ω'_j/ω_k = (ω_h/ω_b)^((j − k − α)/S)` and `ω_j/ω_k = (ω_h/ω_b)^((j − k)/S)`, computed in
/// f64 with `expm1` so that no difference of nearby corners cancels:
///
/// - *differentiating* (α > 0, high-pass form): `H(s) = ω_b^α + Σ R_k s/(s + ω_k)`,
///   `R_k = −K Π_j (ω'_j/ω_k − 1) / Π_{j≠k} (ω_j/ω_k − 1) > 0`; each branch maps to
///   `c_k (1 − z⁻¹)/(1 − p_k z⁻¹)` with `c_k = R_k κ/(κ + ω_k)`:
///
///   ```text
///   s_k[n] = s_k[n−1] − d_k s_k[n−1] + (u[n] − u[n−1]),   y[n] = ω_b^α u[n] + Σ c_k s_k[n]
///   ```
/// - *integrating* (α ≤ 0, low-pass form): `H(s) = K + Σ A_k/(s + ω_k)`,
///   `A_k = K ω_k Π_j (ω'_j/ω_k − 1) / Π_{j≠k} (ω_j/ω_k − 1) > 0`; each branch maps to
///   `A_k/(κ + ω_k) (1 + e_k' z⁻¹/(1 − p_k z⁻¹))`, which gives a direct term
///   `D = K + Σ A_k/(κ + ω_k)` and `e_k = 2κ A_k/(κ + ω_k)²`:
///
///   ```text
///   y[n] = D u[n] + Σ s_k[n],   s_k[n+1] = s_k[n] − d_k s_k[n] + e_k u[n]
///   ```
///
/// `K = ω_h^α`, `d_k = 1 − p_k = 2ω_k/(κ + ω_k)` the pole's distance from z = 1 (computed in f64
/// from the corner, never by subtracting: the slow poles sit a few f32 ulps below 1). Every
/// stored weight is positive, so the DC gain, the high-frequency gain and the real and
/// imaginary parts of the response at every frequency are sums of same-signed terms: f32
/// rounding of the weights moves them by at most the weights' own relative rounding. The
/// differentiating form has zero branch state at DC (no drift under a constant input, as the
/// split integral needs); the integrating form's states carry the low-frequency gain, as the
/// cascade's integrating sections did.
///
/// # Why parallel, not a cascade (measured)
///
/// The previous realization was a cascade of `S` first-order sections (same poles, same
/// design): 5 f32 operations and 2 state words per section, every section waiting for the
/// one before. The parallel form needs 3 operations and 1 state word per branch (plus one
/// shared input difference and the direct term), and its branches are independent, so the
/// dependency chain is one branch plus the output sum. FOAIC on the Cortex-M4F
/// (`tests/firmware/run`): see `tests/firmware/BENCHMARKS-firmware.md`.
///
/// `Copy`, immutable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oustaloup<const S: usize> {
    /// The direct term: `ω_b^α` (high-pass form) or `D` (low-pass form).
    direct: f32,
    /// The branches, slowest pole first.
    branches: [BranchCoefficients; S],
    /// α = 0: the operator is the identity (direct term 1, all weights 0).
    identity: bool,
    /// Largest accepted input magnitude (see [`Oustaloup::input_limit`]), in the input's unit.
    input_limit: f32,
    /// The realized form: high-pass for α > 0 (differentiating), low-pass for α ≤ 0.
    form: Form,
    /// Sample period T, s (for [`Oustaloup::frequency_response`]).
    sample_period: f32,
}

/// One branch of the parallel realization of an [`Oustaloup`] operator: plain data for the
/// design-off-target path.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BranchCoefficients {
    /// `c_k` (high-pass form, in the operator's gain unit) or `e_k` (low-pass form, in the
    /// gain unit), > 0 for a design (0 for a cancelled pole, α = ±1, or the identity).
    pub weight: f32,
    /// Pole distance `d_k = 1 − p_k`, in (0, 2) (a stable real pole).
    pub pole_distance: f32,
}

/// Precomputed coefficients of an [`Oustaloup`] operator: plain `Copy` data (f32 and `bool`),
/// constructible in a `const`, for building the operator on a target without linking the f64
/// design maths ([`Oustaloup::from_coefficients`]). Produced on the host by
/// [`Oustaloup::coefficients`]; `from_coefficients(&o.coefficients())` equals `o`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "[crate::fractional::BranchCoefficients; S]: serde::Serialize",
        deserialize = "[crate::fractional::BranchCoefficients; S]: serde::Deserialize<'de>"
    ))
)]
// Layout-stable: the C interface (core/ffi) reads C-written coefficients as this type in place.
#[repr(C)]
pub struct OustaloupCoefficients<const S: usize> {
    /// `true`: the high-pass (differentiating, α > 0) form; `false`: the low-pass
    /// (integrating, α ≤ 0) form (see [`Oustaloup`]).
    pub differentiating: bool,
    /// The direct term: `ω_b^α` (high-pass form) or `D` (low-pass form), gain unit.
    pub direct: f32,
    /// The branches.
    pub branches: [BranchCoefficients; S],
    /// α = 0: then the form must be low-pass with `direct = 1` and every weight 0.
    pub identity: bool,
    /// Sample period T, s (> 0).
    pub sample_period: f32,
}

/// Per-operator state of an [`Oustaloup`] operator: one f32 per branch and the last accepted
/// input (the high-pass form's `u[n−1]`, and the value held in place of a bad input), S + 1
/// f32. `Default` is at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OustaloupState<const S: usize> {
    /// Per-branch state `s_k`.
    pub(crate) x: [f32; S],
    /// Kahan compensation of each `s_k` (low-pass form only; 0 in the high-pass form).
    pub(crate) lo: [f32; S],
    /// The last accepted input.
    pub(crate) prev: f32,
}

impl<const S: usize> OustaloupState<S> {
    /// The operator's last accepted input (0 at rest).
    pub(crate) fn last_input(&self) -> f32 {
        self.prev
    }
}

/// An [`Oustaloup`] operator known, by construction, to be in the differentiating (high-pass)
/// form (α > 0): the FOPID's `s^μ`. Its own type so that its state,
/// [`DifferentiatingState`], has no Kahan-compensation words (the differentiating branches
/// have zero state at DC and need none, see [`Oustaloup`]) and its step no branch on the form.
/// `Copy`, immutable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Differentiating<const S: usize>(Oustaloup<S>);

/// State of a [`Differentiating`] operator: one f32 per branch and the last accepted input
/// (`u[n−1]`, and the value held in place of a bad input), S + 1 f32. `Default` is at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct DifferentiatingState<const S: usize> {
    /// Per-branch state `s_k`.
    x: [f32; S],
    /// The last accepted input.
    prev: f32,
}

impl<const S: usize> Default for DifferentiatingState<S> {
    fn default() -> Self {
        Self {
            x: [0.0; S],
            prev: 0.0,
        }
    }
}

impl<const S: usize> Differentiating<S> {
    /// `op` if it is in the differentiating form, else `None`.
    pub(crate) fn new(op: Oustaloup<S>) -> Option<Self> {
        (op.form == Form::HighPass).then_some(Self(op))
    }

    /// The operator.
    pub(crate) fn operator(&self) -> &Oustaloup<S> {
        &self.0
    }

    /// [`Oustaloup::step`] of the high-pass form: an input beyond [`Oustaloup::input_limit`]
    /// (or non-finite) is replaced by the last accepted one.
    pub(crate) fn step(&self, state: &mut DifferentiatingState<S>, u: f32) -> f32 {
        let u = if u.abs() <= self.0.input_limit {
            u
        } else {
            state.prev
        };
        self.step_accepted(state, u)
    }

    /// [`Oustaloup::step_accepted`] of the high-pass form: `|u| ≤`
    /// [`Oustaloup::input_limit`], tested by the caller.
    #[inline(always)]
    pub(crate) fn step_accepted(&self, state: &mut DifferentiatingState<S>, u: f32) -> f32 {
        let y = high_pass_step(&self.0, &mut state.x, state.prev, u);
        state.prev = u;
        y
    }

    /// The state at rest under the constant input `u` (every branch 0, the last input `u`),
    /// as [`Oustaloup::steady_state`].
    pub(crate) fn steady_state(u: f32) -> DifferentiatingState<S> {
        DifferentiatingState {
            x: [0.0; S],
            prev: u,
        }
    }
}

/// The high-pass form's branches (see [`Oustaloup`]): `s_k ← s_k − d_k s_k + (u − u_prev)`,
/// returns `ω_b^α u + Σ c_k s_k`. Shared by both state types.
#[inline(always)]
fn high_pass_step<const S: usize>(op: &Oustaloup<S>, x: &mut [f32; S], prev: f32, u: f32) -> f32 {
    let mut y = op.direct * u;
    let du = u - prev;
    for (b, s) in op.branches.iter().zip(x.iter_mut()) {
        let new = *s - b.pole_distance * *s + du;
        *s = new;
        y += b.weight * new;
    }
    y
}

/// Deduction from each decay for f32 rounding, and its floor (a stalled pole), see
/// [`Oustaloup::step`].
fn decay_of(dp: f32) -> f32 {
    const ROUNDING: f32 = 1.0 / 8_388_608.0; // 2^-23
    const STALL: f32 = 1.0 / 67_108_864.0; // 2^-26

    // 1 − |1 − d_p| without cancellation (2 − d_p is exact for d_p in [1, 2]).
    let d = if dp <= 1.0 { dp } else { 2.0 - dp };
    let decay = d - ROUNDING;
    if decay > STALL {
        decay
    } else {
        STALL
    }
}

/// Largest input magnitude for which no value of a chain can overflow, from its bounds per
/// unit input: `peak` (the largest state or intermediate bound so far) and `gain` (the bound
/// on the chain's output so far), then the low-pass `tail` sections after it (see
/// [`Oustaloup::step`] for the derivation). Computed in f32 (the deduction for rounding covers
/// the f32 evaluation of the decay) so that the design path and
/// [`Oustaloup::from_coefficients`] give the same limit without f64 code on a target; 0 if the
/// bound overflows.
pub(crate) fn chain_limit(
    (mut peak, mut gain): (f32, f32),
    tail: impl IntoIterator<Item = Section>,
) -> f32 {
    const MARGIN: f32 = 1024.0; // 2^10
    for sec in tail {
        let (p, y) = section_bound(&sec, gain);
        peak = if p > peak { p } else { peak };
        gain = y;
    }
    let limit = f32::MAX / MARGIN / peak;
    // A NaN bound (∞ · 0) propagates to the last output bound.
    if limit.is_finite() && gain.is_finite() {
        limit
    } else {
        0.0
    }
}

/// (largest of the state and output bounds, output bound) of one low-pass-form section whose
/// input is bounded by `gain`, see [`Oustaloup::step`]. Out of line: construction-time code.
#[inline(never)]
fn section_bound(sec: &Section, gain: f32) -> (f32, f32) {
    let decay = decay_of(sec.pole_distance);
    let s = sec.b.abs() * gain / decay;
    let y = sec.a.abs() * (gain + s);
    (if s > y { s } else { y }, y)
}

/// (largest state or intermediate bound, output bound) per unit input of the operator with
/// these coefficients (see [`Oustaloup::step`]). Out of line: construction-time code.
#[inline(never)]
fn unit_bounds(form: Form, direct: f32, branches: &[BranchCoefficients]) -> (f32, f32) {
    let high_pass = form == Form::HighPass;
    // The high-pass form's input difference is bounded by 2.
    let mut peak = if high_pass { 2.0f32 } else { 1.0 };
    let mut out = direct.abs();
    for b in branches {
        let (s, term) = branch_bound(high_pass, b);
        peak = if s > peak { s } else { peak };
        out += term;
    }
    (if out > peak { out } else { peak }, out)
}

/// (state bound, output term) per unit input of one branch (see [`Oustaloup::step`]):
/// low-pass form `|e|/δ` for both, high-pass form `1 + d_p/δ` and `|c| (1 + d_p/δ)`. Out of
/// line, as a call in [`unit_bounds`]' loop: one copy for both forms and every branch (inlined,
/// the loop was unswitched per form and unrolled, 1.4 KB of construction-time code on the M4F).
#[inline(never)]
fn branch_bound(high_pass: bool, b: &BranchCoefficients) -> (f32, f32) {
    let decay = decay_of(b.pole_distance);
    let w = b.weight.abs();
    if high_pass {
        let s = 1.0 + b.pole_distance / decay;
        (s, w * s)
    } else {
        let s = w / decay;
        (s, s)
    }
}

/// The checks of one branch in [`Oustaloup::from_coefficients`]: the weight finite
/// (`NonFinite("branches")`), the pole distance in (0, 2) (`OutOfRange("branches")`). Out of
/// line, as a call in the loop over the branches: one copy instead of one per branch.
#[inline(never)]
fn check_branch(b: &BranchCoefficients) -> Result<(), ConfigError> {
    finite_f32(b.weight, "branches")?;
    pole_distance_f32(b.pole_distance, "branches")?;
    Ok(())
}

/// The state of the f64 twin recursion [`Oustaloup::step_f64`] (host references and tests).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OustaloupStateF64<const S: usize> {
    x: [f64; S],
    prev: f64,
}

impl<const S: usize> Default for OustaloupStateF64<S> {
    fn default() -> Self {
        Self {
            x: [0.0; S],
            prev: 0.0,
        }
    }
}

impl<const S: usize> Default for OustaloupState<S> {
    fn default() -> Self {
        Self {
            x: [0.0; S],
            lo: [0.0; S],
            prev: 0.0,
        }
    }
}

impl<const S: usize> OustaloupState<S> {
    /// Back to rest (all branch states and the held input at 0).
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

/// `1 − (1 − d) e^{−jθ}` = `2 sin²(θ/2) + d cos θ + j (1 − d) sin θ` (no cancellation near θ = 0).
fn one_minus_pole(d: f64, s2: f64, sin: f64, cos: f64) -> Complex {
    Complex::new(s2 + d * cos, (1.0 - d) * sin)
}

impl<const S: usize> Oustaloup<S> {
    const NONZERO: () = assert!(S >= 1, "an Oustaloup operator needs at least one branch");

    /// Designs the filter in f64 and stores it in f32.
    ///
    /// Rejects: non-finite fields (`NonFinite`), `order` outside [−1, 1] (`OutOfRange("order")`),
    /// non-positive `sample_period`, `omega_b`, `omega_h` (`NotPositive`), `omega_b ≥ omega_h`
    /// (`InvertedRange("omega_b..omega_h")`), `omega_h ≥ π/T` (`AboveNyquist("omega_h")`),
    /// [`OustaloupForm::Fomcon`] with an even `S` (`OutOfRange("form")`).
    pub fn new(cfg: &OustaloupConfig) -> Result<Self, ConfigError> {
        let alpha = finite_f32(cfg.order, "order")?;
        if !(-1.0..=1.0).contains(&alpha) {
            return Err(ConfigError::OutOfRange("order"));
        }
        let alpha = f64::from(alpha);
        let band = Band::new(cfg.omega_b, cfg.omega_h, cfg.sample_period)?;
        if cfg.form == OustaloupForm::Fomcon && S.is_multiple_of(2) {
            return Err(ConfigError::OutOfRange("form"));
        }
        Ok(Self::design(alpha, &band, cfg.form))
    }

    /// Builds the operator from precomputed coefficients (the design-off-target path: no f64
    /// design maths is linked). Checked in f32: the direct term and every weight finite
    /// (`NonFinite("direct")`, `NonFinite("branches")`), every pole distance in (0, 2), i.e.
    /// stable (`OutOfRange("branches")`); `identity` only with the identity's coefficients
    /// (`OutOfRange("identity")`); `sample_period` > 0 (`NotPositive`/`NonFinite("sample_period")`);
    /// an operator whose internal gain bound overflows f32, leaving no input it could accept
    /// (`OutOfRange("branches")`).
    pub fn from_coefficients(c: &OustaloupCoefficients<S>) -> Result<Self, ConfigError> {
        let () = Self::NONZERO;
        let form = if c.differentiating {
            Form::HighPass
        } else {
            Form::LowPass
        };
        finite_f32(c.direct, "direct")?;
        for b in &c.branches {
            check_branch(b)?;
        }
        if c.identity
            && (c.differentiating || c.direct != 1.0 || !c.branches.iter().all(|b| b.weight == 0.0))
        {
            return Err(ConfigError::OutOfRange("identity"));
        }
        let sample_period = positive_f32(c.sample_period, "sample_period")?;
        let input_limit = chain_limit(unit_bounds(form, c.direct, &c.branches), []);
        if !(input_limit > 0.0) {
            return Err(ConfigError::OutOfRange("branches"));
        }
        Ok(Self {
            direct: c.direct,
            branches: c.branches,
            identity: c.identity,
            input_limit,
            form,
            sample_period,
        })
    }

    /// The precomputed coefficients of this operator, for [`Oustaloup::from_coefficients`].
    pub fn coefficients(&self) -> OustaloupCoefficients<S> {
        OustaloupCoefficients {
            differentiating: self.form == Form::HighPass,
            direct: self.direct,
            branches: self.branches,
            identity: self.identity,
            sample_period: self.sample_period,
        }
    }

    /// (largest state or intermediate bound, output bound) per unit input (for bounds over a
    /// longer chain, see the FOPID).
    pub(crate) fn unit_bounds(&self) -> (f32, f32) {
        unit_bounds(self.form, self.direct, &self.branches)
    }

    /// The design proper, on a validated band (`alpha` in [−1, 1]).
    pub(crate) fn design(alpha: f64, band: &Band, form: OustaloupForm) -> Self {
        let () = Self::NONZERO;
        let (wb, wh) = (band.omega_b, band.omega_h);
        let n = S as f64;
        let kappa = band.kappa;
        // K = ω_h^α; the corner ratios are powers of ω_h/ω_b in steps of 1/S.
        let gain = libm::exp(alpha * libm::log(wh));
        let step = libm::log(wh / wb) / n;
        // One form for the whole operator, from the sign of α (not per branch, so that the
        // rounding of a tiny α cannot mix forms).
        let differentiating = alpha > 0.0;
        let mut direct = if differentiating {
            libm::exp(alpha * libm::log(wb))
        } else {
            gain
        };
        let mut branches = [BranchCoefficients {
            weight: 0.0,
            pole_distance: 1.0,
        }; S];
        for (k, br) in branches.iter_mut().enumerate() {
            let pole = match form {
                // eq. 33, k + 1: ω_b ω_u^((2(k+1) − 1 + α)/N), ω_u = sqrt(ω_h/ω_b).
                OustaloupForm::Xue => {
                    wb * libm::pow(
                        libm::sqrt(wh / wb),
                        (2.0 * (k + 1) as f64 - 1.0 + alpha) / n,
                    )
                }
                // k − N, N = (S − 1)/2: ω_b (ω_h/ω_b)^((k + (1 + α)/2)/(2N + 1)).
                OustaloupForm::Fomcon => {
                    let half = ((S - 1) / 2) as f64;
                    let j = k as f64 - half;
                    wb * libm::pow(
                        wh / wb,
                        (j + half + 0.5 * (1.0 + alpha)) / (2.0 * half + 1.0),
                    )
                }
            };
            // Π_j (ω'_j/ω_k − 1) / Π_{j≠k} (ω_j/ω_k − 1), each factor by expm1.
            let mut ratio = 1.0;
            for j in 0..S {
                let d = j as f64 - k as f64;
                ratio *= libm::expm1(step * (d - alpha));
                if j != k {
                    ratio /= libm::expm1(step * d);
                }
            }
            let kp = kappa + pole;
            let weight = if differentiating {
                -gain * ratio * kappa / kp
            } else {
                let a = gain * pole * ratio;
                direct += a / kp;
                2.0 * kappa * a / (kp * kp)
            };
            *br = BranchCoefficients {
                weight: weight as f32,
                pole_distance: (2.0 * pole / kp) as f32,
            };
        }
        let form = if differentiating {
            Form::HighPass
        } else {
            Form::LowPass
        };
        let direct = direct as f32;
        Self {
            direct,
            branches,
            identity: alpha == 0.0,
            input_limit: chain_limit(unit_bounds(form, direct, &branches), []),
            form,
            sample_period: band.t as f32,
        }
    }

    /// Largest input magnitude `step` accepts, in the input's unit; a larger (or non-finite)
    /// input is replaced by the last accepted one. Computed at design time so that no state,
    /// intermediate value or output of the operator can overflow f32 for inputs up to it
    /// (bounded-input bound of every branch, see [`Oustaloup::step`]); ≥ 1e20 for the
    /// default designs (asserted by `core/tests/operator_recovery.rs`), far above any
    /// physical input.
    pub fn input_limit(&self) -> f32 {
        self.input_limit
    }

    /// One sample of `y ≈ D^α u` (u in any unit, y in that unit·s^−α).
    ///
    /// Constant time (2S + 1 multiplies), no design work. Recovery rule: an input that is
    /// non-finite or larger in magnitude than [`Oustaloup::input_limit`] is replaced by the
    /// last accepted input (zero-order hold over the dropout). The limit is chosen at design
    /// time so that, for every input up to it, no branch state, intermediate value or output
    /// can leave the f32 range (see below), so the state is never written with a non-finite
    /// value and one compare on the input replaces a finiteness test per branch.
    /// Inputs of physically impossible size must be rejected upstream (see the input guard);
    /// this rule only keeps the arithmetic finite.
    ///
    /// The bound: a branch with pole distance `d_p` (decay `δ = 1 − |1 − d_p|` per sample) and
    /// input bounded by `U` keeps its state below `|e| U/δ` in the low-pass form and, in the
    /// high-pass form (a filtered sum of input differences, which telescopes),
    /// `U (1 + d_p/δ)`; the output stays below `|direct| U` plus the sum of `|e|`-weighted
    /// resp. `|c|`-weighted state bounds. For f32 rounding (a few ulps of the state per sample)
    /// δ is reduced by `2^−23`; a pole whose decay rounds away entirely stalls instead of
    /// decaying and grows no further than `2^26` times its increment, so δ is floored at
    /// `2^−26`. The limit is `f32::MAX / (2^10 · peak)`, peak the largest of these bounds per
    /// unit input; the factor 2^10 covers the intermediate sums (≤ 4× a bound) and rounding.
    /// `core/tests/operator_recovery.rs` drives every default design at ± its limit for
    /// 2·10^6 samples and checks that nothing overflows.
    #[inline(always)]
    pub fn step(&self, state: &mut OustaloupState<S>, u: f32) -> f32 {
        let u = if u.abs() <= self.input_limit {
            u
        } else {
            state.last_input()
        };
        self.step_accepted(state, u)
    }

    /// [`Oustaloup::step`] on an input the caller has already accepted: `|u| ≤`
    /// [`Oustaloup::input_limit`] (so finite). The FOPID tests its error against the limit
    /// once, for all three terms.
    #[inline(always)]
    pub(crate) fn step_accepted(&self, state: &mut OustaloupState<S>, u: f32) -> f32 {
        // One form for the whole operator (see `form`): one branch per operator. The
        // identity (α = 0) needs no bypass: direct term 1, weights 0, states 0.
        let y = match self.form {
            Form::LowPass => {
                let mut y = self.direct * u;
                for ((b, s), lo) in self
                    .branches
                    .iter()
                    .zip(state.x.iter_mut())
                    .zip(state.lo.iter_mut())
                {
                    let old = *s;
                    // s += e u − d s, compensated (see `compensated.rs`).
                    let inc = (b.weight * u - b.pole_distance * old) - *lo;
                    let new = old + inc;
                    *lo = (new - old) - inc;
                    *s = new;
                    y += old;
                }
                y
            }
            Form::HighPass => high_pass_step(self, &mut state.x, state.prev, u),
        };
        state.prev = u;
        y
    }

    /// Takes the last accepted input back, as if it had been 0: the operator is linear, so
    /// the input `u` of the last [`Oustaloup::step`] is removed from the state (low-pass form
    /// `s_k ← s_k − e_k u`; high-pass form, whose states integrate input differences,
    /// `s_k ← s_k − u`) and the held input set to 0. Returns the change this makes to that
    /// step's output: `−direct · u` (low-pass, whose output read the states before the
    /// update), `−(direct + Σ c_k) · u` (high-pass). Used by the conditional integration of
    /// [`crate::strategy::conditioning`] (eq. C3); constant time.
    #[inline]
    pub(crate) fn retract_last_input(&self, state: &mut OustaloupState<S>) -> f32 {
        let u = state.prev;
        state.prev = 0.0;
        let mut dy = -self.direct * u;
        match self.form {
            Form::LowPass => {
                for (b, s) in self.branches.iter().zip(state.x.iter_mut()) {
                    *s -= b.weight * u;
                }
            }
            Form::HighPass => {
                for (b, s) in self.branches.iter().zip(state.x.iter_mut()) {
                    *s -= u;
                    dy -= b.weight * u;
                }
            }
        }
        dy
    }

    /// The same recursion in f64 on the same f32-stored coefficients: the reference for the
    /// f32-vs-f64 realization tests and for host references.
    pub fn step_f64(&self, state: &mut OustaloupStateF64<S>, u: f64) -> f64 {
        if self.identity {
            return u;
        }
        let mut y = f64::from(self.direct) * u;
        for (b, s) in self.branches.iter().zip(state.x.iter_mut()) {
            let (w, dp) = (f64::from(b.weight), f64::from(b.pole_distance));
            match self.form {
                Form::LowPass => {
                    let old = *s;
                    *s = old - dp * old + w * u;
                    y += old;
                }
                Form::HighPass => {
                    *s = *s - dp * *s + (u - state.prev);
                    y += w * *s;
                }
            }
        }
        state.prev = u;
        y
    }

    /// Magnitude (linear) and phase (rad) of the *realized* discrete filter at `z = e^{jωT}`,
    /// `omega` in rad/s (0 ≤ ω < π/T), evaluated in f64 from the stored f32 coefficients. Its
    /// real part is a sum of positive terms, so the phase is the principal one, in (−π/2, π/2).
    pub fn frequency_response(&self, omega: f64) -> (f64, f64) {
        let theta = omega * f64::from(self.sample_period);
        let h = self.response_theta(theta);
        (h.abs(), h.arg())
    }

    fn response_theta(&self, theta: f64) -> Complex {
        let s2 = 2.0 * libm::pow(libm::sin(0.5 * theta), 2.0);
        let (sin, cos) = (libm::sin(theta), libm::cos(theta));
        let mut h = Complex::new(f64::from(self.direct), 0.0);
        // High-pass numerator 1 − e^{−jθ}; low-pass numerator e^{−jθ}.
        let num = match self.form {
            Form::HighPass => one_minus_pole(0.0, s2, sin, cos),
            Form::LowPass => Complex::new(cos, -sin),
        };
        for b in &self.branches {
            let den = one_minus_pole(f64::from(b.pole_distance), s2, sin, cos);
            h = h + Complex::new(f64::from(b.weight), 0.0) * num / den;
        }
        h
    }

    /// Sample period T, s.
    pub fn sample_period(&self) -> f32 {
        self.sample_period
    }

    /// Upper bound on the peak gain of the realized filter: the ℓ1 norm bound of its impulse
    /// response, `|direct| + Σ |c_k| (1 + d_k/(1 − |p_k|))` (high-pass form) resp.
    /// `|D| + Σ |e_k|/(1 − |p_k|)` (low-pass form). For any input with `|u| ≤ U`, exact
    /// arithmetic on the stored coefficients gives `|y| ≤ bound · U` (bounded-input
    /// bounded-output; finite because every pole is strictly inside the unit circle). Useful
    /// for sizing output limits on the target.
    pub fn peak_gain_bound(&self) -> f64 {
        if self.identity {
            return 1.0;
        }
        let mut bound = libm::fabs(f64::from(self.direct));
        for b in &self.branches {
            let dp = f64::from(b.pole_distance);
            let decay = 1.0 - libm::fabs(1.0 - dp);
            let w = libm::fabs(f64::from(b.weight));
            bound += match self.form {
                Form::HighPass => w * (1.0 + dp / decay),
                Form::LowPass => w / decay,
            };
        }
        bound
    }

    /// DC gain of the realized filter (at z = 1): `ω_b^α` as stored (high-pass form) resp.
    /// `D + Σ e_k/d_k` (low-pass form), = ω_b^α by design.
    pub fn dc_gain(&self) -> f64 {
        if self.identity {
            return 1.0;
        }
        let direct = f64::from(self.direct);
        match self.form {
            Form::HighPass => direct,
            Form::LowPass => {
                direct
                    + self
                        .branches
                        .iter()
                        .map(|b| f64::from(b.weight) / f64::from(b.pole_distance))
                        .sum::<f64>()
            }
        }
    }

    /// z-plane poles of the realized branches (real), `1 − d_k` from the stored distances.
    pub fn poles(&self) -> [f64; S] {
        let mut p = [0.0; S];
        for (pi, b) in p.iter_mut().zip(self.branches.iter()) {
            *pi = 1.0 - f64::from(b.pole_distance);
        }
        p
    }

    /// z-plane zeros of the realized filter (real), found in f64 from the stored coefficients:
    /// between consecutive poles `H` is monotonic along the real axis (its derivative is a sum
    /// of same-signed terms) and runs from −∞ to +∞, so each zero is bracketed by two poles
    /// (the high-pass form's first by z = 1, the low-pass form's last by z = −1) and found by
    /// bisection on the distance `1 − z`, which keeps the relative precision of a zero next to
    /// z = 1. A branch of weight 0 (a pole cancelled by a zero, α = ±1 exactly, or the
    /// identity) contributes its pole as the zero.
    pub fn zeros(&self) -> [f64; S] {
        let mut z = self.poles();
        // Distances of the poles in effect, ascending.
        let mut d = [0.0f64; S];
        let mut m = 0;
        for b in self.branches.iter().filter(|b| b.weight != 0.0) {
            if let Some(slot) = d.get_mut(m) {
                *slot = f64::from(b.pole_distance);
                m += 1;
            }
        }
        if let Some(active) = d.get_mut(..m) {
            active.sort_unstable_by(f64::total_cmp);
        }
        let direct = f64::from(self.direct);
        let form = self.form;
        // H at the real point z = 1 − x, from the stored weights.
        let h = |x: f64| -> f64 {
            self.branches.iter().fold(direct, |acc, b| {
                let (w, dp) = (f64::from(b.weight), f64::from(b.pole_distance));
                match form {
                    // (1 − z⁻¹)/(1 − p z⁻¹) = (z − 1)/(z − p) = −x/(d − x)
                    Form::HighPass => acc - w * x / (dp - x),
                    // z⁻¹/(1 − p z⁻¹) = 1/(z − p) = 1/(d − x)
                    Form::LowPass => acc + w / (dp - x),
                }
            })
        };
        let active = d.get(..m).unwrap_or(&[]);
        // Brackets: high-pass (0, d_0), (d_0, d_1), …; low-pass (d_0, d_1), …, (d_last, 2).
        let mut slot = 0;
        for (k, zk) in z.iter_mut().enumerate() {
            // The cancelled branches keep their pole as the zero.
            if self.branches.get(k).is_none_or(|b| b.weight == 0.0) {
                continue;
            }
            let (lo, hi) = match form {
                Form::HighPass => (
                    if slot == 0 {
                        0.0
                    } else {
                        active.get(slot - 1).copied().unwrap_or(0.0)
                    },
                    active.get(slot).copied().unwrap_or(2.0),
                ),
                Form::LowPass => (
                    active.get(slot).copied().unwrap_or(0.0),
                    active.get(slot + 1).copied().unwrap_or(2.0),
                ),
            };
            // High-pass: H falls across the bracket; low-pass: it rises.
            *zk = 1.0 - bisect(&h, lo, hi, form == Form::HighPass);
            slot += 1;
        }
        z
    }

    /// Pole distances `d_k = 1 − p_k` as stored (f32), for precision checks.
    pub fn pole_distances(&self) -> [f32; S] {
        let mut d = [0.0; S];
        for (di, b) in d.iter_mut().zip(self.branches.iter()) {
            *di = b.pole_distance;
        }
        d
    }

    /// The state at rest under the constant input `u`: stepping it with `u` returns
    /// `dc_gain() · u` and leaves it (up to rounding) unchanged. Used for bumpless retuning.
    pub fn steady_state(&self, u: f32) -> OustaloupState<S> {
        let mut st = OustaloupState::<S> {
            x: [0.0; S],
            lo: [0.0; S],
            prev: u,
        };
        if self.form == Form::LowPass {
            for (s, b) in st.x.iter_mut().zip(self.branches.iter()) {
                *s = (f64::from(b.weight) * f64::from(u) / f64::from(b.pole_distance)) as f32;
            }
        }
        if st.x.iter().all(|x| x.is_finite()) {
            st
        } else {
            OustaloupState::default()
        }
    }

    /// The smallest pole distance (slowest mode), for decay rates derived from this filter.
    pub(crate) fn slowest_pole_distance(&self) -> f32 {
        self.branches
            .iter()
            .map(|b| b.pole_distance)
            .fold(f32::INFINITY, f32::min)
    }
}

/// The root of `h` in the open interval (lo, hi), where `h` is monotonic (`falling` or rising),
/// by bisection until the midpoint no longer moves (the last bit of f64).
fn bisect(h: &impl Fn(f64) -> f64, lo: f64, hi: f64, falling: bool) -> f64 {
    let (mut a, mut b) = (lo, hi);
    for _ in 0..4096 {
        let m = 0.5 * (a + b);
        if !(m > a && m < b) {
            break;
        }
        let fm = h(m);
        // Past the root when h has crossed zero in the direction it runs.
        let past = if falling { fm < 0.0 } else { fm > 0.0 };
        if past {
            b = m;
        } else {
            a = m;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn with(f: impl Fn(&mut OustaloupConfig)) -> Result<Oustaloup<5>, ConfigError> {
        let mut c = OustaloupConfig::new(0.5, 1e-3);
        f(&mut c);
        Oustaloup::new(&c)
    }

    #[test]
    fn rejects_bad_configurations_naming_the_field() {
        assert!(with(|_| ()).is_ok());
        assert_eq!(
            with(|c| c.order = 1.5).err(),
            Some(ConfigError::OutOfRange("order"))
        );
        assert_eq!(
            with(|c| c.order = f32::NAN).err(),
            Some(ConfigError::NonFinite("order"))
        );
        assert_eq!(
            with(|c| c.sample_period = -1.0).err(),
            Some(ConfigError::NotPositive("sample_period"))
        );
        assert_eq!(
            with(|c| c.omega_b = f32::INFINITY).err(),
            Some(ConfigError::NonFinite("omega_b"))
        );
        assert_eq!(
            with(|c| c.omega_h = 1e-3).err(),
            Some(ConfigError::InvertedRange("omega_b..omega_h"))
        );
        // π/T = 3141.59 rad/s at T = 1 ms.
        assert_eq!(
            with(|c| c.omega_h = 3141.6).err(),
            Some(ConfigError::AboveNyquist("omega_h"))
        );
        assert!(with(|c| c.omega_h = 3141.5).is_ok());
        assert!(with(|c| c.order = -1.0).is_ok());
    }

    #[test]
    fn defaults_are_the_documented_ones() {
        let c = OustaloupConfig::new(0.3, 2e-4);
        assert_eq!(
            (c.omega_b, c.omega_h, c.form),
            (1e-3, 1e3, OustaloupForm::Xue)
        );
    }

    #[test]
    fn reset_returns_to_rest() {
        let o = Oustaloup::<3>::new(&OustaloupConfig::new(0.7, 1e-3)).unwrap();
        let mut st = OustaloupState::default();
        o.step(&mut st, 4.0);
        assert_ne!(st, OustaloupState::default());
        st.reset();
        assert_eq!(st, OustaloupState::default());
    }

    #[test]
    fn steady_state_is_a_fixed_point() {
        let o = Oustaloup::<5>::new(&OustaloupConfig::new(-0.6, 1e-3)).unwrap();
        let mut st = o.steady_state(2.0);
        let y = o.step(&mut st, 2.0);
        // f32 rounding of states of order ω_b^−0.6 ≈ 63 times the input: 1e-5 relative.
        assert!((f64::from(y) / (2.0 * o.dc_gain()) - 1.0).abs() < 1e-5);
    }
}
