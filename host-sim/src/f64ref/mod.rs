//! f64 references of the controller, independent of the f32 core, in two halves.
//!
//! **The independent reference** (every module here but [`adapter`]): the continuous-time closed
//! loop of each strategy (CIC, AIC, VIC, FOAIC) on its own ideal plant (x = x_d) and contact model,
//! in its own f64 types ([`ReferenceProblem`], [`Law`], [`Signal`]), integrated by an adaptive
//! Dormand–Prince solver ([`solve`](mod@solve)); the sampled f64 controller for a plant stepped
//! from outside ([`controller`]); the exact Grünwald–Letnikov operators ([`gl`], [`gl_loop`]) with
//! their analytic oracles ([`oracles`]); the continuous Oustaloup filter ([`oustaloup`]); the
//! fixture format ([`fixture`]), the tolerances file ([`tolerance`]) and the comparison
//! ([`deviation`](mod@deviation)). None of it imports the `foaic` core or the simulator (`crate::`
//! outside `crate::f64ref`); a test below reads these files and fails on such an import.
//!
//! What the independence buys: the fixtures the f32 core is held to are computed by code that
//! shares no line with it — not its discretization (Tustin, zero-order hold), not its Oustaloup
//! design, not its f32 arithmetic, not the simulator's scenario parser or loop. A mistake in the
//! core's derivation, its coefficients or the simulator's loop therefore shows as a deviation
//! from the fixtures instead of being reproduced on both sides of the comparison; only the
//! paper's equations and numbers are common, and the numbers are restated, not imported.
//!
//! **The adapter** ([`adapter`]): maps the simulator's scenarios (TOML files, the built-ins) to
//! [`ReferenceProblem`], runs the reference controller on the simulator's two-link arm, and
//! regenerates the fixtures. It is the only place that translates a scenario's meaning for the
//! reference, and a test there checks the translation against the reference's own catalog.

pub mod adapter;
pub mod controller;
pub mod deviation;
pub mod fixture;
pub mod gl;
pub mod gl_loop;
pub mod model;
pub mod oracles;
pub mod oustaloup;
pub mod problem;
pub mod signal;
pub mod solve;
pub mod tolerance;

pub use deviation::{deviation, Deviation};
pub use oustaloup::{OustaloupBand, OustaloupContinuous};
pub use problem::{Estimator, FopidGains, Impedance, IntegralRealization, Law, ReferenceProblem};
pub use signal::Signal;
pub use solve::{solve, SolverSettings, Trace};
pub use tolerance::Tolerances;

#[cfg(test)]
mod tests {
    /// The independent half's sources (every file of this folder but `adapter/`), whose code
    /// before its `#[cfg(test)]` module is checked (tests may compare against the adapter).
    const INDEPENDENT: [(&str, &str); 13] = [
        ("mod.rs", include_str!("mod.rs")),
        ("controller.rs", include_str!("controller.rs")),
        ("deviation.rs", include_str!("deviation.rs")),
        ("fixture.rs", include_str!("fixture.rs")),
        ("gl.rs", include_str!("gl.rs")),
        ("gl_loop.rs", include_str!("gl_loop.rs")),
        ("model.rs", include_str!("model.rs")),
        ("oracles.rs", include_str!("oracles.rs")),
        ("oustaloup.rs", include_str!("oustaloup.rs")),
        ("problem.rs", include_str!("problem.rs")),
        ("signal.rs", include_str!("signal.rs")),
        ("solve.rs", include_str!("solve.rs")),
        ("tolerance.rs", include_str!("tolerance.rs")),
    ];

    #[test]
    fn the_independent_reference_imports_neither_the_core_nor_the_simulator() {
        let mut offending = Vec::new();
        for (file, text) in INDEPENDENT {
            let library = text.split("#[cfg(test)]").next().unwrap_or("");
            for (n, line) in library.lines().enumerate() {
                let code = line.split("//").next().unwrap_or("");
                let outside = code.match_indices("crate::").any(|(i, _)| {
                    code.get(i..)
                        .is_some_and(|r| !r.starts_with("crate::f64ref"))
                });
                if outside || code.contains("foaic::") || code.contains("foaic_sim::") {
                    offending.push(format!("{file}:{}: {}", n + 1, line.trim()));
                }
            }
        }
        assert!(
            offending.is_empty(),
            "imports outside f64ref: {offending:#?}"
        );
    }
}
