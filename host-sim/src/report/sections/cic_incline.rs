//! CIC on the incline: the scan of the impedance damping b.

use super::*;
use std::fmt::Write as _;

/// CIC impedance damping values of the incline experiment, N·s/m (key `controller.b`).
pub const CIC_DAMPING_SCAN: [f64; 5] = [300.0, 240.0, 200.0, 100.0, 40.0];

/// The scenario of the scan.
const INCLINE: BuiltinScenario = BuiltinScenario::InclineConstant;

/// How close a run's late mean error must come to the steady-contact prediction −b·ẋ_e for the
/// prose's derivation to count as borne out, N: 0.1 N, a twentieth of the paper's 2 N error
/// that the derivation explains.
const PREDICTION_TOLERANCE: f64 = 0.1;

pub(super) fn damping_label(b: f64) -> String {
    format!("b-{b}")
}

/// CIC on the incline with every damping of [`CIC_DAMPING_SCAN`], both plants, with traces.
pub(super) fn plan(jobs: &mut Vec<Job>) -> Result<()> {
    let incline = builtin(INCLINE)?;
    for b in CIC_DAMPING_SCAN {
        let sc = variant(&incline, &damping_label(b), |f| f.controller.b = b)?;
        for plant in PLANTS {
            jobs.push(
                Job::new(
                    &damping_label(b),
                    INCLINE,
                    &sc,
                    Controller::Strategy(StrategyKind::Cic),
                    plant,
                )
                .with_trace(),
            );
        }
    }
    Ok(())
}

pub(super) fn contact_fraction(
    inp: &Inputs,
    variant: &str,
    plant: PlantKind,
) -> Result<(f64, f64)> {
    let tr = inp.trace(
        variant,
        INCLINE,
        Controller::Strategy(StrategyKind::Cic),
        plant,
    )?;
    let [w0, w1] = tr.error_window;
    let win: Vec<f64> = tr
        .rows
        .iter()
        .filter(|r| r.t >= w0 && r.t <= w1)
        .map(|r| r.f_e)
        .collect();
    let lost = win.iter().filter(|&&f| f <= 0.0).count() as f64 / win.len().max(1) as f64;
    let late: Vec<f64> = tr
        .rows
        .iter()
        .filter(|r| r.t >= w1 - 1.0 && r.t <= w1)
        .map(|r| r.f_e - r.f_r)
        .collect();
    let mean_err = late.iter().sum::<f64>() / late.len().max(1) as f64;
    Ok((100.0 * lost, mean_err))
}

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("### CIC on the incline\n\n");
    let _ = writeln!(
        md,
        "The paper reports a CIC force error of about {PAPER_CIC_INCLINE_ERROR} N on the incline \
         (x_e = 0.3 + {INCLINE_SPEED} t). CIC has a fixed reference and k = 0, so in steady \
         contact m Δẍ + b Δẋ = Δf with Δẋ = ẋ_e gives f_r − f_e = b·{INCLINE_SPEED}: with b = {PAPER_DAMPING} \
         N·s/m that is {} N, more than f_r = 12 N, and the tool must lose contact. Scan of b (key \
         `controller.b`, CIC only), incline, constant force:\n",
        PAPER_DAMPING * INCLINE_SPEED
    );
    md.push_str("| b N·s/m | predicted f_e − f_r N | ideal: mean f_e − f_r over 4–5 s N | ideal: time out of contact in 1–5 s % | two-link: mean f_e − f_r N | two-link: out of contact % |\n|---|---|---|---|---|---|\n");
    let f_r = builtin(INCLINE)?.reference.at(0.0);
    let mut predicted_holds = true;
    for b in CIC_DAMPING_SCAN {
        let v = damping_label(b);
        let (lost_i, err_i) = contact_fraction(inp, &v, PlantKind::Ideal)?;
        let (lost_a, err_a) = contact_fraction(inp, &v, PlantKind::TwoLink)?;
        let predicted = (-b * INCLINE_SPEED).max(-f_r);
        predicted_holds &= (err_i - predicted).abs() <= PREDICTION_TOLERANCE
            && (err_a - predicted).abs() <= PREDICTION_TOLERANCE;
        if b == PAPER_DAMPING {
            md.claim(
                PAPER_DAMPING * INCLINE_SPEED > f_r && lost_i > 0.0 && lost_a > 0.0,
                "with the paper's b, b·ẋ_e exceeds f_r and the tool loses contact on both plants",
            );
        }
        let _ = writeln!(
            md,
            "| {b} | {} | {} | {} | {} | {} |",
            num(predicted, 2),
            num(err_i, 2),
            num(lost_i, 1),
            num(err_a, 2),
            num(lost_a, 1)
        );
    }
    md.claim(
        predicted_holds,
        "every run of the b scan ends within PREDICTION_TOLERANCE of f_e − f_r = −b·ẋ_e (floored \
         at −f_r)",
    );
    let _ = writeln!(
        md,
        "\n(predicted: −b·{INCLINE_SPEED} N, floored at −f_r = −12 N when contact is lost.) The \
         paper's 2 N corresponds to b ≈ {} N·s/m, not the b = {PAPER_DAMPING} it states for all \
         four strategies; its CIC must have used another impedance (or another surface speed).\n",
        PAPER_CIC_INCLINE_ERROR / INCLINE_SPEED
    );
    Ok(())
}
