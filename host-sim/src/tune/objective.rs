//! What the tuner minimizes: the score of one closed-loop run ([`Objective`]: the MSE of the
//! paper's eq. 45 over the scenario's error window, or the ITAE) and how the scores of several
//! cases (scenarios × stiffnesses) combine into one cost ([`Aggregate`]).
//!
//! Each case's score is divided by the same score of that case's hand-tuned gains (the gains in
//! its scenario file: the paper's for the built-ins), so a cost of 0.8 means "20 % better than
//! the paper" whatever the surface, and the worst case or the mean over cases compares like with
//! like (raw MSEs of the four surfaces differ by orders of magnitude).

use std::fmt;
use std::str::FromStr;

/// The score of one run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Objective {
    /// Mean square force error over the error window, N² (eq. 45).
    #[default]
    Mse,
    /// Integral of time × absolute force error over the whole run, ∫ t |f_e − f_r| dt, N·s².
    Itae,
}

impl Objective {
    /// The CLI name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Mse => "mse",
            Self::Itae => "itae",
        }
    }

    /// This objective's value of `o`.
    pub fn of(self, o: &Outcome) -> f64 {
        match self {
            Self::Mse => o.mse,
            Self::Itae => o.itae,
        }
    }
}

impl FromStr for Objective {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "mse" => Ok(Self::Mse),
            "itae" => Ok(Self::Itae),
            _ => Err(format!("unknown objective `{s}`: expected mse or itae")),
        }
    }
}

impl fmt::Display for Objective {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// How the normalized scores of several cases combine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Aggregate {
    /// The largest normalized score (minimax: the gains are judged by their worst case).
    #[default]
    Worst,
    /// The arithmetic mean of the normalized scores.
    Mean,
}

impl Aggregate {
    /// The CLI name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Worst => "worst",
            Self::Mean => "mean",
        }
    }

    /// Combines `values` (NaN if empty or if any is NaN).
    pub fn combine(self, values: &[f64]) -> f64 {
        if values.is_empty() || values.iter().any(|v| v.is_nan()) {
            return f64::NAN;
        }
        match self {
            Self::Worst => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            Self::Mean => values.iter().sum::<f64>() / values.len() as f64,
        }
    }
}

impl FromStr for Aggregate {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "worst" => Ok(Self::Worst),
            "mean" => Ok(Self::Mean),
            _ => Err(format!("unknown aggregate `{s}`: expected worst or mean")),
        }
    }
}

impl fmt::Display for Aggregate {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What the tuner needs from one closed-loop run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outcome {
    /// MSE of f_e − f_r over the error window, N² (eq. 45).
    pub mse: f64,
    /// ∫ t |f_e − f_r| dt over the run, N·s².
    pub itae: f64,
    /// Peak relative excess of f_e over f_r anywhere in the run, % (the simulator's metric).
    pub overshoot_pct: f64,
    /// The same before the error window opens: the contact transient's overshoot, %
    /// ([`crate::metrics`]).
    pub contact_overshoot_pct: f64,
    /// Share of the samples (0–1) in which a controller bound (impedance displacement or
    /// velocity, FOPID output, estimator projection) or an actuator (joint torque) limit was
    /// active.
    pub saturated_fraction: f64,
}

impl Outcome {
    /// True if a score is NaN or infinite: the run diverged.
    pub fn diverged(&self) -> bool {
        !(self.mse.is_finite()
            && self.itae.is_finite()
            && self.overshoot_pct.is_finite()
            && self.contact_overshoot_pct.is_finite())
            || self.saturated_fraction.is_nan()
    }
}

/// ITAE = ∫ t |e(t)| dt by the trapezoidal rule over samples `(t, e)`, N·s² (NaN if any sample
/// is not finite).
pub fn itae(t: &[f64], e: &[f64]) -> f64 {
    let mut sum = 0.0;
    for (tw, ew) in t.windows(2).zip(e.windows(2)) {
        if let ([t0, t1], [e0, e1]) = (tw, ew) {
            sum += 0.5 * (t1 - t0) * (t0 * e0.abs() + t1 * e1.abs());
        }
    }
    if t.iter().chain(e).all(|v| v.is_finite()) {
        sum
    } else {
        f64::NAN
    }
}
