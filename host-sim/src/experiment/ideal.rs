//! The paper's 1-D closed loop in its barest form: ideal position control (the tool is where
//! the previous command put it, `x_k = x_d[k−1]`, zero-order hold) against a unilateral spring
//! surface `f_e = k_e(t)·max(x − x_e(t), 0)` (eq. 6), the strategy stepped in f32 on the true
//! force. No sensor model, no faults, no guard, no trace: the caller sees every sample through a
//! callback and keeps what it needs.
//!
//! The conformance harness (`foaic-tests`, against the f64 references) and the tuner's engine
//! tests (`host-sim/tests/tune_engine.rs`) step this one function. The simulator's
//! [`run()`](super::run()) with `PlantKind::Ideal` is the same loop with the sensor, faults and
//! trace around it; `foaic-loop1d` is its f32, `no_std` twin for the firmware (it must run on
//! the target, so it cannot call this), and the core's own tests keep theirs (the core cannot
//! depend on the simulator).

use foaic::{Command, Sample, Strategy};

/// One sample of the loop, as the callback of [`run_ideal_1d`] sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdealSample {
    /// Sample index k.
    pub k: usize,
    /// Time t = k / rate, s.
    pub t: f64,
    /// Tool position at t (the previous command), m.
    pub x: f64,
    /// Contact force at t, N.
    pub f_e: f64,
    /// Desired force at t, N.
    pub f_r: f64,
    /// The strategy's command for this sample.
    pub command: Command,
}

/// Steps `strategy` from its default state at `t_k = k / rate` (`rate` in Hz: dividing, not
/// multiplying by a rounded period, keeps the sample times of a 5 kHz loop exact at whole
/// milliseconds, where the scenarios' steps switch) for `k = 0..=steps`, starting at
/// rest at `x(0) = strategy.initial_command(f_r(0)).x_d` (x_r(0)). `surface(t)` gives
/// `(x_e, k_e)` in m and N/m; `visit` sees each sample after the strategy has stepped it.
/// Returns the last command's position, m.
pub fn run_ideal_1d<S: Strategy>(
    strategy: &S,
    rate: f64,
    steps: usize,
    surface: impl Fn(f64) -> (f64, f64),
    f_r: impl Fn(f64) -> f64,
    mut visit: impl FnMut(&IdealSample),
) -> f64 {
    let mut state = S::State::default();
    let mut x = f64::from(strategy.initial_command(f_r(0.0) as f32).x_d);
    for k in 0..=steps {
        let t = k as f64 / rate;
        let (x_e, k_e) = surface(t);
        let f_e = (k_e * (x - x_e)).max(0.0);
        let f_r = f_r(t);
        let command = strategy.step(
            &mut state,
            Sample {
                f_e: f_e as f32,
                x: x as f32,
                f_r: f_r as f32,
            },
        );
        visit(&IdealSample {
            k,
            t,
            x,
            f_e,
            f_r,
            command,
        });
        x = f64::from(command.x_d);
    }
    x
}
