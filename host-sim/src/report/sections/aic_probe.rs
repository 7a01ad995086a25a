//! AIC on the sine surface: one shared parameter changed at a time ([`AicProbe`]).

use super::*;
use crate::scenario::ScenarioFile;
use std::fmt::Write as _;

/// A change of the AIC probe (ideal plant, AIC and FOAIC on both table scenarios): each a
/// parameter the two strategies share.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AicProbe {
    /// η2 = 11 (paper 13).
    Eta2Low,
    /// η2 = 14.
    Eta2High,
    /// η1 = 50 (paper 75).
    Eta1Low,
    /// η1 = 100.
    Eta1High,
    /// Impedance stiffness k = 0 (paper 80).
    ImpedanceK0,
    /// T = 0.1 ms (paper 0.2 ms).
    PeriodShort,
    /// T = 0.5 ms.
    PeriodLong,
    /// The error window 0–5 s (paper 1–5 s).
    WindowFromZero,
}

impl AicProbe {
    /// Every probe, in the table's order.
    pub const ALL: [Self; 8] = [
        Self::Eta2Low,
        Self::Eta2High,
        Self::Eta1Low,
        Self::Eta1High,
        Self::ImpedanceK0,
        Self::PeriodShort,
        Self::PeriodLong,
        Self::WindowFromZero,
    ];

    /// The variant label (run keys, scenario origin).
    pub const fn label(self) -> &'static str {
        match self {
            Self::Eta2Low => "eta2-11",
            Self::Eta2High => "eta2-14",
            Self::Eta1Low => "eta1-50",
            Self::Eta1High => "eta1-100",
            Self::ImpedanceK0 => "k-0",
            Self::PeriodShort => "T-1e-4",
            Self::PeriodLong => "T-5e-4",
            Self::WindowFromZero => "window-0-5",
        }
    }

    /// The table's description of the change.
    pub const fn description(self) -> &'static str {
        match self {
            Self::Eta2Low => "η2 = 11 (paper 13)",
            Self::Eta2High => "η2 = 14",
            Self::Eta1Low => "η1 = 50 (paper 75)",
            Self::Eta1High => "η1 = 100",
            Self::ImpedanceK0 => "impedance k = 0 (paper 80)",
            Self::PeriodShort => "T = 0.1 ms (paper 0.2 ms)",
            Self::PeriodLong => "T = 0.5 ms",
            Self::WindowFromZero => "error window 0–5 s (paper 1–5 s)",
        }
    }

    /// Applies the change to a scenario file.
    pub fn apply(self, f: &mut ScenarioFile) {
        match self {
            Self::Eta2Low => f.controller.eta2 = 11.0,
            Self::Eta2High => f.controller.eta2 = 14.0,
            Self::Eta1Low => f.controller.eta1 = 50.0,
            Self::Eta1High => f.controller.eta1 = 100.0,
            Self::ImpedanceK0 => f.controller.k = 0.0,
            Self::PeriodShort => f.sample_period = 1e-4,
            Self::PeriodLong => f.sample_period = 5e-4,
            Self::WindowFromZero => f.error_window = [0.0, 5.0],
        }
    }
}

/// AIC and FOAIC under every [`AicProbe`], ideal plant, both table scenarios.
pub(super) fn plan(jobs: &mut Vec<Job>) -> Result<()> {
    let aic = Controller::Strategy(StrategyKind::Aic);
    let foaic = Controller::Strategy(StrategyKind::Foaic);
    for table in TABLE_SCENARIOS {
        let base = builtin(table)?;
        for probe in AicProbe::ALL {
            let sc = variant(&base, probe.label(), |f| probe.apply(f))?;
            for c in [aic, foaic] {
                jobs.push(Job::new(probe.label(), table, &sc, c, PlantKind::Ideal));
            }
        }
    }
    Ok(())
}

/// One row of the probe table on one table scenario: AIC's and FOAIC's MAE and AIC's
/// overshoot.
#[derive(Debug, Clone, Copy)]
struct Cell {
    aic_mae: f64,
    foaic_mae: f64,
    aic_overshoot: f64,
}

impl Cell {
    fn ratio(self) -> f64 {
        self.aic_mae / self.foaic_mae
    }
}

fn cell(inp: &Inputs, variant: &str, sc: BuiltinScenario) -> Result<Cell> {
    let m = |kind| inp.metrics(variant, sc, Controller::Strategy(kind), PlantKind::Ideal);
    let (a, f) = (m(StrategyKind::Aic)?, m(StrategyKind::Foaic)?);
    Ok(Cell {
        aic_mae: a.mae,
        foaic_mae: f.mae,
        aic_overshoot: a.overshoot_pct,
    })
}

fn paper_ratio(sc: BuiltinScenario) -> f64 {
    paper_mae(sc, StrategyKind::Aic) / paper_mae(sc, StrategyKind::Foaic)
}

fn paper_overshoot(sc: BuiltinScenario) -> f64 {
    PAPER_OVERSHOOTS
        .iter()
        .find(|r| r.0 == sc)
        .map_or(f64::NAN, |r| r.1)
}

/// Share of the gap between our base value and the paper's that a probe may close while the
/// prose still says it does not move the value "towards the paper's" or "leaves it where it
/// is": a tenth, so the claim is about what the table shows to two decimals, not about noise in
/// the last digit.
const STILL_FRACTION: f64 = 0.1;

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("### AIC on the sine surface\n\n");
    md.push_str(
        "Our AIC matches Table 3 (complex) but is better than Table 2 (sine). AIC and FOAIC share \
         the estimator and the reference, so a shared parameter moves both; the ratio AIC/FOAIC \
         of the MAE isolates what differs between them. Ideal plant, one change at a time:\n\n",
    );
    let [sine, complex] = TABLE_SCENARIOS;
    let base_aic = |sc| {
        inp.metrics(
            BASE,
            sc,
            Controller::Strategy(StrategyKind::Aic),
            PlantKind::Ideal,
        )
    };
    let (base_sine, base_cx) = (base_aic(sine)?, base_aic(complex)?);
    let paper_sine = paper_metrics(sine, StrategyKind::Aic).unwrap_or([f64::NAN; 3]);
    let paper_cx = paper_metrics(complex, StrategyKind::Aic).unwrap_or([f64::NAN; 3]);
    md.claim(
        metric_values(&base_cx)
            .iter()
            .zip(paper_cx)
            .all(|(&o, p)| agrees(o, p)),
        "our AIC matches Table 3: every complex AIC cell within AGREEMENT_PCT (ideal plant)",
    );
    md.claim(
        metric_values(&base_sine)
            .iter()
            .zip(paper_sine)
            .all(|(&o, p)| o < p)
            && !agrees(base_sine.mae, paper_sine[0]),
        "our AIC is better than Table 2: every sine AIC cell below the paper's, the MAE beyond \
         AGREEMENT_PCT",
    );
    md.push_str("| change | sine AIC MAE | sine FOAIC MAE | sine ratio | sine AIC overshoot % | complex AIC MAE | complex FOAIC MAE | complex ratio | complex AIC overshoot % |\n|---|---|---|---|---|---|---|---|---|\n");
    let labels: Vec<(&str, &str)> = std::iter::once((BASE, "none (built-in)"))
        .chain(AicProbe::ALL.iter().map(|p| (p.label(), p.description())))
        .collect();
    let _ = write!(md, "| the paper's Tables 2–3 |");
    for sc in TABLE_SCENARIOS {
        let _ = write!(
            md,
            " {} | {} | {} | {} |",
            paper_mae(sc, StrategyKind::Aic),
            paper_mae(sc, StrategyKind::Foaic),
            num(paper_ratio(sc), 2),
            paper_overshoot(sc)
        );
    }
    md.push('\n');
    for (v, what) in labels {
        let _ = write!(md, "| {what} |");
        for sc in TABLE_SCENARIOS {
            let c = cell(inp, v, sc)?;
            let _ = write!(
                md,
                " {} | {} | {} | {} |",
                num(c.aic_mae, 4),
                num(c.foaic_mae, 4),
                num(c.ratio(), 2),
                num(c.aic_overshoot, 1)
            );
        }
        md.push('\n');
    }
    claims(md, inp)?;
    let _ = writeln!(
        md,
        "\nη1, η2, k and T move AIC and FOAIC together and leave the ratios where they are (the \
         errors fall as either estimator gain rises: both strategies share the estimator's lag \
         behind the moving surface), and none moves AIC's overshoot towards the paper's. η1 = 50 \
         brings the sine AIC MAE to the paper's but raises every other row of both tables. Counting the first second (window 0–5 s) adds the contact transient, which \
         raises the sine ratio but the complex one as much, away from the paper's complex ratio. The start \
         position does not move the rows ([Sensitivity](#sensitivity-to-the-unstated-choices), \
         [start position](#overshoot-and-the-start-position)). **Not found**: no shared choice \
         tried reproduces the paper's sine AIC row (ours {} against {}) while keeping its \
         complex row (ours {} against {}). Our AIC is a reconstruction of ref. [20] (the paper \
         gives no law); its sine row stays unexplained.\n",
        num(base_sine.mae, 4),
        paper_mae(sine, StrategyKind::Aic),
        num(base_cx.mae, 4),
        paper_mae(complex, StrategyKind::Aic)
    );
    Ok(())
}

/// The claims of the paragraph under the probe table, against the table's numbers.
fn claims(md: &mut Doc, inp: &Inputs) -> Result<()> {
    use AicProbe as P;
    let [sine, complex] = TABLE_SCENARIOS;
    // The probes of shared parameters (η1, η2, k, T); the window is a change of metric.
    let shared = [
        P::Eta2Low,
        P::Eta2High,
        P::Eta1Low,
        P::Eta1High,
        P::ImpedanceK0,
        P::PeriodShort,
        P::PeriodLong,
    ];
    let base = [cell(inp, BASE, sine)?, cell(inp, BASE, complex)?];
    let [base_sine, base_cx] = base;
    let probe = |p: AicProbe, sc: BuiltinScenario| cell(inp, p.label(), sc);
    let ratio_scale = STILL_FRACTION * (paper_ratio(sine) - base_sine.ratio()).abs();
    let mut ratios_still = true;
    let mut overshoot_not_closer = true;
    for p in shared {
        for (b, sc) in base.iter().zip(TABLE_SCENARIOS) {
            let c = probe(p, sc)?;
            ratios_still &= (c.ratio() - b.ratio()).abs() <= ratio_scale;
            let gap = (paper_overshoot(sc) - b.aic_overshoot).abs();
            overshoot_not_closer &=
                gap - (paper_overshoot(sc) - c.aic_overshoot).abs() <= STILL_FRACTION * gap;
        }
    }
    md.claim(
        ratios_still,
        "η1, η2, k and T leave the ratios where they are: each moves the AIC/FOAIC ratio by at \
         most STILL_FRACTION of the gap between our sine ratio and the paper's",
    );
    md.claim(
        overshoot_not_closer,
        "none of η1, η2, k, T moves AIC's overshoot towards the paper's: none closes more than \
         STILL_FRACTION of the gap",
    );
    let mut falls = true;
    for (b, sc) in base.iter().zip(TABLE_SCENARIOS) {
        for (low, high) in [(P::Eta1Low, P::Eta1High), (P::Eta2Low, P::Eta2High)] {
            let (l, h) = (probe(low, sc)?, probe(high, sc)?);
            falls &= h.aic_mae < b.aic_mae && b.aic_mae < l.aic_mae;
            falls &= h.foaic_mae < b.foaic_mae && b.foaic_mae < l.foaic_mae;
        }
    }
    md.claim(
        falls,
        "AIC's and FOAIC's MAE fall as η1 or η2 rises, on both surfaces",
    );
    let (e_sine, e_cx) = (probe(P::Eta1Low, sine)?, probe(P::Eta1Low, complex)?);
    md.claim(
        agrees(e_sine.aic_mae, paper_mae(sine, StrategyKind::Aic))
            && e_sine.foaic_mae > base_sine.foaic_mae
            && e_cx.aic_mae > base_cx.aic_mae
            && e_cx.foaic_mae > base_cx.foaic_mae,
        "η1 = 50 brings the sine AIC MAE within AGREEMENT_PCT of the paper's and raises the \
         other three MAEs of its row",
    );
    let (w_sine, w_cx) = (
        probe(P::WindowFromZero, sine)?,
        probe(P::WindowFromZero, complex)?,
    );
    let (rise_sine, rise_cx) = (
        w_sine.ratio() - base_sine.ratio(),
        w_cx.ratio() - base_cx.ratio(),
    );
    md.claim(
        rise_sine > 0.0
            && rise_cx >= 0.5 * rise_sine
            && (w_cx.ratio() - paper_ratio(complex)).abs()
                > (base_cx.ratio() - paper_ratio(complex)).abs(),
        "the 0–5 s window raises the sine ratio, the complex one by at least half as much, away \
         from the paper's complex ratio",
    );
    let mut found = false;
    for v in std::iter::once(BASE).chain(AicProbe::ALL.iter().map(|p| p.label())) {
        let (s, c) = (cell(inp, v, sine)?, cell(inp, v, complex)?);
        found |= agrees(s.aic_mae, paper_mae(sine, StrategyKind::Aic))
            && agrees(c.aic_mae, paper_mae(complex, StrategyKind::Aic));
    }
    md.claim(
        !found,
        "Not found: no row of the probe table has both the sine and the complex AIC MAE within \
         AGREEMENT_PCT of the paper's",
    );
    Ok(())
}
