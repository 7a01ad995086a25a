//! A minimal integral force controller, `x_d ← x_d + g T (f_r − f_e)`: the baseline of the
//! firmware checks. It proves the loop, checksum and instruction-count pipeline independently
//! of the core's strategies, and its cost is the floor any strategy's count sits on
//! (call, sample in, command out).

use foaic::{Command, Sample, Status, Strategy};

/// Integral force control with a fixed gain, stepping the commanded position directly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegralForce {
    /// `g·T`: position change per newton of force error per sample, m/N.
    gain_per_sample: f32,
    /// Position commanded at t = 0, m.
    x_start: f32,
}

/// State of [`IntegralForce`]: the commanded position so far.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct IntegralForceState {
    /// Commanded position offset from the start, m.
    offset: f32,
}

impl IntegralForce {
    /// A controller closing the force loop with time constant `tau` (s) on a surface of
    /// stiffness `k_e` (N/m), starting at `x_start` (m), sampled every `period` (s):
    /// `g·T = T / (τ k_e)`. Stable for `T/τ < 2`.
    pub fn new(tau: f32, k_e: f32, x_start: f32, period: f32) -> Self {
        Self {
            gain_per_sample: period / (tau * k_e),
            x_start,
        }
    }
}

impl Strategy for IntegralForce {
    type State = IntegralForceState;

    fn step(&self, state: &mut Self::State, sample: Sample) -> Command {
        state.offset += self.gain_per_sample * (sample.f_r - sample.f_e);
        let x_d = self.x_start + state.offset;
        Command {
            x_d,
            x_r: self.x_start,
            k_e_hat: 0.0,
            x_e_hat: 0.0,
            u: sample.f_r - sample.f_e,
            status: Status {
                in_contact: sample.f_e > 0.0,
                ..Status::default()
            },
        }
    }

    fn initial_command(&self, f_r: f32) -> Command {
        Command {
            x_d: self.x_start,
            x_r: self.x_start,
            u: f_r,
            ..Command::default()
        }
    }
}
