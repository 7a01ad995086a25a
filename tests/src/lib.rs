//! Shared helpers of the cross-crate tests in `tests/tests/`: the f32 core on the ideal plant
//! through the simulator's one ideal 1-D loop (`foaic_sim::experiment::run_ideal_1d`) on the
//! fixture grid, the paper's core configurations per scenario, and the
//! comparison of a run against its f64 fixture under `fixtures/tolerances.toml`.

use anyhow::{anyhow, Context, Result};
use foaic::paper::{self, PaperSurface};
use foaic::strategy::{Aic, Cic, Foaic, Vic};
use foaic::Strategy;
use foaic_sim::experiment::{run_ideal_1d, BuiltinScenario, StrategyKind};
use foaic_sim::f64ref::adapter::catalog;
use foaic_sim::f64ref::fixture::{self, Row};
use foaic_sim::f64ref::tolerance::{Regression, Tolerances};
use foaic_sim::f64ref::{deviation, Deviation, IntegralRealization, ReferenceProblem};

/// Control rate of the paper, Hz (T = 0.2 ms). Times are `n / RATE`, exact at the switches.
pub const RATE: u32 = 5000;
/// Samples per fixture row (fixtures are on a 1 ms grid).
pub const DECIMATION: usize = 5;

/// A sampled run on the fixture grid.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sampled {
    /// Time, s.
    pub t: Vec<f64>,
    /// Contact force measured at `t` (before the command of that sample), N.
    pub f_e: Vec<f64>,
    /// Plant position at `t` (= the command of the previous sample, ideal plant), m.
    pub x: Vec<f64>,
}

/// Runs `strategy` in the sampled-data loop on the ideal plant: at `t_n = n/RATE` the
/// position is the previous command held by a zero-order hold (`x = x_d[n−1]`, ideal position
/// control), the force is `k_e(t_n)·max(0, x − x_e(t_n))` (eq. 6), the strategy reads
/// `(f_e, x, f_r(t_n))` in f32 and commands `x_d[n]`. Starts at `initial_command(f_r(0))`,
/// i.e. at rest at `x_r(0)`, as the reference does. Records every [`DECIMATION`]-th sample.
pub fn run_ideal<S: Strategy>(strategy: &S, problem: &ReferenceProblem) -> Sampled {
    run_ideal_at(strategy, problem, RATE)
}

/// [`run_ideal`] at another control rate `rate` (Hz, a multiple of 1 kHz; the strategy must
/// be configured for the period `1/rate`), still recording on the 1 ms grid.
pub fn run_ideal_at<S: Strategy>(strategy: &S, problem: &ReferenceProblem, rate: u32) -> Sampled {
    let decimation = (rate / 1000).max(1) as usize;
    let n = (problem.duration * f64::from(rate)).round() as usize;
    let mut out = Sampled::default();
    run_ideal_1d(
        strategy,
        f64::from(rate),
        n,
        |t| (problem.x_e.at(t), problem.k_e.at(t)),
        |t| problem.f_r.at(t),
        |s| {
            if s.k % decimation == 0 {
                out.t.push(s.t);
                out.f_e.push(s.f_e);
                out.x.push(s.x);
            }
        },
    );
    out
}

/// Runs the f32 core's `kind` with the `foaic::paper` configuration (FOAIC: the gains of the
/// scenario's surface, [`BuiltinScenario::surface`]) on `scenario`.
///
/// # Errors
/// A scenario without a reference (not in the paper) or a configuration the core rejects.
pub fn run_core(kind: StrategyKind, scenario: BuiltinScenario) -> Result<Sampled> {
    let problem = catalog::problem(scenario, kind, IntegralRealization::Split)?;
    let bad = |e: foaic::ConfigError| anyhow!("core rejects the paper configuration: {e}");
    Ok(match kind {
        StrategyKind::Cic => run_ideal(&Cic::new(&paper::cic()).map_err(bad)?, &problem),
        StrategyKind::Aic => run_ideal(&Aic::new(&paper::aic()).map_err(bad)?, &problem),
        StrategyKind::Vic => run_ideal(&Vic::new(&paper::vic()).map_err(bad)?, &problem),
        StrategyKind::Foaic => run_ideal(
            &Foaic::<5>::new(&paper::foaic(scenario.surface())).map_err(bad)?,
            &problem,
        ),
    })
}

/// The fixture file name of `kind` (`foaic` is the split integral, the core's default).
pub fn variant(kind: StrategyKind) -> &'static str {
    kind.name()
}

/// Figures of one run against its fixture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conformance {
    /// Force deviation, N.
    pub f_e: Deviation,
    /// Position deviation, m.
    pub x_d: Deviation,
    /// Force scale: max |f_r| over the run, N.
    pub f_scale: f64,
    /// Position scale: max |f_r| / min k_e, m.
    pub x_scale: f64,
}

impl Conformance {
    /// Force rms as a percentage of the force scale.
    pub fn f_rms_pct(&self) -> f64 {
        100.0 * self.f_e.rms / self.f_scale
    }

    /// Force max (after the settle window) as a percentage of the force scale.
    pub fn f_max_pct(&self) -> f64 {
        100.0 * self.f_e.max / self.f_scale
    }
}

/// Compares `run` with the fixture rows of the same scenario: `max` after `settle` seconds,
/// and the grid points within `switch_skip` seconds after a step of `f_r` left out of both
/// figures (see `switch_skip_reason` in `tolerances.toml`).
///
/// # Errors
/// Grids that differ (length or time stamps beyond 1 µs).
pub fn compare(
    run: &Sampled,
    rows: &[Row],
    problem: &ReferenceProblem,
    settle: f64,
    switch_skip: f64,
) -> Result<Conformance> {
    anyhow::ensure!(
        run.t.len() == rows.len(),
        "run has {} samples, fixture {}",
        run.t.len(),
        rows.len()
    );
    if let Some((a, r)) = run
        .t
        .iter()
        .zip(rows)
        .find(|(a, r)| (*a - r.t).abs() > 1e-6)
    {
        anyhow::bail!("grids differ: run t = {a}, fixture t = {}", r.t);
    }
    let switches = problem.f_r.breakpoints();
    let kept = |t: f64| !switches.iter().any(|s| t >= *s && t < s + switch_skip);
    let keep: Vec<bool> = rows.iter().map(|r| kept(r.t)).collect();
    let pick = |v: &mut dyn Iterator<Item = f64>| -> Vec<f64> {
        v.zip(&keep).filter(|(_, k)| **k).map(|(x, _)| x).collect()
    };
    let t = pick(&mut rows.iter().map(|r| r.t));
    let f_ref = pick(&mut rows.iter().map(|r| r.f_e));
    let x_ref = pick(&mut rows.iter().map(|r| r.x_d));
    let f_run = pick(&mut run.f_e.iter().copied());
    let x_run = pick(&mut run.x.iter().copied());
    let f_scale = rows.iter().map(|r| r.f_r.abs()).fold(0.0, f64::max);
    let k_min = t
        .iter()
        .map(|t| problem.k_e.at(*t))
        .fold(f64::INFINITY, f64::min);
    Ok(Conformance {
        f_e: deviation(&t, &f_ref, &f_run, settle)?,
        x_d: deviation(&t, &x_ref, &x_run, settle)?,
        f_scale,
        x_scale: f_scale / k_min,
    })
}

/// The tolerance file.
///
/// # Errors
/// A missing or invalid file.
pub fn tolerances() -> Result<Tolerances> {
    Tolerances::read(&fixture::fixtures_dir().join("tolerances.toml"))
}

/// Reads the ideal-plant fixture of `scenario` × `variant`.
///
/// # Errors
/// A missing or malformed file.
pub fn ideal_fixture(scenario: &str, variant: &str) -> Result<Vec<Row>> {
    fixture::read(&fixture::ideal_path(
        &fixture::fixtures_dir(),
        scenario,
        variant,
    ))
    .with_context(|| format!("fixture {scenario}.{variant}"))
}

/// Largest accepted ratio of an exception's or a regression bound's relative limit to the
/// figure it was set from. `tolerances.toml` sets each such bound at the measured figure plus
/// 20 %, written with two significant digits and rounded up; rounding a value in
/// [10^e, 10^(e+1)) up to two digits adds less than 10^(e−1), at most a tenth of it, so the
/// rule gives at most 1.2 × 1.1 = 1.32 times the figure. A bound above that was not set by the
/// rule, and would let a regression of that size pass.
pub const HEADROOM_LIMIT: f64 = 1.32;

/// The name of a run in `tolerances.toml`: `<plant>/<scenario>.<strategy>`.
pub fn run_name(plant: &str, scenario: &str, kind: StrategyKind) -> String {
    format!("{plant}/{scenario}.{}", kind.name())
}

/// Every run the conformance tests judge: the paper's configurations on the ideal plant
/// (`ideal`), FOAIC with its binding safety bounds widened (`ideal-unbounded`), and the two-link
/// arm (`two-link`), each on every scenario of the paper, [`BuiltinScenario::paper`].
pub fn judged_runs() -> Vec<String> {
    let mut runs = Vec::new();
    for scenario in BuiltinScenario::paper().map(BuiltinScenario::name) {
        for kind in StrategyKind::ALL {
            runs.push(run_name("ideal", scenario, kind));
            runs.push(run_name("two-link", scenario, kind));
        }
        runs.push(run_name("ideal-unbounded", scenario, StrategyKind::Foaic));
    }
    runs
}

/// Checks `c` for run `name` (`ideal/<scenario>.<strategy>`) against the tolerances; returns
/// the violations as sentences (empty when it passes).
///
/// Beyond the signal bounds (or the run's exception) and its regression bound, an exception's
/// bound must be needed (the figure is above the signal bound) and tight (at most
/// [`HEADROOM_LIMIT`] times the figure), so that an exception is neither stale nor loose.
///
/// # Errors
/// A tolerance file without `f_e` or `x_d`.
pub fn violations(tol: &Tolerances, name: &str, c: &Conformance) -> Result<Vec<String>> {
    let mut out = Vec::new();
    for (signal, dev, scale, unit) in [
        ("f_e", c.f_e, c.f_scale, "N"),
        ("x_d", c.x_d, c.x_scale, "m"),
    ] {
        let st = tol.signal(signal)?;
        let exc = tol.exception(name, signal);
        if let Some(e) = exc.filter(|e| e.skip) {
            println!("{name} {signal}: not compared: {}", e.reason);
            continue;
        }
        let figures = [
            (
                "rms",
                dev.rms,
                st.rms.abs,
                st.rms.rel,
                exc.and_then(|e| e.rms_rel),
            ),
            (
                "max",
                dev.max,
                st.max.abs,
                st.max.rel,
                exc.and_then(|e| e.max_rel),
            ),
        ];
        for (what, figure, abs, goal_rel, exc_rel) in figures {
            let at = if what == "max" {
                format!(" at {:.3} s", dev.t_max)
            } else {
                String::new()
            };
            let goal = abs + goal_rel * scale;
            let limit = abs + exc_rel.unwrap_or(goal_rel) * scale;
            // NaN fails.
            if figure.is_nan() || figure > limit {
                out.push(format!(
                    "{name} {signal}: {what} {figure:.3e} {unit}{at} > {limit:.3e} {unit}"
                ));
            } else if exc_rel.is_some() && figure <= goal {
                out.push(format!(
                    "{name} {signal}: {what} {figure:.3e} {unit}{at} meets the signal bound \
                     {goal:.3e} {unit}: its exception is not needed"
                ));
            } else if exc_rel.is_some_and(|rel| rel * scale > HEADROOM_LIMIT * figure) {
                out.push(format!(
                    "{name} {signal}: the exception's {what} bound {limit:.3e} {unit} is more \
                     than {HEADROOM_LIMIT} x the measured {figure:.3e} {unit}{at}: too loose to \
                     catch a regression"
                ));
            }
        }
        if let Some((g, b)) = tol
            .regression(name)
            .and_then(|g| g.bound(signal).map(|b| (g, b)))
        {
            for (what, figure, abs, rel) in [
                ("rms", dev.rms, st.rms.abs, b.rms_rel),
                ("max", dev.max, st.max.abs, b.max_rel),
            ] {
                let limit = abs + rel * scale;
                if figure.is_nan() || figure > limit {
                    out.push(format!(
                        "{name} {signal}: {what} {figure:.3e} {unit} > regression bound \
                         {limit:.3e} {unit} (`{}`)",
                        g.name
                    ));
                }
            }
        }
    }
    Ok(out)
}

/// The regression bounds that are loose for `results` (the runs of one table, by name): a
/// relative bound more than [`HEADROOM_LIMIT`] times the largest relative figure among the runs
/// it decides. (The absolute part, the signal's resolution floor, is added on top of the
/// relative one and not counted as headroom.) Returns the findings as sentences.
pub fn loose_regressions(tol: &Tolerances, results: &[(String, Conformance)]) -> Vec<String> {
    let mut out = Vec::new();
    for g in &tol.regressions {
        let decided: Vec<&Conformance> = results
            .iter()
            .filter(|(name, _)| {
                tol.regression(name)
                    .is_some_and(|f| std::ptr::eq::<Regression>(f, g))
            })
            .map(|(_, c)| c)
            .collect();
        if decided.is_empty() {
            continue; // judged by another table; `check_all_used` finds one that none judges
        }
        for (signal, b) in g.bounds() {
            for (what, rel) in [("rms", b.rms_rel), ("max", b.max_rel)] {
                let largest = decided
                    .iter()
                    .map(|c| {
                        let (dev, scale) = if signal == "f_e" {
                            (c.f_e, c.f_scale)
                        } else {
                            (c.x_d, c.x_scale)
                        };
                        (if what == "rms" { dev.rms } else { dev.max }) / scale
                    })
                    .fold(0.0, f64::max);
                if rel > HEADROOM_LIMIT * largest {
                    out.push(format!(
                        "regression bound `{}` {signal} {what}: {rel:.2e} of the scale is more \
                         than {HEADROOM_LIMIT} x the largest figure it decides, {largest:.3e}",
                        g.name
                    ));
                }
            }
        }
    }
    out
}

/// `foaic::paper::foaic(surface)` with its two safety bounds widened so they cannot bind:
/// the impedance's `|Δẋ| ≤ 1 m/s` raised to 100 m/s (the continuous law, with the presets'
/// 100 rad/s derivative roll-off, reaches 0.30–0.36 m/s at contact and 1.15–1.18 m/s for about
/// a millisecond after Table 1's stiffness and position steps) and the FOPID output limit
/// ±2000 N raised to ±1e6 N (the law peaks at 366 N). Everything else as in the preset: the
/// difference from the preset isolates what the bounds do.
pub fn foaic_unbounded(surface: PaperSurface) -> foaic::strategy::FoaicConfig {
    let mut c = paper::foaic(surface);
    c.impedance.max_velocity = 100.0;
    c.fopid.output_limits = (-1e6, 1e6);
    c
}
