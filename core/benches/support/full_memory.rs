//! The peers' approach, host-only: the Grünwald–Letnikov `D^α` with *full* memory (every
//! sample since t = 0, eq. 31 untruncated), in f32 or f64, on the heap. This is what a
//! straightforward FOPID port (MATLAB/Python style) computes; it is not in the core because
//! its cost and memory grow without bound.
//!
//! `D^α u(nT) ≈ T^−α Σ_{j=0}^{n} w_j u((n−j)T)`, `w_0 = 1`, `w_j = w_{j−1} (1 − (α+1)/j)`,
//! weights designed once in f64 up to a capacity. Two summations are provided:
//! - [`FullMemoryGl::step_serial`]: one accumulator, as naïve code writes it (a chain of
//!   dependent adds: latency-bound);
//! - [`FullMemoryGl::step_lanes`]: eight independent accumulators over contiguous slices, which
//!   the compiler vectorizes: the best a careful GL implementation gets on this CPU.

use std::ops::{Add, Mul};

/// f32 or f64.
pub trait Real: Copy + Add<Output = Self> + Mul<Output = Self> {
    /// 0.
    const ZERO: Self;
    /// Rounds an f64 design value to this type.
    fn from_f64(v: f64) -> Self;
}

impl Real for f32 {
    const ZERO: Self = 0.0;
    fn from_f64(v: f64) -> Self {
        v as f32
    }
}

impl Real for f64 {
    const ZERO: Self = 0.0;
    fn from_f64(v: f64) -> Self {
        v
    }
}

/// Full-memory GL `D^α` for up to `capacity` samples.
pub struct FullMemoryGl<F: Real> {
    /// `T^−α w_j` stored *reversed*: `rev[capacity − 1 − j] = T^−α w_j`, so that for a history
    /// of length n the weights are the contiguous tail `rev[capacity − n..]`, aligned with the
    /// history stored oldest first.
    rev: Vec<F>,
    /// Inputs, oldest first.
    history: Vec<F>,
}

impl<F: Real> FullMemoryGl<F> {
    /// `D^order` at period `t` (s), memory for `capacity` samples.
    pub fn new(order: f64, t: f64, capacity: usize) -> Self {
        let scale = t.powf(-order);
        let mut w = 1.0f64;
        let mut weights = Vec::with_capacity(capacity);
        for j in 0..capacity {
            if j > 0 {
                w *= 1.0 - (order + 1.0) / j as f64;
            }
            weights.push(F::from_f64(scale * w));
        }
        weights.reverse();
        Self {
            rev: weights,
            history: Vec::with_capacity(capacity),
        }
    }

    /// Samples in memory.
    pub fn len(&self) -> usize {
        self.history.len()
    }

    /// Preloads the history with `samples` (oldest first) without computing outputs: the state
    /// of a run `samples.len()` steps in, built in O(n) instead of the run's O(n²).
    pub fn preload(&mut self, samples: impl IntoIterator<Item = F>) {
        for s in samples {
            self.push(s);
        }
    }

    /// Drops the newest sample (the horizon bench steps, then undoes, to time step n repeatedly).
    pub fn undo(&mut self) {
        self.history.pop();
    }

    fn push(&mut self, u: F) {
        if self.history.len() == self.rev.len() {
            // Out of capacity: forget the oldest sample (becomes short memory; the benches size
            // the capacity so this never happens in a timed run).
            self.history.remove(0);
        }
        self.history.push(u);
    }

    fn weights(&self) -> &[F] {
        let n = self.history.len();
        self.rev.get(self.rev.len() - n..).unwrap_or(&[])
    }

    /// One sample, single accumulator.
    pub fn step_serial(&mut self, u: F) -> F {
        self.push(u);
        self.weights()
            .iter()
            .zip(self.history.iter())
            .fold(F::ZERO, |acc, (w, x)| acc + *w * *x)
    }

    /// One sample, eight independent accumulators (vectorized).
    pub fn step_lanes(&mut self, u: F) -> F {
        self.push(u);
        dot_lanes(self.weights(), &self.history)
    }
}

/// `Σ a_i b_i` with eight independent partial sums over `chunks_exact(8)`, then the tail.
pub fn dot_lanes<F: Real>(a: &[F], b: &[F]) -> F {
    let mut acc = [F::ZERO; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .fold(F::ZERO, |s, (x, y)| s + *x * *y);
    for (x, y) in ca.zip(cb) {
        for ((s, xi), yi) in acc.iter_mut().zip(x).zip(y) {
            *s = *s + *xi * *yi;
        }
    }
    acc.iter().fold(tail, |s, v| s + *v)
}

/// The core's short-memory GL summation re-done with [`dot_lanes`] over a mirrored ring buffer
/// (each sample written twice, at `i` and `i + L`, so the last `L` samples are always one
/// contiguous slice): what the core's `GrunwaldLetnikov<L>` would cost with the fix described
/// in BENCHMARKS.md. Same arithmetic, same weights, only the summation order differs.
pub struct MirroredGl<const L: usize> {
    /// `T^−α w_j` reversed (oldest-sample weight first), length L.
    rev: Vec<f32>,
    /// 2L samples; the window `[head, head + L)` holds the last L samples, oldest first.
    ring: Vec<f32>,
    head: usize,
}

impl<const L: usize> MirroredGl<L> {
    /// From the core operator's weights (newest first), so both compute the same sum.
    pub fn from_core(gl: &foaic::GrunwaldLetnikov<L>) -> Self {
        let mut rev = gl.weights().to_vec();
        rev.reverse();
        Self {
            rev,
            ring: vec![0.0; 2 * L],
            head: 0,
        }
    }

    /// One sample.
    pub fn step(&mut self, u: f32) -> f32 {
        // The oldest sample at `head` is replaced by u, written at head and head + L; the window
        // then starts one further on.
        if let Some(s) = self.ring.get_mut(self.head) {
            *s = u;
        }
        if let Some(s) = self.ring.get_mut(self.head + L) {
            *s = u;
        }
        self.head += 1;
        if self.head == L {
            self.head = 0;
        }
        let window = self.ring.get(self.head..self.head + L).unwrap_or(&[]);
        dot_lanes(&self.rev, window)
    }
}
