//! The `operator` and `bode` commands: the core's f32 Oustaloup operator s^α (eq. 32–33) applied
//! to a test input, and the frequency response of the realized discrete filter against the ideal
//! s^α. The section count N is a run-time argument (1..=12) dispatched to the const generic of
//! `foaic::Oustaloup<N>`.

use crate::plot::{self, Panel, Series, STRATEGY_COLORS};
use anyhow::{anyhow, bail, Context, Result};
use foaic::{ConfigError, Oustaloup, OustaloupConfig, OustaloupForm, OustaloupState};
use plotters::style::BLACK;
use std::f64::consts::PI;
use std::io::Write;
use std::path::PathBuf;

/// Test inputs of `operator`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum InputKind {
    /// u(t) = 1 for t ≥ 0.
    Step,
    /// u(t) = t (unit slope, 1/s).
    Ramp,
    /// u(t) = sin(2π·1 Hz·t).
    Sine,
}

impl InputKind {
    /// u(t).
    pub fn at(self, t: f64) -> f64 {
        match self {
            Self::Step => 1.0,
            Self::Ramp => t,
            Self::Sine => (2.0 * PI * t).sin(),
        }
    }
}

/// Options of `operator`.
#[derive(Debug, Clone)]
pub struct OperatorOptions {
    /// Order α.
    pub order: f32,
    /// Input.
    pub input: InputKind,
    /// Sample period, s.
    pub dt: f32,
    /// Duration, s.
    pub duration: f64,
    /// ω_b, rad/s.
    pub wb: f32,
    /// ω_h, rad/s.
    pub wh: f32,
    /// Sections N.
    pub n: usize,
    /// CSV path (stdout if `None`).
    pub out: Option<PathBuf>,
}

/// Options of `bode`.
#[derive(Debug, Clone)]
pub struct BodeOptions {
    /// Order α.
    pub order: f32,
    /// Sample period, s.
    pub dt: f32,
    /// ω_b, rad/s.
    pub wb: f32,
    /// ω_h, rad/s.
    pub wh: f32,
    /// Sections N.
    pub n: usize,
    /// CSV path (stdout if `None`).
    pub out: Option<PathBuf>,
    /// Figure path.
    pub plot: Option<PathBuf>,
}

/// One point of a Bode sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodePoint {
    /// Angular frequency, rad/s.
    pub omega: f64,
    /// Realized magnitude, dB.
    pub mag_db: f64,
    /// Realized phase, degrees.
    pub phase_deg: f64,
    /// Ideal s^α magnitude 20 α log10 ω, dB.
    pub ideal_mag_db: f64,
    /// Ideal phase 90 α, degrees.
    pub ideal_phase_deg: f64,
}

/// Calls `$f::<N>($args)` for the run-time section count `$n` in 1..=12.
macro_rules! dispatch_n {
    ($n:expr, $f:ident ( $($arg:expr),* )) => {
        match $n {
            1 => $f::<1>($($arg),*),
            2 => $f::<2>($($arg),*),
            3 => $f::<3>($($arg),*),
            4 => $f::<4>($($arg),*),
            5 => $f::<5>($($arg),*),
            6 => $f::<6>($($arg),*),
            7 => $f::<7>($($arg),*),
            8 => $f::<8>($($arg),*),
            9 => $f::<9>($($arg),*),
            10 => $f::<10>($($arg),*),
            11 => $f::<11>($($arg),*),
            12 => $f::<12>($($arg),*),
            other => bail!("--n: the number of Oustaloup sections must lie in 1..=12, got {other}"),
        }
    };
}

fn config(order: f32, dt: f32, wb: f32, wh: f32) -> OustaloupConfig {
    OustaloupConfig {
        order,
        omega_b: wb,
        omega_h: wh,
        sample_period: dt,
        form: OustaloupForm::Xue,
    }
}

fn design<const S: usize>(cfg: &OustaloupConfig) -> Result<Oustaloup<S>> {
    Oustaloup::<S>::new(cfg).map_err(|e| {
        let flag = match e.field() {
            "order" => "--order",
            "omega_b" | "omega_b..omega_h" => "--wb/--wh",
            "omega_h" => "--wh",
            "sample_period" => "--dt",
            other => other,
        };
        // The core's error names the field; the range and the value are the command line's.
        let range = match e {
            ConfigError::OutOfRange("order") => {
                format!(": the order must lie in [-1, 1], got {}", cfg.order)
            }
            _ => String::new(),
        };
        anyhow!(
            "operator design rejected by the core: {flag} (field `{}`): {e}{range}",
            e.field()
        )
    })
}

fn response_n<const S: usize>(
    cfg: &OustaloupConfig,
    input: InputKind,
    steps: usize,
) -> Result<Vec<(f64, f64, f64)>> {
    let op = design::<S>(cfg)?;
    let mut state = OustaloupState::<S>::default();
    let dt = f64::from(cfg.sample_period);
    Ok((0..=steps)
        .map(|k| {
            let t = k as f64 * dt;
            let u = input.at(t);
            (t, u, f64::from(op.step(&mut state, u as f32)))
        })
        .collect())
}

/// Applies the operator to the test input; rows (t, u, y).
pub fn operator_response(opts: &OperatorOptions) -> Result<Vec<(f64, f64, f64)>> {
    if !(opts.duration.is_finite() && opts.duration > 0.0) {
        bail!(
            "--duration must be a finite number > 0 s, got {}",
            opts.duration
        );
    }
    let dt = f64::from(opts.dt);
    if !(dt.is_finite() && dt > 0.0) {
        bail!("--dt must be a finite number > 0 s, got {dt}");
    }
    let steps = (opts.duration / dt).round();
    if steps > 5e7 {
        bail!("--duration / --dt gives {steps} samples; at most 5e7");
    }
    let cfg = config(opts.order, opts.dt, opts.wb, opts.wh);
    dispatch_n!(opts.n, response_n(&cfg, opts.input, steps as usize))
}

/// The file `out` names, or `stdout` when it names none.
fn sink<'a>(out: &Option<PathBuf>, stdout: &'a mut dyn Write) -> Result<Box<dyn Write + 'a>> {
    Ok(match out {
        Some(p) => Box::new(std::io::BufWriter::new(
            std::fs::File::create(p).with_context(|| format!("cannot create `{}`", p.display()))?,
        )),
        None => Box::new(std::io::BufWriter::new(stdout)),
    })
}

/// The `operator` command: CSV `t,u,y` to `opts.out`, or to `stdout` when that is `None`.
pub fn operator(opts: &OperatorOptions, stdout: &mut dyn Write) -> Result<()> {
    let rows = operator_response(opts)?;
    let mut w = csv::Writer::from_writer(sink(&opts.out, stdout)?);
    w.write_record(["t", "u", "y"])?;
    for (t, u, y) in rows {
        w.write_record([t.to_string(), u.to_string(), y.to_string()])?;
    }
    w.flush()?;
    Ok(())
}

fn bode_n<const S: usize>(cfg: &OustaloupConfig) -> Result<Vec<BodePoint>> {
    let op = design::<S>(cfg)?;
    let nyquist = PI / f64::from(cfg.sample_period);
    let lo = f64::from(cfg.omega_b) / 10.0;
    let hi = (f64::from(cfg.omega_h) * 10.0).min(0.95 * nyquist);
    let n = 400;
    let alpha = f64::from(cfg.order);
    Ok((0..n)
        .map(|i| {
            let omega = lo * (hi / lo).powf(i as f64 / (n - 1) as f64);
            let (mag, phase) = op.frequency_response(omega);
            BodePoint {
                omega,
                mag_db: 20.0 * mag.log10(),
                phase_deg: phase.to_degrees(),
                ideal_mag_db: 20.0 * alpha * omega.log10(),
                ideal_phase_deg: 90.0 * alpha,
            }
        })
        .collect())
}

/// The frequency sweep of `bode` (400 log-spaced points from ω_b/10 to min(10 ω_h, 0.95 π/T)).
pub fn bode_points(opts: &BodeOptions) -> Result<Vec<BodePoint>> {
    let cfg = config(opts.order, opts.dt, opts.wb, opts.wh);
    dispatch_n!(opts.n, bode_n(&cfg))
}

/// The `bode` command: CSV to `opts.out` (or to `stdout` when that is `None`) and the figure
/// `opts.plot` if asked.
pub fn bode(opts: &BodeOptions, stdout: &mut dyn Write) -> Result<()> {
    let pts = bode_points(opts)?;
    let mut w = csv::Writer::from_writer(sink(&opts.out, stdout)?);
    w.write_record([
        "omega_rad_s",
        "mag_db",
        "phase_deg",
        "ideal_mag_db",
        "ideal_phase_deg",
        "mag_error_db",
        "phase_error_deg",
    ])?;
    for p in &pts {
        w.write_record(
            [
                p.omega,
                p.mag_db,
                p.phase_deg,
                p.ideal_mag_db,
                p.ideal_phase_deg,
                p.mag_db - p.ideal_mag_db,
                p.phase_deg - p.ideal_phase_deg,
            ]
            .map(|v| v.to_string()),
        )?;
    }
    w.flush()?;
    drop(w);
    if let Some(path) = &opts.plot {
        let s = |label: &str, color, dashed, f: &dyn Fn(&BodePoint) -> f64| Series {
            label: label.to_owned(),
            color,
            dashed,
            points: pts.iter().map(|p| (p.omega, f(p))).collect(),
        };
        let panels = [
            Panel {
                title: "magnitude".into(),
                x_label: "ω [rad/s]".into(),
                y_label: "|H| [dB]".into(),
                log_x: true,
                series: vec![
                    s("ideal s^α", BLACK, true, &|p| p.ideal_mag_db),
                    s("Oustaloup (realized)", STRATEGY_COLORS[3], false, &|p| {
                        p.mag_db
                    }),
                ],
            },
            Panel {
                title: "phase".into(),
                x_label: "ω [rad/s]".into(),
                y_label: "arg H [deg]".into(),
                log_x: true,
                series: vec![
                    s("ideal s^α", BLACK, true, &|p| p.ideal_phase_deg),
                    s("Oustaloup (realized)", STRATEGY_COLORS[3], false, &|p| {
                        p.phase_deg
                    }),
                ],
            },
        ];
        let title = format!(
            "s^{} — Oustaloup N = {}, band [{}, {}] rad/s, T = {} s",
            opts.order, opts.n, opts.wb, opts.wh, opts.dt
        );
        plot::draw_figure(path, &title, &panels)?;
    }
    Ok(())
}
