//! Regenerates every fixture: the continuous f64 reference of each scenario × strategy on
//! the ideal plant, and the closed-loop cost of the Oustaloup approximation (FOAIC with
//! Oustaloup operators vs with exact Grünwald–Letnikov operators). Deterministic: the same
//! source and `Cargo.lock` give the same bytes.

use anyhow::{Context, Result};
use std::fmt::Write as _;
use std::path::Path;

use super::catalog;
use super::two_link;
use crate::experiment::{BuiltinScenario, StrategyKind};
use crate::f64ref::deviation::deviation;
use crate::f64ref::fixture;
use crate::f64ref::gl_loop;
use crate::f64ref::problem::IntegralRealization;
use crate::f64ref::solve::{solve, SolverSettings, Trace};

/// The strategy variants that get a fixture, with their file-name suffix. `foaic` uses the
/// split integral `(1/s)·s^(1−λ)` (FOMCON's, and the core's default). [`reference()`] also
/// knows `foaic-literal` (the Oustaloup of `s^−λ` itself), which gets no fixture file to keep
/// the folder small.
pub const VARIANTS: [(&str, StrategyKind, IntegralRealization); 4] = [
    ("cic", StrategyKind::Cic, IntegralRealization::Split),
    ("aic", StrategyKind::Aic, IntegralRealization::Split),
    ("vic", StrategyKind::Vic, IntegralRealization::Split),
    ("foaic", StrategyKind::Foaic, IntegralRealization::Split),
];

/// [`VARIANTS`] and the literal-integral FOAIC.
const ALL_VARIANTS: [(&str, StrategyKind, IntegralRealization); 5] = [
    VARIANTS[0],
    VARIANTS[1],
    VARIANTS[2],
    VARIANTS[3],
    (
        "foaic-literal",
        StrategyKind::Foaic,
        IntegralRealization::Literal,
    ),
];

/// The reference trace of `scenario` × variant `variant` (a name of [`VARIANTS`]).
///
/// # Errors
/// An unknown name, or a solver failure.
pub fn reference(scenario: BuiltinScenario, variant: &str) -> Result<Trace> {
    let (_, kind, integral) = ALL_VARIANTS
        .iter()
        .find(|(n, _, _)| *n == variant)
        .with_context(|| format!("unknown strategy variant `{variant}`"))?;
    let problem = catalog::problem(scenario, *kind, *integral)?;
    solve(&problem, SolverSettings::default())
        .with_context(|| format!("solving {}.{variant}", scenario.name()))
}

/// Figures of the Oustaloup approximation's closed-loop cost on one scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OustaloupCost {
    /// rms of `f_e(Oustaloup, split) − f_e(GL, extrapolated)` over the run, N.
    pub rms: f64,
    /// max of the same after 0.1 s, N.
    pub max: f64,
    /// Instant of the max, s.
    pub t_max: f64,
    /// max of the same after 1 s (the settled part), N.
    pub max_after_1s: f64,
    /// rms of `f_e(GL, h) − f_e(GL, h/2)`: the GL discretization error at the coarser step, N.
    pub gl_step_rms: f64,
}

/// GL steps used for the cost: 0.2 ms and 0.1 ms, Richardson-extrapolated to h → 0.
pub const GL_STEPS: [f64; 2] = [2e-4, 1e-4];

/// The cost of the Oustaloup approximation on `scenario` (FOAIC, split integral).
///
/// # Errors
/// A solver failure.
pub fn oustaloup_cost(scenario: BuiltinScenario) -> Result<OustaloupCost> {
    let problem = catalog::problem(scenario, StrategyKind::Foaic, IntegralRealization::Split)?;
    let oustaloup = solve(&problem, SolverSettings::default())?;
    let [h1, h2] = GL_STEPS;
    let coarse = gl_loop::run(&problem, h1, (1e-3 / h1).round() as usize)?;
    let fine = gl_loop::run(&problem, h2, (1e-3 / h2).round() as usize)?;
    let n = oustaloup.t.len().min(coarse.len()).min(fine.len());
    let t: Vec<f64> = oustaloup.t.iter().take(n).copied().collect();
    // Richardson for a first-order scheme: F(0) ≈ 2 F(h/2) − F(h).
    let exact: Vec<f64> = coarse
        .iter()
        .zip(&fine)
        .take(n)
        .map(|(c, f)| 2.0 * f.f_e - c.f_e)
        .collect();
    let f_ous: Vec<f64> = oustaloup.f_e().into_iter().take(n).collect();
    let d = deviation(&t, &exact, &f_ous, 0.1)?;
    let late = deviation(&t, &exact, &f_ous, 1.0)?;
    let fc: Vec<f64> = coarse.iter().take(n).map(|s| s.f_e).collect();
    let ff: Vec<f64> = fine.iter().take(n).map(|s| s.f_e).collect();
    let g = deviation(&t, &ff, &fc, 0.1)?;
    Ok(OustaloupCost {
        rms: d.rms,
        max: d.max,
        t_max: d.t_max,
        max_after_1s: late.max,
        gl_step_rms: g.rms,
    })
}

/// Scenarios on which the Oustaloup cost is stated.
pub const COST_SCENARIOS: [BuiltinScenario; 2] = [
    BuiltinScenario::PlaneConstant,
    BuiltinScenario::SineConstant,
];

/// Regenerates every fixture under `dir` (ideal plant: the continuous reference; two-link
/// plant: the simulator's arm driven by the sampled f64 reference controller, on the
/// simulator's built-in scenarios of the same names) and returns a human-readable summary.
///
/// # Errors
/// A solver or I/O failure, naming the run or the file.
pub fn bless(dir: &Path) -> Result<String> {
    let mut summary = String::new();
    for builtin in BuiltinScenario::paper() {
        let scenario = builtin.name();
        for (variant, _, _) in VARIANTS {
            let trace = reference(builtin, variant)?;
            let path = fixture::ideal_path(dir, scenario, variant);
            fixture::write(&path, &fixture::rows(&trace))?;
            let _ = writeln!(
                summary,
                "{scenario}.{variant}: {} rows, contact events {:?}, {} steps",
                trace.t.len(),
                trace.contact_events,
                trace.work.steps
            );
        }
    }
    for builtin in BuiltinScenario::paper() {
        let scenario = builtin.name();
        let sim = builtin.load().map_err(|e| anyhow::anyhow!("{e}"))?;
        for kind in StrategyKind::ALL {
            let rows = two_link::run(&sim, kind, 5)
                .with_context(|| format!("two-link {scenario}.{}", kind.name()))?;
            let path = fixture::plant_path(dir, "two-link", scenario, kind.name());
            fixture::write(&path, &rows)?;
            let _ = writeln!(
                summary,
                "two-link/{scenario}.{}: {} rows",
                kind.name(),
                rows.len()
            );
        }
    }
    let mut cost = String::from(
        "# Closed-loop cost of the Oustaloup approximation (N = 5, [1e-3, 1e3] rad/s, split\n\
         # integral) in FOAIC on the ideal plant: contact force with Oustaloup operators\n\
         # (continuous, Dop853) minus with exact Grünwald-Letnikov full-memory operators\n\
         # (h = 0.2 ms and 0.1 ms, Richardson-extrapolated). Written by `bless`; N.\n",
    );
    for builtin in COST_SCENARIOS {
        let scenario = builtin.name();
        let c = oustaloup_cost(builtin)?;
        let _ = writeln!(
            cost,
            "\n[\"{scenario}\"]\nrms = {:.6e}\nmax_after_0_1s = {:.6e}\nt_max = {:.3}\n\
             max_after_1s = {:.6e}\n\
             gl_step_rms = {:.6e}  # GL(0.2 ms) - GL(0.1 ms): the extrapolation's own scale",
            c.rms, c.max, c.t_max, c.max_after_1s, c.gl_step_rms
        );
        let _ = writeln!(
            summary,
            "oustaloup cost {scenario}: rms {:.4e} N, max {:.4e} N at {:.3} s, max after 1 s {:.4e} N (GL step effect {:.2e} N)",
            c.rms, c.max, c.t_max, c.max_after_1s, c.gl_step_rms
        );
    }
    let path = dir.join("oustaloup-cost.toml");
    std::fs::write(&path, cost).with_context(|| format!("writing {}", path.display()))?;
    Ok(summary)
}
