//! The choices the paper does not state, read from the code that ran.

use super::*;
use std::fmt::Write as _;

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    let fopid = paper::fopid(paper::PaperSurface::Sine);
    let est = paper::estimator();
    let imp = paper::impedance();
    let guard = paper::guard();
    let servo = ServoGains::default();
    let arm = crate::arm::ArmParams::lewis();
    md.push_str("## Choices the paper does not state\n\n");
    md.push_str(
        "Values read from the code that ran (`foaic::paper`, `foaic_sim` defaults and the built-in \
         scenarios); the reason for each is in the place named.\n\n| choice | value used | where it \
         comes from and why |\n|---|---|---|\n",
    );
    let rows: Vec<(String, String, String)> = vec![
        (
            "Oustaloup band".into(),
            format!("[{:e}, {:e}] rad/s (scenario keys `controller.omega_b`, `omega_h`)", fopid.omega_b, fopid.omega_h),
            "FOMCON's defaults; `foaic::paper` module docs; ripple figures in the root README".into(),
        ),
        (
            "Oustaloup order".into(),
            format!("N = {} sections per operator (`{}`)", experiment::FOAIC_SECTIONS, item!(experiment::FOAIC_SECTIONS)),
            "FOMCON's default; `foaic::paper`; N = 9 in [Sensitivity](#sensitivity-to-the-unstated-choices)".into(),
        ),
        (
            "Discretization".into(),
            "prewarped Tustin per first-order section, stored as distances from 1; impedance by exact zero-order hold".into(),
            "`foaic::fractional`, `foaic::impedance`; root README".into(),
        ),
        (
            "Integral realization".into(),
            format!("{:?}: (1/s)·s^(1−λ)", fopid.integral),
            "true integral action (the literal s^−λ has DC gain ω_b^−λ); root README, `foaic::fractional::integral`".into(),
        ),
        (
            "FOPID derivative roll-off".into(),
            format!("first order at {} rad/s (`controller.derivative_rolloff`)", paper::FOAIC_DERIVATIVE_ROLLOFF),
            "`foaic::paper::FOAIC_DERIVATIVE_ROLLOFF` (measured reasons there); scan in [Deviations](#deviations-over-10--and-their-causes)".into(),
        ),
        (
            "FOPID output limits".into(),
            format!("±{} N, with integral anti-windup", paper::FOPID_OUTPUT_LIMIT),
            "`foaic::paper::FOPID_OUTPUT_LIMIT`: binds only on a fault".into(),
        ),
        (
            "AIC law (ref. [20])".into(),
            "adaptive reference eq. 24 + plain impedance eq. 4 (u = Δf), k = 80".into(),
            "reconstruction, `foaic::strategy::Aic` docs".into(),
        ),
        (
            "VIC law (ref. [22]) and σ".into(),
            format!("Duan et al. (2018) variable damping in product form, k = 0, σ = {}", paper::VIC_SIGMA),
            "reconstruction, `foaic::strategy::Vic`; σ: `foaic::paper::VIC_SIGMA`; scan in [Deviations](#deviations-over-10--and-their-causes)".into(),
        ),
        (
            "CIC".into(),
            format!("k = {}, fixed reference from x̂_e(0), k̂_e(0)", paper::cic().impedance.k),
            "paper Fig. 9a (k_r = 0); `foaic::paper::cic`".into(),
        ),
        (
            "Estimator".into(),
            format!(
                "eq. 23's sign; projection k̂_e ∈ [{}, {}] N/m, x̂_e ∈ [{}, {}] m; no contact gating",
                est.k_e_bounds.0, est.k_e_bounds.1, est.x_e_bounds.0, est.x_e_bounds.1
            ),
            "eq. 25's printed sign diverges ([Eq. 25](#eq-25s-sign)); `foaic::paper::estimator`".into(),
        ),
        (
            "Impedance safety bounds".into(),
            format!("\\|Δx\\| ≤ {} m, \\|Δẋ\\| ≤ {} m/s", imp.max_displacement, imp.max_velocity),
            "`foaic::paper` module docs".into(),
        ),
        (
            "Arm (eq. 44)".into(),
            format!(
                "two-link, vertical plane: m1 = {} kg, m2 = {} kg point masses at the tips, l1 = {} m, l2 = {} m, g = {} m/s²; contact along x on the line y = {} m",
                arm.m1, arm.m2, arm.l1, arm.l2, arm.g, crate::plant::Y_HOLD
            ),
            "Lewis, Dawson & Abdallah (2004); `host-sim/README.md` (Plant)".into(),
        ),
        (
            "Inner loop".into(),
            format!(
                "task-space computed torque, ω_n = {} rad/s, ζ = {}, torque limits {} N·m, feed-forward ≤ {} m/s, {} servo updates per period",
                servo.omega_n, servo.zeta, servo.torque_limit[0], servo.max_feedforward_speed, servo.substeps
            ),
            "`host-sim/src/servo.rs` docs, `host-sim/README.md`".into(),
        ),
        (
            "Start position".into(),
            "at rest at x(0) = x_r(0) = x̂_e(0) + f_r(0)/k̂_e(0) (`approach_distance = 0`)".into(),
            format!("`{}`; 5 mm / 1 cm short in [Overshoots](#overshoots-and-mse-improvements)", item!(experiment::run)),
        ),
        (
            "Sensor model".into(),
            "ideal in every table scenario: no noise, bias, delay or dropouts (`[sensor]` defaults); metrics on the true force".into(),
            "`host-sim/src/sensor.rs`; noisy runs in ROBUSTNESS.md".into(),
        ),
        (
            "Contact model".into(),
            "unilateral spring f_e = k_e (x − x_e) for x > x_e, damping 0".into(),
            "paper eq. 6; `host-sim/src/contact.rs`".into(),
        ),
        (
            "Complex surface".into(),
            "x_e = 0.3 + 0.015 t sin(πt/2) e^(−t/2) m (the paper prints e^(−1/2t))".into(),
            "this reading reproduces Table 3's AIC and FOAIC rows (above)".into(),
        ),
        (
            "Robustness tests' controller".into(),
            "the plane's FOPID gains for Table 1's three scenarios".into(),
            "the paper gives no gains for Section 5.2.1; `host-sim/scenarios/stiffness-step.toml`".into(),
        ),
        (
            "Guard".into(),
            format!(
                "every strategy behind `foaic::guard::Guarded`: \\|f_e\\| ≤ {} N, ≤ {} N per sample, x ∈ [{}, {}] m, safe state after {} rejections",
                guard.force_limit, guard.max_force_step, guard.position_bounds.0, guard.position_bounds.1, guard.max_rejected
            ),
            "`foaic::paper::guard`, ROBUSTNESS.md".into(),
        ),
    ];
    for (c, v, w) in rows {
        let _ = writeln!(md, "| {c} | {v} | {w} |");
    }
    md.push('\n');
    // "this reading reproduces Table 3's AIC and FOAIC rows": every cell of both, both plants.
    let complex = PaperTable::Table3.scenario();
    let mut reproduced = true;
    for kind in [StrategyKind::Aic, StrategyKind::Foaic] {
        let paper = paper_metrics(complex, kind).unwrap_or([f64::NAN; 3]);
        for plant in PLANTS {
            let m = inp.metrics(BASE, complex, Controller::Strategy(kind), plant)?;
            reproduced &= metric_values(&m)
                .iter()
                .zip(paper)
                .all(|(&o, p)| agrees(o, p));
        }
    }
    md.claim(
        reproduced,
        "the complex surface as read reproduces Table 3's AIC and FOAIC rows: every cell within \
         AGREEMENT_PCT on both plants",
    );
    Ok(())
}
