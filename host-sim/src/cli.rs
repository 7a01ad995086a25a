//! The `foaic-sim` command line (clap derive): `list`, `run`, `compare`, `operator`, `bode`,
//! `scenario show`, `stability`, `tune`, `report`. Errors name the file, the key and the problem
//! and exit non-zero.

use crate::compare::{self, CompareOptions};
use crate::controllers::{self, StrategyKind};
use crate::metrics::Metrics;
use crate::operator::{self, BodeOptions, InputKind, OperatorOptions};
use crate::plant::PlantKind;
use crate::plot;
use crate::scenario::{Scenario, BUILTIN};
use anyhow::Result;
use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// Host simulator of the foaic force controller: the paper's scenarios on an ideal position
/// loop or a two-link arm, metrics, plots, and the fractional operators.
#[derive(Debug, Parser)]
#[command(name = "foaic-sim", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the built-in scenarios.
    List,
    /// Run one scenario with one strategy; print the metrics.
    Run {
        /// Built-in scenario name or path to a scenario TOML file.
        #[arg(long)]
        scenario: String,
        /// Strategy.
        #[arg(long, value_enum)]
        strategy: StrategyKind,
        /// Plant.
        #[arg(long, value_enum, default_value = "two-link")]
        plant: PlantKind,
        /// Write the trace as CSV (one row per control step).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Plot force and position against time (.png or .svg).
        #[arg(long)]
        plot: Option<PathBuf>,
        /// Override a scenario key, e.g. `--set controller.omega_h=100` (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Every built-in scenario × strategy in parallel: summary.csv, summary.md, figures.
    Compare {
        /// Only this plant (default: both).
        #[arg(long, value_enum)]
        plant: Option<PlantKind>,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out_dir: PathBuf,
        /// Override a key in every scenario, e.g. `--set controller.omega_h=100` (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Generate REPRODUCTION.md (the paper's Section 5 against our runs) and its figures.
    Report {
        /// Directory of REPRODUCTION.md; figures go to docs/reproduction/ under it
        /// (default: the repository root).
        #[arg(long)]
        out_dir: Option<PathBuf>,
    },
    /// Apply the core's f32 Oustaloup operator s^A to a test input; CSV t,u,y.
    Operator {
        /// Order A in [-1, 1] (negative integrates).
        #[arg(long, allow_hyphen_values = true)]
        order: f32,
        /// Test input.
        #[arg(long, value_enum)]
        input: InputKind,
        /// Sample period, s.
        #[arg(long, default_value_t = 2e-4)]
        dt: f32,
        /// Duration, s.
        #[arg(long, default_value_t = 5.0)]
        duration: f64,
        /// Lower band edge, rad/s.
        #[arg(long, default_value_t = 1e-3)]
        wb: f32,
        /// Upper band edge, rad/s.
        #[arg(long, default_value_t = 1e3)]
        wh: f32,
        /// Number of Oustaloup sections N (1..=12).
        #[arg(long, default_value_t = 5)]
        n: usize,
        /// CSV output (default: stdout).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Magnitude and phase of the realized discrete operator against the ideal s^A.
    Bode {
        /// Order A in [-1, 1].
        #[arg(long, allow_hyphen_values = true)]
        order: f32,
        /// Sample period, s.
        #[arg(long, default_value_t = 2e-4)]
        dt: f32,
        /// Lower band edge, rad/s.
        #[arg(long, default_value_t = 1e-3)]
        wb: f32,
        /// Upper band edge, rad/s.
        #[arg(long, default_value_t = 1e3)]
        wh: f32,
        /// Number of Oustaloup sections N (1..=12).
        #[arg(long, default_value_t = 5)]
        n: usize,
        /// CSV output (default: stdout).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Bode plot (.png or .svg).
        #[arg(long)]
        plot: Option<PathBuf>,
    },
    /// Eq. 43 and Matignon's criterion for a scenario's gains over a stiffness range; map.
    Stability {
        /// Built-in scenario name or path to a scenario TOML file.
        #[arg(long)]
        scenario: String,
        /// Stiffness range LO:HI in N/m (default: the scenario's own stiffness and its steps).
        #[arg(long)]
        ke_range: Option<crate::stability::StiffnessRange>,
        /// Stiffness samples (log-spaced) over the range.
        #[arg(long, default_value_t = 9)]
        samples: usize,
        /// Draw the stability region over two parameters, e.g. kp:kd or lambda:mu.
        #[arg(long)]
        map: Option<String>,
        /// Grid points per gain axis of the map (orders use steps of 0.1).
        #[arg(long, default_value_t = 60)]
        grid: usize,
        /// Map file (.png or .svg; default stability-X-Y.png).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Tune kp, ki, kd, lambda, mu by closed-loop simulation (particle swarm + Nelder-Mead).
    Tune {
        /// Built-in scenario names or TOML paths; several tune one robust gain set.
        #[arg(long, num_args = 1.., required = true)]
        scenario: Vec<String>,
        /// Score of one run: mse (eq. 45 over the error window) or itae.
        #[arg(long, default_value = "mse")]
        objective: crate::tune::Objective,
        /// How cases combine (each normalized by its hand-tuned score): worst or mean.
        #[arg(long, default_value = "worst")]
        aggregate: crate::tune::Aggregate,
        /// Divide each case's score by its hand-tuned score (hand-tuned), by its own optimum found
        /// first by tuning each case alone (optimum), or by what the best gains for its scenario
        /// alone over the stiffness range achieve on it (group-optimum).
        #[arg(long, default_value = "hand-tuned")]
        normalize: crate::tune::Normalization,
        /// Overshoot bound, % (negative: none).
        #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
        max_overshoot: f64,
        /// Which overshoot --max-overshoot bounds: the contact transient before the error window
        /// (contact, the paper's meaning) or the peak excess anywhere in the run (run).
        #[arg(long, value_enum, default_value = "contact")]
        overshoot_scope: crate::tune::OvershootScope,
        /// Bound on the share of samples with a controller or actuator limit active, %.
        #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
        max_saturation: f64,
        /// Robust over stiffness LO:HI, N/m (simulated at --ke-samples log-spaced values).
        #[arg(long)]
        ke_range: Option<crate::stability::StiffnessRange>,
        /// Stiffness samples simulated over --ke-range.
        #[arg(long, default_value_t = 3)]
        ke_samples: usize,
        /// Plant.
        #[arg(long, value_enum, default_value = "ideal")]
        plant: PlantKind,
        /// Particle-swarm size.
        #[arg(long, default_value_t = 12)]
        particles: usize,
        /// Particle-swarm generations after the first.
        #[arg(long, default_value_t = 10)]
        iterations: u64,
        /// Nelder-Mead iterations on (kp, ki, kd) after the swarm (0: none).
        #[arg(long, default_value_t = 20)]
        polish: u64,
        /// Random seed of the swarm.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Change one range of the search box, KEY=LO:HI with KEY one of kp, ki, kd, lambda, mu
        /// (repeatable; e.g. `--bounds kp=0.05:100 --bounds kd=0.001:10`). Default box:
        /// kp 0.05:20, ki 0.01:50, kd 0.005:3, lambda and mu 0.1:1.
        #[arg(long = "bounds", value_name = "KEY=LO:HI")]
        bounds: Vec<String>,
        /// Write the tuned gains as a scenario TOML (based on the first scenario).
        #[arg(long)]
        out: Option<PathBuf>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
    },
    /// Scenario files.
    Scenario {
        /// What to do with them.
        #[command(subcommand)]
        action: ScenarioAction,
    },
}

/// `scenario` subcommands.
#[derive(Debug, Subcommand)]
pub enum ScenarioAction {
    /// Print a built-in scenario's TOML (or a file's, after validating it).
    Show {
        /// Built-in name or path.
        name: String,
    },
}

/// Prints the metrics of a run as aligned `name value unit` lines.
pub fn print_metrics(m: &Metrics) {
    let rows = [
        ("overshoot", m.overshoot_pct, "%"),
        ("contact overshoot", m.contact_overshoot_pct, "%"),
        ("settling time (2 %)", m.settling_time_s, "s"),
        ("steady-state error", m.steady_state_error, "N"),
        ("MAE (eq. 45)", m.mae, "N"),
        ("RMSE (eq. 45)", m.rmse, "N"),
        ("MSE (eq. 45)", m.mse, "N^2"),
        ("peak force", m.peak_force, "N"),
        ("time to first contact", m.time_to_first_contact_s, "s"),
    ];
    for (name, v, unit) in rows {
        outln!("  {name:<24} {v:>12.5} {unit}");
    }
}

/// Runs the parsed command line.
pub fn execute(cli: Cli) -> Result<()> {
    match cli.command {
        Command::List => {
            outln!("{:<22} description", "scenario");
            for (name, _) in BUILTIN {
                let s = Scenario::load(name)?;
                outln!("{name:<22} {}", s.file.description);
            }
            Ok(())
        }
        Command::Run {
            scenario,
            strategy,
            plant,
            out,
            plot: plot_path,
            set,
        } => {
            if let Some(p) = &plot_path {
                plot::check_extension(p)?;
            }
            let sc = Scenario::load(&scenario)?.with_overrides(&set)?;
            let trace = controllers::run(strategy, &sc, plant)?;
            outln!(
                "scenario {} ({}), strategy {}, plant {}: {} steps of {} s",
                sc.name(),
                sc.origin,
                strategy.name(),
                plant.name(),
                trace.rows.len().saturating_sub(1),
                sc.file.sample_period
            );
            print_metrics(&trace.metrics());
            if let Some(p) = out {
                trace.write_csv(&p)?;
                outln!("trace written to {}", p.display());
            }
            if let Some(p) = plot_path {
                plot::run_figure(&trace.decimated(plot::MAX_POINTS), &p)?;
                outln!("figure written to {}", p.display());
            }
            Ok(())
        }
        Command::Compare {
            plant,
            out_dir,
            set,
        } => {
            let plants = match plant {
                Some(p) => vec![p],
                None => vec![PlantKind::Ideal, PlantKind::TwoLink],
            };
            compare::compare(&CompareOptions {
                plants,
                out_dir,
                overrides: set,
            })
        }
        Command::Report { out_dir } => crate::report::report(&crate::report::ReportOptions {
            out_dir: out_dir.unwrap_or_else(crate::report::default_out_dir),
        }),
        Command::Operator {
            order,
            input,
            dt,
            duration,
            wb,
            wh,
            n,
            out,
        } => operator::operator(&OperatorOptions {
            order,
            input,
            dt,
            duration,
            wb,
            wh,
            n,
            out,
        }),
        Command::Bode {
            order,
            dt,
            wb,
            wh,
            n,
            out,
            plot: plot_path,
        } => {
            if let Some(p) = &plot_path {
                plot::check_extension(p)?;
            }
            operator::bode(&BodeOptions {
                order,
                dt,
                wb,
                wh,
                n,
                out,
                plot: plot_path,
            })
        }
        Command::Stability {
            scenario,
            ke_range,
            samples,
            map,
            grid,
            out,
        } => crate::stability::command::stability(&crate::stability::command::StabilityOptions {
            scenario,
            ke_range,
            samples,
            map,
            grid,
            out,
        }),
        Command::Tune {
            scenario,
            objective,
            aggregate,
            normalize,
            max_overshoot,
            overshoot_scope,
            max_saturation,
            ke_range,
            ke_samples,
            plant,
            particles,
            iterations,
            polish,
            seed,
            bounds,
            out,
            quiet,
        } => crate::tune::command::tune_command(&crate::tune::command::TuneOptions {
            scenarios: scenario,
            objective,
            aggregate,
            normalize,
            max_overshoot,
            overshoot_scope,
            max_saturation,
            ke_range,
            ke_samples,
            plant,
            particles,
            iterations,
            polish,
            seed,
            bounds,
            out,
            quiet,
        }),
        Command::Scenario {
            action: ScenarioAction::Show { name },
        } => {
            let s = Scenario::load(&name)?;
            print!("{}", s.text);
            if !s.text.ends_with('\n') {
                outln!();
            }
            Ok(())
        }
    }
}

/// Entry point of the binary: parses, runs, prints `error: …` and exits 1 on failure.
pub fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    match execute(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// Writes one line to stdout (the body of `outln!`). A closed pipe ends the process with status
/// 141 (128 + SIGPIPE) and no message, like a Unix tool killed by SIGPIPE; any other error is
/// reported on stderr and ends it with status 1. Never panics, unlike `println!`.
pub fn write_stdout(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_fmt(args).and_then(|()| out.write_all(b"\n")) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(141);
        }
        eprintln!("foaic-sim: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}
