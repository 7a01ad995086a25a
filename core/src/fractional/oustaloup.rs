//! The Oustaloup approximation of `s^α` (paper eq. 32–33), designed in f64 and realized as a
//! cascade of `S` first-order Tustin sections stepped in f32.

use super::section::{Form, Section, SectionCoefficients, SectionState};
use crate::complex::Complex;
use crate::error::{finite_f32, ordered_f32, positive_f32, ConfigError};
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

/// The Oustaloup filter of `s^α` (paper eq. 32–33) as `S` first-order sections.
///
/// Discretization: **Tustin, prewarped at the geometric band centre** `ω_c = sqrt(ω_b ω_h)`,
/// `s = κ (1 − z⁻¹)/(1 + z⁻¹)`, `κ = ω_c/tan(ω_c T/2)`. Why:
/// - Tustin maps every left-half-plane corner strictly inside the unit circle for *any* T and
///   any corner up to Nyquist (forward Euler goes unstable for corners above 2/T; the matched
///   z-transform is stable too, but needs a gain fix-up per section and bends the power law
///   near Nyquist), and maps s = 0 to z = 1, so the DC gain of the design (ω_b^α) is kept
///   exactly (tested);
/// - the realized response at ω equals the analog design at `κ tan(ωT/2)`, so the power-law
///   shape survives the warping as a pure frequency rescaling; prewarping at ω_c makes it exact
///   at the centre of the band, where the approximation is best. For the default band at the
///   paper's T the prewarp differs from plain Tustin (κ = 2/T) by (ω_c T)²/12 ≈ 3e-9.
///
/// The gain `K = ω_h^α` is spread as `K^(1/S)` over the sections. `Copy`, immutable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oustaloup<const S: usize> {
    sections: [Section; S],
    /// α = 0: the operator is the identity and is stepped by a bypass (exact).
    identity: bool,
    /// Largest accepted input magnitude (see [`Oustaloup::input_limit`]), in the input's unit.
    input_limit: f32,
    /// The realized form every section shares: an Oustaloup zero lies below its pole in every
    /// section for α > 0 (all differentiating: high-pass form) and above it for α < 0 (all
    /// integrating: low-pass form; α = 0 gives identity sections, low-pass form too).
    form: Form,
    /// Sample period T, s (for [`Oustaloup::frequency_response`]).
    sample_period: f32,
}

/// Precomputed coefficients of an [`Oustaloup`] cascade: plain `Copy` data (f32 and `bool`),
/// constructible in a `const`, for building the operator on a target without linking the f64
/// design maths ([`Oustaloup::from_coefficients`]). Produced on the host by
/// [`Oustaloup::coefficients`]; `from_coefficients(&o.coefficients())` equals `o`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "[crate::fractional::SectionCoefficients; S]: serde::Serialize",
        deserialize = "[crate::fractional::SectionCoefficients; S]: serde::Deserialize<'de>"
    ))
)]
// Layout-stable: the C interface (core/ffi) reads C-written coefficients as this type in place.
#[repr(C)]
pub struct OustaloupCoefficients<const S: usize> {
    /// `true`: every section is in the high-pass (differentiating, α > 0) form; `false`: in
    /// the low-pass (integrating, α ≤ 0) form (see the `section` module docs).
    pub differentiating: bool,
    /// The sections in cascade order.
    pub sections: [SectionCoefficients; S],
    /// α = 0: every section must then be an exact pass-through (`a = 1`, `b = 0`, low-pass).
    pub identity: bool,
    /// Sample period T, s (> 0).
    pub sample_period: f32,
}

/// Per-operator state of an [`Oustaloup`] cascade: two f32 per section (its internal state
/// and its previous input), 2S f32. The first section's previous input is the cascade's last
/// accepted input, the value held in place of a bad one. `Default` is at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OustaloupState<const S: usize> {
    /// Per-section state.
    pub(crate) x: [SectionState; S],
}

impl<const S: usize> OustaloupState<S> {
    /// The cascade's last accepted input (0 at rest).
    pub(crate) fn last_input(&self) -> f32 {
        self.x.first().map_or(0.0, |x| x[1])
    }
}

/// Largest input magnitude for which no value in the cascade can overflow (see
/// [`Oustaloup::step`] for the derivation), from the stored coefficients. Computed in f32 (the
/// deduction for rounding covers the f32 evaluation of the decay) so that the design path and
/// [`Oustaloup::from_coefficients`] give the same limit without f64 code on a target; 0 if
/// the bound overflows.
pub(crate) fn input_limit(sections: impl IntoIterator<Item = Section>) -> f32 {
    const MARGIN: f32 = 1024.0; // 2^10
    let mut gain = 1.0f32; // bound on the section's input per unit cascade input
    let mut peak = 1.0f32;
    for sec in sections {
        let (p, y) = section_bound(&sec, gain);
        peak = if p > peak { p } else { peak };
        gain = y;
    }
    let limit = f32::MAX / MARGIN / peak;
    // A NaN bound (∞ · 0 in a section) propagates to the last output bound.
    if limit.is_finite() && gain.is_finite() {
        limit
    } else {
        0.0
    }
}

/// (largest of the state and output bounds, output bound) of one section whose input is
/// bounded by `gain`, see [`Oustaloup::step`]. Out of line: construction-time code, one copy
/// for every cascade (flash).
#[inline(never)]
fn section_bound(sec: &Section, gain: f32) -> (f32, f32) {
    // Deduction from each decay for f32 rounding, and its floor (a stalled pole), see `step`.
    const ROUNDING: f32 = 1.0 / 8_388_608.0; // 2^-23
    const STALL: f32 = 1.0 / 67_108_864.0; // 2^-26
    let dp = sec.pole_distance;
    // 1 − |1 − d_p| without cancellation (2 − d_p is exact for d_p in [1, 2]).
    let d = if dp <= 1.0 { dp } else { 2.0 - dp };
    let decay = d - ROUNDING;
    let decay = if decay > STALL { decay } else { STALL };
    let (a, b) = (sec.a.abs(), sec.b.abs());
    let (s, y) = match sec.form {
        Form::LowPass => {
            let s = b * gain / decay;
            (s, a * (gain + s))
        }
        Form::HighPass => {
            let s = gain * (1.0 + dp / decay);
            (s, a * gain + b * s)
        }
    };
    (if s > y { s } else { y }, y)
}

/// The state of the f64 twin recursion [`Oustaloup::step_f64`] (host references and tests).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OustaloupStateF64<const S: usize> {
    x: [[f64; 2]; S],
}

impl<const S: usize> Default for OustaloupStateF64<S> {
    fn default() -> Self {
        Self { x: [[0.0; 2]; S] }
    }
}

impl<const S: usize> Default for OustaloupState<S> {
    fn default() -> Self {
        Self { x: [[0.0; 2]; S] }
    }
}

impl<const S: usize> OustaloupState<S> {
    /// Back to rest (all section states and the held input at 0).
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

impl<const S: usize> Oustaloup<S> {
    const NONZERO: () = assert!(S >= 1, "an Oustaloup cascade needs at least one section");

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
    /// design maths is linked). Checked in f32: every section finite with its pole distance
    /// in (0, 2), i.e. stable (`NonFinite("sections")`, `OutOfRange("sections")`); `identity`
    /// only with pass-through sections (`OutOfRange("identity")`); `sample_period` > 0
    /// (`NotPositive`/`NonFinite("sample_period")`); a cascade whose internal gain bound
    /// overflows f32, leaving no input it could accept (`OutOfRange("sections")`).
    pub fn from_coefficients(c: &OustaloupCoefficients<S>) -> Result<Self, ConfigError> {
        let () = Self::NONZERO;
        let form = if c.differentiating {
            Form::HighPass
        } else {
            Form::LowPass
        };
        // Checked first, then mapped straight into the result (filling a local array and
        // moving it costs a memcpy: ~900 B of flash).
        for sc in &c.sections {
            Section::from_coefficients(form, sc, "sections")?;
        }
        if c.identity && (c.differentiating || !c.sections.iter().all(|s| s.a == 1.0 && s.b == 0.0))
        {
            return Err(ConfigError::OutOfRange("identity"));
        }
        let sample_period = positive_f32(c.sample_period, "sample_period")?;
        let input_limit = input_limit(c.sections.iter().map(|sc| Section::with_form(form, sc)));
        if !(input_limit > 0.0) {
            return Err(ConfigError::OutOfRange("sections"));
        }
        Ok(Self {
            sections: c.sections.map(|sc| Section::with_form(form, &sc)),
            identity: c.identity,
            input_limit,
            form,
            sample_period,
        })
    }

    /// The precomputed coefficients of this operator, for [`Oustaloup::from_coefficients`].
    pub fn coefficients(&self) -> OustaloupCoefficients<S> {
        let mut sections = [Section::IDENTITY.coefficients(); S];
        for (c, sec) in sections.iter_mut().zip(self.sections.iter()) {
            *c = sec.coefficients();
        }
        OustaloupCoefficients {
            differentiating: self.form == Form::HighPass,
            sections,
            identity: self.identity,
            sample_period: self.sample_period,
        }
    }

    /// The sections, in cascade order (for bounds over a longer chain, see the FOPID).
    pub(crate) fn sections(&self) -> &[Section; S] {
        &self.sections
    }

    /// The design proper, on a validated band (`alpha` in [−1, 1]).
    pub(crate) fn design(alpha: f64, band: &Band, form: OustaloupForm) -> Self {
        let () = Self::NONZERO;
        let (wb, wh) = (band.omega_b, band.omega_h);
        let n = S as f64;
        // Gain K = ω_h^α spread evenly: K^(1/S) per section.
        let share = libm::exp(alpha * libm::log(wh) / n);
        let mut sections = [Section::IDENTITY; S];
        // Every zero lies below its pole for α > 0 and above it for α < 0 (the exponents of
        // eq. 33 differ by 2α/N), so one form serves the cascade; chosen from the sign of α,
        // not per section, so that rounding of a tiny α cannot mix forms.
        let form_of_sections = if alpha > 0.0 {
            Form::HighPass
        } else {
            Form::LowPass
        };
        for (j, sec) in sections.iter_mut().enumerate() {
            let (zero, pole) = match form {
                OustaloupForm::Xue => {
                    // eq. 33, k = j + 1: ω_b ω_u^((2k − 1 ∓ α)/N), ω_u = sqrt(ω_h/ω_b).
                    let wu = libm::sqrt(wh / wb);
                    let k = (j + 1) as f64;
                    (
                        wb * libm::pow(wu, (2.0 * k - 1.0 - alpha) / n),
                        wb * libm::pow(wu, (2.0 * k - 1.0 + alpha) / n),
                    )
                }
                OustaloupForm::Fomcon => {
                    // k = j − N, N = (S − 1)/2: ω_b (ω_h/ω_b)^((k + N + (1 ∓ α)/2)/(2N + 1)).
                    let half = ((S - 1) / 2) as f64;
                    let k = j as f64 - half;
                    let mu = wh / wb;
                    (
                        wb * libm::pow(mu, (k + half + 0.5 * (1.0 - alpha)) / (2.0 * half + 1.0)),
                        wb * libm::pow(mu, (k + half + 0.5 * (1.0 + alpha)) / (2.0 * half + 1.0)),
                    )
                }
            };
            *sec = Section::tustin_in(form_of_sections, zero, pole, band.kappa, share);
        }
        Self {
            sections,
            identity: alpha == 0.0,
            input_limit: input_limit(sections.iter().copied()),
            form: form_of_sections,
            sample_period: band.t as f32,
        }
    }

    /// Largest input magnitude `step` accepts, in the input's unit; a larger (or non-finite)
    /// input is replaced by the last accepted one. Computed at design time so that no state,
    /// intermediate value or output of the cascade can overflow f32 for inputs up to it
    /// (bounded-input bound of every section, see [`Oustaloup::step`]); ≥ 1e20 for the
    /// default designs (asserted by `core/tests/operator_recovery.rs`), far above any
    /// physical input.
    pub fn input_limit(&self) -> f32 {
        self.input_limit
    }

    /// One sample of `y ≈ D^α u` (u in any unit, y in that unit·s^−α).
    ///
    /// Constant time (3S multiplies), no design work. Recovery rule: an input that is
    /// non-finite or larger in magnitude than [`Oustaloup::input_limit`] is replaced by the
    /// last accepted input (zero-order hold over the dropout). The limit is chosen at design
    /// time so that, for every input up to it, no section state, intermediate value or output
    /// can leave the f32 range (see below), so the state is never written with a non-finite
    /// value and one compare on the input replaces a finiteness test per section (12 for
    /// S = 5 on the M4F and M0 alike; measured in `tests/firmware/BENCHMARKS-firmware.md`).
    /// Inputs of physically impossible size must be rejected upstream (see the input guard);
    /// this rule only keeps the arithmetic finite.
    ///
    /// The bound: a section with pole distance `d_p` (decay `δ = 1 − |1 − d_p|` per sample)
    /// and input bounded by `U` keeps its state below `|b| U/δ` in the low-pass form and, in
    /// the high-pass form (a filtered sum of input differences, which telescopes),
    /// `U (1 + d_p/δ)`; its output stays below `|g| (U + s)` resp. `|c_0| U + |c_1| s`. For
    /// f32 rounding (a few ulps of the state per sample) δ is reduced by `2^−23`; a pole whose
    /// decay rounds away entirely stalls instead of decaying and grows no further than
    /// `2^26` times its increment, so δ is floored at `2^−26`. The limit is
    /// `f32::MAX / (2^10 · peak)`, peak the largest of these bounds over the cascade per unit
    /// input; the factor 2^10 covers the intermediate sums (≤ 4× a bound) and rounding.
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
        // One form for the whole cascade (see `form`): one branch per cascade instead of one
        // per section. The identity (α = 0) needs no bypass: its sections are exact
        // pass-throughs (g = 1, e = 0, state 0).
        let mut y = u;
        match self.form {
            Form::LowPass => {
                for (sec, xs) in self.sections.iter().zip(state.x.iter_mut()) {
                    y = sec.step_lowpass(xs, y);
                }
            }
            Form::HighPass => {
                for (sec, xs) in self.sections.iter().zip(state.x.iter_mut()) {
                    y = sec.step_highpass(xs, y);
                }
            }
        }
        y
    }

    /// The same recursion in f64 on the same f32-stored coefficients: the reference for the
    /// f32-vs-f64 realization tests and for host references.
    pub fn step_f64(&self, state: &mut OustaloupStateF64<S>, u: f64) -> f64 {
        if self.identity {
            return u;
        }
        let mut y = u;
        for (sec, xs) in self.sections.iter().zip(state.x.iter_mut()) {
            y = sec.step_f64(xs, y);
        }
        y
    }

    /// Magnitude (linear) and phase (rad, unwrapped as the sum of the section phases) of the
    /// *realized* discrete filter at `z = e^{jωT}`, `omega` in rad/s (0 ≤ ω < π/T), evaluated in
    /// f64 from the stored f32 coefficients.
    pub fn frequency_response(&self, omega: f64) -> (f64, f64) {
        let theta = omega * f64::from(self.sample_period);
        self.response_theta(theta)
    }

    fn response_theta(&self, theta: f64) -> (f64, f64) {
        let mut mag = 1.0;
        let mut phase = 0.0;
        for sec in &self.sections {
            let h: Complex = sec.response(theta);
            mag *= h.abs();
            phase += h.arg();
        }
        (mag, phase)
    }

    /// Sample period T, s.
    pub fn sample_period(&self) -> f32 {
        self.sample_period
    }

    /// Upper bound on the peak gain of the realized filter: the product over the sections of
    /// the ℓ1 norms of their impulse responses, `Π |g| (1 + |d_z − d_p|/(1 − |p_d|))`. For any input
    /// with `|u| ≤ U`, exact arithmetic on the stored coefficients gives `|y| ≤ bound · U`
    /// (bounded-input bounded-output; finite because every pole is strictly inside the unit
    /// circle). Useful for sizing output limits on the target.
    pub fn peak_gain_bound(&self) -> f64 {
        if self.identity {
            return 1.0;
        }
        self.sections.iter().map(Section::l1_norm).product()
    }

    /// DC gain of the realized filter (at z = 1): `Π g d_z/d_p` (= ω_b^α by design).
    pub fn dc_gain(&self) -> f64 {
        if self.identity {
            return 1.0;
        }
        self.sections.iter().map(|s| s.equilibrium(1.0).0).product()
    }

    /// z-plane poles of the realized sections (real), `1 − d_p` from the stored distances.
    pub fn poles(&self) -> [f64; S] {
        let mut p = [0.0; S];
        for (pi, s) in p.iter_mut().zip(self.sections.iter()) {
            *pi = s.pole();
        }
        p
    }

    /// z-plane zeros of the realized sections (real).
    pub fn zeros(&self) -> [f64; S] {
        let mut z = [0.0; S];
        for (zi, s) in z.iter_mut().zip(self.sections.iter()) {
            *zi = s.zero();
        }
        z
    }

    /// Pole distances `d_p = 1 − p` as stored (f32), for precision checks.
    pub fn pole_distances(&self) -> [f32; S] {
        let mut d = [0.0; S];
        for (di, s) in d.iter_mut().zip(self.sections.iter()) {
            *di = s.pole_distance;
        }
        d
    }

    /// The state at rest under the constant input `u`: stepping it with `u` returns
    /// `dc_gain() · u` and leaves it (up to rounding) unchanged. Used for bumpless retuning.
    pub fn steady_state(&self, u: f32) -> OustaloupState<S> {
        // Identity sections included: their equilibrium is `[0, u]`, so the held input is u.
        let mut st = OustaloupState::<S>::default();
        let mut v = f64::from(u);
        for (sec, xs) in self.sections.iter().zip(st.x.iter_mut()) {
            let (y, x) = sec.equilibrium(v);
            *xs = [x[0] as f32, x[1] as f32];
            v = y;
        }
        if st.x.iter().flatten().all(|x| x.is_finite()) {
            st
        } else {
            OustaloupState::default()
        }
    }

    /// The smallest pole distance (slowest mode), for decay rates derived from this filter.
    pub(crate) fn slowest_pole_distance(&self) -> f32 {
        self.sections
            .iter()
            .map(|s| s.pole_distance)
            .fold(f32::INFINITY, f32::min)
    }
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
