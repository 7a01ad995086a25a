//! `compare`: every built-in scenario × strategy (× plant) in parallel (rayon, with an indicatif
//! progress bar); writes `summary.csv`, `summary.md` (metrics, the paper's Tables 2–3 side by
//! side, and how far the two-link traces are from the ideal-plant ones) and one figure per
//! scenario and plant in the style of the paper's Figs. 8–12, as PNG and SVG.

use crate::experiment::{self, BuiltinScenario, StrategyKind, Trace};
use crate::metrics::Metrics;
use crate::paper_results::PAPER_TABLES;
use crate::plant::PlantKind;
use crate::plot;
use crate::scenario::Scenario;
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// What `compare` runs and where it writes.
#[derive(Debug, Clone)]
pub struct CompareOptions {
    /// Plants to simulate.
    pub plants: Vec<PlantKind>,
    /// Output directory (created if missing).
    pub out_dir: PathBuf,
    /// `KEY=VALUE` overrides applied to every scenario (see [`Scenario::with_overrides`]).
    pub overrides: Vec<String>,
}

/// The exact header of `summary.csv`.
pub const SUMMARY_HEADER: &str =
    "plant,scenario,strategy,overshoot_pct,contact_overshoot_pct,settling_time_s,steady_state_error,mae,rmse,mse,peak_force";

/// The outcome of one run kept by `compare`.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// Plant.
    pub plant: PlantKind,
    /// Index into the scenario list.
    pub scenario: usize,
    /// Strategy.
    pub strategy: StrategyKind,
    /// Metrics of the full trace.
    pub metrics: Metrics,
    /// The true contact force at every step (for the ideal-vs-two-link comparison).
    pub f_e: Vec<f64>,
    /// The trace thinned for plotting.
    pub plot: Trace,
}

fn style(template: &str) -> ProgressStyle {
    ProgressStyle::with_template(template).unwrap_or_else(|_| ProgressStyle::default_bar())
}

/// Runs every job of `opts` and returns the results in (plant, scenario, strategy) order.
pub fn run_all(
    scenarios: &[Scenario],
    plants: &[PlantKind],
    bar: &ProgressBar,
) -> Result<Vec<RunResult>> {
    let jobs: Vec<(PlantKind, usize, StrategyKind)> = plants
        .iter()
        .flat_map(|&p| (0..scenarios.len()).flat_map(move |s| StrategyKind::ALL.map(|k| (p, s, k))))
        .collect();
    bar.set_length(jobs.len() as u64);
    jobs.par_iter()
        .map(|&(plant, si, kind)| {
            let sc = scenarios.get(si).context("scenario index")?;
            let trace = experiment::run_strategy(kind, sc, plant)?;
            bar.inc(1);
            Ok(RunResult {
                plant,
                scenario: si,
                strategy: kind,
                metrics: trace.metrics(),
                f_e: trace.column(|r| r.f_e),
                plot: trace.decimated(plot::MAX_POINTS),
            })
        })
        .collect()
}

fn fmt(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format!("{v:.digits$}")
    } else {
        "—".to_owned()
    }
}

/// Writes `summary.csv`.
pub fn write_summary_csv(
    path: &std::path::Path,
    scenarios: &[Scenario],
    results: &[RunResult],
) -> Result<()> {
    let mut out = String::from(SUMMARY_HEADER);
    out.push('\n');
    for r in results {
        let m = &r.metrics;
        let name = scenarios.get(r.scenario).map_or("?", |s| s.name());
        let _ = write!(out, "{},{},{}", r.plant.name(), name, r.strategy.name());
        for v in m.summary_values() {
            let _ = write!(out, ",{v}");
        }
        let _ = writeln!(out);
    }
    std::fs::write(path, out).with_context(|| format!("cannot write `{}`", path.display()))
}

/// The run of `kind` on the scenario at `index` of the scenario list, on `plant`.
fn find_at(
    results: &[RunResult],
    plant: PlantKind,
    index: usize,
    kind: StrategyKind,
) -> Option<&RunResult> {
    results
        .iter()
        .find(|r| r.plant == plant && r.strategy == kind && r.scenario == index)
}

/// The run of `kind` on the built-in `scenario` (possibly with `--set` overrides, which keep
/// its name), on `plant`.
fn find<'a>(
    results: &'a [RunResult],
    scenarios: &[Scenario],
    plant: PlantKind,
    scenario: BuiltinScenario,
    kind: StrategyKind,
) -> Option<&'a RunResult> {
    let index = scenarios.iter().position(|s| s.name() == scenario.name())?;
    find_at(results, plant, index, kind)
}

/// The markdown summary.
pub fn summary_markdown(
    scenarios: &[Scenario],
    plants: &[PlantKind],
    results: &[RunResult],
    wall_s: f64,
) -> String {
    let mut md = String::from("# foaic-sim compare\n\n");
    let _ = writeln!(
        md,
        "Every built-in scenario × strategy on the {} plant(s); {} runs in {wall_s:.1} s. \
         Metrics as defined in `host-sim/src/metrics.rs` (error e = f_e − f_r on the true contact \
         force; MAE/RMSE/MSE over each scenario's error window, 1–5 s for the 5-s scenarios, \
         1–12 s for Table 1's). Start at rest at x(0) = x_r(0). — = not settled / not defined.\n",
        plants
            .iter()
            .map(|p| p.name())
            .collect::<Vec<_>>()
            .join(" and "),
        results.len()
    );
    md.push_str("## Against the paper's Tables 2 and 3 (ideal plant)\n\n");
    if plants.contains(&PlantKind::Ideal) {
        md.push_str("| scenario | strategy | MAE | paper | Δ % | RMSE | paper | Δ % | MSE | paper | Δ % |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (sc, kind, mae, rmse, mse) in PAPER_TABLES {
            if let Some(r) = find(results, scenarios, PlantKind::Ideal, sc, kind) {
                let m = &r.metrics;
                let d = |a: f64, b: f64| fmt(100.0 * (a - b) / b, 1);
                let _ = writeln!(
                    md,
                    "| {sc} | {} | {} | {mae} | {} | {} | {rmse} | {} | {} | {mse} | {} |",
                    kind.name(),
                    fmt(m.mae, 4),
                    d(m.mae, mae),
                    fmt(m.rmse, 4),
                    d(m.rmse, rmse),
                    fmt(m.mse, 4),
                    d(m.mse, mse)
                );
            }
        }
        md.push('\n');
    } else {
        md.push_str("(ideal plant not simulated)\n\n");
    }
    if plants.contains(&PlantKind::Ideal) && plants.contains(&PlantKind::TwoLink) {
        md.push_str(
            "## Two-link arm against the ideal plant\n\nmax |f_e(two-link) − f_e(ideal)| over the \
             run, and the same over the error window as RMS, N.\n\n| scenario | cic | aic | vic | foaic |\n|---|---|---|---|---|\n",
        );
        for (index, sc) in scenarios.iter().enumerate() {
            let mut cells = Vec::new();
            for kind in StrategyKind::ALL {
                let (Some(a), Some(b)) = (
                    find_at(results, PlantKind::Ideal, index, kind),
                    find_at(results, PlantKind::TwoLink, index, kind),
                ) else {
                    cells.push("not run".to_owned()); // a subset (`--controller pil`)
                    continue;
                };
                let (max, rms) = trace_distance(&a.f_e, &b.f_e, sc);
                cells.push(format!("{} / {}", fmt(max, 3), fmt(rms, 4)));
            }
            let _ = writeln!(md, "| {} | {} |", sc.name(), cells.join(" | "));
        }
        md.push('\n');
    }
    for &plant in plants {
        let _ = writeln!(md, "## {} plant\n", plant.name());
        md.push_str("| scenario | strategy | overshoot % | contact overshoot % | settling s | ss error N | MAE N | RMSE N | MSE N² | peak N | first contact s |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
        for r in results.iter().filter(|r| r.plant == plant) {
            let m = &r.metrics;
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                scenarios.get(r.scenario).map_or("?", |s| s.name()),
                r.strategy.name(),
                fmt(m.overshoot_pct, 2),
                fmt(m.contact_overshoot_pct, 2),
                fmt(m.settling_time_s, 3),
                fmt(m.steady_state_error, 4),
                fmt(m.mae, 4),
                fmt(m.rmse, 4),
                fmt(m.mse, 5),
                fmt(m.peak_force, 2),
                fmt(m.time_to_first_contact_s, 4)
            );
        }
        md.push('\n');
    }
    md
}

/// (max |a − b| over the run, RMS of a − b over the scenario's error window), N.
pub fn trace_distance(a: &[f64], b: &[f64], sc: &Scenario) -> (f64, f64) {
    let dt = sc.file.sample_period;
    let [w0, w1] = sc.file.error_window;
    let mut max = 0.0_f64;
    let (mut sum, mut n) = (0.0, 0usize);
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        let d = x - y;
        if !d.is_finite() {
            return (f64::NAN, f64::NAN);
        }
        max = max.max(d.abs());
        let t = k as f64 * dt;
        if t >= w0 && t <= w1 {
            sum += d * d;
            n += 1;
        }
    }
    (
        max,
        if n > 0 {
            (sum / n as f64).sqrt()
        } else {
            f64::NAN
        },
    )
}

/// The `compare` command: runs, figures and tables into `opts.out_dir`; a summary and the
/// ideal plant's Tables 2–3 to `out`.
pub fn compare(opts: &CompareOptions, out: &mut dyn std::io::Write) -> Result<()> {
    let start = Instant::now();
    let scenarios = Scenario::all_builtin()?
        .iter()
        .map(|s| s.with_overrides(&opts.overrides))
        .collect::<Result<Vec<_>, _>>()?;
    std::fs::create_dir_all(&opts.out_dir).with_context(|| {
        format!(
            "cannot create output directory `{}`",
            opts.out_dir.display()
        )
    })?;
    let bar = ProgressBar::new(0);
    bar.set_style(style(
        "{prefix:>8} [{bar:40}] {pos}/{len} {elapsed_precise}",
    ));
    bar.set_prefix("runs");
    let results = run_all(&scenarios, &opts.plants, &bar)?;
    bar.finish();
    let sim_s = start.elapsed().as_secs_f64();

    let figs: Vec<(PlantKind, usize)> = opts
        .plants
        .iter()
        .flat_map(|&p| (0..scenarios.len()).map(move |s| (p, s)))
        .collect();
    let fig_bar = ProgressBar::new(figs.len() as u64);
    fig_bar.set_style(style(
        "{prefix:>8} [{bar:40}] {pos}/{len} {elapsed_precise}",
    ));
    fig_bar.set_prefix("figures");
    figs.par_iter()
        .map(|&(plant, si)| {
            let traces: Vec<Trace> = results
                .iter()
                .filter(|r| r.plant == plant && r.scenario == si)
                .map(|r| r.plot.clone())
                .collect();
            let name = scenarios.get(si).map_or("?", |s| s.name());
            for ext in ["png", "svg"] {
                let path = opts.out_dir.join(format!("{}-{name}.{ext}", plant.name()));
                plot::compare_figure(&traces, &path)?;
            }
            fig_bar.inc(1);
            Ok(())
        })
        .collect::<Result<Vec<()>>>()?;
    fig_bar.finish();

    let csv_path = opts.out_dir.join("summary.csv");
    write_summary_csv(&csv_path, &scenarios, &results)?;
    let wall = start.elapsed().as_secs_f64();
    let md = summary_markdown(&scenarios, &opts.plants, &results, wall);
    let md_path = opts.out_dir.join("summary.md");
    std::fs::write(&md_path, &md)
        .with_context(|| format!("cannot write `{}`", md_path.display()))?;

    writeln!(
        out,
        "{} runs in {sim_s:.2} s, figures and tables done at {wall:.2} s; wrote {}, {} and {} figures (PNG + SVG) to {}",
        results.len(),
        csv_path.display(),
        md_path.display(),
        figs.len(),
        opts.out_dir.display()
    )?;
    if opts.plants.contains(&PlantKind::Ideal) {
        writeln!(
            out,
            "\nideal plant against the paper's Tables 2-3 (MAE / RMSE / MSE):"
        )?;
        for (sc, kind, mae, rmse, mse) in PAPER_TABLES {
            if let Some(r) = find(&results, &scenarios, PlantKind::Ideal, sc, kind) {
                let m = &r.metrics;
                writeln!(
                    out,
                    "  {:<17} {:<6} {:.4} / {:.4} / {:.4}   paper {mae} / {rmse} / {mse}",
                    sc.name(),
                    kind.name(),
                    m.mae,
                    m.rmse,
                    m.mse
                )?;
            }
        }
    }
    Ok(())
}
