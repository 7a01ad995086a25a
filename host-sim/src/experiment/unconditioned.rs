//! [`Unconditioned`]: a strategy with its anti-windup switched off, for measuring what the
//! conditioning of `foaic::strategy::conditioning` does. Its `command_limited` is the
//! `foaic::Strategy` trait's default (does nothing, returns a shift of 0), so the guard's
//! shaping follows the strategy's requests as it did before the anti-windup, and a binding
//! limit can wind the strategy up. Everything else is the wrapped strategy's.

use foaic::{Command, Sample, Strategy};

/// `S` with `command_limited` left at the trait's default (no conditioning).
#[derive(Debug, Clone, Copy)]
pub struct Unconditioned<S>(pub S);

impl<S: Strategy> Strategy for Unconditioned<S> {
    type State = S::State;
    const FINITE_WHEN_X_D_IS: bool = S::FINITE_WHEN_X_D_IS;

    fn step(&self, state: &mut S::State, sample: Sample) -> Command {
        self.0.step(state, sample)
    }

    fn initial_command(&self, f_r: f32) -> Command {
        self.0.initial_command(f_r)
    }

    fn missed(&self, state: &mut S::State) -> Option<Command> {
        self.0.missed(state)
    }
}
