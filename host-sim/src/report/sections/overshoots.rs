//! Overshoots (the paper quotes AIC's and VIC's) and FOAIC's MSE improvements, for three
//! starts: at x_r(0) and [`APPROACHES`] short of it.

use super::*;
use std::fmt::Write as _;

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("## Overshoots and MSE improvements\n\n");
    md.push_str(
        "Peak of (f_e − f_r)/f_r over the run, %, constant force. The paper quotes AIC and VIC \
         (Section 5.2.2, text after Figs. 10–12) and says FOAIC has \"minimal\" / \"almost no\" / \
         \"negligible\" overshoot. It does not say where the tool starts; we show three starts: at \
         rest at x_r(0) (the built-ins), 5 mm short and 1 cm short of it (`approach_distance`). \
         On the ideal plant x = x_d, so the start only lasts one sample; on the two-link arm the \
         inner loop drives the tool onto the surface.",
    );
    let first = inp
        .trace(
            EQ25_VARIANT,
            BuiltinScenario::PlaneConstant,
            Controller::Strategy(StrategyKind::Aic),
            PlantKind::Ideal,
        )?
        .rows
        .first()
        .context("report: the plane's AIC run has no rows")?;
    md.claim(
        first.x_r < first.x_e,
        "x_r(0) lies short of the surface, so every start begins in free space",
    );
    let _ = writeln!(
        md,
        " x_r(0) = x̂_e(0) + f_r/k̂_e(0) = {} mm lies {} mm short of the surface at t = 0 (x_e(0) = \
         {} mm on the plane, sine and complex surfaces and the incline), so every start begins in \
         free space; \"5 mm short\" is then {} mm from the surface.\n",
        num(1e3 * first.x_r, 2),
        num(1e3 * (first.x_e - first.x_r), 2),
        num(1e3 * first.x_e, 1),
        num(1e3 * (first.x_e - first.x_r) + 5.0, 2)
    );
    let starts: Vec<(String, String)> = std::iter::once((BASE.to_owned(), "x_r(0)".to_owned()))
        .chain(
            APPROACHES
                .iter()
                .map(|&d| (approach_label(d), format!("{} mm short", mm(d)))),
        )
        .collect();
    md.push_str("| surface | strategy | paper |");
    for (_, s) in &starts {
        let _ = write!(md, " {s}, ideal | {s}, two-link |");
    }
    md.push_str("\n|---|---|---|");
    for _ in &starts {
        md.push_str("---|---|");
    }
    md.push('\n');
    for (sc, p_aic, p_vic) in PAPER_OVERSHOOTS {
        for kind in ADAPTIVE {
            let paper = match kind {
                StrategyKind::Aic => format!("{p_aic}"),
                StrategyKind::Vic => format!("{p_vic}"),
                StrategyKind::Cic | StrategyKind::Foaic => "\"almost none\"".to_owned(),
            };
            let _ = write!(md, "| {sc} | {} | {paper} |", kind.name().to_uppercase());
            for (v, _) in &starts {
                for plant in PLANTS {
                    let m = inp.metrics(v, sc, Controller::Strategy(kind), plant)?;
                    let _ = write!(md, " {} |", num(m.overshoot_pct, 1));
                }
            }
            md.push('\n');
        }
    }
    md.push_str(
        "\nMSE improvement of FOAIC, 100·(MSE_other − MSE_FOAIC)/MSE_other, %. \"paper text\" is \
         the claim after Tables 2 and 3; \"paper tables\" is the same ratio computed from the \
         paper's own Table 2/3 MSEs (the Conclusions quote 29 % for sine/AIC, which is what Table 2 \
         gives; the 26 % of Section 5.2.2 is not).\n\n",
    );
    md.push_str("| surface | over | paper text | paper tables |");
    for (_, s) in &starts {
        let _ = write!(md, " {s}, ideal | {s}, two-link |");
    }
    md.push_str("\n|---|---|---|---|");
    for _ in &starts {
        md.push_str("---|---|");
    }
    md.push('\n');
    for (sc, t_aic, t_vic) in PAPER_IMPROVEMENTS {
        let paper_mse = |k: StrategyKind| paper_metrics(sc, k).map_or(f64::NAN, |[_, _, mse]| mse);
        for (other, text) in [(StrategyKind::Aic, t_aic), (StrategyKind::Vic, t_vic)] {
            let _ = write!(
                md,
                "| {sc} | {} | {text} | {} |",
                other.name().to_uppercase(),
                num(
                    improvement(paper_mse(other), paper_mse(StrategyKind::Foaic)),
                    1
                )
            );
            for (v, _) in &starts {
                for plant in PLANTS {
                    let o = inp.metrics(v, sc, Controller::Strategy(other), plant)?;
                    let f = inp.metrics(v, sc, Controller::Strategy(StrategyKind::Foaic), plant)?;
                    let _ = write!(md, " {} |", num(improvement(o.mse, f.mse), 1));
                }
            }
            md.push('\n');
        }
    }
    md.push('\n');
    Ok(())
}
