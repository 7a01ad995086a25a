//! Tables 2 and 3: the paper's MAE, RMSE, MSE beside ours on both plants.

use super::*;
use std::fmt::Write as _;

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("## Tables 2 and 3\n\n");
    md.push_str(
        "MAE (N), RMSE (N), MSE (N²) of f_e − f_r over 1–5 s, constant force f_r = 12 N. \"paper\" is \
         the paper's Table 2 (sine surface, Section 5.2.2) or Table 3 (complex surface); Δ is \
         (ours − paper)/paper. Same runs as `foaic-sim compare`.\n\n",
    );
    for sc in TABLE_SCENARIOS {
        let _ = writeln!(md, "### {} — `{sc}`\n", table_name(sc));
        md.push_str("| strategy | metric | paper | ideal | Δ ideal | two-link | Δ two-link |\n|---|---|---|---|---|---|---|\n");
        for (s, kind, mae, rmse, mse) in PAPER_TABLES {
            if s != sc {
                continue;
            }
            let ideal = inp.metrics(BASE, sc, Controller::Strategy(kind), PlantKind::Ideal)?;
            let arm = inp.metrics(BASE, sc, Controller::Strategy(kind), PlantKind::TwoLink)?;
            for (((name, paper), i), a) in METRIC_NAMES
                .into_iter()
                .zip([mae, rmse, mse])
                .zip(metric_values(&ideal))
                .zip(metric_values(&arm))
            {
                let _ = writeln!(
                    md,
                    "| {} | {name} | {paper:.4} | {} | {} | {} | {} |",
                    kind.name().to_uppercase(),
                    num(i, 4),
                    signed_pct(rel(i, paper)),
                    num(a, 4),
                    signed_pct(rel(a, paper))
                );
            }
        }
        md.push('\n');
    }
    Ok(())
}
