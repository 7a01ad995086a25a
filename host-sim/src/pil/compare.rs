//! `foaic-sim compare --controller pil`: the `compare` outputs (`summary.csv`, `summary.md`, one
//! figure per scenario and plant) for a subset of scenario × strategy × plant, every run with
//! the firmware as the controller over one link. The runs are sequential (one firmware, one
//! link); each is also run in process and must be bit-identical to it, field by field, so the
//! summary's figures are the in-process `compare`'s figures for the same runs (the check makes
//! that a tested claim, not an assumption).
//!
//! The default subset is the CI set of `foaic-sim pil --matrix` ([`super::command::matrix`]:
//! FOAIC on every built-in scenario, CIC/AIC/VIC on plane-constant and sine-constant, on the
//! plants asked for); `--scenario` and `--strategy` (repeatable) choose another product set.

use super::check::{first_difference, run_pil};
use super::command::{connect, matrix};
use super::transport::LinkSpec;
use crate::compare::{summary_markdown, write_summary_csv, RunResult};
use crate::experiment::{run_strategy, BuiltinScenario, StrategyKind, Trace};
use crate::plant::PlantKind;
use crate::plot;
use crate::scenario::Scenario;
use anyhow::{bail, Context, Result};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// What `compare --controller pil` runs and where it writes.
#[derive(Debug, Clone)]
pub struct PilCompareOptions {
    /// Plants to simulate.
    pub plants: Vec<PlantKind>,
    /// Output directory (created if missing).
    pub out_dir: PathBuf,
    /// `KEY=VALUE` overrides applied to every scenario.
    pub overrides: Vec<String>,
    /// Scenarios (built-in names or TOML paths); empty: the CI set's.
    pub scenarios: Vec<String>,
    /// Strategies; empty: the CI set's (or every strategy, if scenarios are given).
    pub strategies: Vec<StrategyKind>,
    /// The link to the firmware.
    pub link: LinkSpec,
    /// How long one exchange may take, ms.
    pub timeout_ms: u64,
}

/// The runs of `opts`: (scenario argument, strategy, plant), in plant, scenario, strategy order.
pub fn subset(opts: &PilCompareOptions) -> Vec<(String, StrategyKind, PlantKind)> {
    let mut jobs = Vec::new();
    if opts.scenarios.is_empty() && opts.strategies.is_empty() {
        for &plant in &opts.plants {
            for (kind, name, p) in matrix() {
                if p == plant {
                    jobs.push((name.to_owned(), kind, plant));
                }
            }
        }
    } else {
        let scenarios: Vec<String> = if opts.scenarios.is_empty() {
            BuiltinScenario::ALL
                .iter()
                .map(|b| b.name().to_owned())
                .collect()
        } else {
            opts.scenarios.clone()
        };
        let strategies: &[StrategyKind] = if opts.strategies.is_empty() {
            &StrategyKind::ALL
        } else {
            &opts.strategies
        };
        for &plant in &opts.plants {
            for name in &scenarios {
                for &kind in strategies {
                    jobs.push((name.clone(), kind, plant));
                }
            }
        }
    }
    jobs
}

/// The `compare --controller pil` command.
///
/// # Errors
/// A scenario does not load, the link fails (the error names the run, the frame and the last
/// one answered), an output cannot be written, or a run is not bit-identical to the in-process
/// run (after the outputs are written; the summary names the first difference).
pub fn compare_pil(opts: &PilCompareOptions, out: &mut dyn std::io::Write) -> Result<()> {
    let start = Instant::now();
    let jobs = subset(opts);
    // The distinct scenarios in order of first use: `RunResult::scenario` indexes this list.
    let mut names: Vec<&str> = Vec::new();
    for (name, _, _) in &jobs {
        if !names.contains(&name.as_str()) {
            names.push(name);
        }
    }
    let scenarios = names
        .iter()
        .map(|n| Scenario::load(n)?.with_overrides(&opts.overrides))
        .collect::<Result<Vec<_>, _>>()?;
    std::fs::create_dir_all(&opts.out_dir).with_context(|| {
        format!(
            "cannot create output directory `{}`",
            opts.out_dir.display()
        )
    })?;
    let (qemu, mut client) = connect(&opts.link, None, &[], opts.timeout_ms)?;
    let mut results = Vec::new();
    let mut differences = Vec::new();
    for (k, (name, kind, plant)) in jobs.iter().enumerate() {
        let si = names.iter().position(|n| n == name).unwrap_or(0);
        let sc = scenarios.get(si).context("scenario index")?;
        let t0 = Instant::now();
        let trace = run_pil(&mut client, *kind, sc, *plant).with_context(|| {
            format!(
                "run {}/{}: scenario `{name}`, {}, plant {}",
                k + 1,
                jobs.len(),
                kind.name(),
                plant.name()
            )
        })?;
        let host = run_strategy(*kind, sc, *plant)?;
        let identical = match first_difference(&trace, &host) {
            None => "bit-identical to the in-process run".to_owned(),
            Some(d) => {
                differences.push(format!("{name} {} {}: {d}", kind.name(), plant.name()));
                format!("DIFFERS from the in-process run: {d}")
            }
        };
        writeln!(
            out,
            "run {}/{}: {name} {} {}: {} steps through the link in {:.2} s, {identical}",
            k + 1,
            jobs.len(),
            kind.name(),
            plant.name(),
            trace.rows.len().saturating_sub(1),
            t0.elapsed().as_secs_f64()
        )?;
        results.push(RunResult {
            plant: *plant,
            scenario: si,
            strategy: *kind,
            metrics: trace.metrics(),
            f_e: trace.column(|r| r.f_e),
            plot: trace.decimated(plot::MAX_POINTS),
        });
    }
    if let Some(q) = qemu {
        q.stop();
    }
    let runs_s = start.elapsed().as_secs_f64();

    let mut figures = 0;
    for &plant in &opts.plants {
        for (si, sc) in scenarios.iter().enumerate() {
            let traces: Vec<Trace> = results
                .iter()
                .filter(|r| r.plant == plant && r.scenario == si)
                .map(|r| r.plot.clone())
                .collect();
            if traces.is_empty() {
                continue;
            }
            for ext in ["png", "svg"] {
                let path = opts
                    .out_dir
                    .join(format!("{}-{}.{ext}", plant.name(), sc.name()));
                plot::compare_figure(&traces, &path)?;
            }
            figures += 1;
        }
    }
    let csv_path = opts.out_dir.join("summary.csv");
    write_summary_csv(&csv_path, &scenarios, &results)?;
    let wall = start.elapsed().as_secs_f64();
    let md_path = opts.out_dir.join("summary.md");
    std::fs::write(
        &md_path,
        markdown(opts, &scenarios, &results, &differences, wall),
    )
    .with_context(|| format!("cannot write `{}`", md_path.display()))?;
    writeln!(
        out,
        "{} runs through the link in {runs_s:.1} s, outputs done at {wall:.1} s; wrote {}, {} and {figures} figures (PNG + SVG) to {}",
        results.len(),
        csv_path.display(),
        md_path.display(),
        opts.out_dir.display()
    )?;
    if !differences.is_empty() {
        bail!(
            "{} of {} PIL runs differ from the in-process runs (first: {})",
            differences.len(),
            results.len(),
            differences.first().map_or("", String::as_str)
        );
    }
    Ok(())
}

/// `summary.md`: what ran and through which link, the bit-identity verdict, then `compare`'s
/// sections for these runs.
fn markdown(
    opts: &PilCompareOptions,
    scenarios: &[Scenario],
    results: &[RunResult],
    differences: &[String],
    wall_s: f64,
) -> String {
    let mut md = String::from("# foaic-sim compare --controller pil\n\n");
    let link = match &opts.link {
        LinkSpec::Qemu => "the foaic-pil firmware under QEMU mps2-an386 (Cortex-M4F)".to_owned(),
        other => format!("the firmware at `{other:?}`"),
    };
    let _ = writeln!(
        md,
        "{} runs with {link} as the controller, one exchange per control period; {wall_s:.1} s. \
         Each run was also run in process: {}.\n",
        results.len(),
        if differences.is_empty() {
            "every command of every run is bit-identical, so these figures are the in-process \
             `compare`'s for the same runs"
                .to_owned()
        } else {
            format!(
                "{} runs differ: {}",
                differences.len(),
                differences.join("; ")
            )
        }
    );
    let inner = summary_markdown(scenarios, &opts.plants, results, wall_s);
    // `compare`'s own title and intro describe the full in-process set: keep its sections.
    let sections = inner.find("\n## ").and_then(|i| inner.get(i + 1..));
    md.push_str(sections.unwrap_or(&inner));
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options(scenarios: &[&str], strategies: &[StrategyKind]) -> PilCompareOptions {
        PilCompareOptions {
            plants: vec![PlantKind::Ideal, PlantKind::TwoLink],
            out_dir: PathBuf::from("unused"),
            overrides: Vec::new(),
            scenarios: scenarios.iter().map(|s| (*s).to_owned()).collect(),
            strategies: strategies.to_vec(),
            link: LinkSpec::Qemu,
            timeout_ms: 1,
        }
    }

    #[test]
    fn the_default_subset_is_the_ci_set() {
        let jobs = subset(&options(&[], &[]));
        assert_eq!(jobs.len(), matrix().len());
        // FOAIC on every built-in scenario, the other three on two, on both plants.
        assert_eq!(jobs.len(), 2 * (BuiltinScenario::ALL.len() + 3 * 2));
        assert!(jobs.iter().all(|(s, k, _)| *k == StrategyKind::Foaic
            || s == "plane-constant"
            || s == "sine-constant"));
    }

    #[test]
    fn scenarios_and_strategies_choose_a_product() {
        let jobs = subset(&options(
            &["plane-constant", "sine-constant"],
            &[StrategyKind::Foaic, StrategyKind::Cic],
        ));
        assert_eq!(jobs.len(), 2 * 2 * 2);
        assert_eq!(
            jobs.first(),
            Some(&(
                "plane-constant".to_owned(),
                StrategyKind::Foaic,
                PlantKind::Ideal
            ))
        );
        // Scenarios alone: every strategy on them.
        assert_eq!(subset(&options(&["force-step"], &[])).len(), 2 * 4);
        // Strategies alone: on every built-in scenario.
        assert_eq!(
            subset(&options(&[], &[StrategyKind::Vic])).len(),
            2 * BuiltinScenario::ALL.len()
        );
    }
}
