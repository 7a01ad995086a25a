//! Stability of one gain set over a range of environment stiffness k_e: Routh–Hurwitz on the
//! integer-order loop (eq. 42/43 for the bare derivative, the quartic with the derivative
//! roll-off; see [`foaic::stability`]) and Matignon's criterion (Lemma 1 on eq. 40, with the
//! roll-off if any) at log-spaced samples of the range, plus the worst case of Routh–Hurwitz over
//! the whole interval.
//!
//! Bare derivative: eq. 43's margin `(b + kd k_e)(k + kp k_e) − m ki k_e` is a quadratic in k_e,
//! `kd kp k_e² + (b kp + k kd − m ki) k_e + b k`, so its minimum over `[lo, hi]` is found in closed
//! form (at an end or at the vertex). Rolled off: the quartic's relative margin
//! `Δ3 / (a3 a2 a1) = 1 − a4 a1/(a3 a2) − a3 a0/(a2 a1)` is a rational function of k_e without a
//! closed-form minimum; it is scanned at [`WORST_CASE_SCAN`] log-spaced points and refined by
//! golden-section search around the smallest. Matignon's margin has no such form and is sampled.

use crate::experiment::StiffnessRange;
use foaic::stability::{
    integer_order_polynomial, matignon, routh_hurwitz, LoopParameters, Verdict,
};
use foaic::ConfigError;

/// Both verdicts at one stiffness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffnessVerdict {
    /// Environment stiffness k_e, N/m.
    pub k_e: f64,
    /// Routh–Hurwitz on the integer-order loop (λ = μ = 1): eq. 43, or the quartic with the
    /// roll-off. Margin in the N²/m²-like units of eq. 43.
    pub routh_hurwitz: Verdict,
    /// That margin divided by `a2 a1` of the characteristic polynomial: `1 − m ki k_e / (a2 a1)`
    /// (bare), `1 − a4 a1/(a3 a2) − a3 a0/(a2 a1)` (rolled off); dimensionless, comparable across
    /// k_e (> 0 stable, at most 1).
    pub routh_hurwitz_relative: f64,
    /// Matignon's criterion with the gain set's λ, μ (and roll-off). Margin in rad.
    pub matignon: Verdict,
}

/// The verdicts of one gain set over a stiffness range.
#[derive(Debug, Clone, PartialEq)]
pub struct RangeReport {
    /// One row per stiffness sample, in increasing k_e.
    pub samples: Vec<StiffnessVerdict>,
    /// The minimum of Routh–Hurwitz's relative margin over the whole interval, and where (exact
    /// for the bare derivative, scanned and refined with the roll-off).
    pub routh_hurwitz_worst: StiffnessVerdict,
    /// The sample with the smallest Matignon margin.
    pub matignon_worst: StiffnessVerdict,
}

impl RangeReport {
    /// Stable by Matignon at every sample (the criterion for the fractional loop).
    pub fn matignon_stable(&self) -> bool {
        self.samples.iter().all(|s| s.matignon.stable)
    }

    /// Stable by Routh–Hurwitz (integer orders) over the whole interval.
    pub fn routh_hurwitz_stable(&self) -> bool {
        self.routh_hurwitz_worst.routh_hurwitz.stable
    }
}

/// Routh–Hurwitz's verdict and relative margin at `k_e`.
fn routh_hurwitz_at(template: &LoopParameters, k_e: f64) -> Result<(Verdict, f64), ConfigError> {
    let p = LoopParameters { k_e, ..*template };
    let rh = routh_hurwitz(&p)?;
    let [_, a1, a2, _, _] = integer_order_polynomial(&p)?;
    Ok((rh, rh.margin / (a2 * a1)))
}

fn verdict_at(template: &LoopParameters, k_e: f64) -> Result<StiffnessVerdict, ConfigError> {
    let (rh, relative) = routh_hurwitz_at(template, k_e)?;
    Ok(StiffnessVerdict {
        k_e,
        routh_hurwitz: rh,
        routh_hurwitz_relative: relative,
        matignon: matignon(&LoopParameters { k_e, ..*template })?,
    })
}

/// Points of the log-spaced scan of the rolled-off Routh–Hurwitz margin over the interval: 400
/// points over a 25× range (2000–50000 N/m) are 0.8 % apart in k_e, and the golden-section
/// refinement between the neighbours of the smallest then finds the minimum to 1e-9 in log k_e.
pub const WORST_CASE_SCAN: usize = 400;

/// The k_e in `[lo, hi]` (a bracket of one minimum) minimizing `f`, by golden-section search in
/// log k_e to 1e-9 relative width.
fn golden_min(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (lo.ln(), hi.ln());
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (f(c.exp()), f(d.exp()));
    while b - a > 1e-9 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c.exp());
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d.exp());
        }
    }
    (0.5 * (a + b)).exp()
}

/// Checks `template` (its `k_e` ignored) at `n` log-spaced stiffness samples of `range`, and
/// finds the exact worst case of eq. 43 over the interval. Errors: the core's, naming the field
/// (for example λ, μ without a common denominator ≤ 20).
pub fn check_range(
    template: &LoopParameters,
    range: StiffnessRange,
    n: usize,
) -> Result<RangeReport, ConfigError> {
    let samples = range
        .samples(n)
        .into_iter()
        .map(|k_e| verdict_at(template, k_e))
        .collect::<Result<Vec<_>, _>>()?;
    // Relative margin 1 − m ki k_e / ((b + kd k_e)(k + kp k_e)): its minimum over k_e is where
    // g(k_e) = k_e / ((b + kd k_e)(k + kp k_e)) is largest, at sqrt(b k / (kd kp)) (g' = 0) when
    // that lies inside the interval, else at an end.
    let p = template;
    let mut candidates = vec![range.lo, range.hi];
    if p.derivative_rolloff.is_some() {
        let scan = range.samples(WORST_CASE_SCAN);
        let relative = |k_e: f64| routh_hurwitz_at(template, k_e).map(|(_, r)| r);
        let values = scan
            .iter()
            .map(|&k| relative(k))
            .collect::<Result<Vec<_>, _>>()?;
        if let Some((i, _)) = values.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)) {
            let lo = scan.get(i.saturating_sub(1)).copied().unwrap_or(range.lo);
            let hi = scan.get(i + 1).copied().unwrap_or(range.hi);
            if lo < hi {
                candidates.push(golden_min(|k| relative(k).unwrap_or(f64::INFINITY), lo, hi));
            }
        }
    } else if p.kd * p.kp > 0.0 {
        let vertex = (p.b * p.k / (p.kd * p.kp)).sqrt();
        if vertex > range.lo && vertex < range.hi {
            candidates.push(vertex);
        }
    }
    let mut rh_worst: Option<StiffnessVerdict> = None;
    for k_e in candidates {
        let v = verdict_at(template, k_e)?;
        if rh_worst.is_none_or(|w| v.routh_hurwitz_relative < w.routh_hurwitz_relative) {
            rh_worst = Some(v);
        }
    }
    let mut m_worst: Option<StiffnessVerdict> = None;
    for v in &samples {
        if m_worst.is_none_or(|w| v.matignon.margin < w.matignon.margin) {
            m_worst = Some(*v);
        }
    }
    match (rh_worst, m_worst) {
        (Some(routh_hurwitz_worst), Some(matignon_worst)) => Ok(RangeReport {
            samples,
            routh_hurwitz_worst,
            matignon_worst,
        }),
        // Unreachable: `samples(n)` is never empty and the candidates hold both ends.
        _ => Err(ConfigError::OutOfRange("k_e")),
    }
}
