//! The `foaic-sim tune` command: builds the cases (scenarios × stiffness samples on one plant),
//! runs [`tune`] with a progress bar, writes the comparison against each case's hand-tuned gains
//! (the paper's, for the built-in scenarios), and writes the tuned gains as a scenario TOML that
//! every other command accepts.
//!
//! Robust mode: several scenarios and/or `--ke-range` make several cases; the cost is then the
//! worst (default) or the mean of the per-case scores, each divided by that case's hand-tuned
//! score, and Matignon's criterion is checked at 8 stiffnesses across the range as well.

use crate::experiment::StiffnessRange;
use crate::plant::PlantKind;
use crate::scenario::Scenario;
use crate::tune::constraints::Constraints;
use crate::tune::gains::SearchBox;
use crate::tune::objective::{Aggregate, Objective};
use crate::tune::search::{tune, Normalization, Settings, TuneReport};
use crate::tune::simulated::SimulatedCases;
use anyhow::{anyhow, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Options of the `tune` command; also its command line (clap, flattened into
/// [`crate::cli::Command::Tune`]), so each field's documentation is its `--help` text.
#[derive(Debug, Clone, clap::Args)]
pub struct TuneOptions {
    /// Built-in scenario names or TOML paths; several tune one robust gain set.
    #[arg(long = "scenario", value_name = "SCENARIO", num_args = 1.., required = true)]
    pub scenarios: Vec<String>,
    /// Score of one run: mse (eq. 45 over the error window) or itae.
    #[arg(long, default_value = "mse")]
    pub objective: Objective,
    /// How cases combine (each normalized by its hand-tuned score): worst or mean.
    #[arg(long, default_value = "worst")]
    pub aggregate: Aggregate,
    /// Divide each case's score by its hand-tuned score (hand-tuned), by its own optimum found
    /// first by tuning each case alone (optimum), or by what the best gains for its scenario
    /// alone over the stiffness range achieve on it (group-optimum).
    #[arg(long, default_value = "hand-tuned")]
    pub normalize: Normalization,
    /// Overshoot bound, % (negative: none).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub max_overshoot: f64,
    /// Which overshoot --max-overshoot bounds: the contact transient before the error window
    /// (contact, the paper's meaning) or the peak excess anywhere in the run (run).
    #[arg(long, value_enum, default_value = "contact")]
    pub overshoot_scope: crate::tune::OvershootScope,
    /// Bound on the share of samples with a controller or actuator limit active, %.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub max_saturation: f64,
    /// Robust over stiffness LO:HI, N/m (simulated at --ke-samples log-spaced values).
    #[arg(long)]
    pub ke_range: Option<StiffnessRange>,
    /// Stiffness samples simulated over --ke-range.
    #[arg(long, default_value_t = 3)]
    pub ke_samples: usize,
    /// Plant.
    #[arg(long, value_enum, default_value = "ideal")]
    pub plant: PlantKind,
    /// Particle-swarm size.
    #[arg(long, default_value_t = 12)]
    pub particles: usize,
    /// Particle-swarm generations after the first.
    #[arg(long, default_value_t = 10)]
    pub iterations: u64,
    /// Nelder-Mead iterations on (kp, ki, kd) after the swarm (0: none).
    #[arg(long, default_value_t = 20)]
    pub polish: u64,
    /// Random seed of the swarm.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Independent swarms (seeds SEED, SEED+1, …; the best goes on, and the group optima of
    /// --normalize are searched the same way): the robust search is seed-sensitive.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    pub starts: u64,
    /// Change one range of the search box, KEY=LO:HI with KEY one of kp, ki, kd, lambda, mu
    /// (repeatable; e.g. `--bounds kp=0.05:100 --bounds kd=0.001:10`). Default box:
    /// kp 0.05:20, ki 0.01:50, kd 0.005:3, lambda and mu 0.1:1.
    #[arg(long = "bounds", value_name = "KEY=LO:HI")]
    pub bounds: Vec<String>,
    /// Override a key of every scenario before tuning, as `run --set` does, e.g.
    /// `--set controller.derivative_input="measurement"` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Write the tuned gains as a scenario TOML (based on the first scenario).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// The comparison table of `r` as Markdown.
pub fn comparison_table(r: &TuneReport, objective: Objective) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| case | hand-tuned MSE | tuned MSE | MSE change | hand-tuned ITAE | tuned ITAE | hand-tuned overshoot, contact / run | tuned overshoot, contact / run | tuned limits active | tuned {objective} / normalizer | hand-tuned verdict | tuned verdict |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (c, norm) in r.cases.iter().zip(&r.normalizers) {
        let ok = |v: &Option<crate::tune::Violation>| {
            v.as_ref().map_or("ok".to_owned(), |v| v.to_string())
        };
        let _ = writeln!(
            s,
            "| {} | {:.4e} | {:.4e} | {:+.1} % | {:.4e} | {:.4e} | {:.3} / {:.3} % | {:.3} / {:.3} % | {:.2} % | {:.3} | {} | {} |",
            c.name,
            c.baseline.mse,
            c.tuned.mse,
            100.0 * (c.tuned.mse / c.baseline.mse - 1.0),
            c.baseline.itae,
            c.tuned.itae,
            c.baseline.contact_overshoot_pct,
            c.baseline.overshoot_pct,
            c.tuned.contact_overshoot_pct,
            c.tuned.overshoot_pct,
            100.0 * c.tuned.saturated_fraction,
            objective.of(&c.tuned) / norm,
            ok(&c.baseline_violation),
            ok(&c.tuned_violation),
        );
    }
    let _ = writeln!(
        s,
        "\nobjective {objective}: cost {:.4} (aggregate of tuned / normalizer), found by {}; {} simulations ({} of them cut short and {} more skipped by the cutoff of decided candidates, {} more reused), {} gain sets rejected as unstable before simulation, {:.1} s",
        r.cost,
        r.found_by,
        r.simulations,
        r.cut_short,
        r.skipped,
        r.reused,
        r.rejected_unstable,
        r.wall_time.as_secs_f64()
    );
    s
}

/// Runs the command, writing the settings, the best gains and the comparison table to `out`
/// (the progress bar goes to stderr).
pub fn tune_command(o: &TuneOptions, out: &mut dyn std::io::Write) -> Result<()> {
    if o.scenarios.is_empty() {
        return Err(anyhow!("tune: give at least one --scenario"));
    }
    let search_box = o
        .bounds
        .iter()
        .try_fold(SearchBox::default(), |b, spec| b.with_bound(spec))
        .map_err(|e| anyhow!("tune: --bounds: {e}"))?;
    let scenarios = o
        .scenarios
        .iter()
        .map(|s| {
            Scenario::load(s)
                .and_then(|sc| {
                    if o.set.is_empty() {
                        Ok(sc)
                    } else {
                        sc.with_overrides(&o.set)
                    }
                })
                .map_err(|e| anyhow!("{e}"))
        })
        .collect::<Result<Vec<_>>>()?;
    let stiffness = o
        .ke_range
        .map(|r| r.samples(o.ke_samples))
        .unwrap_or_default();
    let cases = SimulatedCases::new(&scenarios, o.plant, &stiffness)?;
    let bound = |v: f64| (v >= 0.0).then_some(v);
    let mut constraints = Constraints {
        max_overshoot_pct: bound(o.max_overshoot),
        overshoot_scope: o.overshoot_scope,
        max_saturated_fraction: bound(o.max_saturation).map(|p| p / 100.0),
        ..Constraints::default()
    };
    if let Some(r) = o.ke_range {
        constraints = constraints.with_stability_range(r);
    }
    let settings = Settings {
        objective: o.objective,
        aggregate: o.aggregate,
        normalization: o.normalize,
        constraints,
        search_box,
        particles: o.particles,
        iterations: o.iterations,
        polish_iterations: o.polish,
        seed: o.seed,
        starts: o.starts,
    };
    let n_cases = cases.cases.len();
    writeln!(
        out,
        "tuning kp, ki, kd, lambda, mu for {} case(s) on the {} plant: objective {}, {} over cases, \
         {} overshoot <= {}, limits active <= {}; {} swarm(s) of {} x {} generations (seed {}) + {} \
         Nelder-Mead iterations, {} threads",
        n_cases,
        o.plant.name(),
        o.objective,
        o.aggregate,
        o.overshoot_scope.name(),
        settings.constraints.max_overshoot_pct.map_or("any".into(), |v| format!("{v} %")),
        settings.constraints.max_saturated_fraction.map_or("any".into(), |v| format!("{} %", 100.0 * v)),
        o.starts,
        o.particles,
        o.iterations + 1,
        o.seed,
        o.polish,
        rayon::current_num_threads()
    )?;
    writeln!(out, "search box: {}", search_box.to_args())?;
    let bar = if o.quiet {
        None
    } else {
        let b = ProgressBar::new(0);
        if let Ok(style) = ProgressStyle::with_template(
            "{bar:40} {pos}/{len} simulations, {elapsed} elapsed, eta {eta}",
        ) {
            b.set_style(style);
        }
        Some(b)
    };
    let r = tune(&cases, &settings, bar)?;
    writeln!(out, "best: {}", r.best)?;
    let table = comparison_table(&r, o.objective);
    writeln!(out, "{}", table.strip_suffix('\n').unwrap_or(&table))?;
    if let Some(path) = &o.out {
        let first = scenarios
            .first()
            .ok_or_else(|| anyhow!("tune: no scenario"))?;
        let mut tuned = first.file.clone();
        tuned.controller.fopid = r.best;
        tuned.name = format!("{}-tuned", first.name());
        tuned.description = format!(
            "{} -- FOPID gains tuned by `foaic-sim tune` ({}, {} over {} case(s), {} plant)",
            first.file.description,
            o.objective,
            o.aggregate,
            n_cases,
            o.plant.name()
        );
        let mut text = String::new();
        let _ = writeln!(
            text,
            "# Written by `foaic-sim tune --scenario {} --objective {} --plant {}{}{}`.",
            o.scenarios.join(" "),
            o.objective,
            o.plant.name(),
            o.ke_range
                .map_or(String::new(), |r| format!(" --ke-range {r}")),
            o.bounds
                .iter()
                .map(|b| format!(" --bounds {b}"))
                .collect::<String>(),
        );
        let _ = writeln!(text, "# Search box (as --bounds): {}", search_box.to_args());
        for line in comparison_table(&r, o.objective).lines() {
            let _ = writeln!(text, "# {line}");
        }
        text.push_str(&toml::to_string(&tuned).context("serializing the tuned scenario")?);
        // Check that what is written loads back as a scenario.
        Scenario::from_toml(&text, &path.display().to_string())
            .map_err(|e| anyhow!("the tuned scenario does not validate: {e}"))?;
        std::fs::write(path, text)
            .with_context(|| format!("cannot write the tuned scenario `{}`", path.display()))?;
        writeln!(out, "tuned scenario written to {}", path.display())?;
    }
    Ok(())
}
