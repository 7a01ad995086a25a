//! The `foaic-sim stability` command: eq. 43 and Matignon's criterion for a scenario's gains
//! over a stiffness range (per sample and the worst case), the ki boundary at the worst
//! stiffness, and optionally a two-gain stability map with the paper's four gain sets marked.

use crate::experiment::builtin::{surface_name, PAPER_SURFACES};
use crate::experiment::gains::{loop_of, Gains, LoopModel};
use crate::experiment::StiffnessRange;
use crate::scenario::Scenario;
use crate::stability::boundary::critical_ki;
use crate::stability::map::{parse_axes, MapAxis, StabilityMap};
use crate::stability::plot::{draw_map, Marker};
use crate::stability::range::check_range;
use anyhow::{anyhow, Result};
use foaic::stability::LoopParameters;
use std::io::Write;
use std::path::PathBuf;

/// Options of the `stability` command; also its command line (clap, flattened into
/// [`crate::cli::Command::Stability`]), so each field's documentation is its `--help` text.
#[derive(Debug, Clone, clap::Args)]
pub struct StabilityOptions {
    /// Built-in scenario name or path to a scenario TOML file.
    #[arg(long)]
    pub scenario: String,
    /// Stiffness range LO:HI in N/m (default: the scenario's own stiffness and its steps).
    #[arg(long)]
    pub ke_range: Option<StiffnessRange>,
    /// Stiffness samples (log-spaced) over the range.
    #[arg(long, default_value_t = 9)]
    pub samples: usize,
    /// Draw the stability region over two parameters, e.g. kp:kd or lambda:mu.
    #[arg(long)]
    pub map: Option<String>,
    /// Grid points per gain axis of the map (orders use steps of 0.1).
    #[arg(long, default_value_t = 60)]
    pub grid: usize,
    /// Map file (.png or .svg; default stability-X-Y.png).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The range of stiffness a scenario visits (its initial value and every step).
pub fn scenario_range(scenario: &Scenario) -> Result<StiffnessRange> {
    let s = &scenario.file.surface;
    let all = std::iter::once(s.stiffness).chain(s.stiffness_steps.iter().map(|st| st.value));
    let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    StiffnessRange::new(lo, hi).map_err(|e| anyhow!("scenario `{}`: {e}", scenario.origin))
}

fn verdict(stable: bool) -> &'static str {
    if stable {
        "stable"
    } else {
        "UNSTABLE"
    }
}

/// Runs the command: writes the table to `out`, draws the map if asked.
pub fn stability(o: &StabilityOptions, out: &mut dyn Write) -> Result<()> {
    let sc = Scenario::load(&o.scenario)?;
    let gains = sc.file.controller.fopid;
    let range = match o.ke_range {
        Some(r) => r,
        None => scenario_range(&sc)?,
    };
    let model = LoopModel::of(&sc);
    let p = loop_of(&sc, &gains);
    let report = check_range(&p, range, o.samples)
        .map_err(|e| anyhow!("scenario `{}`: stability check: {e}", sc.origin))?;
    writeln!(out, "scenario {} ({}): {gains}", sc.name(), sc.origin)?;
    writeln!(
        out,
        "impedance m = {} kg, b = {} N s/m, k = {} N/m; k_e over [{}, {}] N/m",
        p.m, p.b, p.k, range.lo, range.hi
    )?;
    writeln!(
        out,
        "derivative checked: {} (the scenario's FOAIC)",
        model.derivative_description()
    )?;
    match model.derivative_rolloff {
        None => writeln!(
            out,
            "eq. 43 = Routh-Hurwitz on eq. 42 (integer orders, lambda = mu = 1), relative margin \
             1 - m ki k_e / ((b + kd k_e)(k + kp k_e));"
        )?,
        Some(_) => writeln!(
            out,
            "eq. 43 = Routh-Hurwitz on the integer-order loop (lambda = mu = 1) with the roll-off: \
             the quartic a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0, relative margin \
             1 - a4 a1/(a3 a2) - a3 a0/(a2 a1);"
        )?,
    }
    writeln!(
        out,
        "Matignon = Lemma 1 on the characteristic equation (eq. 40{}) with lambda = {}, mu = {}, \
         margin min|arg w| - q pi/2 (rad).",
        if model.derivative_rolloff.is_some() {
            " times (1 + s/w_r), derivative rolled off"
        } else {
            ""
        },
        gains.lambda,
        gains.mu
    )?;
    writeln!(
        out,
        "{:>12}  {:>9} {:>12}  {:>9} {:>12}",
        "k_e [N/m]", "eq. 43", "rel. margin", "Matignon", "margin [rad]"
    )?;
    for s in &report.samples {
        writeln!(
            out,
            "{:>12.1}  {:>9} {:>12.6}  {:>9} {:>12.6}",
            s.k_e,
            verdict(s.routh_hurwitz.stable),
            s.routh_hurwitz_relative,
            verdict(s.matignon.stable),
            s.matignon.margin
        )?;
    }
    let rw = &report.routh_hurwitz_worst;
    let mw = &report.matignon_worst;
    writeln!(
        out,
        "worst case eq. 43 (over the interval): {} at k_e = {:.1} N/m, relative margin {:.6}",
        verdict(rw.routh_hurwitz.stable),
        rw.k_e,
        rw.routh_hurwitz_relative
    )?;
    writeln!(
        out,
        "worst case Matignon (over the samples): {} at k_e = {:.1} N/m, margin {:.6} rad",
        verdict(mw.matignon.stable),
        mw.k_e,
        mw.matignon.margin
    )?;
    if let Some(c) = critical_ki(&LoopParameters { k_e: mw.k_e, ..p }) {
        writeln!(
            out,
            "boundary in ki at k_e = {:.1} N/m (D-decomposition, derivative as checked): ki = {:.4} ({:.3e} x the scenario's), \
             crossing at {:.1} rad/s",
            mw.k_e,
            c.ki,
            c.ki / gains.ki,
            c.omega
        )?;
    }
    writeln!(
        out,
        "overall: {} by Matignon, {} by eq. 43",
        verdict(report.matignon_stable()),
        verdict(report.routh_hurwitz_stable())
    )?;
    if let Some(spec) = &o.map {
        let (xa, ya) = parse_axes(spec).map_err(|e| anyhow!("--map: {e}"))?;
        let path = o
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from(format!("stability-{}-{}.png", xa.name(), ya.name())));
        crate::plot::check_extension(&path)?;
        let stiffness = range.samples(o.samples.min(5));
        let map = StabilityMap::compute(
            &p,
            (xa, xa.grid(xa.default_range(), o.grid)),
            (ya, ya.grid(ya.default_range(), o.grid)),
            &stiffness,
        );
        let markers: Vec<Marker> = PAPER_SURFACES
            .iter()
            .map(|&s| {
                let g = Gains::paper(s).loop_parameters(&model, p.k_e);
                Marker {
                    label: surface_name(s).to_owned(),
                    x: xa.get(&g),
                    y: ya.get(&g),
                }
            })
            .collect();
        let others: Vec<String> = [
            MapAxis::Kp,
            MapAxis::Ki,
            MapAxis::Kd,
            MapAxis::Lambda,
            MapAxis::Mu,
        ]
        .iter()
        .filter(|a| **a != xa && **a != ya)
        .map(|a| format!("{} = {}", a.name(), a.get(&p)))
        .collect();
        let title = format!(
            "green stable, red unstable (Matignon, worst over k_e in [{:.0}, {:.0}] N/m, {}); {}",
            range.lo,
            range.hi,
            match model.derivative_rolloff {
                None => "bare derivative".to_owned(),
                Some(w) => format!("derivative rolled off at {w} rad/s"),
            },
            others.join(", ")
        );
        draw_map(&map, &markers, &title, &path)?;
        writeln!(
            out,
            "map {}:{} ({} x {} cells, {:.1} % stable) written to {}",
            xa.name(),
            ya.name(),
            map.xs.len(),
            map.ys.len(),
            100.0 * map.stable_fraction(),
            path.display()
        )?;
    }
    Ok(())
}
