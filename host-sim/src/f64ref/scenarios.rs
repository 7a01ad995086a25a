//! The paper's Section 5 scenarios (Table 1's three robustness runs, and the four surfaces ×
//! constant/variable force of Section 5.2.2) written as [`ReferenceProblem`]s in this module's
//! own types, with the paper's common parameters and FOAIC gains.

use anyhow::{bail, Result};
use std::sync::Arc;

use super::oustaloup::OustaloupBand;
use super::problem::{
    Estimator, FopidGains, Impedance, IntegralRealization, Law, ReferenceProblem,
};
use super::signal::Signal;

/// The four strategies compared in the paper: the simulator's own enum (one list of strategies
/// and names for the simulator, the references and the fixtures).
pub use crate::controllers::StrategyKind;

/// Names of the eleven scenarios, in fixture order.
pub const SCENARIOS: [&str; 11] = [
    "stiffness-step",
    "position-step",
    "force-step",
    "plane-constant",
    "plane-variable",
    "incline-constant",
    "incline-variable",
    "sine-constant",
    "sine-variable",
    "complex-constant",
    "complex-variable",
];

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

/// FOAIC gains `(kp, ki, kd, λ, μ)` of Section 5.2.2 for a surface (`plane`, `incline`,
/// `sine`, `complex`); the robustness runs use the plane's.
pub fn foaic_gains(surface: &str) -> Result<FopidGains> {
    let (kp, ki, kd, lambda, mu) = match surface {
        "plane" => (0.85, 0.1, 0.3, 0.5, 0.8),
        "incline" => (0.95, 0.15, 0.3, 0.5, 0.8),
        "sine" => (0.9, 0.23, 0.25, 0.8, 0.8),
        "complex" => (0.96, 0.3, 0.3, 0.6, 0.8),
        other => bail!("unknown surface `{other}` (plane, incline, sine, complex)"),
    };
    Ok(FopidGains {
        kp,
        ki,
        kd,
        lambda,
        mu,
    })
}

/// The law of `kind` with the gains of `surface` (FOAIC: default band, `integral`).
pub fn law(kind: StrategyKind, surface: &str, integral: IntegralRealization) -> Result<Law> {
    Ok(match kind {
        StrategyKind::Cic => Law::Cic,
        StrategyKind::Aic => Law::Aic,
        StrategyKind::Vic => Law::Vic {
            sigma: VIC_SIGMA,
            period: VIC_PERIOD,
        },
        StrategyKind::Foaic => Law::Foaic {
            gains: foaic_gains(surface)?,
            band: OustaloupBand::default(),
            integral,
            derivative_rolloff: Some(FOAIC_DERIVATIVE_ROLLOFF),
            derivative_on_measurement: false,
        },
    })
}

/// The problem of scenario `name` for strategy `kind`, starting at rest at `x_r(0)`.
///
/// # Errors
/// An unknown scenario name.
pub fn problem(
    name: &str,
    kind: StrategyKind,
    integral: IntegralRealization,
) -> Result<ReferenceProblem> {
    let steps = |a: f64, b: f64, c: f64| Signal::Steps {
        times: vec![4.0, 8.0],
        values: vec![a, b, c],
    };
    let (surface, x_e, k_e, f_r, duration) = match name {
        "stiffness-step" => (
            "plane",
            Signal::Constant(0.3),
            steps(4000.0, 6000.0, 8000.0),
            Signal::Constant(100.0),
            12.0,
        ),
        "position-step" => (
            "plane",
            steps(0.3, 0.305, 0.315),
            Signal::Constant(5000.0),
            Signal::Constant(100.0),
            12.0,
        ),
        "force-step" => (
            "plane",
            Signal::Constant(0.3),
            Signal::Constant(5000.0),
            steps(50.0, 100.0, 80.0),
            12.0,
        ),
        _ => {
            let Some((surface, force)) = name.split_once('-') else {
                bail!("unknown scenario `{name}`");
            };
            let x_e = match surface {
                "plane" => Signal::Constant(0.3),
                "incline" => Signal::Ramp {
                    offset: 0.3,
                    rate: 0.05,
                },
                "sine" => Signal::Sine {
                    offset: 0.3,
                    amplitude: 0.01,
                    period: 7.0,
                },
                "complex" => Signal::Smooth(Arc::new(|t: f64| {
                    0.3 + 0.015 * t * (std::f64::consts::FRAC_PI_2 * t).sin() * (-t / 2.0).exp()
                })),
                _ => bail!("unknown scenario `{name}`"),
            };
            let f_r = match force {
                "constant" => Signal::Constant(12.0),
                // 12 + 3 sin(πt/3) = Sine with period 6 s.
                "variable" => Signal::Sine {
                    offset: 12.0,
                    amplitude: 3.0,
                    period: 6.0,
                },
                _ => bail!("unknown scenario `{name}`"),
            };
            (surface, x_e, Signal::Constant(5000.0), f_r, 5.0)
        }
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
        law: law(kind, surface, integral)?,
        x_e,
        k_e,
        f_r,
        duration,
        x0: None,
    })
}
