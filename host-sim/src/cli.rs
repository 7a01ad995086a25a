//! The `foaic-sim` command line (clap derive): `list`, `run` (in process or `--controller pil`), `pil`, `compare`, `operator`, `bode`,
//! `scenario show`, `stability`, `tune`, `report`, `robustness`. Errors name the file, the key and the problem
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
use std::io::Write;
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
    /// Measure the fault and safety scenarios and rewrite the generated tables of
    /// ROBUSTNESS.md (between its `<!-- generated: NAME -->` markers).
    Robustness {
        /// The document to update (default: ROBUSTNESS.md at the repository root).
        #[arg(long)]
        file: Option<PathBuf>,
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

/// Writes the metrics of a run as aligned `name value unit` lines.
///
/// # Errors
/// `out` fails.
pub fn write_metrics(out: &mut dyn Write, m: &Metrics) -> std::io::Result<()> {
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
        writeln!(out, "  {name:<24} {v:>12.5} {unit}")?;
    }
    Ok(())
}

/// Runs the parsed command line, writing what it reports to `out` (the commands' library
/// functions write there too; only this layer chooses stdout).
pub fn execute(cli: Cli, out: &mut (dyn Write + Send)) -> Result<()> {
    match cli.command {
        Command::List => {
            writeln!(out, "{:<22} description", "scenario")?;
            for builtin in BuiltinScenario::ALL {
                let s = builtin.load()?;
                writeln!(out, "{:<22} {}", builtin.name(), s.file.description)?;
            }
            Ok(())
        }
        Command::Run {
            scenario,
            strategy,
            plant,
            out: csv,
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
                            crate::pil::command::keep_partial(&e, csv.as_deref())?;
                            return Err(e);
                        }
                    }
                }
            };
            writeln!(
                out,
                "scenario {} ({}), strategy {}, plant {}: {} steps of {} s",
                sc.name(),
                sc.origin,
                strategy.name(),
                plant.name(),
                trace.rows.len().saturating_sub(1),
                sc.file.sample_period
            )?;
            write_metrics(out, &trace.metrics())?;
            if let Some(p) = csv {
                trace.write_csv(&p)?;
                writeln!(out, "trace written to {}", p.display())?;
            }
            if let Some(p) = plot_path {
                plot::run_figure(&trace.decimated(plot::MAX_POINTS), &p)?;
                writeln!(out, "figure written to {}", p.display())?;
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
                    compare::compare(
                        &CompareOptions {
                            plants,
                            out_dir,
                            overrides: set,
                        },
                        out,
                    )
                }
                ControllerChoice::Pil => crate::pil::compare::compare_pil(
                    &crate::pil::compare::PilCompareOptions {
                        plants,
                        out_dir,
                        overrides: set,
                        scenarios,
                        strategies,
                        link,
                        timeout_ms,
                    },
                    out,
                ),
            }
        }
        Command::Report { out_dir } => {
            let opts = crate::report::ReportOptions {
                out_dir: out_dir.unwrap_or_else(crate::report::default_out_dir),
            };
            let r = crate::report::generate(&opts)?;
            writeln!(
                out,
                "{} runs, {} figures in {:.1} s; wrote {} and {}",
                r.runs,
                r.figures.len(),
                r.wall_s,
                r.path.display(),
                opts.out_dir.join(crate::report::FIGURE_DIR).display()
            )?;
            Ok(())
        }
        Command::Robustness { file } => {
            let path = file.unwrap_or_else(crate::robustness::default_path);
            let g = crate::robustness::generate(&path)?;
            writeln!(
                out,
                "{} runs in {:.1} s; wrote {} tables to {}",
                g.runs,
                g.wall_s,
                g.blocks.len(),
                path.display()
            )?;
            Ok(())
        }
        Command::Operator {
            order,
            input,
            dt,
            duration,
            wb,
            wh,
            n,
            out: csv,
        } => {
            operator::operator(
                &OperatorOptions {
                    order,
                    input,
                    dt,
                    duration,
                    wb,
                    wh,
                    n,
                    out: csv.clone(),
                },
                out,
            )?;
            // Stdout may be the CSV: where it went is said on stderr.
            if let Some(p) = csv {
                eprintln!("wrote {}", p.display());
            }
            Ok(())
        }
        Command::Bode {
            order,
            dt,
            wb,
            wh,
            n,
            out: csv,
            plot: plot_path,
        } => {
            if let Some(p) = &plot_path {
                plot::check_extension(p)?;
            }
            operator::bode(
                &BodeOptions {
                    order,
                    dt,
                    wb,
                    wh,
                    n,
                    out: csv,
                    plot: plot_path.clone(),
                },
                out,
            )?;
            // Stdout may be the CSV: where the figure went is said on stderr.
            if let Some(p) = plot_path {
                eprintln!("figure written to {}", p.display());
            }
            Ok(())
        }
        Command::Pil(o) => crate::pil::command::pil_command(&o, out),
        Command::Stability(o) => crate::stability::command::stability(&o, out),
        Command::Tune(o) => crate::tune::command::tune_command(&o, out),
        Command::Scenario {
            action: ScenarioAction::Show { name },
        } => {
            let s = Scenario::load(&name)?;
            // The text as it is, ending in one newline.
            writeln!(out, "{}", s.text.strip_suffix('\n').unwrap_or(&s.text))?;
            Ok(())
        }
    }
}

/// Entry point of the binary: parses, runs with [`Stdout`] as the output, prints `error: …`
/// and exits 1 on failure; exits 141 (128 + SIGPIPE) without a message when stdout was closed
/// (`foaic-sim list | head -0`), as a Unix tool killed by SIGPIPE does.
pub fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let mut out = Stdout;
    match execute(cli, &mut out).and_then(|()| out.flush().map_err(anyhow::Error::from)) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) if stdout_closed(&e) => std::process::ExitCode::from(141),
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// The payload of the `BrokenPipe` error [`Stdout`] returns when its reader is gone, so
/// [`main`] can tell a closed stdout from any other broken pipe (a `--out` FIFO, the PIL link).
#[derive(Debug)]
pub struct StdoutClosed;

impl std::fmt::Display for StdoutClosed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("stdout was closed")
    }
}

impl std::error::Error for StdoutClosed {}

/// The process's stdout as the commands' output: writes through `std::io::stdout()` (line
/// buffered) and turns `BrokenPipe` into an error carrying [`StdoutClosed`]. Never panics,
/// unlike `println!`, and never ends the process: the error returns to [`main`].
#[derive(Debug, Clone, Copy, Default)]
pub struct Stdout;

fn mark_closed(e: std::io::Error) -> std::io::Error {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::io::Error::new(std::io::ErrorKind::BrokenPipe, StdoutClosed)
    } else {
        e
    }
}

impl Write for Stdout {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        std::io::stdout().write(buf).map_err(mark_closed)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        std::io::stdout().flush().map_err(mark_closed)
    }
}

/// Whether `e` (or an error in its chain) is [`Stdout`]'s closed-pipe error.
pub fn stdout_closed(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .and_then(std::io::Error::get_ref)
            .is_some_and(|inner| inner.is::<StdoutClosed>())
    })
}
