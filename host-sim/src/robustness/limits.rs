//! Binding set-point limits and their anti-windup (`foaic::strategy::conditioning`): the three
//! generated tables of `ROBUSTNESS.md`'s bullet "Binding `x_d` limits".
//!
//! - [`ideal_rows`]: the paper's 1-D loop with ideal position control
//!   ([`run_ideal_1d`]) against the plane of Section 5.2.2 (`x_e = 0.3` m, `k_e = 5000` N/m,
//!   `f_r = 12` N, 5 s), the four strategies at the `foaic::paper` presets behind the guard with
//!   the limits of [`IDEAL_LIMITS`] on `x_d`, with and without the conditioning
//!   ([`Unconditioned`]). The same loop and settings as `core/tests/guard_limits.rs`, whose
//!   assertions are the tests of these figures.
//! - [`stiff_rows`]: the same on a plane ten times stiffer ([`K_STIFF`], 20 s), with FOAIC
//!   also at gains scaled to the stiffness ([`IdealController::FoaicScaled`]).
//! - [`compare`]: the paper's scenarios (Figs. 8–12), four strategies, both plants, through the
//!   simulator's run path with `controller.shaping = true` at [`COMPARE_LIMITS`], with and
//!   without the conditioning ([`Choice::conditioned`]), against the paper's configuration
//!   (shaping off).

use super::tables::{g4, mode_name, Table};
use crate::compare::RunResult;
use crate::experiment::{configs, run_choice, run_ideal_1d, Choice, StrategyKind, Unconditioned};
use crate::metrics::Metrics;
use crate::plant::PlantKind;
use crate::scenario::Scenario;
use anyhow::{anyhow, Context, Result};
use foaic::guard::{GuardConfig, Guarded};
use foaic::paper::{self, PaperSurface};
use foaic::safety::{Mode, ShapingConfig};
use foaic::strategy::{Aic, Cic, Foaic, Vic};
use foaic::Strategy;
use rayon::prelude::*;
use std::fmt::Write as _;

/// The `x_d` limits `(v_max m/s, a_max m/s²)` of the ideal 1-D table, `None` for shaping off:
/// ISO 10218-1's reduced speed (0.25 m/s) with a moderate and a low acceleration limit, and a
/// slow arm (0.05 m/s). The preset (1 m/s, 1000 m/s²) does not bind on this loop (its figures
/// are those of shaping off, `core/tests/guard_limits.rs`).
pub const IDEAL_LIMITS: [Option<(f32, f32)>; 4] = [
    None,
    Some((0.25, 50.0)),
    Some((0.25, 2.5)),
    Some((0.05, 2.5)),
];

/// The limits of the compare table, m/s and m/s² (the tighter of the ideal table's 0.25 m/s
/// settings; 0.05 m/s is below the retraction's 0.2 m/s, which the scenario keys refuse).
pub const COMPARE_LIMITS: (f64, f64) = (0.25, 2.5);

/// Position of the ideal 1-D loop's plane, m (Section 5.2.2).
const X_E: f64 = 0.3;
/// Stiffness of the paper's plane, N/m (Section 5.2.2), on which its gains were tuned.
pub const K_E: f64 = 5000.0;
/// A plane ten times stiffer, N/m: the stiffness of `fault-stiffness-jump` after its jump.
pub const K_STIFF: f64 = 50_000.0;
/// Desired force of the ideal 1-D loop, N.
const F_R: f64 = 12.0;
/// Length of an ideal 1-D run on the paper's plane, s: every contact transient is over within
/// 1 s, so the last second shows what persists.
const DURATION: f64 = 5.0;
/// Length of a run on the stiff plane, s: at 2.5 m/s² FOAIC at scaled gains is still settling
/// at 5 s (0.04 N peak to peak over the last second, measured), and at 20 s what is left is
/// f32 steps of the position (under 0.005 N), so the last second tells a limit cycle from a
/// tail.
const STIFF_DURATION: f64 = 20.0;

/// The controller of a row of the ideal 1-D tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IdealController {
    /// A strategy at its `foaic::paper` preset.
    Preset(StrategyKind),
    /// FOAIC at its plane preset with the FOPID gains k_p, k_i, k_d scaled by `K_E / k_e`:
    /// the force loop's gain (k_e times the FOPID's, through the impedance) is then the one
    /// the paper tuned on its 5000 N/m plane.
    FoaicScaled,
}

impl IdealController {
    /// The row's label on the plane `k_e` (N/m).
    fn label(self, k_e: f64) -> String {
        match self {
            Self::Preset(kind) => kind.name().to_owned(),
            Self::FoaicScaled => format!("foaic, gains × {}", K_E / k_e),
        }
    }
}

/// Figures of one ideal 1-D run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdealFigures {
    /// Peak-to-peak of f_e over the last second, N.
    pub p2p: f64,
    /// Mean |f_e − f_r| over the run, N.
    pub mae: f64,
    /// Largest f_e − f_r, % of f_r (0 if f_e never exceeds f_r).
    pub overshoot: f64,
    /// The guard's mode at the last sample (`contact`, or a protective mode that ended the
    /// task: an overload retracts the tool, which then holds off the surface).
    pub final_mode: Option<Mode>,
    /// Speed at the first sample in contact, `(x_k − x_{k−1}) / T`, m/s (0 if never, NaN if
    /// in contact from the first sample; every run here starts 2.32 mm short of the plane).
    pub contact_speed: f64,
}

impl IdealFigures {
    /// The least overshoot, % of f_r, that an acceleration limit `a_max` (m/s²) allows after
    /// a contact at [`Self::contact_speed`] on the plane `k_e` (N/m): the follower changes the
    /// speed by at most `a_max T` per period T, so the tool goes on at least
    /// `v_c²/(2 a_max) − v_c T` into the surface (the second term is the discrete sum's slack)
    /// and f_e reaches `k_e` times that. 0 where that is below f_r.
    pub fn overshoot_floor(&self, a_max: f64, k_e: f64) -> f64 {
        let v = self.contact_speed;
        let t = f64::from(paper::SAMPLE_PERIOD);
        let peak = k_e * (v * v / (2.0 * a_max) - v * t);
        (100.0 * (peak - F_R) / F_R).max(0.0)
    }
}

/// The guard of the paper's scenarios with `limits` on `x_d` (or shaping off) and the preset's
/// `f_r` ramp; the retraction's limits brought inside the shaping ones (the guard requires it).
fn guard(limits: Option<(f32, f32)>) -> GuardConfig {
    let mut g = paper::guard();
    if let Some((v, a)) = limits {
        g.shaping = Some(ShapingConfig {
            max_velocity: v,
            max_acceleration: a,
            ..paper::shaping()
        });
        g.retraction.speed = g.retraction.speed.min(v);
        g.retraction.acceleration = g.retraction.acceleration.min(a);
    }
    g
}

/// `duration` s of the ideal 1-D loop for `strategy` on the plane `k_e` (N/m), `n` samples at
/// the paper's period.
fn run<S: Strategy>(strategy: &S, k_e: f64, duration: f64) -> IdealFigures {
    let t = f64::from(paper::SAMPLE_PERIOD);
    let n = (duration / t).round() as usize;
    let last_second = n - (1.0 / t).round() as usize;
    let (mut lo, mut hi, mut sum, mut peak) = (f64::MAX, f64::MIN, 0.0, 0.0f64);
    let mut final_mode = None;
    let (mut x_before, mut contact_speed) = (f64::NAN, None);
    run_ideal_1d(
        strategy,
        1.0 / t,
        n - 1,
        |_| (X_E, k_e),
        |_| F_R,
        |s| {
            sum += (s.f_e - F_R).abs();
            peak = peak.max(s.f_e - F_R);
            final_mode = s.command.status.mode;
            if s.f_e > 0.0 && contact_speed.is_none() {
                contact_speed = Some((s.x - x_before) / t);
            }
            x_before = s.x;
            if s.k >= last_second {
                lo = lo.min(s.f_e);
                hi = hi.max(s.f_e);
            }
        },
    );
    IdealFigures {
        p2p: hi - lo,
        mae: sum / n as f64,
        overshoot: 100.0 * peak / F_R,
        final_mode,
        contact_speed: contact_speed.unwrap_or(0.0),
    }
}

/// A plane of the ideal 1-D loop: stiffness N/m and run length s.
#[derive(Debug, Clone, Copy)]
struct Plane {
    k_e: f64,
    duration: f64,
}

/// `strategy` behind the guard with `limits` on `plane`: (conditioned, unconditioned).
fn both<S: Strategy + Copy>(
    strategy: S,
    limits: Option<(f32, f32)>,
    plane: Plane,
) -> Result<(IdealFigures, IdealFigures)> {
    let g = guard(limits);
    let rejected = |e| anyhow!("the guard with x_d limits {limits:?} was rejected: {e}");
    let with = Guarded::new(strategy, &g).map_err(rejected)?;
    let without = Guarded::new(Unconditioned(strategy), &g).map_err(rejected)?;
    Ok((
        run(&with, plane.k_e, plane.duration),
        run(&without, plane.k_e, plane.duration),
    ))
}

/// The ideal 1-D figures of `controller` at `limits` on `plane`, (with, without) the
/// conditioning.
fn ideal_1d(
    controller: IdealController,
    limits: Option<(f32, f32)>,
    plane: Plane,
) -> Result<(IdealFigures, IdealFigures)> {
    let preset = |e| {
        anyhow!(
            "the {} preset was rejected: {e}",
            controller.label(plane.k_e)
        )
    };
    let foaic = |scale: f32| {
        let mut c = paper::foaic(PaperSurface::Plane);
        c.fopid.kp *= scale;
        c.fopid.ki *= scale;
        c.fopid.kd *= scale;
        Foaic::<5>::new(&c).map_err(preset)
    };
    match controller {
        IdealController::Preset(StrategyKind::Cic) => {
            both(Cic::new(&paper::cic()).map_err(preset)?, limits, plane)
        }
        IdealController::Preset(StrategyKind::Aic) => {
            both(Aic::new(&paper::aic()).map_err(preset)?, limits, plane)
        }
        IdealController::Preset(StrategyKind::Vic) => {
            both(Vic::new(&paper::vic()).map_err(preset)?, limits, plane)
        }
        IdealController::Preset(StrategyKind::Foaic) => both(foaic(1.0)?, limits, plane),
        IdealController::FoaicScaled => both(foaic((K_E / plane.k_e) as f32)?, limits, plane),
    }
}

/// A row of an ideal 1-D table: limits, controller's label, (with, without) the conditioning.
pub type IdealRow = (Option<(f32, f32)>, String, IdealFigures, IdealFigures);

/// An ideal 1-D table's rows and the stiffness of their plane, N/m.
pub struct IdealRows {
    /// The plane's stiffness, N/m.
    pub k_e: f64,
    /// The rows, in table order.
    pub rows: Vec<IdealRow>,
}

/// Runs [`ideal_1d`] for every setting of [`IDEAL_LIMITS`] and every controller, in table
/// order (limits, then controller), in parallel.
fn rows(controllers: &[IdealController], plane: Plane) -> Result<IdealRows> {
    let jobs: Vec<_> = IDEAL_LIMITS
        .iter()
        .flat_map(|&l| controllers.iter().map(move |&c| (l, c)))
        .collect();
    let rows = jobs
        .par_iter()
        .map(|&(l, c)| {
            let (with, without) = ideal_1d(c, l, plane)?;
            Ok((l, c.label(plane.k_e), with, without))
        })
        .collect::<Result<_>>()?;
    Ok(IdealRows {
        k_e: plane.k_e,
        rows,
    })
}

/// The rows of the table on the paper's plane: the four strategies at their presets, 5 s.
pub fn ideal_rows() -> Result<IdealRows> {
    rows(
        &StrategyKind::ALL.map(IdealController::Preset),
        Plane {
            k_e: K_E,
            duration: DURATION,
        },
    )
}

/// The rows of the table on the plane ten times stiffer ([`K_STIFF`], 20 s):
/// the four presets and FOAIC at gains scaled to the stiffness.
pub fn stiff_rows() -> Result<IdealRows> {
    let mut controllers = StrategyKind::ALL.map(IdealController::Preset).to_vec();
    controllers.push(IdealController::FoaicScaled);
    rows(
        &controllers,
        Plane {
            k_e: K_STIFF,
            duration: STIFF_DURATION,
        },
    )
}

fn limits_name(l: Option<(f32, f32)>) -> String {
    match l {
        None => "off".to_owned(),
        Some((v, a)) => format!("{v} m/s, {a} m/s²"),
    }
}

/// An ideal 1-D table: each figure with the conditioning, then without; the contact speed
/// with it and the overshoot that speed forces at the limits' acceleration
/// ([`IdealFigures::overshoot_floor`], `—` with shaping off).
pub fn ideal_table(rows: &IdealRows) -> Table {
    let mut t = Table::new(&[
        "x_d limits",
        "strategy",
        "p-p of f_e, last s, N: with",
        "without",
        "MAE N: with",
        "without",
        "overshoot %: with",
        "without",
        "guard at the end: with",
        "without",
        "contact speed m/s: with",
        "its overshoot floor %",
    ]);
    for (l, k, w, u) in &rows.rows {
        let floor = l.map_or_else(
            || "—".to_owned(),
            |(_, a)| g4(w.overshoot_floor(f64::from(a), rows.k_e)),
        );
        t.rows.push(vec![
            limits_name(*l),
            k.clone(),
            g4(w.p2p),
            g4(u.p2p),
            g4(w.mae),
            g4(u.mae),
            g4(w.overshoot),
            g4(u.overshoot),
            mode_name(w.final_mode),
            mode_name(u.final_mode),
            g4(w.contact_speed),
            floor,
        ]);
    }
    t
}

/// The `--set` overrides of the compare table: shaping on at [`COMPARE_LIMITS`].
pub fn compare_overrides() -> Vec<String> {
    let (v, a) = COMPARE_LIMITS;
    vec![
        "controller.shaping=true".to_owned(),
        format!("controller.shaping_max_velocity={v}"),
        format!("controller.shaping_max_acceleration={a}"),
    ]
}

/// The metrics of every (plant, scenario, strategy) of `scenarios` (the order of
/// `compare::run_all`), conditioned or not, in parallel.
pub fn compare(
    scenarios: &[Scenario],
    plants: &[PlantKind],
    conditioned: bool,
) -> Result<Vec<Metrics>> {
    let jobs: Vec<(PlantKind, usize, StrategyKind)> = plants
        .iter()
        .flat_map(|&p| (0..scenarios.len()).flat_map(move |s| StrategyKind::ALL.map(|k| (p, s, k))))
        .collect();
    jobs.par_iter()
        .map(|&(plant, si, kind)| {
            let sc = scenarios.get(si).context("scenario index")?;
            let choice = Choice {
                conditioned,
                ..Choice::of(sc, kind)
            };
            Ok(run_choice(sc, &configs(sc), choice, kind.name(), plant)?.metrics())
        })
        .collect()
}

/// A reporting threshold of the compare table's sentence, N: MAE differences below it are
/// counted, not listed (0.01 N is 0.1 % of the paper's 12 N and a fifth of the mean-error goal
/// of 0.05 N).
pub const MAE_LISTED_ABOVE: f64 = 0.01;

/// The compare tables: per plant and strategy, the largest contact overshoot and the MAE on
/// `plane-constant` and averaged over the scenarios (unlimited / without / with the
/// conditioning); then a sentence counting the rows whose MAE the conditioning does not raise,
/// and the rows it raises by more than [`MAE_LISTED_ABOVE`]. `off` is `compare::run_all` of
/// `scenarios` (shaping off), `with` and `without` [`compare`] of the same scenarios with
/// [`compare_overrides`].
pub fn compare_tables(
    scenarios: &[Scenario],
    off: &[RunResult],
    with: &[Metrics],
    without: &[Metrics],
) -> (Table, String, Table) {
    let mut summary = Table::new(&[
        "plant",
        "strategy",
        "largest contact overshoot %: unlimited / without / with",
        "plane-constant MAE N: unlimited / without / with",
        "mean MAE over the scenarios N: unlimited / without / with",
    ]);
    let name = |r: &RunResult| scenarios.get(r.scenario).map_or("?", |s| s.name());
    let rows: Vec<_> = off.iter().zip(without).zip(with).collect();
    let mut plants: Vec<PlantKind> = Vec::new();
    for r in off {
        if !plants.contains(&r.plant) {
            plants.push(r.plant);
        }
    }
    for plant in plants {
        for kind in StrategyKind::ALL {
            // [unlimited, without, with] of every scenario of this plant and strategy.
            let mine: Vec<(&str, [&Metrics; 3])> = rows
                .iter()
                .filter(|((r, _), _)| r.plant == plant && r.strategy == kind)
                .map(|((r, u), w)| (name(r), [&r.metrics, *u, *w]))
                .collect();
            let cell = |value: fn(&Metrics) -> f64, fold: fn(Vec<f64>) -> f64| {
                let col = |i: usize| {
                    fold(
                        mine.iter()
                            .filter_map(|(_, m)| m.get(i).map(|m| value(m)))
                            .collect(),
                    )
                };
                format!("{} / {} / {}", g4(col(0)), g4(col(1)), g4(col(2)))
            };
            let max: fn(Vec<f64>) -> f64 = |v| v.into_iter().fold(f64::NEG_INFINITY, f64::max);
            let mean: fn(Vec<f64>) -> f64 = |v| v.iter().sum::<f64>() / v.len() as f64;
            let plane_mae = mine
                .iter()
                .find(|(n, _)| *n == "plane-constant")
                .map_or_else(
                    || "—".to_owned(),
                    |(_, [r, u, w])| format!("{} / {} / {}", g4(r.mae), g4(u.mae), g4(w.mae)),
                );
            summary.rows.push(vec![
                plant.name().to_owned(),
                kind.name().to_owned(),
                cell(|m| m.contact_overshoot_pct, max),
                plane_mae,
                cell(|m| m.mae, mean),
            ]);
        }
    }
    let mut listed = Table::new(&[
        "plant",
        "scenario",
        "strategy",
        "MAE N: unlimited",
        "without",
        "with",
    ]);
    let (mut no_larger, mut small) = (0, 0);
    for ((r, u), w) in &rows {
        if w.mae <= u.mae {
            no_larger += 1;
        } else if w.mae - u.mae <= MAE_LISTED_ABOVE {
            small += 1;
        } else {
            listed.rows.push(vec![
                r.plant.name().to_owned(),
                name(r).to_owned(),
                r.strategy.name().to_owned(),
                g4(r.metrics.mae),
                g4(u.mae),
                g4(w.mae),
            ]);
        }
    }
    let mut sentence = String::new();
    let _ = write!(
        sentence,
        "With the anti-windup, **{no_larger} of the {} rows have an MAE no larger than without it**; {small} are larger by at most {MAE_LISTED_ABOVE} N, and the {} larger by more are:",
        rows.len(),
        listed.rows.len()
    );
    (summary, sentence, listed)
}
