//! Two-gain stability maps: the worst Matignon margin (Lemma 1 on eq. 40) over a set of
//! environment stiffnesses, on a grid spanned by two of the FOPID parameters (kp, ki, kd, λ, μ)
//! with the others held at a base gain set (its derivative roll-off included). Gains are gridded
//! in log scale (they span decades), the orders λ, μ on multiples of [`ORDER_STEP`] = 1/10, the
//! tuner's grid: Matignon needs commensurate orders (the core's root finder also converges on
//! denominator 20, degrees up to 80, but a map on it would cost about 4× per cell).

use foaic::stability::{matignon, LoopParameters};
use rayon::prelude::*;
use std::str::FromStr;

/// One axis of a map: which parameter it varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapAxis {
    /// Proportional gain kp.
    Kp,
    /// Integral gain ki, 1/s^λ.
    Ki,
    /// Derivative gain kd, s^μ.
    Kd,
    /// Integral order λ.
    Lambda,
    /// Derivative order μ.
    Mu,
}

pub use crate::experiment::gains::ORDER_STEP;

impl MapAxis {
    /// Every axis, in the order the command line lists them.
    pub const ALL: [Self; 5] = [Self::Kp, Self::Ki, Self::Kd, Self::Lambda, Self::Mu];

    /// The Greek letter also accepted on the command line for an order (`λ`, `μ`).
    const fn symbol(self) -> Option<&'static str> {
        match self {
            Self::Lambda => Some("λ"),
            Self::Mu => Some("μ"),
            Self::Kp | Self::Ki | Self::Kd => None,
        }
    }

    /// The name used on the command line and in plots.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Kp => "kp",
            Self::Ki => "ki",
            Self::Kd => "kd",
            Self::Lambda => "lambda",
            Self::Mu => "mu",
        }
    }

    /// Default plotted range: gains over decades around the paper's values and out to where the
    /// loop loses stability (ki ≈ 1e4 for the paper's plane gains with λ = μ = 1); orders over
    /// (0, 1].
    pub const fn default_range(self) -> (f64, f64) {
        match self {
            Self::Kp => (1e-2, 1e2),
            Self::Ki => (1e-2, 1e6),
            Self::Kd => (1e-3, 1e1),
            Self::Lambda | Self::Mu => (ORDER_STEP, 1.0),
        }
    }

    /// True for the orders (linear axis snapped to [`ORDER_STEP`]), false for gains (log axis).
    pub const fn is_order(self) -> bool {
        matches!(self, Self::Lambda | Self::Mu)
    }

    /// `p` with this axis' parameter set to `v`.
    pub fn set(self, p: &LoopParameters, v: f64) -> LoopParameters {
        let mut q = *p;
        match self {
            Self::Kp => q.kp = v,
            Self::Ki => q.ki = v,
            Self::Kd => q.kd = v,
            Self::Lambda => q.lambda = v,
            Self::Mu => q.mu = v,
        }
        q
    }

    /// This axis' parameter of `p`.
    pub fn get(self, p: &LoopParameters) -> f64 {
        match self {
            Self::Kp => p.kp,
            Self::Ki => p.ki,
            Self::Kd => p.kd,
            Self::Lambda => p.lambda,
            Self::Mu => p.mu,
        }
    }

    /// `n` grid values over `[lo, hi]`: log-spaced for gains; for orders, the multiples of
    /// [`ORDER_STEP`] inside the range (`n` ignored).
    pub fn grid(self, (lo, hi): (f64, f64), n: usize) -> Vec<f64> {
        if self.is_order() {
            let first = (lo / ORDER_STEP).ceil().max(1.0) as u32;
            let last = (hi / ORDER_STEP).floor().min(1.0 / ORDER_STEP) as u32;
            return (first..=last).map(|i| f64::from(i) * ORDER_STEP).collect();
        }
        let n = n.max(2);
        let (a, b) = (lo.ln(), hi.ln());
        (0..n)
            .map(|i| (a + (b - a) * i as f64 / (n - 1) as f64).exp())
            .collect()
    }
}

impl FromStr for MapAxis {
    type Err = String;

    /// An axis by its [`name`](MapAxis::name) or symbol, case-insensitive.
    fn from_str(s: &str) -> Result<Self, String> {
        let s = s.trim().to_lowercase();
        Self::ALL
            .into_iter()
            .find(|a| a.name() == s || a.symbol() == Some(s.as_str()))
            .ok_or_else(|| {
                format!("unknown map axis `{s}`: expected one of kp, ki, kd, lambda, mu")
            })
    }
}

/// Parses `X:Y` (e.g. `kp:kd`, `lambda:mu`) into two distinct axes.
pub fn parse_axes(s: &str) -> Result<(MapAxis, MapAxis), String> {
    let (x, y) = s
        .split_once(':')
        .ok_or_else(|| format!("map `{s}`: expected two axes as X:Y, e.g. kp:kd or lambda:mu"))?;
    let (x, y) = (x.parse::<MapAxis>()?, y.parse::<MapAxis>()?);
    if x == y {
        return Err(format!("map `{s}`: the two axes must differ"));
    }
    Ok((x, y))
}

/// A computed map: `margin[j][i]` belongs to `(xs[i], ys[j])`.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMap {
    /// Horizontal axis.
    pub x_axis: MapAxis,
    /// Vertical axis.
    pub y_axis: MapAxis,
    /// Grid values along x.
    pub xs: Vec<f64>,
    /// Grid values along y.
    pub ys: Vec<f64>,
    /// Stiffness samples the worst case is taken over, N/m.
    pub stiffness: Vec<f64>,
    /// Worst Matignon margin over `stiffness` per cell, rad (> 0 stable; NaN: the root finder
    /// did not converge there).
    pub margin: Vec<Vec<f64>>,
}

impl StabilityMap {
    /// Computes the map around `base` (its `k_e` ignored) on `xs × ys`, in parallel over rows.
    pub fn compute(
        base: &LoopParameters,
        (x_axis, xs): (MapAxis, Vec<f64>),
        (y_axis, ys): (MapAxis, Vec<f64>),
        stiffness: &[f64],
    ) -> Self {
        let margin = ys
            .par_iter()
            .map(|&y| {
                xs.iter()
                    .map(|&x| {
                        let p = y_axis.set(&x_axis.set(base, x), y);
                        stiffness
                            .iter()
                            .map(|&k_e| {
                                matignon(&LoopParameters { k_e, ..p })
                                    .map_or(f64::NAN, |v| v.margin)
                            })
                            .fold(f64::INFINITY, |a, b| {
                                if a.is_nan() || b.is_nan() {
                                    f64::NAN
                                } else {
                                    a.min(b)
                                }
                            })
                    })
                    .collect()
            })
            .collect();
        Self {
            x_axis,
            y_axis,
            xs,
            ys,
            stiffness: stiffness.to_vec(),
            margin,
        }
    }

    /// Share of the cells that are stable (margin > 0).
    pub fn stable_fraction(&self) -> f64 {
        let cells: Vec<f64> = self.margin.iter().flatten().copied().collect();
        let stable = cells.iter().filter(|m| **m > 0.0).count();
        stable as f64 / cells.len().max(1) as f64
    }
}
