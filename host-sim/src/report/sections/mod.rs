//! The sections of `REPRODUCTION.md`, one file each with the runs it needs (`plan`) and the
//! markdown it writes from their outcomes (`write`); this file holds what they share (the
//! plants, the labels, [`Inputs`], the number formats) and [`plan`] / [`document`], which call
//! them in document order. Every number in the document comes from a run, except the paper's
//! own figures, which are the constants of [`crate::paper_results`], each citing where the
//! paper states it.

mod aic_probe;
mod approach_scan;
mod choices;
mod cic_incline;
mod deviations;
mod eq25;
mod figure_claims;
mod header;
mod overshoots;
mod rolloff;
mod sensitivity;
mod sigma;
mod tables;

pub use aic_probe::AicProbe;
pub use approach_scan::{APPROACH_SCAN, OVERSHOOT_SCENARIOS};
pub use cic_incline::CIC_DAMPING_SCAN;
pub use eq25::{EQ25_SCENARIOS, EQ25_TIMES, EQ25_VARIANT};
pub use rolloff::ROLLOFF_SCAN;
pub use sigma::{SIGMA_SCAN, SIGMA_SETTLED_MAX};

/// The name of a simulator item, as the prose cites it (`foaic_sim::PATH`): the path is
/// compiled, so renaming or removing the item fails the build instead of leaving a stale name in
/// the document.
macro_rules! item {
    ($($path:ident)::+) => {{
        #[allow(unused_imports)]
        use crate::$($path)::+ as _;
        concat!("foaic_sim", $("::", stringify!($path)),+)
    }};
}
use item;

use super::runs::{key, variant, Controller, Job, Runs};
use super::{figure_name, COMMAND, FIGURE_DIR};
use crate::compare::RunResult;
use crate::experiment::{self, BuiltinScenario, PaperFigure, PaperTable, StrategyKind};
use crate::metrics::Metrics;
use crate::paper_results::*;
use crate::plant::PlantKind;
use crate::scenario::Scenario;
use crate::servo::ServoGains;
use anyhow::{Context, Result};
use foaic::paper;

/// Both plants, in the order the tables show them.
pub const PLANTS: [PlantKind; 2] = [PlantKind::Ideal, PlantKind::TwoLink];

/// The scenarios of Tables 2 (sine) and 3 (complex) ([`PaperTable::scenario`]).
pub const TABLE_SCENARIOS: [BuiltinScenario; 2] =
    [PaperTable::Table2.scenario(), PaperTable::Table3.scenario()];

/// The three adaptive strategies of the tables.
pub const ADAPTIVE: [StrategyKind; 3] = [StrategyKind::Aic, StrategyKind::Vic, StrategyKind::Foaic];

/// Start distances short of x_r(0) of the overshoot and sensitivity tables, m (key
/// `approach_distance`; 0 is the built-in scenarios').
pub const APPROACHES: [f64; 2] = [0.005, 0.01];

/// Label of the built-in scenario itself.
pub const BASE: &str = "base";

fn mm(d: f64) -> String {
    format!("{}", 1e3 * d)
}

/// Variant label of a start `d` m short of x_r(0).
pub fn approach_label(d: f64) -> String {
    format!("approach-{}mm", mm(d))
}

fn builtin(scenario: BuiltinScenario) -> Result<Scenario> {
    scenario.load().map_err(anyhow::Error::from)
}

/// Every run the document needs beyond the base runs (`compare::run_all` over the figure
/// scenarios on both plants): each section's plan, in document order.
pub fn plan() -> Result<Vec<Job>> {
    let mut jobs = Vec::new();
    approach_scan::plan(&mut jobs)?;
    sensitivity::plan(&mut jobs)?;
    rolloff::plan(&mut jobs)?;
    sigma::plan(&mut jobs)?;
    aic_probe::plan(&mut jobs)?;
    cic_incline::plan(&mut jobs)?;
    eq25::plan(&mut jobs)?;
    Ok(jobs)
}

/// What the document is written from.
pub struct Inputs<'a> {
    /// The figure scenarios, in `compare::run_all`'s index order.
    pub scenarios: &'a [BuiltinScenario],
    /// `compare::run_all` over `scenarios` on both plants.
    pub base: &'a [RunResult],
    /// The runs of [`plan`].
    pub runs: &'a Runs,
    /// Number of runs performed in all.
    pub run_count: usize,
}

impl Inputs<'_> {
    /// The base run of `kind` on `scenario` and `plant`.
    pub fn base_run(
        &self,
        scenario: BuiltinScenario,
        kind: StrategyKind,
        plant: PlantKind,
    ) -> Result<&RunResult> {
        self.base
            .iter()
            .find(|r| {
                r.plant == plant
                    && r.strategy == kind
                    && self.scenarios.get(r.scenario) == Some(&scenario)
            })
            .with_context(|| {
                format!(
                    "report: no base run {scenario}/{}/{}",
                    kind.name(),
                    plant.name()
                )
            })
    }

    /// The metrics of a run: the base runs for `variant == "base"` with one of the four
    /// strategies, otherwise the planned run.
    pub fn metrics(
        &self,
        variant: &str,
        scenario: BuiltinScenario,
        controller: Controller,
        plant: PlantKind,
    ) -> Result<Metrics> {
        match controller {
            Controller::Strategy(kind) if variant == BASE => {
                self.base_run(scenario, kind, plant).map(|r| r.metrics)
            }
            Controller::Strategy(_) | Controller::FoaicN9 | Controller::AicEq25Printed => self
                .runs
                .metrics(&key(variant, scenario, controller, plant)),
        }
    }

    /// The trace of a planned run that kept one ([`Job::with_trace`]).
    pub fn trace(
        &self,
        variant: &str,
        scenario: BuiltinScenario,
        controller: Controller,
        plant: PlantKind,
    ) -> Result<&crate::experiment::Trace> {
        let k = key(variant, scenario, controller, plant);
        self.runs
            .get(&k)?
            .trace
            .as_ref()
            .with_context(|| format!("report: run `{k}` kept no trace"))
    }
}

/// `v` with `digits` decimals, or — when not finite.
pub fn num(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format!("{v:.digits$}")
    } else {
        "—".to_owned()
    }
}

/// Relative difference of `ours` from `paper`, %.
pub fn rel(ours: f64, paper: f64) -> f64 {
    100.0 * (ours - paper) / paper
}

/// Signed percentage with one decimal, or —.
pub fn signed_pct(v: f64) -> String {
    if v.is_finite() {
        format!("{v:+.1} %")
    } else {
        "—".to_owned()
    }
}

/// 100·(MSE_other − MSE_foaic)/MSE_other: the paper's "improvement in accuracy".
pub fn improvement(other: f64, foaic: f64) -> f64 {
    100.0 * (other - foaic) / other
}

fn metric_values(m: &Metrics) -> [f64; 3] {
    [m.mae, m.rmse, m.mse]
}

const METRIC_NAMES: [&str; 3] = ["MAE", "RMSE", "MSE"];

/// The label of the paper table quoting `scenario` (`—` for a scenario no table quotes).
fn table_name(scenario: BuiltinScenario) -> &'static str {
    scenario.table().map_or("—", PaperTable::label)
}

/// A conclusion the prose states about the numbers, and whether the numbers bear it out.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// What the prose says, with the test applied to the numbers.
    pub text: String,
    /// The numbers bear it out.
    pub holds: bool,
}

/// The document being written: its markdown and the claims its prose makes, each checked
/// against the numbers the section computed ([`Doc::claim`]). `document` fails when one does
/// not hold, so a change in the runs that makes a sentence false stops the report (and its
/// test) instead of leaving the sentence in place.
#[derive(Debug, Default)]
pub struct Doc {
    md: String,
    claims: Vec<Claim>,
}

impl Doc {
    /// Appends text.
    pub fn push_str(&mut self, s: &str) {
        self.md.push_str(s);
    }

    /// Appends a character.
    pub fn push(&mut self, c: char) {
        self.md.push(c);
    }

    /// Records that the prose states `text`, which the numbers bear out when `holds`.
    pub fn claim(&mut self, holds: bool, text: impl Into<String>) {
        self.claims.push(Claim {
            text: text.into(),
            holds,
        });
    }

    /// The markdown and every claim; `Err` listing the claims that do not hold.
    pub fn finish(self) -> Result<Document> {
        let false_claims: Vec<&str> = self
            .claims
            .iter()
            .filter(|c| !c.holds)
            .map(|c| c.text.as_str())
            .collect();
        if !false_claims.is_empty() {
            anyhow::bail!(
                "report: the prose states what its numbers no longer bear out (rewrite the \
                 sentence or find what changed): {}",
                false_claims.join("; ")
            );
        }
        Ok(Document {
            markdown: self.md,
            claims: self.claims,
        })
    }
}

impl std::fmt::Write for Doc {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        self.md.push_str(s);
        Ok(())
    }
}

/// The written document.
#[derive(Debug)]
pub struct Document {
    /// `REPRODUCTION.md`'s text.
    pub markdown: String,
    /// The claims its prose makes, every one of which holds.
    pub claims: Vec<Claim>,
}

/// Relative difference within which one of our numbers "matches" or "reproduces" the paper's,
/// %: the report's own line between agreement and a deviation (the Deviations section lists
/// every cell beyond it).
pub const AGREEMENT_PCT: f64 = 10.0;

/// `ours` is within [`AGREEMENT_PCT`] of `paper`.
pub fn agrees(ours: f64, paper: f64) -> bool {
    rel(ours, paper).abs() <= AGREEMENT_PCT
}

/// Writes the whole document, checking every claim of its prose.
pub fn document(inp: &Inputs) -> Result<Document> {
    let mut md = Doc::default();
    header::write(&mut md, inp)?;
    tables::write(&mut md, inp)?;
    overshoots::write(&mut md, inp)?;
    figure_claims::write(&mut md, inp)?;
    choices::write(&mut md, inp)?;
    sensitivity::write(&mut md, inp)?;
    deviations::write(&mut md, inp)?;
    eq25::write(&mut md, inp)?;
    md.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_claim_the_numbers_contradict_stops_the_document() {
        let mut doc = Doc::default();
        doc.push_str("ours 0.10 against the paper's 0.20: they agree.");
        doc.claim(agrees(0.10, 0.20), "0.10 agrees with 0.20");
        let err = doc
            .finish()
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(err.contains("0.10 agrees with 0.20"), "{err}");
        let mut doc = Doc::default();
        doc.claim(agrees(0.105, 0.10), "0.105 agrees with 0.10");
        assert!(doc.finish().is_ok_and(|d| d.claims.len() == 1));
    }
}
