//! Eq. 25's sign: AIC with eq. 23's and with eq. 25's printed sign.

use super::*;
use std::fmt::Write as _;

/// Times at which the eq. 25 table samples the runs, s.
pub const EQ25_TIMES: [f64; 6] = [0.05, 0.2, 0.5, 1.0, 2.0, 5.0];

/// Scenarios of the eq. 25 comparison.
pub const EQ25_SCENARIOS: [BuiltinScenario; 2] = [
    BuiltinScenario::PlaneConstant,
    BuiltinScenario::SineConstant,
];

/// Variant label of the eq. 25 runs (the built-in scenarios themselves, with traces).
pub const EQ25_VARIANT: &str = "eq25";

/// How close eq. 23's final force must come to f_r for the prose's "f_e → f_r" on the plane,
/// relative: 1e-3, a hundredth of the report's agreement line, since the plane has no moving
/// surface to lag behind.
const CONVERGED: f64 = 1e-3;

fn sample_at(tr: &crate::experiment::Trace, t: f64) -> Option<&crate::experiment::Row> {
    tr.rows
        .iter()
        .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
}

/// AIC with eq. 23's and with eq. 25's printed sign on [`EQ25_SCENARIOS`], both plants, with
/// traces.
pub(super) fn plan(jobs: &mut Vec<Job>) -> Result<()> {
    let aic = Controller::Strategy(StrategyKind::Aic);
    for scenario in EQ25_SCENARIOS {
        let sc = builtin(scenario)?;
        for plant in PLANTS {
            for c in [aic, Controller::AicEq25Printed] {
                jobs.push(Job::new(EQ25_VARIANT, scenario, &sc, c, plant).with_trace());
            }
        }
    }
    Ok(())
}

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("## Eq. 25's sign\n\n");
    let _ = writeln!(
        md,
        "Eq. 23 (from the Lyapunov derivation, eqs. 19–22) gives x̂_e' = +(f̂_e − f_e)/k̂_e · (η1 x \
         x̂_e + η2); eq. 25 prints the integral with a minus sign. The core implements both \
         (`foaic::estimator::EstimatorLaw::Eq23`, the default, and `Eq25Printed`); the scenario \
         TOML has no key for the law, so these runs build the core's AIC with `Eq25Printed` from \
         `{}` and run it through `{}`. AIC, f_r = 12 N:\n",
        item!(experiment::configs),
        item!(experiment::run_choice)
    );
    md.push_str("| scenario | plant | law | t s | f_e N | x̂_e mm | x_e mm | k̂_e N/m |\n|---|---|---|---|---|---|---|---|\n");
    for sc in EQ25_SCENARIOS {
        for plant in PLANTS {
            for c in [
                Controller::Strategy(StrategyKind::Aic),
                Controller::AicEq25Printed,
            ] {
                let tr = inp.trace(EQ25_VARIANT, sc, c, plant)?;
                let law = if c == Controller::AicEq25Printed {
                    "eq. 25 as printed"
                } else {
                    "eq. 23"
                };
                for t in EQ25_TIMES {
                    if let Some(r) = sample_at(tr, t) {
                        let _ = writeln!(
                            md,
                            "| {sc} | {} | {law} | {t} | {} | {} | {} | {} |",
                            plant.name(),
                            num(r.f_e, 3),
                            num(1e3 * r.x_e_hat, 2),
                            num(1e3 * r.x_e, 2),
                            num(r.k_e_hat, 0)
                        );
                    }
                }
            }
        }
    }
    let mut never_touches = true;
    md.push_str("\nWhole-run metrics (MAE over 1–5 s / final f_e):\n\n| scenario | plant | eq. 23 | eq. 25 as printed |\n|---|---|---|---|\n");
    for sc in EQ25_SCENARIOS {
        for plant in PLANTS {
            let mut cells = Vec::new();
            for c in [
                Controller::Strategy(StrategyKind::Aic),
                Controller::AicEq25Printed,
            ] {
                let o = inp.runs.get(&key(EQ25_VARIANT, sc, c, plant))?;
                if c == Controller::AicEq25Printed {
                    never_touches &= !o.metrics.time_to_first_contact_s.is_finite()
                        && o.metrics.peak_force == 0.0;
                }
                let last = o
                    .trace
                    .as_ref()
                    .and_then(|t| t.rows.last())
                    .map_or(f64::NAN, |r| r.f_e);
                cells.push(format!("{} N / {} N", num(o.metrics.mae, 4), num(last, 3)));
            }
            let _ = writeln!(md, "| {sc} | {} | {} |", plant.name(), cells.join(" | "));
        }
    }
    md.claim(
        never_touches,
        "eq. 25's printed sign never makes contact: no contact and peak force 0 on every eq. 25 \
         scenario and plant",
    );
    md.push('\n');
    for sc in EQ25_SCENARIOS {
        for plant in PLANTS {
            let file = figure_name(&format!("eq25-{sc}"), plant);
            let _ = writeln!(
                md,
                "![eq. 25 sign, {sc}, {} plant]({FIGURE_DIR}/{file})\n",
                plant.name()
            );
        }
    }
    let trace_of =
        |sc: BuiltinScenario, c: Controller| inp.trace(EQ25_VARIANT, sc, c, PlantKind::Ideal);
    let mut all_at_bound = true;
    for sc in EQ25_SCENARIOS {
        let tr = trace_of(sc, Controller::AicEq25Printed)?;
        let m = inp.runs.metrics(&key(
            EQ25_VARIANT,
            sc,
            Controller::AicEq25Printed,
            PlantKind::Ideal,
        ))?;
        let bound = paper::estimator().x_e_bounds.0;
        let at_bound = tr
            .rows
            .iter()
            .find(|r| r.x_e_hat <= f64::from(bound) + 1e-6)
            .map_or(f64::NAN, |r| r.t);
        all_at_bound &= at_bound.is_finite();
        let touch = if m.time_to_first_contact_s.is_finite() {
            format!(
                "first contact at t = {} s, peak force {} N",
                num(m.time_to_first_contact_s, 4),
                num(m.peak_force, 2)
            )
        } else {
            "the tool never touches the surface (peak force 0 N)".to_owned()
        };
        let _ = writeln!(
            md,
            "- `{sc}`, eq. 25 as printed (ideal plant): {touch}; x̂_e reaches its projection \
             bound {bound} m at t = {} s; k̂_e is {} N/m at the end.",
            num(at_bound, 3),
            num(tr.rows.last().map_or(f64::NAN, |r| r.k_e_hat), 0)
        );
    }
    md.claim(
        all_at_bound,
        "with eq. 25's printed sign x̂_e reaches its projection bound on every eq. 25 scenario \
         (ideal plant)",
    );
    let plane = trace_of(
        BuiltinScenario::PlaneConstant,
        Controller::Strategy(StrategyKind::Aic),
    )?;
    let (f_end, f_r) = plane
        .rows
        .last()
        .map_or((f64::NAN, f64::NAN), |r| (r.f_e, r.f_r));
    let (x_r0, x_e0) = plane
        .rows
        .first()
        .map_or((f64::NAN, f64::NAN), |r| (r.x_r, r.x_e));
    let k_end = plane.rows.last().map_or(f64::NAN, |r| r.k_e_hat);
    let k_true = plane.rows.last().map_or(f64::NAN, |r| r.k_e);
    md.claim(
        (f_end - f_r).abs() <= CONVERGED * f_r && x_r0 < x_e0,
        "the tool starts short of the surface and eq. 23's sign converges on the plane: final \
         f_e within CONVERGED of f_r",
    );
    md.claim(
        !agrees(k_end, k_true),
        "on the plane k̂_e settles away from the true k_e (beyond AGREEMENT_PCT): not separately \
         identifiable",
    );
    let _ = writeln!(
        md,
        "\nThe tool starts at x_r(0) = x̂_e(0) + f_r/k̂_e(0) = {} mm, short of the surface at {} mm, \
         so f̂_e = k̂_e (x − x̂_e) = f_r > f_e = 0. Eq. 23's sign raises x̂_e and the tool moves onto \
         the surface; the printed sign lowers x̂_e, the reference x_r = x̂_e + f_r/k̂_e retracts \
         with it, the tool never arrives, and since f_e stays 0 the error keeps its sign and x̂_e \
         runs on to its bound. Eq. 23's sign converges (f_e → f_r; on the plane k̂_e settles at \
         {} N/m, not {}: with the single regressor [x, −1] k_e and x_e are not separately \
         identifiable). Eq. 25's sign is a typo; the core uses eq. 23's.",
        num(1e3 * x_r0, 2),
        num(1e3 * x_e0, 2),
        num(k_end, 0),
        num(k_true, 0)
    );
    Ok(())
}
