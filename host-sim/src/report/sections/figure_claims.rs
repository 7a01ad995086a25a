//! Figures 8–12 redrawn, and the text's claims about Figs. 9–12 against our constant-force
//! runs.

use super::*;
use std::fmt::Write as _;

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("## Figures 8–12\n\n");
    md.push_str(
        "Redrawn from the base runs (the same as `foaic-sim compare`), in the paper's layout, \
         CIC / AIC / VIC / FOAIC overlaid. One file per figure and plant.\n\n",
    );
    for figure in PaperFigure::ALL {
        let (stem, fig) = (figure.stem(), figure.label());
        let _ = writeln!(md, "### {fig} — {}\n", figure_caption(figure));
        for plant in PLANTS {
            let file = figure_name(stem, plant);
            let _ = writeln!(
                md,
                "![{fig}, {} plant]({FIGURE_DIR}/{file})\n",
                plant.name()
            );
        }
    }
    md.push_str(
        "### The text's claims about Figs. 9–12 against our constant-force runs\n\n\
         Overshoot % / settling time s (last entry into ±2 % of f_r; — = not settled) of the \
         base runs drawn above.\n\n| scenario | the paper says | plant | CIC | AIC | VIC | FOAIC | \
         fastest to settle |\n|---|---|---|---|---|---|---|---|\n",
    );
    for (sc, claim) in PAPER_FIGURE_CLAIMS {
        for plant in PLANTS {
            let mut cells = Vec::new();
            let mut fastest: Option<(f64, StrategyKind)> = None;
            for kind in StrategyKind::ALL {
                let m = inp.metrics(BASE, sc, Controller::Strategy(kind), plant)?;
                cells.push(format!(
                    "{} / {}",
                    num(m.overshoot_pct, 1),
                    num(m.settling_time_s, 2)
                ));
                if m.settling_time_s.is_finite() && fastest.is_none_or(|f| m.settling_time_s < f.0)
                {
                    fastest = Some((m.settling_time_s, kind));
                }
            }
            let _ = writeln!(
                md,
                "| `{sc}` | {} | {} | {} | {} |",
                if plant == PlantKind::Ideal {
                    claim
                } else {
                    "(same)"
                },
                plant.name(),
                cells.join(" | "),
                fastest.map_or_else(|| "—".to_owned(), |f| f.1.name().to_uppercase())
            );
        }
    }
    // Where the runs contradict the text (ideal plant).
    let mut high = Vec::new();
    for kind in StrategyKind::ALL {
        let m = inp.metrics(
            BASE,
            BuiltinScenario::PlaneConstant,
            Controller::Strategy(kind),
            PlantKind::Ideal,
        )?;
        if m.overshoot_pct > 10.0 {
            high.push(format!(
                "{} {} %",
                kind.name().to_uppercase(),
                num(m.overshoot_pct, 1)
            ));
        }
    }
    let mut not_fastest = Vec::new();
    let mut smallest_os = true;
    for (sc, _) in PAPER_FIGURE_CLAIMS {
        let f = inp.metrics(
            BASE,
            sc,
            Controller::Strategy(StrategyKind::Foaic),
            PlantKind::Ideal,
        )?;
        for kind in [StrategyKind::Aic, StrategyKind::Vic] {
            let o = inp.metrics(BASE, sc, Controller::Strategy(kind), PlantKind::Ideal)?;
            smallest_os &= f.overshoot_pct <= o.overshoot_pct;
            if o.settling_time_s < f.settling_time_s {
                not_fastest.push(format!(
                    "`{sc}` ({} settles first)",
                    kind.name().to_uppercase()
                ));
            }
        }
    }
    let _ = writeln!(
        md,
        "\nWhere our runs contradict the text (ideal plant): on the plane, overshoot above 10 % for \
         {}; FOAIC does not settle first among the adaptive strategies on {}. {} The AIC and VIC \
         overshoots share the open point of the [AIC](#aic-on-the-sine-surface) and \
         [VIC](#vic-no-σ-reproduces-the-paper) rows: their laws are reconstructions. Our \
         settling time on the moving surfaces is the last entry into a ±2 % band around a \
         tracking error that is itself near 2 % (complex surface), so it is a weak measure there.\n",
        if high.is_empty() { "none".to_owned() } else { high.join(", ") },
        if not_fastest.is_empty() { "none".to_owned() } else { not_fastest.join(", ") },
        if smallest_os {
            "FOAIC's overshoot is the smallest of the adaptive strategies on all four surfaces, as claimed."
        } else {
            "FOAIC's overshoot is not the smallest on every surface (table)."
        }
    );
    Ok(())
}
