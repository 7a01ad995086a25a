//! The built-in scenarios as one enum: each carries its name, its TOML file (embedded from
//! `host-sim/scenarios/`), the paper surface whose FOAIC gains it uses, the paper figure that
//! shows it and the paper table that quotes it. Every list of scenarios in the simulator, the
//! report, the f64 references and the tests is a filter of [`BuiltinScenario::ALL`].

use crate::scenario::{Scenario, ScenarioError};
use foaic::paper::PaperSurface;

/// One of the built-in scenarios: the paper's Section 5 (Table 1's three robustness runs, the
/// four surfaces × constant and variable force of Section 5.2.2) and four sensor and contact
/// faults and the safety cases of `ROBUSTNESS.md`, which are not in the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum BuiltinScenario {
    /// Table 1: k_e steps 4000 → 6000 → 8000 N/m at 4 s and 8 s; f_r = 100 N.
    StiffnessStep,
    /// Table 1: x_e steps 0.3 → 0.305 → 0.315 m at 4 s and 8 s; f_r = 100 N.
    PositionStep,
    /// Table 1: f_r steps 50 → 100 → 80 N at 4 s and 8 s.
    ForceStep,
    /// Plane x_e = 0.3 m, f_r = 12 N.
    PlaneConstant,
    /// Plane, f_r = 12 + 3 sin(πt/3) N.
    PlaneVariable,
    /// Incline x_e = 0.3 + 0.05 t m, f_r = 12 N.
    InclineConstant,
    /// Incline, f_r = 12 + 3 sin(πt/3) N.
    InclineVariable,
    /// Sine x_e = 0.3 + 0.01 sin(2πt/7) m, f_r = 12 N.
    SineConstant,
    /// Sine, f_r = 12 + 3 sin(πt/3) N.
    SineVariable,
    /// Complex x_e = 0.3 + 0.015 t sin(πt/2) e^(−t/2) m, f_r = 12 N.
    ComplexConstant,
    /// Complex, f_r = 12 + 3 sin(πt/3) N.
    ComplexVariable,
    /// Plane, 12 N, a burst of NaN force readings.
    FaultNanBurst,
    /// Plane, 12 N, single-sample force spikes.
    FaultSpike,
    /// 20 000 N/m plane, 12 N, the surface jumps 20 mm toward the tool at 2 s (overload).
    FaultOverload,
    /// Plane, 12 N, sensor bias +1 N and noise 0.2 N rms, with the guard's tare.
    FaultSensorBias,
    /// Plane, 12 N, the sensor is silent for 10 ms at 2 s, then for 100 ms at 3 s.
    FaultDropout,
    /// Plane, 12 N, the surface steps 5 mm away at 2 s and back at 3 s.
    FaultContactLoss,
    /// Plane, 12 N, the stiffness jumps to 50 000 N/m at 2 s.
    FaultStiffnessJump,
}

/// A figure of the paper's Section 5 that the report redraws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PaperFigure {
    /// Fig. 8: the robustness runs of Table 1.
    Fig8,
    /// Fig. 9: the plane.
    Fig9,
    /// Fig. 10: the incline.
    Fig10,
    /// Fig. 11: the sinusoidal surface.
    Fig11,
    /// Fig. 12: the complex surface.
    Fig12,
}

/// A table of the paper's Section 5.2.2 (MAE, RMSE, MSE of eq. 45, constant force).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PaperTable {
    /// Table 2: the sinusoidal surface.
    Table2,
    /// Table 3: the complex surface.
    Table3,
}

/// The four surfaces of Section 5.2.2, in the paper's order.
pub const PAPER_SURFACES: [PaperSurface; 4] = [
    PaperSurface::Plane,
    PaperSurface::Incline,
    PaperSurface::Sine,
    PaperSurface::Complex,
];

/// The short name of a paper surface (`plane`, `incline`, `sine`, `complex`).
pub const fn surface_name(surface: PaperSurface) -> &'static str {
    match surface {
        PaperSurface::Plane => "plane",
        PaperSurface::Incline => "incline",
        PaperSurface::Sine => "sine",
        PaperSurface::Complex => "complex",
    }
}

impl BuiltinScenario {
    /// Every built-in scenario, in the order `foaic-sim list` shows them.
    pub const ALL: [Self; 18] = [
        Self::StiffnessStep,
        Self::PositionStep,
        Self::ForceStep,
        Self::PlaneConstant,
        Self::PlaneVariable,
        Self::InclineConstant,
        Self::InclineVariable,
        Self::SineConstant,
        Self::SineVariable,
        Self::ComplexConstant,
        Self::ComplexVariable,
        Self::FaultNanBurst,
        Self::FaultSpike,
        Self::FaultOverload,
        Self::FaultSensorBias,
        Self::FaultDropout,
        Self::FaultContactLoss,
        Self::FaultStiffnessJump,
    ];

    /// The eleven scenarios of the paper's Section 5 (those with a [`figure`](Self::figure)),
    /// in the order of [`ALL`](Self::ALL): the fixture order of the f64 references.
    pub fn paper() -> impl Iterator<Item = Self> {
        Self::ALL.into_iter().filter(|s| s.figure().is_some())
    }

    /// The name (`foaic-sim run --scenario NAME`, CSV, fixture files).
    pub const fn name(self) -> &'static str {
        match self {
            Self::StiffnessStep => "stiffness-step",
            Self::PositionStep => "position-step",
            Self::ForceStep => "force-step",
            Self::PlaneConstant => "plane-constant",
            Self::PlaneVariable => "plane-variable",
            Self::InclineConstant => "incline-constant",
            Self::InclineVariable => "incline-variable",
            Self::SineConstant => "sine-constant",
            Self::SineVariable => "sine-variable",
            Self::ComplexConstant => "complex-constant",
            Self::ComplexVariable => "complex-variable",
            Self::FaultNanBurst => "fault-nan-burst",
            Self::FaultSpike => "fault-spike",
            Self::FaultOverload => "fault-overload",
            Self::FaultSensorBias => "fault-sensor-bias",
            Self::FaultDropout => "fault-dropout",
            Self::FaultContactLoss => "fault-contact-loss",
            Self::FaultStiffnessJump => "fault-stiffness-jump",
        }
    }

    /// The scenario's TOML text.
    pub const fn toml(self) -> &'static str {
        match self {
            Self::StiffnessStep => include_str!("../../scenarios/stiffness-step.toml"),
            Self::PositionStep => include_str!("../../scenarios/position-step.toml"),
            Self::ForceStep => include_str!("../../scenarios/force-step.toml"),
            Self::PlaneConstant => include_str!("../../scenarios/plane-constant.toml"),
            Self::PlaneVariable => include_str!("../../scenarios/plane-variable.toml"),
            Self::InclineConstant => include_str!("../../scenarios/incline-constant.toml"),
            Self::InclineVariable => include_str!("../../scenarios/incline-variable.toml"),
            Self::SineConstant => include_str!("../../scenarios/sine-constant.toml"),
            Self::SineVariable => include_str!("../../scenarios/sine-variable.toml"),
            Self::ComplexConstant => include_str!("../../scenarios/complex-constant.toml"),
            Self::ComplexVariable => include_str!("../../scenarios/complex-variable.toml"),
            Self::FaultNanBurst => include_str!("../../scenarios/fault-nan-burst.toml"),
            Self::FaultSpike => include_str!("../../scenarios/fault-spike.toml"),
            Self::FaultOverload => include_str!("../../scenarios/fault-overload.toml"),
            Self::FaultSensorBias => include_str!("../../scenarios/fault-sensor-bias.toml"),
            Self::FaultDropout => include_str!("../../scenarios/fault-dropout.toml"),
            Self::FaultContactLoss => include_str!("../../scenarios/fault-contact-loss.toml"),
            Self::FaultStiffnessJump => include_str!("../../scenarios/fault-stiffness-jump.toml"),
        }
    }

    /// The paper surface whose FOAIC gains the scenario's TOML holds: its own surface for
    /// Section 5.2.2; the plane for Table 1's runs (the paper gives no gains for Section 5.2.1)
    /// and for the faults (all on the plane).
    pub const fn surface(self) -> PaperSurface {
        match self {
            Self::InclineConstant | Self::InclineVariable => PaperSurface::Incline,
            Self::SineConstant | Self::SineVariable => PaperSurface::Sine,
            Self::ComplexConstant | Self::ComplexVariable => PaperSurface::Complex,
            Self::StiffnessStep
            | Self::PositionStep
            | Self::ForceStep
            | Self::PlaneConstant
            | Self::PlaneVariable
            | Self::FaultNanBurst
            | Self::FaultSpike
            | Self::FaultOverload
            | Self::FaultSensorBias
            | Self::FaultDropout
            | Self::FaultContactLoss
            | Self::FaultStiffnessJump => PaperSurface::Plane,
        }
    }

    /// The paper figure that shows this scenario (`None`: not in the paper).
    pub const fn figure(self) -> Option<PaperFigure> {
        match self {
            Self::StiffnessStep | Self::PositionStep | Self::ForceStep => Some(PaperFigure::Fig8),
            Self::PlaneConstant | Self::PlaneVariable => Some(PaperFigure::Fig9),
            Self::InclineConstant | Self::InclineVariable => Some(PaperFigure::Fig10),
            Self::SineConstant | Self::SineVariable => Some(PaperFigure::Fig11),
            Self::ComplexConstant | Self::ComplexVariable => Some(PaperFigure::Fig12),
            Self::FaultNanBurst
            | Self::FaultSpike
            | Self::FaultOverload
            | Self::FaultSensorBias
            | Self::FaultDropout
            | Self::FaultContactLoss
            | Self::FaultStiffnessJump => None,
        }
    }

    /// The paper table that quotes this scenario's metrics (`None`: no table does).
    pub const fn table(self) -> Option<PaperTable> {
        match self {
            Self::SineConstant => Some(PaperTable::Table2),
            Self::ComplexConstant => Some(PaperTable::Table3),
            Self::StiffnessStep
            | Self::PositionStep
            | Self::ForceStep
            | Self::PlaneConstant
            | Self::PlaneVariable
            | Self::InclineConstant
            | Self::InclineVariable
            | Self::SineVariable
            | Self::ComplexVariable
            | Self::FaultNanBurst
            | Self::FaultSpike
            | Self::FaultOverload
            | Self::FaultSensorBias
            | Self::FaultDropout
            | Self::FaultContactLoss
            | Self::FaultStiffnessJump => None,
        }
    }

    /// The built-in scenario called `name`, if there is one.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Parses and validates the scenario (origin `builtin:NAME`).
    ///
    /// # Errors
    /// The embedded TOML does not validate (a test loads every built-in).
    pub fn load(self) -> Result<Scenario, ScenarioError> {
        Scenario::from_toml(self.toml(), &format!("builtin:{}", self.name()))
    }
}

impl std::fmt::Display for BuiltinScenario {
    /// The [`name`](Self::name).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl PaperFigure {
    /// Every figure, in the paper's order.
    pub const ALL: [Self; 5] = [
        Self::Fig8,
        Self::Fig9,
        Self::Fig10,
        Self::Fig11,
        Self::Fig12,
    ];

    /// The paper's label, `Fig. 8` … `Fig. 12`.
    pub const fn label(self) -> &'static str {
        match self {
            Self::Fig8 => "Fig. 8",
            Self::Fig9 => "Fig. 9",
            Self::Fig10 => "Fig. 10",
            Self::Fig11 => "Fig. 11",
            Self::Fig12 => "Fig. 12",
        }
    }

    /// The stem of the redrawn figure's file name.
    pub const fn stem(self) -> &'static str {
        match self {
            Self::Fig8 => "fig08-robustness",
            Self::Fig9 => "fig09-plane",
            Self::Fig10 => "fig10-incline",
            Self::Fig11 => "fig11-sine",
            Self::Fig12 => "fig12-complex",
        }
    }

    /// The scenarios the figure shows, in the paper's panel order ((a), (b), …): Fig. 8's
    /// panels are stiffness, desired force, surface position; the others constant, then
    /// variable force.
    pub const fn scenarios(self) -> &'static [BuiltinScenario] {
        use BuiltinScenario as B;
        match self {
            Self::Fig8 => &[B::StiffnessStep, B::ForceStep, B::PositionStep],
            Self::Fig9 => &[B::PlaneConstant, B::PlaneVariable],
            Self::Fig10 => &[B::InclineConstant, B::InclineVariable],
            Self::Fig11 => &[B::SineConstant, B::SineVariable],
            Self::Fig12 => &[B::ComplexConstant, B::ComplexVariable],
        }
    }
}

impl PaperTable {
    /// Both tables, in the paper's order.
    pub const ALL: [Self; 2] = [Self::Table2, Self::Table3];

    /// The table's label with its surface, e.g. `Table 2 (sine surface)`.
    pub const fn label(self) -> &'static str {
        match self {
            Self::Table2 => "Table 2 (sine surface)",
            Self::Table3 => "Table 3 (complex surface)",
        }
    }

    /// The scenario whose metrics the table quotes.
    pub const fn scenario(self) -> BuiltinScenario {
        match self {
            Self::Table2 => BuiltinScenario::SineConstant,
            Self::Table3 => BuiltinScenario::ComplexConstant,
        }
    }
}
