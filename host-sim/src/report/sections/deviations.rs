//! Every table cell more than 10 % from the paper, with the experiment that locates its
//! cause (the sections that follow it).

use super::*;
use std::fmt::Write as _;

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("## Deviations over 10 % and their causes\n\n");
    md.push_str("Every table cell of ours more than 10 % from the paper (start at x_r(0)):\n\n");
    md.push_str("| table | strategy | plant | metric | paper | ours | Δ | cause (experiment below) |\n|---|---|---|---|---|---|---|---|\n");
    for (sc, kind, mae, rmse, mse) in PAPER_TABLES {
        for plant in PLANTS {
            let m = inp.metrics(BASE, sc, Controller::Strategy(kind), plant)?;
            for ((name, paper), ours) in METRIC_NAMES
                .into_iter()
                .zip([mae, rmse, mse])
                .zip(metric_values(&m))
            {
                let d = rel(ours, paper);
                if d.abs() > 10.0 || !d.is_finite() {
                    let cause = match kind {
                        StrategyKind::Vic => "[VIC law and σ](#vic-no-σ-reproduces-the-paper)",
                        StrategyKind::Aic => "[AIC on the sine surface](#aic-on-the-sine-surface)",
                        StrategyKind::Foaic | StrategyKind::Cic => "[FOAIC and the derivative roll-off](#foaic-and-the-derivative-roll-off)",
                    };
                    let _ = writeln!(
                        md,
                        "| {} | {} | {} | {name} | {paper:.4} | {} | {} | {cause} |",
                        table_name(sc),
                        kind.name().to_uppercase(),
                        plant.name(),
                        num(ours, 4),
                        signed_pct(d)
                    );
                }
            }
        }
    }
    for (sc, p_aic, p_vic) in PAPER_OVERSHOOTS {
        for (kind, paper) in [(StrategyKind::Aic, p_aic), (StrategyKind::Vic, p_vic)] {
            for plant in PLANTS {
                let m = inp.metrics(BASE, sc, Controller::Strategy(kind), plant)?;
                let d = rel(m.overshoot_pct, paper);
                if d.abs() > 10.0 {
                    let _ = writeln!(
                        md,
                        "| text, `{sc}` | {} | {} | overshoot % | {paper} | {} | {} | [start position](#overshoot-and-the-start-position) |",
                        kind.name().to_uppercase(),
                        plant.name(),
                        num(m.overshoot_pct, 1),
                        signed_pct(d)
                    );
                }
            }
        }
    }
    for plant in PLANTS {
        let (lost, err) = super::cic_incline::contact_fraction(
            inp,
            &super::cic_incline::damping_label(PAPER_DAMPING),
            plant,
        )?;
        let _ = writeln!(
            md,
            "| text, `incline-constant` | CIC | {} | f_e − f_r N (4–5 s) | ≈ −{PAPER_CIC_INCLINE_ERROR} | {} (out of contact {} % of 1–5 s) | — | [CIC on the incline](#cic-on-the-incline) |",
            plant.name(),
            num(err, 2),
            num(lost, 0)
        );
    }
    let mut vic_better = true;
    for (sc, _, _) in PAPER_IMPROVEMENTS {
        for v in std::iter::once(BASE.to_owned()).chain(APPROACHES.map(approach_label)) {
            for plant in PLANTS {
                let m = |kind| inp.metrics(&v, sc, Controller::Strategy(kind), plant);
                vic_better &=
                    improvement(m(StrategyKind::Vic)?.mse, m(StrategyKind::Foaic)?.mse) < 0.0;
            }
        }
    }
    md.claim(
        vic_better,
        "every VIC row of the MSE improvements is negative: our VIC's MSE is below our FOAIC's \
         for every start and plant",
    );
    md.push_str(
        "\nThe VIC rows of the MSE improvements (above) are negative for the same reason as the \
         VIC table rows: our VIC tracks better than our FOAIC.\n\n",
    );
    super::rolloff::write(md, inp)?;
    super::sigma::write(md, inp)?;
    super::aic_probe::write(md, inp)?;
    super::approach_scan::write(md, inp)?;
    super::cic_incline::write(md, inp)?;
    Ok(())
}
