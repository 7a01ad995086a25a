//! Overshoot and the start position: the scan of `approach_distance` on the two-link arm.

use super::*;
use std::fmt::Write as _;

/// The constant-force scenarios whose overshoots the paper quotes.
pub const OVERSHOOT_SCENARIOS: [BuiltinScenario; 3] = [
    BuiltinScenario::InclineConstant,
    BuiltinScenario::SineConstant,
    BuiltinScenario::ComplexConstant,
];

/// Start distance up to which the prose says the start adds little, m (1 cm, the largest of
/// [`APPROACHES`]).
const NEAR_START: f64 = 0.01;

/// What "a few per cent" of overshoot means in the prose, %.
const FEW_PCT: f64 = 5.0;

/// Start distances of the overshoot scan, m (two-link arm only: on the ideal plant x = x_d, so
/// the tool reaches x_d(0) ≈ x_r(0) after one sample whatever the start).
pub const APPROACH_SCAN: [f64; 6] = [0.0025, 0.005, 0.0075, 0.01, 0.015, 0.02];

/// The approach runs: every start of [`APPROACH_SCAN`] on the two-link arm, and those of
/// [`APPROACHES`] on both plants, for the three adaptive strategies on the overshoot scenarios.
pub(super) fn plan(jobs: &mut Vec<Job>) -> Result<()> {
    for scenario in OVERSHOOT_SCENARIOS {
        let base = builtin(scenario)?;
        for d in APPROACH_SCAN {
            let sc = variant(&base, &approach_label(d), |f| f.approach_distance = d)?;
            let plants: &[PlantKind] = if APPROACHES.contains(&d) {
                &PLANTS
            } else {
                &[PlantKind::TwoLink]
            };
            for &plant in plants {
                for kind in ADAPTIVE {
                    jobs.push(Job::new(
                        &approach_label(d),
                        scenario,
                        &sc,
                        Controller::Strategy(kind),
                        plant,
                    ));
                }
            }
        }
    }
    Ok(())
}

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("### Overshoot and the start position\n\n");
    md.push_str(
        "Two-link arm, constant force, overshoot % by how far short of x_r(0) the tool starts at \
         rest (key `approach_distance`):\n\n| surface | strategy | paper |",
    );
    let mut dists = vec![0.0];
    dists.extend(APPROACH_SCAN);
    for d in &dists {
        let _ = write!(md, " {} mm |", mm(*d));
    }
    md.push_str("\n|---|---|---|");
    for _ in &dists {
        md.push_str("---|");
    }
    md.push('\n');
    let mut notes = Vec::new();
    for (sc, p_aic, p_vic) in PAPER_OVERSHOOTS {
        for kind in ADAPTIVE {
            let paper = match kind {
                StrategyKind::Aic => Some(p_aic),
                StrategyKind::Vic => Some(p_vic),
                StrategyKind::Cic | StrategyKind::Foaic => None,
            };
            let _ = write!(
                md,
                "| {sc} | {} | {} |",
                kind.name().to_uppercase(),
                paper.map_or_else(|| "\"almost none\"".to_owned(), |p| format!("{p}"))
            );
            let mut closest: Option<(f64, f64, f64)> = None;
            for &d in &dists {
                let v = if d == 0.0 {
                    BASE.to_owned()
                } else {
                    approach_label(d)
                };
                let m = inp.metrics(&v, sc, Controller::Strategy(kind), PlantKind::TwoLink)?;
                let _ = write!(md, " {} |", num(m.overshoot_pct, 1));
                if let Some(p) = paper {
                    let e = (m.overshoot_pct - p).abs();
                    if closest.is_none_or(|c| e < c.0) {
                        closest = Some((e, d, m.overshoot_pct));
                    }
                }
            }
            md.push('\n');
            if let (Some(p), Some((_, d, o))) = (paper, closest) {
                notes.push(format!(
                    "{} on `{sc}`: paper {p} %, closest {} % at {} mm",
                    kind.name().to_uppercase(),
                    num(o, 1),
                    mm(d)
                ));
            }
        }
    }
    md.push_str("\nClosest start per row: ");
    md.push_str(&notes.join("; "));
    let mut small = 0.0_f64;
    let paper_aic = |sc: BuiltinScenario| {
        PAPER_OVERSHOOTS
            .iter()
            .find(|r| r.0 == sc)
            .map_or(f64::NAN, |r| r.1)
    };
    let (mut aic_unexplained, mut foaic_few) = (true, true);
    let mut strike = Vec::new();
    let mut struck_beyond_near = true;
    for kind in ADAPTIVE {
        let mut first: Option<f64> = None;
        for (sc, _, _) in PAPER_OVERSHOOTS {
            let a = inp.metrics(BASE, sc, Controller::Strategy(kind), PlantKind::TwoLink)?;
            let b = inp.metrics(
                &approach_label(0.01),
                sc,
                Controller::Strategy(kind),
                PlantKind::TwoLink,
            )?;
            small = small.max(b.overshoot_pct - a.overshoot_pct);
            for d in
                std::iter::once(0.0).chain(APPROACH_SCAN.into_iter().filter(|&d| d <= NEAR_START))
            {
                let v = if d == 0.0 {
                    BASE.to_owned()
                } else {
                    approach_label(d)
                };
                let m = inp.metrics(&v, sc, Controller::Strategy(kind), PlantKind::TwoLink)?;
                match kind {
                    StrategyKind::Aic => {
                        aic_unexplained &= !agrees(m.overshoot_pct, paper_aic(sc));
                    }
                    StrategyKind::Foaic => foaic_few &= m.overshoot_pct <= FEW_PCT,
                    StrategyKind::Cic | StrategyKind::Vic => {}
                }
            }
            for d in APPROACH_SCAN {
                let m = inp.metrics(
                    &approach_label(d),
                    sc,
                    Controller::Strategy(kind),
                    PlantKind::TwoLink,
                )?;
                if m.overshoot_pct >= 100.0 && first.is_none_or(|f| d < f) {
                    first = Some(d);
                }
            }
        }
        struck_beyond_near &= first.is_some_and(|d| d > NEAR_START);
        strike.push(format!(
            "{} {}",
            kind.name().to_uppercase(),
            first.map_or_else(
                || "never in the scan".to_owned(),
                |d| format!("from {} mm", mm(d))
            )
        ));
    }
    md.claim(
        struck_beyond_near,
        "every adaptive strategy reaches 100 % overshoot somewhere in the scan, and only beyond \
         NEAR_START",
    );
    md.claim(
        aic_unexplained,
        "the start does not explain the paper's AIC overshoots: no start up to NEAR_START brings \
         any AIC overshoot within AGREEMENT_PCT of the paper's (two-link)",
    );
    md.claim(
        foaic_few,
        "FOAIC's overshoot stays at most FEW_PCT for every start up to NEAR_START (two-link)",
    );
    let mut aic_vs_vic = true;
    for (sc, p_aic, p_vic) in PAPER_OVERSHOOTS {
        let m = |kind| inp.metrics(BASE, sc, Controller::Strategy(kind), PlantKind::TwoLink);
        aic_vs_vic &= p_aic > p_vic
            && m(StrategyKind::Aic)?.overshoot_pct < m(StrategyKind::Vic)?.overshoot_pct;
    }
    md.claim(
        aic_vs_vic,
        "the paper's AIC overshoots more than its VIC on all three surfaces, ours less (two-link, \
         start at x_r(0))",
    );
    let overshoots = |kind| {
        PAPER_OVERSHOOTS
            .iter()
            .map(|&(sc, _, _)| {
                let m = inp.metrics(BASE, sc, Controller::Strategy(kind), PlantKind::TwoLink)?;
                Ok(num(m.overshoot_pct, 1))
            })
            .collect::<Result<Vec<String>>>()
    };
    let (aic_overshoots, vic_overshoots) = (
        overshoots(StrategyKind::Aic)?,
        overshoots(StrategyKind::Vic)?,
    );
    let paper = |vic: bool| {
        PAPER_OVERSHOOTS
            .iter()
            .map(|r| if vic { r.2 } else { r.1 }.to_string())
            .collect::<Vec<_>>()
            .join(" / ")
    };
    let _ = writeln!(
        md,
        ".\n\nUp to 1 cm short of x_r(0) the start adds at most {} points of overshoot to any \
         row; further out the tool strikes the surface and the overshoot reaches 100 % or more \
         ({}). So the start does not explain the \
         paper's AIC overshoots ({} %): ours are {} % at x_r(0). VIC's are {} % against the \
         paper's {} %, σ being the scan's closest match to them (above). FOAIC's stay at a few \
         per cent, as the \
         paper says, for any start up to 1 cm. The paper's AIC overshoots more than its VIC; our \
         AIC overshoots less. **Not found**: the one choice not varied here is the AIC law \
         itself (ref. [20]), which the paper does not give.\n",
        num(small, 1),
        strike.join(", "),
        paper(false),
        aic_overshoots.join(" / "),
        vic_overshoots.join(" / "),
        paper(true),
    );
    Ok(())
}
