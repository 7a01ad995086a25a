//! Deterministic input signals for the operator benches: a force-error-like waveform, read
//! from a table so that no `sin` is evaluated inside a timed step.

/// Sample period of the paper, s (as f64 for design and oracle arithmetic).
pub const T: f64 = 2e-4;

/// `len` samples of `1 + 0.5 sin(2π·1.3 t) + 0.1 sin(2π·37 t)` at period [`T`]: a slow and a
/// fast component around a step-like offset, so every section of a cascade is exercised and
/// no state decays into subnormals (which would slow a step down and misrepresent its cost).
pub fn waveform(len: usize) -> Vec<f32> {
    use std::f64::consts::TAU;
    (0..len)
        .map(|n| {
            let t = n as f64 * T;
            (1.0 + 0.5 * (TAU * 1.3 * t).sin() + 0.1 * (TAU * 37.0 * t).sin()) as f32
        })
        .collect()
}

/// Cycles over a table without bounds-check panics: `next_sample` returns the current entry
/// and advances, wrapping at the end.
pub struct Cycle<V: Copy + Default> {
    table: Vec<V>,
    index: usize,
}

impl<V: Copy + Default> Cycle<V> {
    /// A cycle over `table` (an empty table yields `V::default()`).
    pub fn new(table: Vec<V>) -> Self {
        Self { table, index: 0 }
    }

    /// The current entry; advances the position.
    #[inline(always)]
    pub fn next_sample(&mut self) -> V {
        let v = self.table.get(self.index).copied().unwrap_or_default();
        self.index += 1;
        if self.index >= self.table.len() {
            self.index = 0;
        }
        v
    }
}
