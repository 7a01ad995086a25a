//! Time functions of a reference problem (surface position `x_e(t)`, stiffness `k_e(t)`,
//! desired force `f_r(t)`), with their discontinuity instants so the integrator can restart
//! there.

use std::fmt;
use std::sync::Arc;

/// A scalar function of time `t` (s), piecewise smooth.
#[derive(Clone)]
pub enum Signal {
    /// `c`.
    Constant(f64),
    /// `values[i]` on `[times[i−1], times[i])`, right-continuous: `times` has one entry fewer
    /// than `values` (Table 1's switches).
    Steps {
        /// Switching instants, s, increasing.
        times: Vec<f64>,
        /// Values before the first switch, after it, …
        values: Vec<f64>,
    },
    /// `offset + rate·t` (the incline).
    Ramp {
        /// Value at t = 0.
        offset: f64,
        /// Slope per second.
        rate: f64,
    },
    /// `offset + amplitude·sin(2π t / period)`.
    Sine {
        /// Mean value.
        offset: f64,
        /// Amplitude.
        amplitude: f64,
        /// Period, s.
        period: f64,
    },
    /// Any smooth closure (no discontinuities inside the run).
    Smooth(Arc<dyn Fn(f64) -> f64 + Send + Sync>),
    /// A piecewise-constant base (as [`Signal::Steps`]) plus a smooth closure.
    SteppedPlus {
        /// Switching instants of the base, s, increasing.
        times: Vec<f64>,
        /// Base values before the first switch, after it, …
        values: Vec<f64>,
        /// The smooth part added to the base.
        smooth: Arc<dyn Fn(f64) -> f64 + Send + Sync>,
    },
}

impl fmt::Debug for Signal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Constant(c) => write!(f, "Constant({c})"),
            Self::Steps { times, values } => write!(f, "Steps({times:?}, {values:?})"),
            Self::Ramp { offset, rate } => write!(f, "Ramp({offset} + {rate} t)"),
            Self::Sine {
                offset,
                amplitude,
                period,
            } => write!(f, "Sine({offset} + {amplitude} sin(2 pi t / {period}))"),
            Self::Smooth(_) => write!(f, "Smooth(<closure>)"),
            Self::SteppedPlus { times, values, .. } => {
                write!(f, "SteppedPlus({times:?}, {values:?} + <closure>)")
            }
        }
    }
}

impl Signal {
    /// The value at `t` (right-continuous at switches).
    pub fn at(&self, t: f64) -> f64 {
        self.on_piece(self.piece(t), t)
    }

    /// The value at `t` using piece `piece`'s formula (so that an integrator working on
    /// `[t_i, t_{i+1}]` sees the left piece at `t_{i+1}` too).
    pub fn on_piece(&self, piece: usize, t: f64) -> f64 {
        match self {
            Self::Constant(c) => *c,
            Self::Steps { values, .. } => values
                .get(piece)
                .or(values.last())
                .copied()
                .unwrap_or(f64::NAN),
            Self::Ramp { offset, rate } => offset + rate * t,
            Self::Sine {
                offset,
                amplitude,
                period,
            } => offset + amplitude * (std::f64::consts::TAU * t / period).sin(),
            Self::Smooth(f) => f(t),
            Self::SteppedPlus { values, smooth, .. } => {
                values
                    .get(piece)
                    .or(values.last())
                    .copied()
                    .unwrap_or(f64::NAN)
                    + smooth(t)
            }
        }
    }

    /// Index of the piece holding `t` (number of switches at or before `t`).
    pub fn piece(&self, t: f64) -> usize {
        match self {
            Self::Steps { times, .. } | Self::SteppedPlus { times, .. } => {
                times.iter().filter(|s| **s <= t).count()
            }
            _ => 0,
        }
    }

    /// The discontinuity instants.
    pub fn breakpoints(&self) -> &[f64] {
        match self {
            Self::Steps { times, .. } | Self::SteppedPlus { times, .. } => times,
            _ => &[],
        }
    }
}
