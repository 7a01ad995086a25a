//! Surface position profiles x_e(t) of the paper's Section 5.2.2 (plane, inclined plane,
//! sinusoidal, complex) and the piecewise-constant schedules (steps at given times) used for the
//! robustness scenarios of Table 1 and the `fault-*` scenarios.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The time-varying part of the surface position along the contact axis (m, t in s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum SurfaceShape {
    /// x_e = x0.
    Plane,
    /// x_e = x0 + rate·t (paper: rate = 0.05 m/s).
    Incline {
        /// Speed of the surface along x, m/s.
        rate: f64,
    },
    /// x_e = x0 + amplitude·sin(2πt/period) (paper: 0.01 m, 7 s).
    Sine {
        /// Amplitude, m.
        amplitude: f64,
        /// Period, s.
        period: f64,
    },
    /// x_e = x0 + rate·t·sin(ω t)·e^(−decay·t) (paper: rate = 0.015 m/s, ω = π/2 rad/s,
    /// decay = 0.5 1/s).
    Complex {
        /// Growth rate of the envelope, m/s.
        rate: f64,
        /// Angular frequency ω, rad/s.
        omega: f64,
        /// Decay rate of the envelope, 1/s.
        decay: f64,
    },
}

impl SurfaceShape {
    /// True when `other` is the same shape with the same parameters, bit for bit (then
    /// [`Self::offset`] gives both the same value at any time).
    pub fn same_bits(&self, other: &Self) -> bool {
        let bits = |s: &Self| match *s {
            Self::Plane => (0, [0; 3]),
            Self::Incline { rate } => (1, [rate.to_bits(), 0, 0]),
            Self::Sine { amplitude, period } => (2, [amplitude.to_bits(), period.to_bits(), 0]),
            Self::Complex { rate, omega, decay } => {
                (3, [rate.to_bits(), omega.to_bits(), decay.to_bits()])
            }
        };
        bits(self) == bits(other)
    }

    /// The offset added to x0 at time `t`, m.
    #[inline]
    pub fn offset(&self, t: f64) -> f64 {
        match *self {
            Self::Plane => 0.0,
            Self::Incline { rate } => rate * t,
            Self::Sine { amplitude, period } => amplitude * (2.0 * PI * t / period).sin(),
            Self::Complex { rate, omega, decay } => {
                rate * t * (omega * t).sin() * (-decay * t).exp()
            }
        }
    }

    /// The time derivative of [`Self::offset`], m/s (closed form).
    #[inline]
    pub fn rate_of_change(&self, t: f64) -> f64 {
        match *self {
            Self::Plane => 0.0,
            Self::Incline { rate } => rate,
            Self::Sine { amplitude, period } => {
                let w = 2.0 * PI / period;
                amplitude * w * (w * t).cos()
            }
            Self::Complex { rate, omega, decay } => {
                let e = (-decay * t).exp();
                let (s, c) = (omega * t).sin_cos();
                rate * e * (s + t * omega * c - decay * t * s)
            }
        }
    }

    /// Checks the parameters (finite, periods positive); `Err` names the field.
    pub fn validate(&self) -> Result<(), String> {
        let finite = |v: f64, name: &str| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("`{name}` must be a finite number, got {v}"))
            }
        };
        match *self {
            Self::Plane => Ok(()),
            Self::Incline { rate } => finite(rate, "rate"),
            Self::Sine { amplitude, period } => {
                finite(amplitude, "amplitude")?;
                finite(period, "period")?;
                if period > 0.0 {
                    Ok(())
                } else {
                    Err(format!("`period` must be > 0 s, got {period}"))
                }
            }
            Self::Complex { rate, omega, decay } => {
                finite(rate, "rate")?;
                finite(omega, "omega")?;
                finite(decay, "decay")
            }
        }
    }
}

/// One step of a piecewise-constant schedule: from time `t` on, the value is `value`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// Switching time, s.
    pub t: f64,
    /// Value from `t` on (unit of the scheduled quantity).
    pub value: f64,
}

/// A value that starts at `initial` and switches at the times of `steps` (sorted by time).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Schedule {
    /// Value before the first step.
    pub initial: f64,
    /// Steps in increasing time.
    pub steps: Vec<Step>,
}

impl Schedule {
    /// A schedule; `Err` if the step times are not finite and strictly increasing or a value is
    /// not finite.
    pub fn new(initial: f64, steps: &[Step]) -> Result<Self, String> {
        if !initial.is_finite() {
            return Err(format!("initial value must be finite, got {initial}"));
        }
        let mut last = f64::NEG_INFINITY;
        for (i, s) in steps.iter().enumerate() {
            if !s.t.is_finite() || !s.value.is_finite() {
                return Err(format!("step {i}: `t` and `value` must be finite numbers"));
            }
            if s.t <= last {
                return Err(format!(
                    "step {i}: times must be strictly increasing (t = {})",
                    s.t
                ));
            }
            last = s.t;
        }
        Ok(Self {
            initial,
            steps: steps.to_vec(),
        })
    }

    /// The value at time `t` (a step at exactly `t` is already in force; a NaN `t` gives the
    /// initial value).
    #[inline]
    pub fn at(&self, t: f64) -> f64 {
        let mut value = self.initial;
        for s in &self.steps {
            if s.t <= t {
                value = s.value;
            } else {
                break;
            }
        }
        value
    }

    /// [`Self::at`] and the time of the next step after `t` (∞ when there is none): the value
    /// holds, bit for bit, at every time in [`t`, next).
    pub fn at_and_next(&self, t: f64) -> (f64, f64) {
        let mut value = self.initial;
        for s in &self.steps {
            if s.t <= t {
                value = s.value;
            } else {
                return (value, s.t);
            }
        }
        (value, f64::INFINITY)
    }
}
