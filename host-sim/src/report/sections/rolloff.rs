//! FOAIC and the derivative roll-off: the scan of the roll-off corner and ω_h.

use super::*;
use crate::scenario::Rolloff;
use std::fmt::Write as _;

/// FOPID derivative roll-off corners of the scan, rad/s (None: no roll-off, the paper's law).
pub const ROLLOFF_SCAN: [Option<f64>; 7] = [
    None,
    Some(50.0),
    Some(100.0),
    Some(150.0),
    Some(200.0),
    Some(300.0),
    Some(1000.0),
];

/// What "within about 1 %" means in the prose, %: 1.5, the 1 % the sentence names rounded to
/// its one significant digit.
const ABOUT_ONE_PCT: f64 = 1.5;

pub(super) fn rolloff_label(w: Option<f64>) -> String {
    w.map_or_else(|| "rolloff-none".to_owned(), |w| format!("rolloff-{w}"))
}

/// FOAIC with every roll-off corner of [`ROLLOFF_SCAN`], and with ω_h = 100 rad/s and no
/// roll-off, on both table scenarios and plants.
pub(super) fn plan(jobs: &mut Vec<Job>) -> Result<()> {
    let foaic = Controller::Strategy(StrategyKind::Foaic);
    for scenario in TABLE_SCENARIOS {
        let base = builtin(scenario)?;
        for w in ROLLOFF_SCAN {
            let sc = variant(&base, &rolloff_label(w), |f| {
                f.controller.derivative_rolloff =
                    Some(w.map_or_else(|| Rolloff::Off("none".into()), Rolloff::Corner));
            })?;
            for plant in PLANTS {
                jobs.push(Job::new(&rolloff_label(w), scenario, &sc, foaic, plant));
            }
        }
        let wh = variant(&base, "omega-h-100-no-rolloff", |f| {
            f.controller.omega_h = 100.0;
            f.controller.derivative_rolloff = Some(Rolloff::Off("none".into()));
        })?;
        for plant in PLANTS {
            jobs.push(Job::new(
                "omega-h-100-no-rolloff",
                scenario,
                &wh,
                foaic,
                plant,
            ));
        }
    }
    Ok(())
}

pub(super) fn write(md: &mut Doc, inp: &Inputs) -> Result<()> {
    md.push_str("### FOAIC and the derivative roll-off\n\n");
    md.push_str(
        "The paper's eq. 36 has no roll-off on k_d s^μ; over the band [1e-3, 1e3] rad/s its \
         Oustaloup gain at high frequency is k_d ω_h^μ. FOAIC, both table scenarios, MAE with Δ \
         to the paper, by roll-off corner (key `controller.derivative_rolloff`), and with the band \
         edge ω_h lowered to 100 rad/s instead of a roll-off:\n\n",
    );
    md.push_str("| derivative | sine ideal | sine two-link | complex ideal | complex two-link |\n|---|---|---|---|---|\n");
    let mut variants: Vec<(String, String)> = ROLLOFF_SCAN
        .iter()
        .map(|&w| {
            (
                super::rolloff::rolloff_label(w),
                w.map_or_else(
                    || "no roll-off (paper)".to_owned(),
                    |w| format!("roll-off {w} rad/s"),
                ),
            )
        })
        .collect();
    variants.push((
        "omega-h-100-no-rolloff".into(),
        "ω_h = 100 rad/s, no roll-off".into(),
    ));
    // Worst |Δ MAE| on the sine surface, ideal plant: with any bandwidth limit, and without.
    let (mut limited, mut bare) = (0.0_f64, f64::NAN);
    // Worst |Δ MAE| on the complex surface over every row, and whether every bandwidth-limited
    // row agrees with the paper on both surfaces and plants.
    let (mut complex_worst, mut all_fit) = (0.0_f64, true);
    let [sine, complex] = TABLE_SCENARIOS;
    let sine_paper = paper_mae(sine, StrategyKind::Foaic);
    for (v, label) in &variants {
        let _ = write!(md, "| {label} |");
        for sc in TABLE_SCENARIOS {
            let paper = paper_mae(sc, StrategyKind::Foaic);
            for plant in PLANTS {
                let m = inp.metrics(v, sc, Controller::Strategy(StrategyKind::Foaic), plant)?;
                if sc == complex {
                    complex_worst = complex_worst.max(rel(m.mae, paper).abs());
                }
                if *v != rolloff_label(None) {
                    all_fit &= agrees(m.mae, paper);
                }
                let _ = write!(
                    md,
                    " {} ({}) |",
                    num(m.mae, 4),
                    signed_pct(rel(m.mae, paper))
                );
            }
        }
        md.push('\n');
        let m = inp.metrics(
            v,
            sine,
            Controller::Strategy(StrategyKind::Foaic),
            PlantKind::Ideal,
        )?;
        let d = rel(m.mae, sine_paper).abs();
        if *v == super::rolloff::rolloff_label(None) {
            bare = d;
        } else {
            limited = limited.max(d);
        }
    }
    md.claim(
        !agrees(
            inp.metrics(
                &rolloff_label(None),
                sine,
                Controller::Strategy(StrategyKind::Foaic),
                PlantKind::Ideal,
            )?
            .mae,
            sine_paper,
        ) && limited < bare,
        "without a bandwidth limit the sine FOAIC MAE is beyond AGREEMENT_PCT (ideal plant), and \
         every limit brings it closer",
    );
    md.claim(
        complex_worst <= ABOUT_ONE_PCT,
        "the complex FOAIC MAE stays within about 1 % (ABOUT_ONE_PCT) of the paper's in every row",
    );
    md.claim(
        all_fit,
        "every bandwidth limit of the scan fits: sine and complex FOAIC MAE within AGREEMENT_PCT \
         on both plants",
    );
    let _ = writeln!(
        md,
        "\nWithout a bandwidth limit on D^μ the sine FOAIC MAE is {} % off (ideal plant); every \
         roll-off corner of the scan, and ω_h = 100 rad/s without a roll-off, puts it within {} %, \
         while the complex row stays within about 1 % in every case. The runs are consistent with \
         the paper's FOPID having had a bandwidth limit on its derivative that it does not state; \
         which one cannot be told from the tables (50–1000 rad/s all fit).\n",
        num(bare, 1),
        num(limited, 1)
    );
    Ok(())
}
