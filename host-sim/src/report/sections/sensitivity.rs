//! FOAIC's sensitivity to the unstated choices (start, band, N, integral, roll-off).

use super::*;
use crate::scenario::IntegralChoice;
use std::fmt::Write as _;

/// The FOAIC variants of the sensitivity table (the band, N = 9, the literal integral) on both
/// table scenarios and plants.
pub(super) fn plan(jobs: &mut Vec<Job>) -> Result<()> {
    let foaic = Controller::Strategy(StrategyKind::Foaic);
    for scenario in TABLE_SCENARIOS {
        let base = builtin(scenario)?;
        let band = variant(&base, "band-1e-4-1e4", |f| {
            f.controller.omega_b = 1e-4;
            f.controller.omega_h = 1e4;
        })?;
        let literal = variant(&base, "literal", |f| {
            f.controller.integral = Some(IntegralChoice::Literal);
        })?;
        for plant in PLANTS {
            let n9 = Controller::FoaicN9;
            jobs.push(Job::new("band-1e-4-1e4", scenario, &band, foaic, plant));
            jobs.push(Job::new(BASE, scenario, &base, n9, plant));
            jobs.push(Job::new("band-1e-4-1e4", scenario, &band, n9, plant));
            jobs.push(Job::new("literal", scenario, &literal, foaic, plant));
        }
    }
    Ok(())
}

/// Variant labels of the FOAIC sensitivity table with their description; the N = 9 rows use
/// [`Controller::FoaicN9`], the others FOAIC with N = 5.
fn sensitivity_rows() -> Vec<(String, Controller, String)> {
    let f5 = Controller::Strategy(StrategyKind::Foaic);
    let mut rows = vec![(
        BASE.to_owned(),
        f5,
        "as built in: start at x_r(0), band [1e-3, 1e3] rad/s, N = 5, split integral, roll-off 100 rad/s".to_owned(),
    )];
    for d in APPROACHES {
        rows.push((
            approach_label(d),
            f5,
            format!(
                "start {} mm short of x_r(0) (`approach_distance = {d}`)",
                mm(d)
            ),
        ));
    }
    rows.push((
        "band-1e-4-1e4".into(),
        f5,
        "band [1e-4, 1e4] rad/s (`controller.omega_b = 1e-4`, `omega_h = 1e4`)".into(),
    ));
    rows.push((
        BASE.into(),
        Controller::FoaicN9,
        "N = 9 sections (`Foaic::<9>`), band [1e-3, 1e3]".into(),
    ));
    rows.push((
        "band-1e-4-1e4".into(),
        Controller::FoaicN9,
        "N = 9 over [1e-4, 1e4] (Xue's FOTF defaults)".into(),
    ));
    rows.push((
        "literal".into(),
        f5,
        "literal integral: Oustaloup of s^−λ (`controller.integral = \"literal\"`)".into(),
    ));
    rows.push((
        super::rolloff::rolloff_label(None),
        f5,
        "no derivative roll-off (`controller.derivative_rolloff = \"none\"`), the paper's eq. 36"
            .into(),
    ));
    rows
}

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("## Sensitivity to the unstated choices\n\n");
    let _ = writeln!(
        md,
        "FOAIC, constant force; each cell is our value and, in brackets, its difference from the \
         paper's table (overshoot: the paper says \"almost none\"). One change at a time from the \
         built-in scenario. N = 9 runs the core's `Foaic::<9>` through the simulator's loop \
         (`{}` with `FoaicSections::Nine`, from the same `{}`): the scenario TOML has no key \
         for N, `{}` builds `Foaic<5>`.\n",
        item!(experiment::run_choice),
        item!(experiment::configs),
        item!(experiment::run_strategy)
    );
    for sc in TABLE_SCENARIOS {
        let paper = paper_metrics(sc, StrategyKind::Foaic).unwrap_or([f64::NAN; 3]);
        let _ = writeln!(
            md,
            "### FOAIC on `{sc}` ({}: {} / {} / {})\n",
            table_name(sc),
            paper[0],
            paper[1],
            paper[2]
        );
        md.push_str(
            "| variant | plant | MAE | RMSE | MSE | overshoot % |\n|---|---|---|---|---|---|\n",
        );
        for (variant, controller, what) in sensitivity_rows() {
            for plant in PLANTS {
                let m = inp.metrics(&variant, sc, controller, plant)?;
                let cells: Vec<String> = metric_values(&m)
                    .iter()
                    .zip(paper)
                    .map(|(&v, p)| format!("{} ({})", num(v, 4), signed_pct(rel(v, p))))
                    .collect();
                let _ = writeln!(
                    md,
                    "| {what} | {} | {} | {} |",
                    plant.name(),
                    cells.join(" | "),
                    num(m.overshoot_pct, 1)
                );
            }
        }
        md.push('\n');
    }
    Ok(())
}
