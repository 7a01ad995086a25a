//! Several decoupled Cartesian axes: the diagonal `M_r`, `B_r`, `K_r`, `K_e` of eq. 2 make each
//! direction an independent copy of the single-axis problem of Section 3 (the paper's own
//! reduction). [`Cartesian`] runs `D` strategies side by side, one per axis, each with its own
//! coefficients (they may differ: a stiff normal axis and compliant tangential ones).

use crate::strategy::{Command, Sample, Strategy};

/// `D` independent axes, each a strategy `S`. Coefficients: immutable, `Copy` when `S` is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cartesian<S, const D: usize> {
    axes: [S; D],
}

/// State of [`Cartesian`]: one strategy state per axis.
#[derive(Debug, Clone, PartialEq)]
pub struct CartesianState<St, const D: usize> {
    /// Per-axis states, in axis order.
    pub axes: [St; D],
}

impl<St: Default, const D: usize> Default for CartesianState<St, D> {
    fn default() -> Self {
        Self {
            axes: core::array::from_fn(|_| St::default()),
        }
    }
}

impl<St: Default, const D: usize> CartesianState<St, D> {
    /// Every axis back to its initial state.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

impl<S: Strategy, const D: usize> Cartesian<S, D> {
    const NON_EMPTY: () = assert!(D > 0, "a Cartesian controller needs at least one axis");

    /// Groups `D` already-validated single-axis strategies (each built by its own fallible
    /// constructor), in axis order.
    pub fn new(axes: [S; D]) -> Self {
        let () = Self::NON_EMPTY;
        Self { axes }
    }

    /// The strategy of each axis.
    pub fn axes(&self) -> &[S; D] {
        &self.axes
    }

    /// One sample on every axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
    pub fn step(
        &self,
        state: &mut CartesianState<S::State, D>,
        samples: [Sample; D],
    ) -> [Command; D] {
        let mut out = [Command::default(); D];
        for (((axis, st), sample), cmd) in self
            .axes
            .iter()
            .zip(state.axes.iter_mut())
            .zip(samples)
            .zip(out.iter_mut())
        {
            *cmd = axis.step(st, sample);
        }
        out
    }

    /// The at-rest command of every axis for the desired forces `f_r` (N).
    pub fn initial_command(&self, f_r: [f32; D]) -> [Command; D] {
        let mut out = [Command::default(); D];
        for ((axis, f), cmd) in self.axes.iter().zip(f_r).zip(out.iter_mut()) {
            *cmd = axis.initial_command(f);
        }
        out
    }
}
