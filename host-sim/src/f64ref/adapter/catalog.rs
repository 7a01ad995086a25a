//! The paper's Section 5 scenarios (Table 1's three robustness runs, and the four surfaces ×
//! constant/variable force of Section 5.2.2) written as [`ReferenceProblem`]s in this module's
//! own types, with the paper's common parameters and FOAIC gains.

use crate::experiment::BuiltinScenario;
use anyhow::{bail, Result};
use foaic::paper::PaperSurface;
use std::sync::Arc;

use crate::f64ref::oustaloup::OustaloupBand;
use crate::f64ref::problem::{
    Estimator, FopidGains, Impedance, IntegralRealization, Law, ReferenceProblem,
};
use crate::f64ref::signal::Signal;

use crate::experiment::StrategyKind;

/// Common impedance of Section 5.2.2: `m = 0.15`, `b = 300`, `k = 80`.
pub const IMPEDANCE: Impedance = Impedance {
    m: 0.15,
    b: 300.0,
    k: 80.0,
};

/// Common estimator of Section 5.2.2: `x̂_e(0) = 0.295 m`, `k̂_e(0) = 4500 N/m`, `η1 = 75`,
/// `η2 = 13`.
pub const ESTIMATOR: Estimator = Estimator {
    x_e0: 0.295,
    k_e0: 4500.0,
    eta1: 75.0,
    eta2: 13.0,
};

/// VIC's adaptation rate `σ` (per sample). A reconstruction (the paper gives none): the value
/// of the core's `foaic::paper::VIC_SIGMA`, whose reason is written there. Restated here, not
/// imported, so the reference stays independent of the core; the conformance tests check the
/// two agree.
pub const VIC_SIGMA: f64 = 1e-3;
/// Corner of the first-order roll-off on FOAIC's derivative term, rad/s: not in the paper; the
/// core's `foaic::paper::FOAIC_DERIVATIVE_ROLLOFF` (its reasons are written there), restated.
pub const FOAIC_DERIVATIVE_ROLLOFF: f64 = 100.0;

/// The sample period of VIC's discrete law, s (the paper's step, 0.2 ms).
pub const VIC_PERIOD: f64 = 2e-4;

/// FOAIC gains `(kp, ki, kd, λ, μ)` of Section 5.2.2 for a surface (restated from the paper,
/// not imported from the core; the robustness runs use the plane's).
pub fn foaic_gains(surface: PaperSurface) -> FopidGains {
    let (kp, ki, kd, lambda, mu) = match surface {
        PaperSurface::Plane => (0.85, 0.1, 0.3, 0.5, 0.8),
        PaperSurface::Incline => (0.95, 0.15, 0.3, 0.5, 0.8),
        PaperSurface::Sine => (0.9, 0.23, 0.25, 0.8, 0.8),
        PaperSurface::Complex => (0.96, 0.3, 0.3, 0.6, 0.8),
    };
    FopidGains {
        kp,
        ki,
        kd,
        lambda,
        mu,
    }
}

/// The law of `kind` with the gains of `surface` (FOAIC: default band, `integral`).
pub fn law(kind: StrategyKind, surface: PaperSurface, integral: IntegralRealization) -> Law {
    match kind {
        StrategyKind::Cic => Law::Cic,
        StrategyKind::Aic => Law::Aic,
        StrategyKind::Vic => Law::Vic {
            sigma: VIC_SIGMA,
            period: VIC_PERIOD,
        },
        StrategyKind::Foaic => Law::Foaic {
            gains: foaic_gains(surface),
            band: OustaloupBand::default(),
            integral,
            derivative_rolloff: Some(FOAIC_DERIVATIVE_ROLLOFF),
            derivative_on_measurement: false,
        },
    }
}

/// The surface position x_e(t) of Section 5.2.2 for `surface`, m.
fn surface_position(surface: PaperSurface) -> Signal {
    match surface {
        PaperSurface::Plane => Signal::Constant(0.3),
        PaperSurface::Incline => Signal::Ramp {
            offset: 0.3,
            rate: 0.05,
        },
        PaperSurface::Sine => Signal::Sine {
            offset: 0.3,
            amplitude: 0.01,
            period: 7.0,
        },
        PaperSurface::Complex => Signal::Smooth(Arc::new(|t: f64| {
            0.3 + 0.015 * t * (std::f64::consts::FRAC_PI_2 * t).sin() * (-t / 2.0).exp()
        })),
    }
}

/// The problem of `scenario` for strategy `kind`, starting at rest at `x_r(0)`.
///
/// # Errors
/// A scenario that is not one of the paper's eleven ([`BuiltinScenario::paper`]): the faults
/// have no reference.
pub fn problem(
    scenario: BuiltinScenario,
    kind: StrategyKind,
    integral: IntegralRealization,
) -> Result<ReferenceProblem> {
    use BuiltinScenario as B;
    let steps = |a: f64, b: f64, c: f64| Signal::Steps {
        times: vec![4.0, 8.0],
        values: vec![a, b, c],
    };
    let constant_force = Signal::Constant(12.0);
    // 12 + 3 sin(πt/3) = Sine with period 6 s.
    let variable_force = Signal::Sine {
        offset: 12.0,
        amplitude: 3.0,
        period: 6.0,
    };
    let on_surface = |force: Signal| {
        (
            surface_position(scenario.surface()),
            Signal::Constant(5000.0),
            force,
            5.0,
        )
    };
    let (x_e, k_e, f_r, duration) = match scenario {
        B::StiffnessStep => (
            Signal::Constant(0.3),
            steps(4000.0, 6000.0, 8000.0),
            Signal::Constant(100.0),
            12.0,
        ),
        B::PositionStep => (
            steps(0.3, 0.305, 0.315),
            Signal::Constant(5000.0),
            Signal::Constant(100.0),
            12.0,
        ),
        B::ForceStep => (
            Signal::Constant(0.3),
            Signal::Constant(5000.0),
            steps(50.0, 100.0, 80.0),
            12.0,
        ),
        B::PlaneConstant | B::InclineConstant | B::SineConstant | B::ComplexConstant => {
            on_surface(constant_force)
        }
        B::PlaneVariable | B::InclineVariable | B::SineVariable | B::ComplexVariable => {
            on_surface(variable_force)
        }
        B::FaultNanBurst
        | B::FaultSpike
        | B::FaultOverload
        | B::FaultSensorBias
        | B::FaultDropout
        | B::FaultContactLoss
        | B::FaultStiffnessJump => bail!(
            "scenario `{}` is not in the paper's Section 5: the f64 references hold only its eleven",
            scenario.name()
        ),
    };
    // CIC runs with k = 0, as the paper's Fig. 9a ("when the parameter k_r of CIC is set to 0,
    // CIC achieves excellent force tracking") and the core's `foaic::paper::cic`; VIC's law
    // sets k = 0 itself.
    let impedance = match kind {
        StrategyKind::Cic => Impedance {
            k: 0.0,
            ..IMPEDANCE
        },
        _ => IMPEDANCE,
    };
    Ok(ReferenceProblem {
        impedance,
        estimator: ESTIMATOR,
        law: law(kind, scenario.surface(), integral),
        x_e,
        k_e,
        f_r,
        duration,
        x0: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::f64ref::solve::{solve, SolverSettings};

    #[test]
    fn tolerance_is_converged() -> Result<()> {
        // The solver's fixture tolerance (rtol 1e-10) against two decades tighter, on a moving
        // surface with a contact event, for the plain and the fractional law (here rather than
        // in `solve`, which knows no scenario).
        for kind in [StrategyKind::Aic, StrategyKind::Foaic] {
            let mut p = problem(
                BuiltinScenario::SineConstant,
                kind,
                IntegralRealization::Split,
            )?;
            p.duration = 1.0;
            let a = solve(&p, SolverSettings::default())?;
            let tight = SolverSettings {
                rtol: 1e-12,
                atol: 1e-14,
                ..SolverSettings::default()
            };
            let b = solve(&p, tight)?;
            let worst = a.max_force_distance(&b);
            println!(
                "{}: max |f_e(1e-10) - f_e(1e-12)| = {worst:.2e} N",
                kind.name()
            );
            // 1e-7 N is 1e-6 of the tightest tolerance of tolerances.toml (60 mN).
            assert!(worst < 1e-7, "{}: {worst:e} N", kind.name());
            assert_eq!(a.contact_events.len(), 1);
        }
        Ok(())
    }
}
