//! VIC: the scan of σ.

use super::*;
use std::fmt::Write as _;

/// VIC σ values of the scan (key `controller.vic_sigma`); stability needs σ < bT/m = 0.4.
pub const SIGMA_SCAN: [f64; 11] = [
    0.0, 1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1, 3e-1,
];

/// Largest σ of the scan whose run settles (the next one, 0.3, oscillates near the sampled
/// loop's stability limit): the "largest error over σ" is taken up to here.
pub const SIGMA_SETTLED_MAX: f64 = 0.1;

fn sigma_label(s: f64) -> String {
    format!("sigma-{s:e}")
}

/// VIC with every σ of [`SIGMA_SCAN`] on both table scenarios and plants.
pub(super) fn plan(jobs: &mut Vec<Job>) -> Result<()> {
    for scenario in TABLE_SCENARIOS {
        let base = builtin(scenario)?;
        for s in SIGMA_SCAN {
            let sc = variant(&base, &sigma_label(s), |f| f.controller.vic_sigma = Some(s))?;
            for plant in PLANTS {
                jobs.push(Job::new(
                    &sigma_label(s),
                    scenario,
                    &sc,
                    Controller::Strategy(StrategyKind::Vic),
                    plant,
                ));
            }
        }
    }
    Ok(())
}

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("### VIC: no σ reproduces the paper\n\n");
    md.push_str(
        "Our VIC is a reconstruction (Duan et al. 2018, `foaic::strategy::Vic`): with σ = 0 it is \
         AIC with k = 0; σ > 0 adds integral action on the force error. Scan of σ (key \
         `controller.vic_sigma`; stable for σ < bT/m = 0.4), MAE / overshoot %:\n\n",
    );
    md.push_str("| σ | sine ideal | sine two-link | complex ideal | complex two-link |\n|---|---|---|---|---|\n");
    let mut worst_mae = [(f64::NEG_INFINITY, 0.0_f64); 2];
    for s in SIGMA_SCAN {
        let _ = write!(md, "| {s:e} |");
        for (i, sc) in TABLE_SCENARIOS.into_iter().enumerate() {
            for plant in PLANTS {
                let m = inp.metrics(
                    &sigma_label(s),
                    sc,
                    Controller::Strategy(StrategyKind::Vic),
                    plant,
                )?;
                if plant == PlantKind::Ideal && s <= SIGMA_SETTLED_MAX {
                    if let Some(w) = worst_mae.get_mut(i) {
                        if m.mae > w.0 {
                            *w = (m.mae, s);
                        }
                    }
                }
                let _ = write!(md, " {} / {} |", num(m.mae, 4), num(m.overshoot_pct, 1));
            }
        }
        md.push('\n');
    }
    md.push('\n');
    let (mut no_sigma_by_margin, mut no_sigma_reproduces) = (true, true);
    for (sc, (mae, s)) in TABLE_SCENARIOS.into_iter().zip(worst_mae) {
        let paper = |k: StrategyKind| paper_mae(sc, k);
        let aic = inp.metrics(
            BASE,
            sc,
            Controller::Strategy(StrategyKind::Aic),
            PlantKind::Ideal,
        )?;
        let _ = writeln!(
            md,
            "- `{sc}`: over σ ≤ {SIGMA_SETTLED_MAX:e} the largest VIC MAE is {} (σ = {s:e}), \
             {} from the paper's VIC {} and {} from our AIC {}; the paper's VIC is {} from its \
             AIC {}.",
            num(mae, 4),
            signed_pct(rel(mae, paper(StrategyKind::Vic))),
            paper(StrategyKind::Vic),
            signed_pct(rel(mae, aic.mae)),
            num(aic.mae, 4),
            signed_pct(rel(paper(StrategyKind::Vic), paper(StrategyKind::Aic))),
            paper(StrategyKind::Aic),
        );
        no_sigma_by_margin &=
            rel(mae, aic.mae) < rel(paper(StrategyKind::Vic), paper(StrategyKind::Aic));
        no_sigma_reproduces &= !agrees(mae, paper(StrategyKind::Vic));
    }
    shape_claims(md, inp)?;
    // The largest MAE over the settled σ is the closest any σ comes to the paper's (larger)
    // VIC MAE, so these two checks cover every σ of the scan up to SIGMA_SETTLED_MAX.
    md.claim(
        no_sigma_by_margin,
        "no settled σ makes our VIC worse than our AIC by the paper's margin, on either surface",
    );
    md.claim(
        no_sigma_reproduces,
        "no settled σ brings our VIC MAE within AGREEMENT_PCT of the paper's VIC row",
    );
    let _ = writeln!(
        md,
        "\nAt σ = 0 our VIC is AIC with k = 0; small σ leaves it there, larger σ (integral action) \
         only lowers the error, and at σ = {:e} the sampled loop oscillates (last row). No σ ≥ 0 \
         makes our VIC worse than our AIC by the paper's margin: the paper's VIC law (ref. [22]) is \
         not the one we could reconstruct. Its overshoot, which σ does control, is matched instead \
         — by construction, since `foaic::paper::VIC_SIGMA` was chosen for it.\n",
        SIGMA_SCAN.last().copied().unwrap_or(f64::NAN)
    );
    Ok(())
}

/// The claims of the closing paragraph about the shape of the scan (ideal plant): the σ
/// before the first one whose MAE leaves [`AGREEMENT_PCT`] of σ = 0's are the "small σ" that
/// "leave it there"; from that one on, every settled σ lowers the MAE below σ = 0's; the last σ
/// oscillates (MAE above half of f_r); and `foaic::paper::VIC_SIGMA` is the σ of the scan whose
/// overshoots come closest to the paper's VIC overshoots on the table surfaces.
fn shape_claims(md: &mut Doc, inp: &Inputs) -> Result<()> {
    let vic = Controller::Strategy(StrategyKind::Vic);
    let m = |s: f64, sc| inp.metrics(&sigma_label(s), sc, vic, PlantKind::Ideal);
    let (mut larger_lowers, mut last_oscillates) = (true, true);
    for sc in TABLE_SCENARIOS {
        let zero = m(0.0, sc)?.mae;
        let mut left_band = false;
        for s in SIGMA_SCAN.into_iter().filter(|&s| s <= SIGMA_SETTLED_MAX) {
            let mae = m(s, sc)?.mae;
            left_band |= !agrees(mae, zero);
            if left_band {
                larger_lowers &= mae < zero;
            }
        }
        larger_lowers &= left_band;
        let f_r = builtin(sc)?.reference.at(0.0);
        let last = SIGMA_SCAN.last().copied().unwrap_or(f64::NAN);
        last_oscillates &= m(last, sc)?.mae > 0.5 * f_r;
    }
    md.claim(
        larger_lowers && last_oscillates,
        "from the first σ that moves VIC's MAE beyond AGREEMENT_PCT of σ = 0's, every settled σ \
         lowers it, on both surfaces, and the last σ of the scan oscillates (MAE above f_r / 2)",
    );
    let distance = |s: f64| -> Result<f64> {
        let mut d = 0.0;
        for sc in TABLE_SCENARIOS {
            let paper = PAPER_OVERSHOOTS
                .iter()
                .find(|r| r.0 == sc)
                .map_or(f64::NAN, |r| r.2);
            d += (m(s, sc)?.overshoot_pct - paper).abs();
        }
        Ok(d)
    };
    // The scan's σ that is the core's f32 VIC_SIGMA (1e-3 is not exact in f32).
    #[allow(clippy::cast_possible_truncation)] // the comparison is in the core's f32
    let in_scan = SIGMA_SCAN
        .into_iter()
        .find(|&s| s as f32 == paper::VIC_SIGMA);
    let mut closest = in_scan.is_some();
    if let Some(chosen) = in_scan {
        let d = distance(chosen)?;
        for s in SIGMA_SCAN {
            closest &= distance(s)? >= d;
        }
    }
    md.claim(
        closest,
        "VIC's overshoot is matched by construction: VIC_SIGMA is the σ of the scan whose sine \
         and complex overshoots are closest to the paper's VIC overshoots (ideal plant)",
    );
    Ok(())
}
