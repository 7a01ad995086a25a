//! The measured figures of `ROBUSTNESS.md`, one function per scenario: each runs the built-in
//! scenario (through [`run_strategy`], the guard and the sensor model of the scenario file) and
//! returns what its table shows. The tests in `tests/tests/{supervision,faults}.rs` assert the
//! requirements on these same values, so the tables and the checks cannot disagree.
//!
//! Every figure is of the true contact force `f_e` (not the reading the controller saw), and
//! times are counted from the fault's start.

use crate::experiment::{run_strategy, StrategyKind, Trace};
use crate::plant::PlantKind;
use crate::scenario::Scenario;
use anyhow::{anyhow, Context, Result};
use foaic::safety::Mode;

/// The plants every table covers.
pub const PLANTS: [PlantKind; 2] = [PlantKind::Ideal, PlantKind::TwoLink];

/// The built-in scenario `name` with `overrides` (`KEY=VALUE`, as `--set`).
pub fn scenario(name: &str, overrides: &[&str]) -> Result<Scenario> {
    let sc =
        Scenario::builtin(name).with_context(|| format!("no built-in scenario `{name}`"))??;
    let ov: Vec<String> = overrides.iter().map(|s| (*s).to_owned()).collect();
    Ok(sc.with_overrides(&ov)?)
}

/// Every logged quantity of every row finite (commands, estimates, force, position).
pub fn all_finite(t: &Trace) -> bool {
    t.rows.iter().all(|r| {
        [r.x_d, r.x_r, r.f_e, r.k_e_hat, r.x_e_hat, r.u, r.x]
            .iter()
            .all(|v| v.is_finite())
    })
}

/// Index of the first row at or after time `t`, s.
fn at(tr: &Trace, t: f64) -> Result<usize> {
    tr.rows
        .iter()
        .position(|r| r.t >= t - 1e-9)
        .with_context(|| format!("{}: no sample at or after {t} s", tr.scenario))
}

/// Largest of `f` over the rows `[a, b)` (0 for none).
fn max_over(tr: &Trace, a: usize, b: usize, f: impl Fn(&crate::experiment::Row) -> f64) -> f64 {
    tr.rows
        .get(a..b)
        .unwrap_or_default()
        .iter()
        .map(f)
        .fold(0.0, f64::max)
}

/// Largest `|f_e − f_r| / f_r` over `t ∈ [a, b]` s.
fn worst_rel_error(t: &Trace, a: f64, b: f64) -> f64 {
    t.rows
        .iter()
        .filter(|r| r.t >= a && r.t <= b)
        .map(|r| (r.f_e - r.f_r).abs() / r.f_r)
        .fold(0.0, f64::max)
}

/// Mean and root mean square of `f_e − f_r` over `t ∈ [a, b]` s, N.
fn error_mean_rms(tr: &Trace, a: f64, b: f64) -> (f64, f64) {
    let w: Vec<f64> = tr
        .rows
        .iter()
        .filter(|r| r.t >= a && r.t <= b)
        .map(|r| r.f_e - r.f_r)
        .collect();
    let n = w.len() as f64;
    let mean = w.iter().sum::<f64>() / n;
    let rms = (w.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
    (mean, rms)
}

/// Distance of the tool from the surface at the end of the run, mm (positive: off it).
fn final_clearance_mm(tr: &Trace) -> f64 {
    tr.rows.last().map_or(f64::NAN, |r| (r.x_e - r.x) * 1e3)
}

/// `fault-overload`: the 20 000 N/m plane jumps 20 mm toward the tool at 2 s.
#[derive(Debug, Clone, PartialEq)]
pub struct Overload {
    /// A protective mode before the jump.
    pub protective_before: bool,
    /// The sample of the jump (1 = its first) on which the supervisor reports Overload.
    pub retraction_sample: usize,
    /// Largest true force from the jump on, N.
    pub peak: f64,
    /// Time from the jump after which the true force stays below 0.5 N, s.
    pub below_half_newton: f64,
    /// Mode at the end of the run.
    pub final_mode: Option<Mode>,
    /// Tool off the surface at the end, mm.
    pub clearance_mm: f64,
    /// Every logged quantity finite.
    pub finite: bool,
}

impl Overload {
    /// The requirement: no protective mode before the jump, the retraction on the jump's
    /// first or second sample (the jump is held back one sample for confirmation), the true
    /// force below 0.5 N within 0.3 s and for good, released-holding at the end, no NaN.
    pub fn meets(&self) -> bool {
        !self.protective_before
            && self.retraction_sample <= 2
            && self.below_half_newton <= 0.3
            && self.final_mode == Some(Mode::ReleasedHolding)
            && self.finite
    }
}

/// Runs `fault-overload` with `kind` on `plant`.
pub fn overload(kind: StrategyKind, plant: PlantKind) -> Result<Overload> {
    let tr = run_strategy(kind, &scenario("fault-overload", &[])?, plant)?;
    let jump = at(&tr, 2.0)?;
    let after = tr.rows.get(jump..).unwrap_or_default();
    let started = after
        .iter()
        .position(|r| r.mode == Some(Mode::Overload))
        .ok_or_else(|| anyhow!("fault-overload {}: never in Overload", kind.name()))?;
    // From this row on the true force stays below 0.5 N.
    let below = after
        .iter()
        .rposition(|r| r.f_e >= 0.5)
        .map_or(0, |i| i + 1);
    let below_t = after.get(below).map_or(f64::NAN, |r| r.t - 2.0);
    Ok(Overload {
        protective_before: tr
            .rows
            .get(..jump)
            .unwrap_or_default()
            .iter()
            .any(|r| r.safe_state),
        retraction_sample: started + 1,
        peak: max_over(&tr, jump, tr.rows.len(), |r| r.f_e),
        below_half_newton: below_t,
        final_mode: tr.rows.last().and_then(|r| r.mode),
        clearance_mm: final_clearance_mm(&tr),
        finite: all_finite(&tr),
    })
}

/// The four sensor variants of `fault-sensor-bias` (label, overrides).
pub const SENSOR_BIAS_VARIANTS: [(&str, &[&str]); 4] = [
    ("tare", &[]),
    ("tare + low-pass", &["controller.force_low_pass=200.0"]),
    ("no tare", &["controller.tare=false"]),
    (
        "no tare + low-pass",
        &["controller.tare=false", "controller.force_low_pass=200.0"],
    ),
];

/// One variant of `fault-sensor-bias`: +1 N bias, 0.2 N rms noise.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorBias {
    /// Mean of `f_e − f_r` over 1–5 s, N.
    pub mean: f64,
    /// Root mean square of `f_e − f_r` over 1–5 s, N.
    pub rms: f64,
    /// A protective mode anywhere in the run.
    pub protective: bool,
    /// Every logged quantity finite.
    pub finite: bool,
}

impl SensorBias {
    /// The requirement over the four variants of [`SENSOR_BIAS_VARIANTS`] in order: tared, the
    /// mean error within 0.05 N (the tare's own uncertainty is 0.2 N / √500 = 0.009 N);
    /// untared, within 0.05 N of −1 N (the controllers track the reading, so the bias shows as
    /// force); no protective mode, no NaN.
    pub fn meet(variants: &[SensorBias]) -> bool {
        variants.len() == SENSOR_BIAS_VARIANTS.len()
            && variants
                .iter()
                .zip(SENSOR_BIAS_VARIANTS)
                .all(|(m, (label, _))| {
                    let target = if label.starts_with("tare") { 0.0 } else { -1.0 };
                    (m.mean - target).abs() <= 0.05 && !m.protective && m.finite
                })
    }
}

/// Runs `fault-sensor-bias` with the overrides of `variant` (see [`SENSOR_BIAS_VARIANTS`]).
pub fn sensor_bias(kind: StrategyKind, plant: PlantKind, variant: &[&str]) -> Result<SensorBias> {
    let tr = run_strategy(kind, &scenario("fault-sensor-bias", variant)?, plant)?;
    let (mean, rms) = error_mean_rms(&tr, 1.0, 5.0);
    Ok(SensorBias {
        mean,
        rms,
        protective: tr.rows.iter().any(|r| r.safe_state),
        finite: all_finite(&tr),
    })
}

/// `fault-dropout`: the sensor silent for 10 ms at 2 s, then for 100 ms at 3 s.
#[derive(Debug, Clone, PartialEq)]
pub struct Dropout {
    /// Every period of the 10 ms silence marked missed (rejected), none protective, and no
    /// protective mode before 3 s. (Which of them coast and which hold is not in the trace:
    /// `core/tests/supervision.rs` tests that rule.)
    pub held_10ms: bool,
    /// Largest `|f_e − f_r|` over 2–2.1 s, N.
    pub worst_around: f64,
    /// The missed period of the 100 ms silence (1 = its first) on which the supervisor reports
    /// Faulted.
    pub faulted_on: usize,
    /// Mode at the end of the run.
    pub final_mode: Option<Mode>,
    /// True force at the end, N.
    pub final_force: f64,
    /// Tool off the surface at the end, mm.
    pub clearance_mm: f64,
    /// Every logged quantity finite.
    pub finite: bool,
}

impl Dropout {
    /// The requirement: the 10 ms silence held (no protective mode before 3 s), the 100 ms one
    /// faulted on its `missed.retract_after`-th missed period ([`foaic::paper::missed`]: 100,
    /// 20 ms), faulted at the end with the tool retracted off the surface (f_e = 0), no NaN.
    pub fn meets(&self) -> bool {
        self.held_10ms
            && self.faulted_on == usize::from(foaic::paper::missed().retract_after)
            && self.final_mode == Some(Mode::Faulted)
            && self.final_force == 0.0
            && self.finite
    }
}

/// Runs `fault-dropout` with `kind` on `plant`.
pub fn dropout(kind: StrategyKind, plant: PlantKind) -> Result<Dropout> {
    let tr = run_strategy(kind, &scenario("fault-dropout", &[])?, plant)?;
    let (a, b, c) = (at(&tr, 2.0)?, at(&tr, 2.01)?, at(&tr, 3.0)?);
    let silence = tr.rows.get(a..b).unwrap_or_default();
    let held_10ms = silence.iter().all(|r| r.rejected && !r.safe_state)
        && !tr
            .rows
            .get(..c)
            .unwrap_or_default()
            .iter()
            .any(|r| r.safe_state);
    let faulted = tr
        .rows
        .get(c..)
        .unwrap_or_default()
        .iter()
        .position(|r| r.mode == Some(Mode::Faulted))
        .ok_or_else(|| anyhow!("fault-dropout {}: never Faulted", kind.name()))?;
    Ok(Dropout {
        held_10ms,
        worst_around: max_over(&tr, a, at(&tr, 2.1)?, |r| (r.f_e - r.f_r).abs()),
        faulted_on: faulted + 1,
        final_mode: tr.rows.last().and_then(|r| r.mode),
        final_force: tr.rows.last().map_or(f64::NAN, |r| r.f_e),
        clearance_mm: final_clearance_mm(&tr),
        finite: all_finite(&tr),
    })
}

/// `force-step` (f_r 50 → 100 N at 4 s, → 80 N at 8 s), with or without set-point shaping.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceStep {
    /// Largest true force over 4–8 s, N.
    pub peak: f64,
    /// `peak` over the f_r after the step (100 N).
    pub peak_ratio: f64,
    /// Samples from 4 s on with a controller bound or a torque limit active.
    pub saturated: usize,
    /// Every logged quantity finite.
    pub finite: bool,
}

impl ForceStep {
    /// The requirement with shaping on: peak at most 1.25 f_r after the step, no saturated
    /// sample from the step on, no NaN.
    pub fn meets(&self) -> bool {
        self.peak_ratio <= 1.25 && self.saturated == 0 && self.finite
    }
}

/// Runs `force-step`, with `controller.shaping = true` when `shaped`.
pub fn force_step(kind: StrategyKind, plant: PlantKind, shaped: bool) -> Result<ForceStep> {
    let ov: &[&str] = if shaped {
        &["controller.shaping=true"]
    } else {
        &[]
    };
    let tr = run_strategy(kind, &scenario("force-step", ov)?, plant)?;
    let (s, e) = (at(&tr, 4.0)?, at(&tr, 8.0)?);
    let f_r = tr.rows.get(s).map_or(f64::NAN, |r| r.f_r);
    let peak = max_over(&tr, s, e, |r| r.f_e);
    Ok(ForceStep {
        peak,
        peak_ratio: peak / f_r,
        saturated: tr
            .rows
            .get(s..)
            .unwrap_or_default()
            .iter()
            .filter(|r| r.saturated)
            .count(),
        finite: all_finite(&tr),
    })
}

/// The FOAIC fault scenarios of `tests/tests/faults.rs` (guarded FOAIC, plane gains, 12 N).
#[derive(Debug, Clone, PartialEq)]
pub struct Faults {
    /// `fault-nan-burst`: readings NaN (from 2 s, 10 ms), all of them rejected.
    pub nan_samples: usize,
    /// Every NaN reading rejected.
    pub nan_all_rejected: bool,
    /// `fault-nan-burst`: worst `|f_e − f_r| / f_r` over 3–5 s.
    pub nan_worst: f64,
    /// `fault-spike`: times of the readings 10× the true force, s.
    pub spikes: Vec<f64>,
    /// `fault-spike`: times of the rejected samples, s (must be the spikes').
    pub spike_rejected: Vec<f64>,
    /// `fault-spike`: worst relative error over 1–5 s.
    pub spike_worst: f64,
    /// `fault-contact-loss`: largest true force after 3 s (the surface back), N.
    pub contact_loss_peak: f64,
    /// `fault-contact-loss`: worst relative error over 4.5–5 s.
    pub contact_loss_worst: f64,
    /// `fault-stiffness-jump`: largest true force after the jump at 2 s, N.
    pub stiffness_peak: f64,
    /// `fault-stiffness-jump`: worst relative error over 3–5 s.
    pub stiffness_worst: f64,
    /// `fault-stiffness-jump`: a protective mode anywhere.
    pub stiffness_protective: bool,
    /// Noisy sensor (plane-constant + 0.2 N rms, 0.1 N bias, 2 % dropouts): rejected samples.
    pub noisy_rejected: usize,
    /// Noisy sensor: a protective mode anywhere.
    pub noisy_protective: bool,
    /// Noisy sensor: mean true force over 3–5 s, N.
    pub noisy_mean: f64,
    /// Every logged quantity finite in all five runs.
    pub finite: bool,
}

/// The contact-loss peak bound after 3 s, N: 12 N on the moved surface plus the jump
/// `k_e · 5 mm` = 25 N when the surface steps back toward the tool (physics, before any
/// controller can act) plus the one-sample reaction (0.1 N). The fault table's first wish of
/// 3 f_r = 36 N is below that jump.
pub const CONTACT_LOSS_PEAK_BOUND: f64 = 12.0 + 5000.0 * 0.005 + 0.1;

/// Spikes injected by `fault-spike`: one every 0.5 s from 1 s to the end (5 s), s.
pub fn spike_times() -> Vec<f64> {
    (0..9).map(|i| 1.0 + 0.5 * f64::from(i)).collect()
}

impl Faults {
    /// The requirement of scenario `i` (rows of the table: 0 NaN burst, 1 spikes, 2 contact
    /// loss, 3 stiffness jump, 4 noisy sensor); every run without NaN.
    pub fn meets(&self, i: usize) -> bool {
        let same_times = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
        };
        self.finite
            && match i {
                // 10 ms at T = 0.2 ms is 50 samples.
                0 => self.nan_samples == 50 && self.nan_all_rejected && self.nan_worst <= 0.05,
                1 => {
                    same_times(&self.spikes, &spike_times())
                        && same_times(&self.spike_rejected, &self.spikes)
                        && self.spike_worst <= 0.10
                }
                2 => {
                    self.contact_loss_peak <= CONTACT_LOSS_PEAK_BOUND
                        && self.contact_loss_worst <= 0.05
                }
                3 => !self.stiffness_protective && self.stiffness_worst <= 0.05,
                // 0.2 N noise against a 10 N jump limit: a 50-sigma event; the mean of 10 000
                // samples filtered by the loop within 0.05 N of f_r − bias.
                4 => {
                    self.noisy_rejected == 0
                        && !self.noisy_protective
                        && (self.noisy_mean - (12.0 - 0.1)).abs() < 0.05
                }
                _ => false,
            }
    }
}

/// The noisy-sensor variant of `plane-constant`: seeded 0.2 N rms noise, a 0.1 N bias and 2 %
/// dropouts (the reading repeated).
pub fn noisy_plane() -> Result<Scenario> {
    let base = scenario("plane-constant", &[])?;
    let text = format!(
        "{}\n[sensor]\nseed = 7\nnoise_std = 0.2\nbias = 0.1\ndropout_probability = 0.02\n",
        base.text
    );
    Ok(Scenario::from_toml(&text, "plane-constant + sensor")?)
}

/// Runs the five FOAIC fault scenarios on `plant`.
pub fn faults(plant: PlantKind) -> Result<Faults> {
    let run = |name: &str| -> Result<Trace> {
        let sc = scenario(name, &[])?;
        if !sc.file.controller.guard {
            return Err(anyhow!("{name}: the fault scenarios run behind the guard"));
        }
        run_strategy(StrategyKind::Foaic, &sc, plant)
    };
    let nan = run("fault-nan-burst")?;
    let spike = run("fault-spike")?;
    let loss = run("fault-contact-loss")?;
    let stiff = run("fault-stiffness-jump")?;
    let noisy = run_strategy(StrategyKind::Foaic, &noisy_plane()?, plant)?;
    let times = |tr: &Trace, f: &dyn Fn(&crate::experiment::Row) -> bool| -> Vec<f64> {
        tr.rows.iter().filter(|r| f(r)).map(|r| r.t).collect()
    };
    let jump = at(&stiff, 2.0)?;
    let noisy_late: Vec<f64> = noisy
        .rows
        .iter()
        .filter(|r| r.t >= 3.0)
        .map(|r| r.f_e)
        .collect();
    Ok(Faults {
        nan_samples: nan.rows.iter().filter(|r| r.f_meas.is_nan()).count(),
        nan_all_rejected: nan
            .rows
            .iter()
            .filter(|r| r.f_meas.is_nan())
            .all(|r| r.rejected),
        nan_worst: worst_rel_error(&nan, 3.0, 5.0),
        spikes: times(&spike, &|r| {
            r.f_e > 0.0 && (r.f_meas - 10.0 * r.f_e).abs() <= 1e-9 * r.f_meas
        }),
        spike_rejected: times(&spike, &|r| r.rejected),
        spike_worst: worst_rel_error(&spike, 1.0, 5.0),
        contact_loss_peak: loss
            .rows
            .iter()
            .filter(|r| r.t >= 3.0)
            .map(|r| r.f_e)
            .fold(0.0, f64::max),
        contact_loss_worst: worst_rel_error(&loss, 4.5, 5.0),
        stiffness_peak: max_over(&stiff, jump, stiff.rows.len(), |r| r.f_e),
        stiffness_worst: worst_rel_error(&stiff, 3.0, 5.0),
        stiffness_protective: stiff.rows.iter().any(|r| r.safe_state),
        noisy_rejected: noisy.rows.iter().filter(|r| r.rejected).count(),
        noisy_protective: noisy.rows.iter().any(|r| r.safe_state),
        noisy_mean: noisy_late.iter().sum::<f64>() / noisy_late.len() as f64,
        finite: [&nan, &spike, &loss, &stiff, &noisy]
            .iter()
            .all(|t| all_finite(t)),
    })
}
