//! The tuner's connection to the simulator: a scenario with other FOPID gains
//! ([`with_gains`]) or another stiffness ([`with_stiffness`]), FOAIC runs through
//! [`crate::controllers`] (exactly what `foaic-sim run --strategy foaic` simulates), optionally
//! with the environment estimator frozen ([`run_foaic`]), the [`Outcome`] of a trace, and
//! [`SimulatedCases`], the [`Evaluate`] whose every run is a full closed-loop simulation of one
//! scenario on one plant at one stiffness.

use crate::controllers::{self, StrategyKind, FOAIC_SECTIONS};
use crate::plant::PlantKind;
use crate::scenario::{DerivativeInputChoice, FopidSection, Scenario};
use crate::sim::{simulate, Trace};
use crate::tune::gains::{Gains, LoopModel};
use crate::tune::objective::{itae, Outcome};
use crate::tune::search::Evaluate;
use anyhow::{anyhow, Context, Result};
use foaic::guard::Guarded;
use foaic::strategy::{Foaic, FoaicOnMeasurement};
use foaic::Strategy;

/// The gains in `scenario`'s `[controller.fopid]`.
pub fn scenario_gains(scenario: &Scenario) -> Gains {
    let f = &scenario.file.controller.fopid;
    Gains {
        kp: f.kp,
        ki: f.ki,
        kd: f.kd,
        lambda: f.lambda,
        mu: f.mu,
    }
}

/// `scenario` with `[controller.fopid]` set to `gains` (the TOML text is left as loaded).
pub fn with_gains(scenario: &Scenario, gains: &Gains) -> Scenario {
    let mut s = scenario.clone();
    s.file.controller.fopid = FopidSection {
        kp: gains.kp,
        ki: gains.ki,
        kd: gains.kd,
        lambda: gains.lambda,
        mu: gains.mu,
    };
    s
}

/// Simulates FOAIC with `gains` through `scenario` on `plant`, as `foaic-sim run` would. With
/// `frozen_estimator` the environment estimates stay at their initial values (adaptation gated
/// by an unreachable contact threshold): the loop is then the linear one of Section 4.2 as long
/// as contact holds.
pub fn run_foaic(
    scenario: &Scenario,
    plant: PlantKind,
    gains: &Gains,
    frozen_estimator: bool,
) -> Result<Trace> {
    let s = with_gains(scenario, gains);
    if !frozen_estimator {
        return controllers::run(StrategyKind::Foaic, &s, plant);
    }
    let mut cfg = controllers::configs(&s);
    cfg.foaic.estimator.contact_threshold = Some(f32::MAX);
    let trace = match s.file.controller.derivative_input {
        None | Some(DerivativeInputChoice::Error) => {
            frozen_run(Foaic::<FOAIC_SECTIONS>::new(&cfg.foaic), &cfg, &s, plant)?
        }
        Some(DerivativeInputChoice::Measurement) => frozen_run(
            FoaicOnMeasurement::<FOAIC_SECTIONS>::new(&cfg.foaic),
            &cfg,
            &s,
            plant,
        )?,
    };
    trace.map_err(|e| anyhow!("scenario `{}` on {}: {e}", s.name(), plant.name()))
}

/// The frozen-estimator run of `ctl` (the core's verdict on the configuration first).
fn frozen_run<C: Strategy>(
    ctl: Result<C, foaic::ConfigError>,
    cfg: &controllers::Configs,
    s: &Scenario,
    plant: PlantKind,
) -> Result<std::result::Result<Trace, String>> {
    let ctl = ctl.map_err(|e| {
        anyhow!(
            "scenario file `{}`: FOAIC rejected by the core: {e}",
            s.origin
        )
    })?;
    Ok(if s.file.controller.guard {
        let g = Guarded::new(ctl, &cfg.guard)
            .map_err(|e| anyhow!("scenario file `{}`: guard rejected: {e}", s.origin))?;
        simulate(&g, "foaic (estimator frozen)", s, plant)
    } else {
        simulate(&ctl, "foaic (estimator frozen)", s, plant)
    })
}

/// `scenario` with its surface stiffness set to `k_e` (N/m) and its stiffness steps scaled by
/// the same factor; validated like a file.
pub fn with_stiffness(scenario: &Scenario, k_e: f64) -> Result<Scenario> {
    let mut file = scenario.file.clone();
    let factor = k_e / file.surface.stiffness;
    file.surface.stiffness = k_e;
    for s in &mut file.surface.stiffness_steps {
        s.value *= factor;
    }
    let text = toml::to_string(&file).context("re-serializing a scenario")?;
    Scenario::from_toml(&text, &format!("{} at k_e = {k_e} N/m", scenario.origin))
        .map_err(|e| anyhow!("{e}"))
}

/// The tuner's figures of a trace: MSE and overshoot as the simulator's metrics define them,
/// ITAE of f_e − f_r over the run, and the share of samples with a limit active.
pub fn outcome(trace: &Trace) -> Outcome {
    let m = trace.metrics();
    let t = trace.column(|r| r.t);
    let e = trace.column(|r| r.f_e - r.f_r);
    let saturated = trace.rows.iter().filter(|r| r.saturated).count();
    Outcome {
        mse: m.mse,
        itae: itae(&t, &e),
        overshoot_pct: m.overshoot_pct,
        contact_overshoot_pct: m.contact_overshoot_pct,
        saturated_fraction: saturated as f64 / trace.rows.len().max(1) as f64,
    }
}

/// One case: a scenario on a plant (at the stiffness the scenario holds).
#[derive(Debug, Clone)]
pub struct Case {
    /// Index of the scenario among those given (the case's group).
    pub group: usize,
    /// The scenario (stiffness already applied).
    pub scenario: Scenario,
    /// The plant.
    pub plant: PlantKind,
}

/// Cases evaluated by full closed-loop simulations.
#[derive(Debug, Clone)]
pub struct SimulatedCases {
    /// The cases.
    pub cases: Vec<Case>,
}

impl SimulatedCases {
    /// Every scenario of `scenarios` on `plant`, at each stiffness of `stiffness` (or at its own
    /// if `stiffness` is empty).
    pub fn new(scenarios: &[Scenario], plant: PlantKind, stiffness: &[f64]) -> Result<Self> {
        let mut cases = Vec::new();
        for (group, s) in scenarios.iter().enumerate() {
            if stiffness.is_empty() {
                cases.push(Case {
                    group,
                    scenario: s.clone(),
                    plant,
                });
            }
            for &k in stiffness {
                cases.push(Case {
                    group,
                    scenario: with_stiffness(s, k)?,
                    plant,
                });
            }
        }
        Ok(Self { cases })
    }

    fn case(&self, i: usize) -> Result<&Case> {
        self.cases
            .get(i)
            .ok_or_else(|| anyhow!("no case {i} (of {})", self.cases.len()))
    }
}

impl Evaluate for SimulatedCases {
    fn cases(&self) -> usize {
        self.cases.len()
    }

    fn case_name(&self, case: usize) -> String {
        self.case(case).map_or_else(
            |e| e.to_string(),
            |c| {
                format!(
                    "{} {} {:.0}",
                    c.scenario.name(),
                    c.plant.name(),
                    c.scenario.file.surface.stiffness
                )
            },
        )
    }

    fn loop_model(&self, case: usize) -> LoopModel {
        self.case(case).map_or(
            LoopModel {
                m: f64::NAN,
                b: f64::NAN,
                k: f64::NAN,
                derivative_rolloff: None,
            },
            |c| LoopModel::of(&c.scenario),
        )
    }

    fn stiffness(&self, case: usize) -> f64 {
        self.case(case)
            .map_or(f64::NAN, |c| c.scenario.file.surface.stiffness)
    }

    fn baseline(&self, case: usize) -> Gains {
        self.case(case).map_or(
            Gains {
                kp: f64::NAN,
                ki: f64::NAN,
                kd: f64::NAN,
                lambda: f64::NAN,
                mu: f64::NAN,
            },
            |c| scenario_gains(&c.scenario),
        )
    }

    fn group(&self, case: usize) -> usize {
        self.case(case).map_or(case, |c| c.group)
    }

    fn run(&self, case: usize, gains: &Gains) -> Result<Outcome> {
        let c = self.case(case)?;
        Ok(outcome(&run_foaic(&c.scenario, c.plant, gains, false)?))
    }
}
