//! The desired-force profiles f_r(t) of the paper's Section 5: constant, sinusoidal
//! (12 + 3 sin(πt/3) N), and piecewise-constant steps (Table 1's 50 → 100 → 80 N).

use crate::surface::Schedule;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The time-varying part added to the (stepped) base value of the desired force.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum ForceShape {
    /// f_r = base.
    Constant,
    /// f_r = base + amplitude·sin(2πt/period) (paper: 3 N, period 6 s, i.e. sin(πt/3)).
    Sine {
        /// Amplitude, N.
        amplitude: f64,
        /// Period, s.
        period: f64,
    },
}

/// A desired-force profile: a stepped base value plus a shape.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceReference {
    /// The base value f0 and its steps, N.
    pub base: Schedule,
    /// What is added to the base, N.
    pub shape: ForceShape,
}

impl ForceReference {
    /// f_r(t), N.
    pub fn at(&self, t: f64) -> f64 {
        let extra = match self.shape {
            ForceShape::Constant => 0.0,
            ForceShape::Sine { amplitude, period } => amplitude * (2.0 * PI * t / period).sin(),
        };
        self.base.at(t) + extra
    }
}
