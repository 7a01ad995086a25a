//! The 1-D closed loop a strategy is stepped in by the benches, so that its branches (contact,
//! saturation, projection, anti-windup) behave as in a real run: ideal position control
//! (`x = x_d`, the model of the paper's Sections 3–4) pressing on the paper's sine surface
//! `x_e = 0.3 + 0.01 sin(2πt/7)` m with `k_e = 5000` N/m, `f_r = 12` N, starting at rest at
//! `x_r(0)` (as in `core/tests/closed_loop.rs`).

use super::signal::T;
use foaic::{Command, Sample, Strategy};
use std::hint::black_box;

/// Environment stiffness of the paper's scenarios, N/m.
pub const K_E: f32 = 5000.0;
/// Desired force of the paper's scenarios, N.
pub const F_R: f32 = 12.0;

/// One period (7 s, 35 000 samples) of the sine surface, m, in f32: the loop wraps around it
/// without a jump, and no `sin` is evaluated inside the timed step.
pub fn sine_surface() -> Vec<f32> {
    let n = (7.0 / T).round() as usize;
    (0..n)
        .map(|i| {
            let t = i as f64 * T;
            (0.3 + 0.01 * (std::f64::consts::TAU * t / 7.0).sin()) as f32
        })
        .collect()
}

/// A strategy, its state and the plant around it.
pub struct ClosedLoop<S: Strategy> {
    strategy: S,
    state: S::State,
    surface: Vec<f32>,
    index: usize,
    x: f32,
}

impl<S: Strategy> ClosedLoop<S> {
    /// Starts at rest at `x = x_r(0)` and runs `warm_up` samples (so the timed steps are taken
    /// in contact, past the transient, as most of a run is).
    pub fn new(strategy: S, warm_up: usize) -> Self {
        let x = strategy.initial_command(F_R).x_d;
        let mut lp = Self {
            strategy,
            state: S::State::default(),
            surface: sine_surface(),
            index: 0,
            x,
        };
        for _ in 0..warm_up {
            lp.step();
        }
        lp
    }

    /// Runs `n` samples and returns their mean `|f_e − f_r|`, N (a sanity figure printed beside
    /// the costs: the loop the steps are timed in really tracks the force).
    pub fn mean_abs_error(&mut self, n: usize) -> f64 {
        let mut sum = 0.0f64;
        for _ in 0..n {
            let f_e = self.force();
            self.step();
            sum += f64::from((f_e - F_R).abs());
        }
        sum / n.max(1) as f64
    }

    /// Runs `n` samples and returns the samples the strategy received (inputs for the
    /// component benches).
    pub fn record(&mut self, n: usize) -> Vec<(Sample, Command)> {
        (0..n)
            .map(|_| {
                let s = Sample {
                    f_e: self.force(),
                    x: self.x,
                    f_r: F_R,
                };
                (s, self.step())
            })
            .collect()
    }

    /// The contact force at the current position and surface sample, N.
    fn force(&self) -> f32 {
        let x_e = self.surface.get(self.index).copied().unwrap_or(0.3);
        (K_E * (self.x - x_e)).max(0.0)
    }

    /// One sample of plant + controller: `f_e = max(0, k_e (x − x_e))`, the strategy's step on
    /// it (behind `black_box`, so nothing is folded), then `x = x_d`.
    #[inline(always)]
    pub fn step(&mut self) -> Command {
        let f_e = self.force();
        self.index += 1;
        if self.index >= self.surface.len() {
            self.index = 0;
        }
        let sample = black_box(Sample {
            f_e,
            x: self.x,
            f_r: F_R,
        });
        let cmd = black_box(self.strategy.step(&mut self.state, sample));
        self.x = cmd.x_d;
        cmd
    }
}

/// The plant and the bench harness alone: a "strategy" that commands `x_d = x` plus a constant
/// fraction of the force error, so the loop stays in contact. Its step time is the overhead
/// included in every strategy figure (subtracted where the tables say "net").
#[derive(Debug, Clone, Copy)]
pub struct PlantOnly;

impl Strategy for PlantOnly {
    type State = ();

    #[inline(always)]
    fn step(&self, _state: &mut (), sample: Sample) -> Command {
        Command {
            x_d: sample.x + 1e-6 * (sample.f_r - sample.f_e),
            ..Command::default()
        }
    }

    fn initial_command(&self, _f_r: f32) -> Command {
        Command {
            x_d: 0.3,
            ..Command::default()
        }
    }
}
