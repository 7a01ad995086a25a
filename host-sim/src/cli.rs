//! The `foaic-sim` command line (clap derive): `list`, `run` (in process or `--controller pil`), `pil`, `compare`, `operator`, `bode`,
//! `scenario show`, `stability`, `tune`, `report`. Errors name the file, the key and the problem
//! and exit non-zero.

use crate::compare::{self, CompareOptions};
use crate::experiment::{self, BuiltinScenario, StrategyKind};
use crate::metrics::Metrics;
use crate::operator::{self, BodeOptions, InputKind, OperatorOptions};
use crate::plant::PlantKind;
use crate::plot;
use crate::scenario::Scenario;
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

/// Where the commands of a run come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ControllerChoice {
    /// The core's strategy, stepped in this process.
    InProcess,
    /// The firmware over a serial link (processor-in-the-loop).
    Pil,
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
        /// Who computes the commands: the strategy in this process, or the firmware over a
        /// serial link (processor-in-the-loop, see `foaic-sim pil`).
        #[arg(long, value_enum, default_value = "in-process")]
        controller: ControllerChoice,
        /// For `--controller pil`: the link (`qemu`, `serial:DEVICE@BAUD`, `unix:PATH`,
        /// `tcp:HOST:PORT`).
        #[arg(long, default_value = "qemu")]
        link: crate::pil::transport::LinkSpec,
        /// For `--controller pil`: how long one exchange may take, ms.
        #[arg(long, default_value_t = 2000)]
        timeout_ms: u64,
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
        /// Who computes the commands. `pil`: the firmware over one link, run by run, for a
        /// subset (default: the CI set of `foaic-sim pil --matrix`; see --scenario,
        /// --strategy), each run checked bit-identical to the in-process run.
        #[arg(long, value_enum, default_value = "in-process")]
        controller: ControllerChoice,
        /// For `--controller pil`: only these scenarios (repeatable; built-in name or TOML).
        #[arg(long = "scenario")]
        scenarios: Vec<String>,
        /// For `--controller pil`: only these strategies (repeatable).
        #[arg(long = "strategy", value_enum)]
        strategies: Vec<StrategyKind>,
        /// For `--controller pil`: the link (`qemu`, `serial:DEVICE@BAUD`, `unix:PATH`,
        /// `tcp:HOST:PORT`).
        #[arg(long, default_value = "qemu")]
        link: crate::pil::transport::LinkSpec,
        /// For `--controller pil`: how long one exchange may take, ms.
        #[arg(long, default_value_t = 2000)]
        timeout_ms: u64,
    },
    /// Processor-in-the-loop: run a scenario with the firmware as the controller (QEMU by
    /// default, or a board on a serial port).
    Pil(crate::pil::command::PilArgs),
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
    Stability(crate::stability::command::StabilityOptions),
    /// Tune kp, ki, kd, lambda, mu by closed-loop simulation (particle swarm + Nelder-Mead).
    Tune(crate::tune::command::TuneOptions),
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
            for builtin in BuiltinScenario::ALL {
                let s = builtin.load()?;
                outln!("{:<22} {}", builtin.name(), s.file.description);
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
            controller,
            link,
            timeout_ms,
        } => {
            if let Some(p) = &plot_path {
                plot::check_extension(p)?;
            }
            let sc = Scenario::load(&scenario)?.with_overrides(&set)?;
            let trace = match controller {
                ControllerChoice::InProcess => experiment::run_strategy(strategy, &sc, plant)?,
                ControllerChoice::Pil => {
                    let (qemu, mut client) =
                        crate::pil::command::connect(&link, None, &[], timeout_ms)?;
                    let result = crate::pil::check::run_pil(&mut client, strategy, &sc, plant);
                    drop(qemu);
                    match result {
                        Ok(t) => t,
                        Err(e) => {
                            crate::pil::command::keep_partial(&e, out.as_deref())?;
                            return Err(e);
                        }
                    }
                }
            };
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
            controller,
            scenarios,
            strategies,
            link,
            timeout_ms,
        } => {
            let plants = match plant {
                Some(p) => vec![p],
                None => vec![PlantKind::Ideal, PlantKind::TwoLink],
            };
            match controller {
                ControllerChoice::InProcess => {
                    if !scenarios.is_empty() || !strategies.is_empty() {
                        anyhow::bail!("compare: --scenario and --strategy choose the subset of `--controller pil`; the in-process compare runs every scenario and strategy");
                    }
                    compare::compare(&CompareOptions {
                        plants,
                        out_dir,
                        overrides: set,
                    })
                }
                ControllerChoice::Pil => {
                    crate::pil::compare::compare_pil(&crate::pil::compare::PilCompareOptions {
                        plants,
                        out_dir,
                        overrides: set,
                        scenarios,
                        strategies,
                        link,
                        timeout_ms,
                    })
                }
            }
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
        Command::Pil(o) => crate::pil::command::pil_command(&o),
        Command::Stability(o) => crate::stability::command::stability(&o),
        Command::Tune(o) => crate::tune::command::tune_command(&o),
        Command::Scenario {
            action: ScenarioAction::Show { name },
        } => {
            let s = Scenario::load(&name)?;
            // The text as it is, ending in one newline (outln! adds it).
            outln!("{}", s.text.strip_suffix('\n').unwrap_or(&s.text));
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
