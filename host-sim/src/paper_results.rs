//! The paper's quoted results, in one place: Tables 2 and 3, the overshoots and MSE
//! improvements its text quotes, its CIC incline error and stated damping, the figures it shows
//! and what its text says about them. Each constant cites where the paper states it; every
//! other number in `compare`'s summary and `REPRODUCTION.md` comes from a run.

use crate::experiment::{BuiltinScenario, PaperFigure, StrategyKind};

/// The paper's Tables 2 (sine) and 3 (complex): (scenario, strategy, MAE, RMSE, MSE).
pub const PAPER_TABLES: [(BuiltinScenario, StrategyKind, f64, f64, f64); 6] = [
    (
        BuiltinScenario::SineConstant,
        StrategyKind::Aic,
        0.0891,
        0.0963,
        0.0093,
    ),
    (
        BuiltinScenario::SineConstant,
        StrategyKind::Vic,
        0.0994,
        0.1094,
        0.0120,
    ),
    (
        BuiltinScenario::SineConstant,
        StrategyKind::Foaic,
        0.0742,
        0.0812,
        0.0066,
    ),
    (
        BuiltinScenario::ComplexConstant,
        StrategyKind::Aic,
        0.2527,
        0.2848,
        0.0811,
    ),
    (
        BuiltinScenario::ComplexConstant,
        StrategyKind::Vic,
        0.3041,
        0.3421,
        0.1170,
    ),
    (
        BuiltinScenario::ComplexConstant,
        StrategyKind::Foaic,
        0.1963,
        0.2201,
        0.0484,
    ),
];

/// Overshoots quoted by the paper (Section 5.2.2, text after Figs. 10, 11 and 12):
/// (scenario, AIC %, VIC %). FOAIC: "minimal" / "almost no" / "negligible" overshoot.
pub const PAPER_OVERSHOOTS: [(BuiltinScenario, f64, f64); 3] = [
    (BuiltinScenario::InclineConstant, 34.5, 25.6),
    (BuiltinScenario::SineConstant, 38.3, 33.4),
    (BuiltinScenario::ComplexConstant, 43.6, 39.2),
];

/// MSE improvements of FOAIC the paper's text claims (Section 5.2.2, after Tables 2 and 3):
/// (scenario, over AIC %, over VIC %). The Conclusions quote 29 % (not 26 %) for the sine/AIC pair.
pub const PAPER_IMPROVEMENTS: [(BuiltinScenario, f64, f64); 2] = [
    (BuiltinScenario::SineConstant, 26.0, 45.0),
    (BuiltinScenario::ComplexConstant, 40.3, 58.6),
];

/// The impedance damping the paper states for all four strategies (Section 5.2.2), N·s/m.
pub const PAPER_DAMPING: f64 = 300.0;

/// The paper's CIC force error on the incline (Section 5.2.2, after Fig. 10: "about 2N"), N.
pub const PAPER_CIC_INCLINE_ERROR: f64 = 2.0;

/// Surface speed of the incline, m/s (x_e = 0.3 + 0.05 t, Section 5.2.2).
pub const INCLINE_SPEED: f64 = 0.05;

/// What the paper's figure shows, as the report captions it.
pub const fn figure_caption(figure: PaperFigure) -> &'static str {
    match figure {
        PaperFigure::Fig8 => "robustness (Table 1): (a) stiffness 4000→6000→8000 N/m, (b) desired force 50→100→80 N, (c) surface position 0.3→0.305→0.315 m",
        PaperFigure::Fig9 => "plane: (a) constant force, (b) variable force, (c) position under constant force",
        PaperFigure::Fig10 => "inclined plane: (a) constant force, (b) variable force, (c) position under constant force",
        PaperFigure::Fig11 => "sinusoidal surface: (a) constant force, (b) variable force, (c) position under constant force",
        PaperFigure::Fig12 => "complex surface: (a) constant force, (b) variable force, (c) position under constant force",
    }
}

/// What the paper's text says about each constant-force figure (Section 5.2.2, after Figs.
/// 9–12), quoted.
pub const PAPER_FIGURE_CLAIMS: [(BuiltinScenario, &str); 4] = [
    (BuiltinScenario::PlaneConstant, "\"all four algorithms exhibit good force tracking performance with minimal overshoot, yet FOAIC demonstrates the fastest response speed\""),
    (BuiltinScenario::InclineConstant, "\"CIC exhibits a force tracking error of about 2N\"; AIC 34.5 %, VIC 25.6 %; \"FOAIC demonstrates minimal overshoot\", \"shorter time to reach a steady state\""),
    (BuiltinScenario::SineConstant, "\"CIC exhibits poor force tracking performance\"; AIC 38.3 %, VIC 33.4 %; \"FOAIC demonstrates almost no overshoot\""),
    (BuiltinScenario::ComplexConstant, "\"CIC still fails\"; AIC 43.6 %, VIC 39.2 %; FOAIC \"negligible overshoot and a shorter settling time\""),
];

/// The paper's MAE, RMSE and MSE of `kind` on `scenario` ([`PAPER_TABLES`]); `None` when no
/// table quotes that pair.
pub fn paper_metrics(scenario: BuiltinScenario, kind: StrategyKind) -> Option<[f64; 3]> {
    PAPER_TABLES
        .iter()
        .find(|r| r.0 == scenario && r.1 == kind)
        .map(|r| [r.2, r.3, r.4])
}

/// The paper's MAE of `kind` on `scenario`, NaN when no table quotes it (a NaN prints as —).
pub fn paper_mae(scenario: BuiltinScenario, kind: StrategyKind) -> f64 {
    paper_metrics(scenario, kind).map_or(f64::NAN, |[mae, _, _]| mae)
}
