//! The typed experiment layer: which built-in scenario ([`builtin`]), what drives the plant
//! ([`controller`]: the [`Controller`] trait and the in-process adapter), how a scenario and a
//! strategy choice become a controller ([`strategy`], the one builder), the one closed loop
//! ([`run()`]) and its barest ideal-plant form for tests ([`ideal`]), its record ([`trace`]), a strategy without its anti-windup for comparison
//! ([`unconditioned`]), the FOPID gain set ([`gains`]) and the stiffness range
//! the stability checks and the tuner share ([`stiffness`]).

pub mod builtin;
pub mod controller;
pub mod gains;
pub mod ideal;
pub mod run;
pub mod stiffness;
pub mod strategy;
pub mod trace;
pub mod unconditioned;

pub use builtin::{BuiltinScenario, PaperFigure, PaperTable};
pub use controller::{Controller, ControllerError, InProcess};
pub use gains::{Gains, LoopModel};
pub use ideal::{run_ideal_1d, IdealSample};
pub use run::{run, RunError};
pub use stiffness::StiffnessRange;
pub use strategy::{
    build, build_with, configs, run_choice, run_strategy, BoxedController, Choice, Configs,
    FoaicSections, RunOn, StrategyKind, UseController, FOAIC_SECTIONS,
};
pub use trace::{Row, Trace};
pub use unconditioned::Unconditioned;
