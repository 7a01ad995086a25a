//! Binding set-point limits and their anti-windup (`foaic::strategy::conditioning`): the two
//! generated tables of `ROBUSTNESS.md`'s bullet "Binding `x_d` limits".
//!
//! - [`ideal_1d`]: the paper's 1-D loop with ideal position control
//!   ([`run_ideal_1d`]) against the plane of Section 5.2.2 (`x_e = 0.3` m, `k_e = 5000` N/m,
//!   `f_r = 12` N, 5 s), the four strategies at the `foaic::paper` presets behind the guard with
//!   the limits of [`IDEAL_LIMITS`] on `x_d`, with and without the conditioning
//!   ([`Unconditioned`]). The same loop and settings as `core/tests/guard_limits.rs`, whose
//!   assertions are the tests of these figures.
//! - [`compare`]: the paper's scenarios (Figs. 8–12), four strategies, both plants, through the
//!   simulator's run path with `controller.shaping = true` at [`COMPARE_LIMITS`], with and
//!   without the conditioning ([`Choice::conditioned`]), against the paper's configuration
//!   (shaping off).

use super::tables::{g4, Table};
use crate::compare::RunResult;
use crate::experiment::{configs, run_choice, run_ideal_1d, Choice, StrategyKind, Unconditioned};
use crate::metrics::Metrics;
use crate::plant::PlantKind;
use crate::scenario::Scenario;
use anyhow::{anyhow, Context, Result};
use foaic::guard::{GuardConfig, Guarded};
use foaic::paper::{self, PaperSurface};
use foaic::safety::ShapingConfig;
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

/// Plane of the ideal 1-D loop: position m, stiffness N/m (Section 5.2.2).
const PLANE: (f64, f64) = (0.3, 5000.0);
/// Desired force of the ideal 1-D loop, N.
const F_R: f64 = 12.0;
/// Length of an ideal 1-D run, s: every contact transient is over within 1 s, so the last
/// second shows what persists.
const DURATION: f64 = 5.0;

/// Figures of one ideal 1-D run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdealFigures {
    /// Peak-to-peak of f_e over the last second, N.
    pub p2p: f64,
    /// Mean |f_e − f_r| over the run, N.
    pub mae: f64,
    /// Largest f_e − f_r, % of f_r (0 if f_e never exceeds f_r).
    pub overshoot: f64,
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

/// [`DURATION`] s of the ideal 1-D loop for `strategy`, `n` samples at the paper's period.
fn run<S: Strategy>(strategy: &S) -> IdealFigures {
    let t = f64::from(paper::SAMPLE_PERIOD);
    let n = (DURATION / t).round() as usize;
    let last_second = n - (1.0 / t).round() as usize;
    let (mut lo, mut hi, mut sum, mut peak) = (f64::MAX, f64::MIN, 0.0, 0.0f64);
    run_ideal_1d(
        strategy,
        1.0 / t,
        n - 1,
        |_| PLANE,
        |_| F_R,
        |s| {
            sum += (s.f_e - F_R).abs();
            peak = peak.max(s.f_e - F_R);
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
    }
}

/// `strategy` behind the guard with `limits`: (conditioned, unconditioned).
fn both<S: Strategy + Copy>(
    strategy: S,
    limits: Option<(f32, f32)>,
) -> Result<(IdealFigures, IdealFigures)> {
    let g = guard(limits);
    let rejected = |e| anyhow!("the guard with x_d limits {limits:?} was rejected: {e}");
    Ok((
        run(&Guarded::new(strategy, &g).map_err(rejected)?),
        run(&Guarded::new(Unconditioned(strategy), &g).map_err(rejected)?),
    ))
}

/// The ideal 1-D figures of `kind` at `limits`, (with, without) the conditioning.
pub fn ideal_1d(
    kind: StrategyKind,
    limits: Option<(f32, f32)>,
) -> Result<(IdealFigures, IdealFigures)> {
    let preset = |e| anyhow!("the {} preset was rejected: {e}", kind.name());
    match kind {
        StrategyKind::Cic => both(Cic::new(&paper::cic()).map_err(preset)?, limits),
        StrategyKind::Aic => both(Aic::new(&paper::aic()).map_err(preset)?, limits),
        StrategyKind::Vic => both(Vic::new(&paper::vic()).map_err(preset)?, limits),
        StrategyKind::Foaic => both(
            Foaic::<5>::new(&paper::foaic(PaperSurface::Plane)).map_err(preset)?,
            limits,
        ),
    }
}

/// Every row of the ideal 1-D table, in table order (limits, then strategy), in parallel.
pub type IdealRow = (Option<(f32, f32)>, StrategyKind, IdealFigures, IdealFigures);

/// Runs [`ideal_1d`] for every setting of [`IDEAL_LIMITS`] and every strategy.
pub fn ideal_rows() -> Result<Vec<IdealRow>> {
    let jobs: Vec<_> = IDEAL_LIMITS
        .iter()
        .flat_map(|&l| StrategyKind::ALL.map(move |k| (l, k)))
        .collect();
    jobs.par_iter()
        .map(|&(l, k)| {
            let (with, without) = ideal_1d(k, l)?;
            Ok((l, k, with, without))
        })
        .collect()
}

fn limits_name(l: Option<(f32, f32)>) -> String {
    match l {
        None => "off".to_owned(),
        Some((v, a)) => format!("{v} m/s, {a} m/s²"),
    }
}

/// The ideal 1-D table: each figure with the conditioning, then without.
pub fn ideal_table(rows: &[IdealRow]) -> Table {
    let mut t = Table::new(&[
        "x_d limits",
        "strategy",
        "p-p of f_e, last s, N: with",
        "without",
        "MAE N: with",
        "without",
        "overshoot %: with",
        "without",
    ]);
    for (l, k, w, u) in rows {
        t.rows.push(vec![
            limits_name(*l),
            k.name().to_owned(),
            g4(w.p2p),
            g4(u.p2p),
            g4(w.mae),
            g4(u.mae),
            g4(w.overshoot),
            g4(u.overshoot),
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
