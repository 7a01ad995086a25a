//! A closed range of environment stiffness k_e, N/m: what the stability checks
//! ([`crate::stability`]) sweep and what the tuner ([`crate::tune`]) makes robust over. It is a
//! type of the experiment, not of either tool, so neither imports the other.

use std::fmt;
use std::str::FromStr;

/// A closed stiffness interval `[lo, hi]`, N/m, `0 < lo ≤ hi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffnessRange {
    /// Lower end, N/m.
    pub lo: f64,
    /// Upper end, N/m.
    pub hi: f64,
}

impl StiffnessRange {
    /// The range `[lo, hi]`; `Err` says what is wrong.
    pub fn new(lo: f64, hi: f64) -> Result<Self, String> {
        if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo <= hi) {
            return Err(format!(
                "stiffness range must satisfy 0 < LO <= HI (N/m, finite), got {lo}:{hi}"
            ));
        }
        Ok(Self { lo, hi })
    }

    /// A single stiffness.
    pub fn point(k_e: f64) -> Result<Self, String> {
        Self::new(k_e, k_e)
    }

    /// `n` samples spaced evenly in log k_e, both ends included (`n ≥ 2`; one sample when
    /// `lo == hi` or `n < 2`).
    pub fn samples(&self, n: usize) -> Vec<f64> {
        if self.lo == self.hi || n < 2 {
            return vec![self.lo];
        }
        let (a, b) = (self.lo.ln(), self.hi.ln());
        (0..n)
            .map(|i| (a + (b - a) * i as f64 / (n - 1) as f64).exp())
            .collect()
    }
}

impl FromStr for StiffnessRange {
    type Err = String;

    /// Parses `LO:HI` (N/m), e.g. `2000:50000`, or a single value.
    fn from_str(s: &str) -> Result<Self, String> {
        let num = |t: &str| {
            t.trim()
                .parse::<f64>()
                .map_err(|e| format!("stiffness `{t}` in `{s}` is not a number: {e}"))
        };
        match s.split_once(':') {
            Some((lo, hi)) => Self::new(num(lo)?, num(hi)?),
            None => Self::point(num(s)?),
        }
    }
}

impl fmt::Display for StiffnessRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.lo, self.hi)
    }
}
