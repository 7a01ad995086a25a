//! The strategies of the paper (CIC, AIC, VIC, FOAIC, and FOAIC with its derivative on the
//! measurement) built from a scenario's `[controller]` section on top of the core's
//! `foaic::paper` presets, optionally behind the core's input guard: [`configs`] gives the
//! core configurations, [`build_with`] the one controller for a [`Choice`] (the only place that
//! picks between `Foaic` and `FoaicOnMeasurement`, N = 5 or 9, guarded or not; [`build`] boxes
//! it), and [`run_choice`] / [`run_strategy`] run it through the closed loop.
//!
//! Mapping: the scenario's m, b, T, the estimator gains and initial estimates and the FOPID
//! gains, Oustaloup band and derivative roll-off override the preset values; the impedance
//! stiffness `k` applies to AIC and FOAIC, while CIC and VIC keep the preset `k = 0` (the paper's
//! CIC uses k_r = 0, Fig. 9a; the VIC reconstruction of Duan et al. has no stiffness along the
//! contact axis). Everything the scenario does not state (safety bounds, estimator projection,
//! FOPID output limits, the derivative roll-off and VIC σ unless set, guard limits) comes from
//! `foaic::paper`. FOAIC uses N = 5 sections per fractional operator (`Foaic<5>`) unless a
//! [`Choice`] asks for 9.

use super::controller::{Controller, InProcess};
use super::run::{run, RunError};
use super::trace::Trace;
use super::unconditioned::Unconditioned;
use crate::plant::PlantKind;
use crate::scenario::{DerivativeInputChoice, IntegralChoice, Rolloff, Scenario};
use anyhow::{anyhow, Result};
use foaic::estimator::EstimatorConfig;
use foaic::guard::{GuardConfig, Guarded};
use foaic::impedance::ImpedanceConfig;
use foaic::paper;
use foaic::strategy::{
    Aic, AicConfig, Cic, CicConfig, Foaic, FoaicConfig, FoaicOnMeasurement, Vic, VicConfig,
};
use foaic::{ConfigError, FopidConfig, IntegralRealization, Strategy};

/// Oustaloup sections per fractional operator in the simulator.
pub const FOAIC_SECTIONS: usize = 5;

/// One of the four strategies compared in the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum StrategyKind {
    /// Classical impedance control with a fixed reference (Section 3.1).
    Cic,
    /// Adaptive impedance control: estimated reference, plain impedance (Section 3.2).
    Aic,
    /// Adaptive variable impedance control (the core's reconstruction of the paper's reference 22).
    Vic,
    /// Fractional-order PID adaptive impedance control (Section 4, eq. 37).
    Foaic,
}

impl StrategyKind {
    /// All four, in the paper's order.
    pub const ALL: [Self; 4] = [Self::Cic, Self::Aic, Self::Vic, Self::Foaic];

    /// The CLI / CSV name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Cic => "cic",
            Self::Aic => "aic",
            Self::Vic => "vic",
            Self::Foaic => "foaic",
        }
    }
}

/// The configurations of the four strategies and the guard for one scenario.
#[derive(Debug, Clone, Copy)]
pub struct Configs {
    /// CIC.
    pub cic: CicConfig,
    /// AIC.
    pub aic: AicConfig,
    /// VIC.
    pub vic: VicConfig,
    /// FOAIC.
    pub foaic: FoaicConfig,
    /// The input guard (used when the scenario's `controller.guard` is true).
    pub guard: GuardConfig,
}

/// Builds the configurations of `scenario` (see the module documentation for the mapping).
pub fn configs(scenario: &Scenario) -> Configs {
    let c = &scenario.file.controller;
    let t = scenario.file.sample_period as f32;
    let impedance = ImpedanceConfig {
        m: c.m as f32,
        b: c.b as f32,
        k: c.k as f32,
        sample_period: t,
        ..paper::impedance()
    };
    let estimator = EstimatorConfig {
        eta1: c.eta1 as f32,
        eta2: c.eta2 as f32,
        k_e_hat0: c.k_e_hat0 as f32,
        x_e_hat0: c.x_e_hat0 as f32,
        sample_period: t,
        ..paper::estimator()
    };
    let preset = paper::fopid(paper::PaperSurface::Plane);
    let fopid = FopidConfig {
        kp: c.fopid.kp as f32,
        ki: c.fopid.ki as f32,
        kd: c.fopid.kd as f32,
        lambda: c.fopid.lambda as f32,
        mu: c.fopid.mu as f32,
        omega_b: c.omega_b as f32,
        omega_h: c.omega_h as f32,
        sample_period: t,
        derivative_rolloff: match &c.derivative_rolloff {
            None => preset.derivative_rolloff,
            Some(Rolloff::Corner(w)) => Some(*w as f32),
            Some(Rolloff::Off(_)) => None,
        },
        integral: match c.integral {
            None => preset.integral,
            Some(IntegralChoice::Literal) => IntegralRealization::Literal,
            Some(IntegralChoice::Split) => IntegralRealization::Split,
        },
        ..preset
    };
    let cic_preset = paper::cic();
    let vic_preset = paper::vic();
    Configs {
        cic: CicConfig {
            impedance: ImpedanceConfig {
                k: cic_preset.impedance.k,
                ..impedance
            },
            k_e_hat: c.k_e_hat0 as f32,
            x_e_hat: c.x_e_hat0 as f32,
        },
        aic: AicConfig {
            impedance,
            estimator,
        },
        vic: VicConfig {
            impedance: ImpedanceConfig {
                k: vic_preset.impedance.k,
                ..impedance
            },
            estimator,
            sigma: c.vic_sigma.map_or(vic_preset.sigma, |s| s as f32),
            ..vic_preset
        },
        foaic: FoaicConfig {
            impedance,
            estimator,
            fopid,
        },
        guard: GuardConfig {
            sample_period: t,
            shaping: c.shaping_config(),
            tare: c.tare.then(paper::tare),
            force_low_pass: c.force_low_pass.map(|w| w as f32),
            ..paper::guard()
        },
    }
}

fn rejected(scenario: &Scenario, kind: StrategyKind, e: ConfigError) -> anyhow::Error {
    anyhow!(
        "scenario file `{}`: the {} configuration was rejected by the core: field `{}`: {e}",
        scenario.origin,
        kind.name(),
        e.field()
    )
}

/// Oustaloup sections per fractional operator of a FOAIC build.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FoaicSections {
    /// N = [`FOAIC_SECTIONS`] (5), the simulator's default.
    Five,
    /// N = 9 (Xue's FOTF default), for the report's sensitivity rows.
    Nine,
}

/// Which controller to build: the strategy and the options a scenario file sets for it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Choice {
    /// The strategy.
    pub kind: StrategyKind,
    /// What FOAIC's derivative acts on (ignored by the other strategies).
    pub derivative_input: DerivativeInputChoice,
    /// FOAIC's Oustaloup sections (ignored by the other strategies).
    pub sections: FoaicSections,
    /// Behind the core's input guard.
    pub guarded: bool,
    /// Conditioned on the commands the guard's shaping limited (the anti-windup of
    /// `foaic::strategy::conditioning`); false only to measure it ([`Unconditioned`]). No
    /// effect unguarded or without shaping.
    pub conditioned: bool,
}

impl Choice {
    /// `kind` as `scenario` asks for it: its `controller.derivative_input` (default: the
    /// error, the paper's) and `controller.guard`, N = 5, conditioned.
    pub fn of(scenario: &Scenario, kind: StrategyKind) -> Self {
        let c = &scenario.file.controller;
        Self {
            kind,
            derivative_input: c.derivative_input.unwrap_or(DerivativeInputChoice::Error),
            sections: FoaicSections::Five,
            guarded: c.guard,
            conditioned: true,
        }
    }
}

/// What to do with a freshly built controller, generic over its concrete type: [`build_with`]
/// hands the controller to [`UseController::apply`], so the closed loop is compiled for each
/// strategy (no dynamic dispatch per step), while [`build`] boxes it for callers that keep it.
pub trait UseController {
    /// What `apply` returns.
    type Output;
    /// Uses `controller`.
    fn apply<C: Controller + Send + 'static>(self, controller: C) -> Self::Output;
}

/// A controller built by [`build`]: any of the in-process strategies, boxed once per run.
pub type BoxedController = Box<dyn Controller + Send>;

/// [`UseController`] that boxes the controller.
struct Boxing;

impl UseController for Boxing {
    type Output = BoxedController;
    fn apply<C: Controller + Send + 'static>(self, controller: C) -> BoxedController {
        Box::new(controller)
    }
}

/// [`UseController`] that runs the controller through the closed loop ([`run`]).
#[derive(Debug, Clone, Copy)]
pub struct RunOn<'a> {
    /// The trace's controller label.
    pub label: &'a str,
    /// The scenario.
    pub scenario: &'a Scenario,
    /// The plant.
    pub plant: PlantKind,
}

impl UseController for RunOn<'_> {
    type Output = Result<Trace, RunError>;
    fn apply<C: Controller + Send + 'static>(self, mut controller: C) -> Self::Output {
        run(&mut controller, self.label, self.scenario, self.plant)
    }
}

/// `strategy` in process, behind the guard `guard` if given (without its anti-windup unless
/// `conditioned`), handed to `user`.
fn in_process<S, U>(
    strategy: S,
    guard: Option<&GuardConfig>,
    conditioned: bool,
    user: U,
) -> Result<U::Output, ConfigError>
where
    S: Strategy + Send + 'static,
    S::State: Send,
    U: UseController,
{
    Ok(match guard {
        Some(g) if conditioned => user.apply(InProcess::new(Guarded::new(strategy, g)?)),
        Some(g) => user.apply(InProcess::new(Guarded::new(Unconditioned(strategy), g)?)),
        None => user.apply(InProcess::new(strategy)),
    })
}

/// Builds the controller `choice` with the configurations `cfg` (usually [`configs`] of
/// `scenario`, possibly edited: another estimator law, a frozen estimator) and hands it to
/// `user`. The one place that picks the strategy type: CIC, AIC, VIC, `Foaic` or
/// `FoaicOnMeasurement` with N = 5 or 9, guarded or not. `scenario` names the file in errors.
///
/// # Errors
/// The core rejects a configuration; the message names the scenario file, the strategy and
/// the field.
pub fn build_with<U: UseController>(
    scenario: &Scenario,
    cfg: &Configs,
    choice: Choice,
    user: U,
) -> Result<U::Output> {
    let guard = choice.guarded.then_some(&cfg.guard);
    let on = choice.conditioned;
    let built = match choice.kind {
        StrategyKind::Cic => Cic::new(&cfg.cic).and_then(|s| in_process(s, guard, on, user)),
        StrategyKind::Aic => Aic::new(&cfg.aic).and_then(|s| in_process(s, guard, on, user)),
        StrategyKind::Vic => Vic::new(&cfg.vic).and_then(|s| in_process(s, guard, on, user)),
        StrategyKind::Foaic => match (choice.derivative_input, choice.sections) {
            (DerivativeInputChoice::Error, FoaicSections::Five) => {
                Foaic::<FOAIC_SECTIONS>::new(&cfg.foaic)
                    .and_then(|s| in_process(s, guard, on, user))
            }
            (DerivativeInputChoice::Error, FoaicSections::Nine) => {
                Foaic::<9>::new(&cfg.foaic).and_then(|s| in_process(s, guard, on, user))
            }
            (DerivativeInputChoice::Measurement, FoaicSections::Five) => {
                FoaicOnMeasurement::<FOAIC_SECTIONS>::new(&cfg.foaic)
                    .and_then(|s| in_process(s, guard, on, user))
            }
            (DerivativeInputChoice::Measurement, FoaicSections::Nine) => {
                FoaicOnMeasurement::<9>::new(&cfg.foaic)
                    .and_then(|s| in_process(s, guard, on, user))
            }
        },
    };
    built.map_err(|e| rejected(scenario, choice.kind, e))
}

/// The controller `choice` with the configurations `cfg`, boxed ([`build_with`]): for callers
/// that keep the controller (the Python package, tests).
///
/// # Errors
/// As [`build_with`].
pub fn build(scenario: &Scenario, cfg: &Configs, choice: Choice) -> Result<BoxedController> {
    build_with(scenario, cfg, choice, Boxing)
}

/// Builds `choice` with `cfg` and runs it through `scenario` on `plant`, the trace labelled
/// `label` ([`build_with`] and [`run`]; compiled per strategy).
///
/// # Errors
/// A configuration the core rejects, or a [`RunError`] (kept as the source, so a caller can
/// downcast to it for the partial trace).
pub fn run_choice(
    scenario: &Scenario,
    cfg: &Configs,
    choice: Choice,
    label: &str,
    plant: PlantKind,
) -> Result<Trace> {
    let on = RunOn {
        label,
        scenario,
        plant,
    };
    Ok(build_with(scenario, cfg, choice, on)??)
}

/// Runs strategy `kind` through `scenario` on `plant`, as the scenario asks for it
/// ([`Choice::of`], [`configs`]); the trace is labelled with the strategy's name.
///
/// # Errors
/// As [`run_choice`].
pub fn run_strategy(kind: StrategyKind, scenario: &Scenario, plant: PlantKind) -> Result<Trace> {
    run_choice(
        scenario,
        &configs(scenario),
        Choice::of(scenario, kind),
        kind.name(),
        plant,
    )
}
