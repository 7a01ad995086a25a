//! `report`: generates `REPRODUCTION.md` (the paper's Section 5 side by side with our runs,
//! every unstated choice, the sensitivity to them, the causes of the deviations, the eq. 25
//! sign) and its SVG figures, from runs it performs through the simulator's library.
//!
//! The base runs are `compare::run_all` over the scenarios of Figs. 8–12 on both plants (so the
//! tables are `compare`'s numbers); [`sections::plan`] lists the other runs (scenario variants
//! made with [`runs::variant`], FOAIC with N = 9, AIC with eq. 25's printed sign), performed in
//! parallel by [`runs::Runs::perform`].

pub mod figures;
pub mod runs;
pub mod sections;

use crate::compare::{self, RunResult};
use crate::experiment::{BuiltinScenario, PaperFigure};
use crate::plant::PlantKind;
use crate::scenario::Scenario;
use anyhow::{Context, Result};
use figures::Quantity;
use indicatif::ProgressBar;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The command that generates the report (quoted in its header).
pub const COMMAND: &str = "cargo run --release -p foaic-sim -- report";

/// File name of the report.
pub const REPORT_FILE: &str = "REPRODUCTION.md";

/// Folder of the figures, relative to the report.
pub const FIGURE_DIR: &str = "docs/reproduction";

/// The built-in scenarios of Figs. 8–12 in figure and panel order (Table 1's three and the four
/// surfaces × constant and variable force), the base runs of the report.
pub fn figure_scenarios() -> Vec<BuiltinScenario> {
    PaperFigure::ALL
        .iter()
        .flat_map(|f| f.scenarios().iter().copied())
        .collect()
}

/// Where the report goes.
#[derive(Debug, Clone)]
pub struct ReportOptions {
    /// Directory of `REPRODUCTION.md`; the figures go to `FIGURE_DIR` under it.
    pub out_dir: PathBuf,
}

/// The repository root (parent of the `host-sim` crate), the default output directory.
pub fn default_out_dir() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// File name of the figure `stem` for `plant`.
pub fn figure_name(stem: &str, plant: PlantKind) -> String {
    format!("{stem}-{}.svg", plant.name())
}

/// What `generate` produced.
#[derive(Debug)]
pub struct Report {
    /// The markdown written to `REPRODUCTION.md`.
    pub markdown: String,
    /// The claims its prose makes, each checked against the numbers (all hold, or
    /// [`generate`] fails).
    pub claims: Vec<sections::Claim>,
    /// Path of `REPRODUCTION.md`.
    pub path: PathBuf,
    /// The figure files written.
    pub figures: Vec<PathBuf>,
    /// Runs performed.
    pub runs: usize,
    /// Wall time, s.
    pub wall_s: f64,
}

fn load(builtins: &[BuiltinScenario]) -> Result<Vec<Scenario>> {
    builtins
        .iter()
        .map(|b| b.load().map_err(anyhow::Error::from))
        .collect()
}

/// The base runs' plotted traces of `scenario` on `plant` (one per strategy); `scenarios` is
/// the base runs' scenario list.
fn traces(
    base: &[RunResult],
    scenarios: &[BuiltinScenario],
    scenario: BuiltinScenario,
    plant: PlantKind,
) -> Vec<crate::experiment::Trace> {
    base.iter()
        .filter(|r| r.plant == plant && scenarios.get(r.scenario) == Some(&scenario))
        .map(|r| r.plot.clone())
        .collect()
}

/// One panel of a paper-layout figure: caption, scenario, quantity.
type PanelSpec = (&'static str, BuiltinScenario, Quantity);

/// One figure to draw: file, title, plant, panels.
type FigureJob = (PathBuf, String, PlantKind, Vec<PanelSpec>);

/// The panels of a redrawn figure, in the paper's layout: Fig. 8 the contact force of its
/// three robustness runs; Figs. 9–12 (a) constant force, (b) variable force, (c) position under
/// constant force.
fn panels(figure: PaperFigure) -> Vec<PanelSpec> {
    let captions: &[(&'static str, Quantity)] = match figure {
        PaperFigure::Fig8 => &[
            ("(a) stiffness shift: contact force", Quantity::Force),
            ("(b) desired-force shift: contact force", Quantity::Force),
            ("(c) surface-position shift: contact force", Quantity::Force),
        ],
        PaperFigure::Fig9 | PaperFigure::Fig10 | PaperFigure::Fig11 | PaperFigure::Fig12 => &[
            ("(a) constant force", Quantity::Force),
            ("(b) variable force", Quantity::Force),
            ("(c) position, constant force", Quantity::Position),
        ],
    };
    // Panels (a), (b), ... show the figure's scenarios in order; Figs. 9-12's (c) shows the
    // position of (a)'s constant-force run.
    let shows = figure.scenarios();
    captions
        .iter()
        .enumerate()
        .filter_map(|(i, &(caption, q))| {
            let scenario = shows.get(i).or_else(|| shows.first())?;
            Some((caption, *scenario, q))
        })
        .collect()
}

fn figure_jobs(fig_dir: &Path) -> Vec<FigureJob> {
    let mut jobs = Vec::new();
    for plant in sections::PLANTS {
        for figure in PaperFigure::ALL {
            jobs.push((
                fig_dir.join(figure_name(figure.stem(), plant)),
                format!("{} (ours) — {} plant", figure.label(), plant.name()),
                plant,
                panels(figure),
            ));
        }
    }
    jobs
}

/// Runs everything, draws the figures and writes `REPRODUCTION.md` into `opts.out_dir`.
pub fn generate(opts: &ReportOptions) -> Result<Report> {
    let start = Instant::now();
    // Output directories first: a bad --out-dir fails before any run.
    let fig_dir = opts.out_dir.join(FIGURE_DIR);
    std::fs::create_dir_all(&fig_dir)
        .with_context(|| format!("cannot create figure directory `{}`", fig_dir.display()))?;
    let builtins = figure_scenarios();
    let scenarios = load(&builtins)?;
    let base = compare::run_all(&scenarios, &sections::PLANTS, &ProgressBar::hidden())?;
    let jobs = sections::plan()?;
    let runs = runs::Runs::perform(&jobs)?;

    let mut figure_files: Vec<PathBuf> = figure_jobs(&fig_dir)
        .par_iter()
        .map(|(path, title, plant, panels)| {
            let plant = *plant;
            let loaded: Vec<(&str, Vec<crate::experiment::Trace>, Quantity)> = panels
                .iter()
                .map(|&(caption, sc, q)| (caption, traces(&base, &builtins, sc, plant), q))
                .collect();
            let refs: Vec<(&str, &[crate::experiment::Trace], Quantity)> = loaded
                .iter()
                .map(|(c, t, q)| (*c, t.as_slice(), *q))
                .collect();
            figures::paper_figure(path, title, &refs)?;
            Ok(path.clone())
        })
        .collect::<Result<_>>()?;
    for sc in sections::EQ25_SCENARIOS {
        for plant in sections::PLANTS {
            let get = |c| -> Result<&crate::experiment::Trace> {
                let k = runs::key(sections::EQ25_VARIANT, sc, c, plant);
                runs.get(&k)?
                    .trace
                    .as_ref()
                    .with_context(|| format!("report: run `{k}` kept no trace"))
            };
            let path = fig_dir.join(figure_name(&format!("eq25-{sc}"), plant));
            figures::eq25_figure(
                &path,
                get(runs::Controller::Strategy(
                    crate::experiment::StrategyKind::Aic,
                ))?,
                get(runs::Controller::AicEq25Printed)?,
                plant,
            )?;
            figure_files.push(path);
        }
    }

    let run_count = base.len() + runs.len();
    let sections::Document { markdown, claims } = sections::document(&sections::Inputs {
        scenarios: &builtins,
        base: &base,
        runs: &runs,
        run_count,
    })?;
    let path = opts.out_dir.join(REPORT_FILE);
    std::fs::write(&path, &markdown)
        .with_context(|| format!("cannot write `{}`", path.display()))?;
    Ok(Report {
        markdown,
        claims,
        path,
        figures: figure_files,
        runs: run_count,
        wall_s: start.elapsed().as_secs_f64(),
    })
}
