//! `foaic-sim pil`: runs scenarios with the firmware as the controller. By default it builds
//! the firmware image, starts QEMU with it and connects to its UART; `--link` names another
//! link (a board on a serial port, a QEMU started by hand). `--check` compares every command
//! with the in-process run; `--matrix` runs the CI set (FOAIC on every built-in scenario on
//! both plants, the other strategies on plane-constant and sine-constant) in one session.

use super::check::{check_identical, prepare, run_configured};
use super::client::PilClient;
use super::qemu::{build_firmware, Qemu};
use super::transport::{self, LinkSpec, Transport};
use crate::experiment::{
    run_strategy, BuiltinScenario, Controller, ControllerError, RunError, StrategyKind,
};
use crate::plant::PlantKind;
use crate::scenario::Scenario;
use anyhow::{bail, Context, Result};
use foaic::{Command, Sample};
use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Options of `foaic-sim pil`.
#[derive(Debug, clap::Args)]
pub struct PilArgs {
    /// Built-in scenario name or path to a scenario TOML file (not with --matrix).
    #[arg(long, required_unless_present = "matrix")]
    pub scenario: Option<String>,
    /// Strategy.
    #[arg(long, value_enum, default_value = "foaic")]
    pub strategy: StrategyKind,
    /// Plant.
    #[arg(long, value_enum, default_value = "two-link")]
    pub plant: PlantKind,
    /// The link: `qemu` (start QEMU with the firmware), `serial:DEVICE@BAUD`, `unix:PATH`,
    /// `tcp:HOST:PORT`.
    #[arg(long, default_value = "qemu")]
    pub link: LinkSpec,
    /// Firmware image for `--link qemu` (default: build tests/firmware's foaic-pil).
    #[arg(long)]
    pub firmware: Option<PathBuf>,
    /// How long one exchange may take before the run ends with an error, ms.
    #[arg(long, default_value_t = 2000)]
    pub timeout_ms: u64,
    /// Compare every command with the in-process run (bit for bit); fail on a difference.
    #[arg(long)]
    pub check: bool,
    /// Run and check the CI set of scenarios, strategies and plants.
    #[arg(long, conflicts_with = "scenario")]
    pub matrix: bool,
    /// With --matrix: sessions in parallel, each its own QEMU (a session keeps about one core
    /// busy: the exchange is lock-step between the host, QEMU's I/O thread and its vCPU).
    #[arg(long, default_value_t = 1, requires = "matrix")]
    pub jobs: usize,
    /// Write the trace (partial if the run failed) as CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// After the run (or with --matrix, after the set), send this many bad frames, each
    /// followed by a valid sample that must be answered.
    #[arg(long, default_value_t = 0)]
    pub bad_frames: usize,
    /// Override a scenario key, e.g. `--set duration=0.5` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Test hook of the timeout path: freeze QEMU (SIGSTOP) after this many samples.
    #[arg(long, requires = "scenario")]
    pub freeze_after: Option<usize>,
    /// Extra QEMU arguments for `--link qemu` (e.g. an instruction-counting plugin), one per
    /// use.
    #[arg(long = "qemu-arg", allow_hyphen_values = true)]
    pub qemu_args: Vec<String>,
}

/// The CI set: FOAIC on every built-in scenario on both plants, the other strategies on
/// plane-constant and sine-constant on both plants.
pub fn matrix() -> Vec<(StrategyKind, &'static str, PlantKind)> {
    let plants = [PlantKind::Ideal, PlantKind::TwoLink];
    let mut set = Vec::new();
    for b in BuiltinScenario::ALL {
        for p in plants {
            set.push((StrategyKind::Foaic, b.name(), p));
        }
    }
    for kind in [StrategyKind::Cic, StrategyKind::Aic, StrategyKind::Vic] {
        for name in ["plane-constant", "sine-constant"] {
            for p in plants {
                set.push((kind, name, p));
            }
        }
    }
    set
}

/// Opens the link `spec` (for `qemu`: builds the firmware unless `firmware` names an image,
/// and starts QEMU with `qemu_args` added) and a session on it with the exchange timeout
/// `timeout_ms`. The QEMU, if any, stops when the returned value is dropped.
pub fn connect(
    spec: &LinkSpec,
    firmware: Option<&std::path::Path>,
    qemu_args: &[String],
    timeout_ms: u64,
) -> Result<(Option<Qemu>, PilClient)> {
    let (qemu, link): (Option<Qemu>, Box<dyn Transport>) = match spec {
        LinkSpec::Qemu => {
            let elf = match firmware {
                Some(p) => p.to_path_buf(),
                None => build_firmware()?,
            };
            let (q, s) = Qemu::start(&elf, qemu_args)?;
            (Some(q), Box::new(s))
        }
        other => (None, transport::open(other)?),
    };
    Ok((
        qemu,
        PilClient::new(link, Duration::from_millis(timeout_ms)),
    ))
}

/// Runs `foaic-sim pil`, writing its report lines to `out` (parallel sessions share it through a
/// lock, one line at a time).
pub fn pil_command(args: &PilArgs, out: &mut (dyn Write + Send)) -> Result<()> {
    // Built once, before any session starts (parallel sessions share the image).
    let firmware = match (&args.link, &args.firmware) {
        (LinkSpec::Qemu, None) => Some(build_firmware()?),
        (_, f) => f.clone(),
    };
    let (qemu, mut client) = connect(
        &args.link,
        firmware.as_deref(),
        &args.qemu_args,
        args.timeout_ms,
    )?;
    if args.matrix {
        let set = matrix();
        let started = Instant::now();
        let jobs = args.jobs.clamp(1, set.len());
        if jobs > 1 && args.link != LinkSpec::Qemu {
            bail!("--jobs {jobs}: parallel sessions need one QEMU each (--link qemu); a board is one link");
        }
        // A shared queue of the runs: each session (its own QEMU and link) takes the next one.
        // A failure stops every session at its next run.
        let next = AtomicUsize::new(0);
        let failed = AtomicBool::new(false);
        let shared = Mutex::new(&mut *out);
        let run_one = |client: &mut PilClient,
                       (kind, name, plant): &(StrategyKind, &str, PlantKind)|
         -> Result<()> {
            let sc = Scenario::load(name)?.with_overrides(&args.set)?;
            let t0 = Instant::now();
            let trace = check_identical(client, *kind, &sc, *plant)?;
            let mut o = shared
                .lock()
                .map_err(|_| anyhow::anyhow!("a PIL session panicked while writing"))?;
            writeln!(
                o,
                "PASS pil {} {name} {}: {} commands bit-identical to the host-only run ({:.2} s)",
                kind.name(),
                plant.name(),
                trace.rows.len(),
                t0.elapsed().as_secs_f64()
            )?;
            Ok(())
        };
        let run_queue = |client: &mut PilClient| -> Result<()> {
            while !failed.load(Ordering::Relaxed) {
                let Some(job) = set.get(next.fetch_add(1, Ordering::Relaxed)) else {
                    break;
                };
                if let Err(e) = run_one(client, job) {
                    failed.store(true, Ordering::Relaxed);
                    return Err(e);
                }
            }
            Ok(())
        };
        std::thread::scope(|scope| -> Result<()> {
            let others: Vec<_> = (1..jobs)
                .map(|_| {
                    scope.spawn(|| -> Result<()> {
                        let (q, mut c) = connect(
                            &args.link,
                            firmware.as_deref(),
                            &args.qemu_args,
                            args.timeout_ms,
                        )?;
                        run_queue(&mut c)?;
                        if let Some(q) = q {
                            q.stop();
                        }
                        Ok(())
                    })
                })
                .collect();
            let mine = run_queue(&mut client);
            for h in others {
                h.join()
                    .map_err(|_| anyhow::anyhow!("a PIL session panicked"))??;
            }
            mine
        })?;
        writeln!(
            out,
            "pil: {} runs bit-identical in {:.1} s ({jobs} session{} in parallel)",
            set.len(),
            started.elapsed().as_secs_f64(),
            if jobs == 1 { "" } else { "s" }
        )?;
        report_bad_frames(&mut client, args.bad_frames, out)?;
        if let Some(q) = qemu {
            q.stop();
        }
        return Ok(());
    }
    let Some(name) = &args.scenario else {
        bail!("--scenario is required without --matrix");
    };
    let sc = Scenario::load(name)?.with_overrides(&args.set)?;
    let t0 = Instant::now();
    let result = match args.freeze_after {
        Some(n) => {
            let pid = qemu
                .as_ref()
                .map(|q| q.pid())
                .context("--freeze-after needs --link qemu")?;
            prepare(&mut client, args.strategy, &sc)?;
            let mut frozen = FreezeAfter {
                client: &mut client,
                pid,
                after: n,
                served: 0,
            };
            run_configured(&mut frozen, args.strategy, &sc, args.plant)
        }
        None => super::check::run_pil(&mut client, args.strategy, &sc, args.plant),
    };
    let trace = match result {
        Ok(t) => t,
        Err(e) => {
            keep_partial(&e, args.out.as_deref())?;
            return Err(e);
        }
    };
    let wall = t0.elapsed().as_secs_f64();
    writeln!(
        out,
        "scenario {} ({}), strategy {}, plant {}: {} steps through the link in {wall:.2} s",
        sc.name(),
        sc.origin,
        args.strategy.name(),
        args.plant.name(),
        trace.rows.len().saturating_sub(1)
    )?;
    if let Some(max) = client.cycles.iter().max() {
        let mut sorted = client.cycles.clone();
        sorted.sort_unstable();
        let median = sorted.get(sorted.len() / 2).copied().unwrap_or(0);
        writeln!(
            out,
            "firmware step cycles (SysTick): median {median}, max {max}"
        )?;
    }
    if args.check {
        let host = run_strategy(args.strategy, &sc, args.plant)?;
        match super::check::first_difference(&trace, &host) {
            None => writeln!(out, "PASS every command bit-identical to the host-only run")?,
            Some(d) => bail!("the PIL run differs from the host-only run: {d}"),
        }
    }
    if let Some(p) = &args.out {
        trace.write_csv(p)?;
        writeln!(out, "trace written to {}", p.display())?;
    }
    report_bad_frames(&mut client, args.bad_frames, out)?;
    if let Some(q) = qemu {
        q.stop();
    }
    Ok(())
}

/// Writes the partial trace of a failed run to `out`, if the error holds one and a path is
/// given.
///
/// # Errors
/// The CSV cannot be written.
pub fn keep_partial(e: &anyhow::Error, out: Option<&std::path::Path>) -> Result<()> {
    let partial = e
        .downcast_ref::<RunError>()
        .and_then(RunError::partial_trace);
    if let (Some(partial), Some(p)) = (partial, out) {
        partial.write_csv(p)?;
        eprintln!(
            "partial trace ({} steps) written to {}",
            partial.rows.len(),
            p.display()
        );
    }
    Ok(())
}

/// The firmware as the controller, with QEMU frozen (SIGSTOP) after `after` samples: the
/// timeout path's test hook.
struct FreezeAfter<'a> {
    client: &'a mut PilClient,
    pid: u32,
    after: usize,
    served: usize,
}

impl FreezeAfter<'_> {
    fn count(&mut self) {
        if self.served == self.after {
            let _ = std::process::Command::new("kill")
                .args(["-STOP", &self.pid.to_string()])
                .status();
        }
        self.served += 1;
    }
}

impl Controller for FreezeAfter<'_> {
    fn initial_command(&mut self, f_r: f32) -> Result<Command, ControllerError> {
        Controller::initial_command(self.client, f_r)
    }

    fn step(&mut self, sample: Sample) -> Result<Command, ControllerError> {
        self.count();
        Controller::step(self.client, sample)
    }

    fn missed(&mut self) -> Result<Command, ControllerError> {
        self.count();
        Controller::missed(self.client)
    }
}

fn report_bad_frames(client: &mut PilClient, n: usize, out: &mut dyn Write) -> Result<()> {
    if n == 0 {
        return Ok(());
    }
    let report =
        super::bad_frames::bad_frames(client, n).map_err(|e| anyhow::anyhow!("bad frames: {e}"))?;
    let codes: Vec<String> = report
        .errors
        .iter()
        .map(|(c, k)| format!("{c:?} {k}"))
        .collect();
    writeln!(
        out,
        "PASS bad frames: {} pieces of garbage answered with error frames ({}), the valid sample after each served",
        report.sent,
        codes.join(", ")
    )?;
    Ok(())
}
