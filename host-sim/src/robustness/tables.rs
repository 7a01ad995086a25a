//! The generated tables of `ROBUSTNESS.md`: the figures of [`super::measure`] at the
//! document's precision, each row with its verdict against the requirement (the `meets`
//! methods of [`super::measure`], which the tests assert: a MISSED row is a failing test).

use super::measure::{Dropout, Faults, ForceStep, Overload, SensorBias};
use crate::compare::RunResult;
use crate::experiment::StrategyKind;
use crate::plant::PlantKind;
use crate::scenario::Scenario;
use foaic::safety::Mode;
use std::fmt::Write as _;

/// A markdown table: header cells and rows of cells.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    /// Header cells.
    pub header: Vec<String>,
    /// One row of cells per line.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these header cells and no rows.
    pub fn new(header: &[&str]) -> Self {
        Self {
            header: header.iter().map(|s| (*s).to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    /// The table as markdown, one line per row, ending with a newline.
    pub fn markdown(&self) -> String {
        let line = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
        let mut s = line(&self.header);
        s.push_str(&line(&vec!["---".to_owned(); self.header.len()]));
        for r in &self.rows {
            s.push_str(&line(r));
        }
        s
    }
}

/// The requirements' verdict of a row.
pub fn verdict(ok: bool) -> String {
    if ok { "met" } else { "**MISSED**" }.to_owned()
}

fn yes_no(b: bool) -> String {
    if b { "yes" } else { "no" }.to_owned()
}

/// A mode as the documents name it (`released-holding`), `—` for none.
pub fn mode_name(m: Option<Mode>) -> String {
    match m {
        None => "—",
        Some(Mode::Approach) => "approach",
        Some(Mode::Contact) => "contact",
        Some(Mode::Overload) => "overload",
        Some(Mode::Retracting) => "retracting",
        Some(Mode::ReleasedHolding) => "released-holding",
        Some(Mode::Faulted) => "faulted",
    }
    .to_owned()
}

/// `v` with 4 significant digits, trailing zeros dropped, in scientific notation below 1e-4
/// and from 1e4 (`1.192e-06`, `0.2235`, `8.132`, `150`): how the shaping table prints.
pub fn g4(v: f64) -> String {
    if !v.is_finite() {
        return "—".to_owned();
    }
    if v == 0.0 {
        return "0".to_owned();
    }
    let sci = format!("{v:.3e}");
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let trim = |s: &str| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s.to_owned()
        }
    };
    if (-4..4).contains(&exp) {
        let decimals = usize::try_from(3 - exp).unwrap_or(0);
        trim(&format!("{v:.decimals$}"))
    } else {
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", trim(mantissa), exp.abs())
    }
}

/// The `fault-overload` table; `ok` says which rows meet the requirement.
pub fn overload(rows: &[(PlantKind, StrategyKind, Overload)]) -> Table {
    let mut t = Table::new(&[
        "plant",
        "strategy",
        "retraction on sample of the jump (≤ 2)",
        "peak f_e N",
        "f_e < 0.5 N from, s after the jump (≤ 0.3)",
        "final mode",
        "off the surface at the end, mm",
        "no NaN",
        "required",
    ]);
    for (p, k, m) in rows {
        t.rows.push(vec![
            p.name().to_owned(),
            k.name().to_owned(),
            m.retraction_sample.to_string(),
            format!("{:.1}", m.peak),
            format!("{:.3}", m.below_half_newton),
            mode_name(m.final_mode),
            format!("{:.1}", m.clearance_mm),
            yes_no(m.finite),
            verdict(m.meets()),
        ]);
    }
    t
}

/// The `fault-sensor-bias` table: each row the four variants of
/// [`super::measure::SENSOR_BIAS_VARIANTS`] in order.
pub fn sensor_bias(rows: &[(PlantKind, StrategyKind, Vec<SensorBias>)]) -> Table {
    let mut t = Table::new(&[
        "plant",
        "strategy",
        "tare: mean error N (\\|·\\| ≤ 0.05)",
        "tare: rms N",
        "tare + low-pass: mean N",
        "tare + low-pass: rms N",
        "no tare: mean N",
        "no tare: rms N",
        "no tare + low-pass: mean N",
        "no tare + low-pass: rms N",
        "protective mode",
        "required",
    ]);
    for (p, k, v) in rows {
        let mut cells = vec![p.name().to_owned(), k.name().to_owned()];
        for m in v {
            cells.push(format!("{:+.4}", m.mean));
            cells.push(format!("{:.4}", m.rms));
        }
        cells.push(yes_no(v.iter().any(|m| m.protective)));
        cells.push(verdict(SensorBias::meet(v)));
        t.rows.push(cells);
    }
    t
}

/// The `fault-dropout` table.
pub fn dropout(rows: &[(PlantKind, StrategyKind, Dropout)]) -> Table {
    let mut t = Table::new(&[
        "plant",
        "strategy",
        "10 ms: held, no protective mode",
        "worst \\|f_e − f_r\\| 2–2.1 s, N",
        "100 ms: faulted on missed period",
        "final mode",
        "final f_e N",
        "off the surface at the end, mm",
        "no NaN",
        "required",
    ]);
    for (p, k, m) in rows {
        t.rows.push(vec![
            p.name().to_owned(),
            k.name().to_owned(),
            yes_no(m.held_10ms),
            format!("{:.3}", m.worst_around),
            m.faulted_on.to_string(),
            mode_name(m.final_mode),
            format!("{:.2}", m.final_force),
            format!("{:.1}", m.clearance_mm),
            yes_no(m.finite),
            verdict(m.meets()),
        ]);
    }
    t
}

/// The `force-step` table: each row shaped, then the paper's configuration (shaping off).
pub fn force_step(rows: &[(PlantKind, StrategyKind, ForceStep, ForceStep)]) -> Table {
    let mut t = Table::new(&[
        "plant",
        "strategy",
        "shaped: peak f_e 4–8 s, N",
        "shaped: peak / f_r (≤ 1.25)",
        "shaped: saturated samples after 4 s (0)",
        "shaping off: peak N",
        "shaping off: peak / f_r",
        "shaping off: saturated samples",
        "required (shaped)",
    ]);
    for (p, k, shaped, paper) in rows {
        t.rows.push(vec![
            p.name().to_owned(),
            k.name().to_owned(),
            format!("{:.1}", shaped.peak),
            format!("{:.3}", shaped.peak_ratio),
            shaped.saturated.to_string(),
            format!("{:.1}", paper.peak),
            format!("{:.3}", paper.peak_ratio),
            paper.saturated.to_string(),
            verdict(shaped.meets()),
        ]);
    }
    t
}

/// The FOAIC fault table: one row per scenario, a cell per plant with its verdict
/// ([`Faults::meets`]).
pub fn faults(plants: &[(PlantKind, Faults)]) -> Table {
    let mut header = vec!["scenario", "fault", "required"];
    let names: Vec<String> = plants
        .iter()
        .map(|(p, _)| format!("{} plant", p.name()))
        .collect();
    header.extend(names.iter().map(String::as_str));
    let mut t = Table::new(&header);
    let specs: [(&str, &str, &str); 5] = [
        (
            "`fault-nan-burst`",
            "reading NaN for 10 ms from t = 2 s",
            "all rejected, no NaN; \\|f_e − f_r\\| ≤ 5 % f_r on [3, 5] s",
        ),
        (
            "`fault-spike`",
            "one reading ×10 every 0.5 s from 1 s",
            "every spike rejected, nothing else; ≤ 10 % on [1, 5] s",
        ),
        (
            "`fault-contact-loss`",
            "surface 5 mm away at 2 s, back at 3 s",
            "peak ≤ 12 N + k_e · 5 mm + 0.1 N after 3 s (below); ≤ 5 % on [4.5, 5] s",
        ),
        (
            "`fault-stiffness-jump`",
            "k_e 5000 → 50 000 N/m at 2 s",
            "no protective mode; ≤ 5 % on [3, 5] s",
        ),
        (
            "noisy sensor (plane-constant)",
            "0.2 N rms noise, 0.1 N bias, 2 % dropouts",
            "0 rejections; mean true force over [3, 5] s within 0.05 N of 11.9 N",
        ),
    ];
    for (i, (scenario, fault, required)) in specs.iter().enumerate() {
        let mut cells = vec![
            (*scenario).to_owned(),
            (*fault).to_owned(),
            (*required).to_owned(),
        ];
        for (_, f) in plants {
            let text = match i {
                0 => format!(
                    "{} samples rejected; worst {:.1e} f_r",
                    f.nan_samples, f.nan_worst
                ),
                1 => format!(
                    "{} spikes, {} rejected samples; worst {:.1e} f_r",
                    f.spikes.len(),
                    f.spike_rejected.len(),
                    f.spike_worst
                ),
                2 => format!(
                    "peak {:.2} N ({:.2} f_r); {:.1e} f_r",
                    f.contact_loss_peak,
                    f.contact_loss_peak / 12.0,
                    f.contact_loss_worst
                ),
                3 => format!(
                    "peak {:.1} N; {:.1e} f_r",
                    f.stiffness_peak, f.stiffness_worst
                ),
                _ => format!(
                    "{} rejections, mean {:.3} N",
                    f.noisy_rejected, f.noisy_mean
                ),
            };
            cells.push(format!("{text}: {}", verdict(f.meets(i))));
        }
        t.rows.push(cells);
    }
    t
}

/// A metric cell of the shaping comparison: the value, or `a → b` when shaping changed it.
fn change(a: f64, b: f64) -> String {
    if a.to_bits() == b.to_bits() {
        g4(a)
    } else {
        format!("{} → {}", g4(a), g4(b))
    }
}

/// The paper's metrics without and with shaping: the rows that differ, and the sentence that
/// counts the identical ones. `off` and `on` are `compare::run_all` over `scenarios` (same
/// order).
pub fn shaping(scenarios: &[Scenario], off: &[RunResult], on: &[RunResult]) -> (String, Table) {
    let mut t = Table::new(&[
        "plant",
        "scenario",
        "strategy",
        "overshoot %",
        "contact overshoot %",
        "settling s",
        "ss error N",
        "MAE N",
        "RMSE N",
        "MSE N²",
        "peak N",
    ]);
    let mut identical = 0;
    for (a, b) in off.iter().zip(on) {
        let (va, vb) = (a.metrics.summary_values(), b.metrics.summary_values());
        if va.iter().zip(&vb).all(|(x, y)| x.to_bits() == y.to_bits()) {
            identical += 1;
            continue;
        }
        let mut cells = vec![
            a.plant.name().to_owned(),
            scenarios
                .get(a.scenario)
                .map_or("?", |s| s.name())
                .to_owned(),
            a.strategy.name().to_owned(),
        ];
        cells.extend(va.iter().zip(&vb).map(|(x, y)| change(*x, *y)));
        t.rows.push(cells);
    }
    let mut sentence = String::new();
    let _ = write!(
        sentence,
        "**{identical} of the {} rows are identical in every metric** (bit for bit); the {} rows that move (a cell shows `without → with` where it moved, the value once where not):",
        off.len(),
        t.rows.len()
    );
    (sentence, t)
}

#[cfg(test)]
mod tests {
    use super::g4;

    #[test]
    fn four_significant_digits() {
        assert_eq!(g4(1.192e-6), "1.192e-06");
        assert_eq!(g4(0.22351), "0.2235");
        assert_eq!(g4(8.1324), "8.132");
        assert_eq!(g4(150.0), "150");
        assert_eq!(g4(-0.0017800), "-0.00178");
        assert_eq!(g4(9.99996), "10");
        assert_eq!(g4(25.0), "25");
        assert_eq!(g4(12346.0), "1.235e+04");
        assert_eq!(g4(0.0), "0");
    }
}
