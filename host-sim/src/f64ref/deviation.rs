//! Deviation figures between a candidate signal and a reference on the same time grid: rms
//! over the whole run, and max (with its instant) after a settling window.

use anyhow::{ensure, Result};

/// Deviation of a candidate from a reference.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Deviation {
    /// Root mean square of `candidate − reference` over every grid point of the run.
    pub rms: f64,
    /// Largest `|candidate − reference|` at or after the settling window.
    pub max: f64,
    /// Instant of `max`, s.
    pub t_max: f64,
}

/// Computes the [`Deviation`] of `candidate` from `reference` on the grid `t`; `max` counts
/// only instants `t ≥ after`.
///
/// # Errors
/// Columns of different lengths, or an empty run.
pub fn deviation(t: &[f64], reference: &[f64], candidate: &[f64], after: f64) -> Result<Deviation> {
    ensure!(
        t.len() == reference.len() && t.len() == candidate.len() && !t.is_empty(),
        "deviation: lengths differ or are empty (t {}, reference {}, candidate {})",
        t.len(),
        reference.len(),
        candidate.len()
    );
    let mut sum = 0.0;
    let mut out = Deviation::default();
    for ((ti, r), c) in t.iter().zip(reference).zip(candidate) {
        let d = c - r;
        sum += d * d;
        // NaN counts as infinitely far.
        let a = if d.is_nan() { f64::INFINITY } else { d.abs() };
        if *ti >= after && a > out.max {
            out.max = a;
            out.t_max = *ti;
        }
    }
    out.rms = (sum / t.len() as f64).sqrt();
    if out.rms.is_nan() {
        out.rms = f64::INFINITY;
    }
    Ok(out)
}
