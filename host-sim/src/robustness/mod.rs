//! `robustness`: measures the fault and safety scenarios and writes the measured tables of
//! `ROBUSTNESS.md` between their markers, so that no figure there is copied by hand:
//!
//! ```text
//! <!-- generated: NAME -->
//! ... (replaced on every run)
//! <!-- end generated: NAME -->
//! ```
//!
//! The text around the markers is left as it is. A marker missing, repeated or unknown is an
//! error naming it (a table must not silently stop being regenerated). CI runs [`COMMAND`] and
//! `git diff --exit-code -- ROBUSTNESS.md`, as for `REPRODUCTION.md`. The figures are those of
//! [`measure`], whose requirement checks (`meets`) the tests in `tests/tests/supervision.rs`
//! and `tests/tests/faults.rs` assert, and of [`limits`] (binding set-point limits and their
//! anti-windup), whose ideal 1-D loop `core/tests/guard_limits.rs` asserts.

pub mod limits;
pub mod measure;
pub mod tables;

use crate::compare;
use crate::experiment::StrategyKind;
use crate::plant::PlantKind;
use crate::report;
use anyhow::{anyhow, Context, Result};
use indicatif::ProgressBar;
use measure::PLANTS;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The command that regenerates the tables (quoted in the document).
pub const COMMAND: &str = "cargo run --release -p foaic-sim -- robustness";

/// File name of the document, at the repository root.
pub const FILE: &str = "ROBUSTNESS.md";

/// `ROBUSTNESS.md` at the repository root.
pub fn default_path() -> PathBuf {
    report::default_out_dir().join(FILE)
}

/// One generated block: its marker name and its markdown.
#[derive(Debug, Clone)]
pub struct Block {
    /// The `NAME` of its markers.
    pub name: &'static str,
    /// What goes between them.
    pub markdown: String,
}

/// What [`generate`] did.
#[derive(Debug)]
pub struct Generated {
    /// The blocks written.
    pub blocks: Vec<Block>,
    /// Simulator runs performed.
    pub runs: usize,
    /// Wall time, s.
    pub wall_s: f64,
}

/// Every (plant, strategy) pair in table order.
fn pairs() -> Vec<(PlantKind, StrategyKind)> {
    PLANTS
        .iter()
        .flat_map(|&p| StrategyKind::ALL.map(move |k| (p, k)))
        .collect()
}

/// Runs every scenario of the tables (in parallel) and renders the blocks.
pub fn blocks() -> Result<(Vec<Block>, usize)> {
    let pairs = pairs();
    let overload: Vec<_> = pairs
        .par_iter()
        .map(|&(p, k)| Ok((p, k, measure::overload(k, p)?)))
        .collect::<Result<_>>()?;
    let bias: Vec<_> = pairs
        .par_iter()
        .map(|&(p, k)| {
            let v = measure::SENSOR_BIAS_VARIANTS
                .par_iter()
                .map(|(_, ov)| measure::sensor_bias(k, p, ov))
                .collect::<Result<Vec<_>>>()?;
            Ok((p, k, v))
        })
        .collect::<Result<_>>()?;
    let dropout: Vec<_> = pairs
        .par_iter()
        .map(|&(p, k)| Ok((p, k, measure::dropout(k, p)?)))
        .collect::<Result<_>>()?;
    let step: Vec<_> = pairs
        .par_iter()
        .map(|&(p, k)| {
            let (shaped, paper) = rayon::join(
                || measure::force_step(k, p, true),
                || measure::force_step(k, p, false),
            );
            Ok((p, k, shaped?, paper?))
        })
        .collect::<Result<_>>()?;
    let faults: Vec<_> = PLANTS
        .par_iter()
        .map(|&p| Ok((p, measure::faults(p)?)))
        .collect::<Result<_>>()?;

    let builtins = report::figure_scenarios();
    let load = |overrides: &[String]| -> Result<Vec<crate::scenario::Scenario>> {
        builtins
            .iter()
            .map(|b| Ok(b.load()?.with_overrides(overrides)?))
            .collect()
    };
    let off_scenarios = load(&[])?;
    let on_scenarios = load(&["controller.shaping=true".to_owned()])?;
    let off = compare::run_all(&off_scenarios, &PLANTS, &ProgressBar::hidden())?;
    let on = compare::run_all(&on_scenarios, &PLANTS, &ProgressBar::hidden())?;
    let (sentence, shaping) = tables::shaping(&off_scenarios, &off, &on);
    let (ideal, stiff) = rayon::join(limits::ideal_rows, limits::stiff_rows);
    let (ideal, stiff) = (ideal?, stiff?);
    let limited_scenarios = load(&limits::compare_overrides())?;
    let (with, without) = rayon::join(
        || limits::compare(&limited_scenarios, &PLANTS, true),
        || limits::compare(&limited_scenarios, &PLANTS, false),
    );
    let (with, without) = (with?, without?);
    let (limited, limited_sentence, limited_rows) =
        limits::compare_tables(&off_scenarios, &off, &with, &without);

    let runs = overload.len()
        + bias.len() * measure::SENSOR_BIAS_VARIANTS.len()
        + dropout.len()
        + 2 * step.len()
        + 5 * faults.len()
        + off.len()
        + on.len()
        + 2 * ideal.rows.len()
        + 2 * stiff.rows.len()
        + with.len()
        + without.len();
    let blocks = vec![
        Block {
            name: "faults",
            markdown: tables::faults(&faults).markdown(),
        },
        Block {
            name: "fault-overload",
            markdown: tables::overload(&overload).markdown(),
        },
        Block {
            name: "fault-sensor-bias",
            markdown: tables::sensor_bias(&bias).markdown(),
        },
        Block {
            name: "fault-dropout",
            markdown: tables::dropout(&dropout).markdown(),
        },
        Block {
            name: "force-step",
            markdown: tables::force_step(&step).markdown(),
        },
        Block {
            name: "shaping-metrics",
            markdown: format!("{sentence}\n\n{}", shaping.markdown()),
        },
        Block {
            name: "binding-limits-ideal",
            markdown: limits::ideal_table(&ideal).markdown(),
        },
        Block {
            name: "binding-limits-stiff",
            markdown: limits::ideal_table(&stiff).markdown(),
        },
        Block {
            name: "binding-limits-compare",
            markdown: format!(
                "{}\n{limited_sentence}\n\n{}",
                limited.markdown(),
                limited_rows.markdown()
            ),
        },
    ];
    Ok((blocks, runs))
}

fn begin(name: &str) -> String {
    format!("<!-- generated: {name} -->")
}

fn end(name: &str) -> String {
    format!("<!-- end generated: {name} -->")
}

/// `text` with what lies between each block's markers (each alone on its line) replaced by the
/// block, a blank line on each side. Fails naming the marker when a block's markers are
/// missing, repeated or unclosed, or when the text has a `generated:` marker no block fills.
pub fn splice(text: &str, blocks: &[Block]) -> Result<String> {
    let mut out = String::with_capacity(text.len());
    let mut seen = vec![0usize; blocks.len()];
    let mut lines = text.split_inclusive('\n');
    while let Some(line) = lines.next() {
        out.push_str(line);
        let l = line.trim();
        let Some(name) = l
            .strip_prefix("<!-- generated: ")
            .and_then(|s| s.strip_suffix(" -->"))
        else {
            continue;
        };
        let (i, block) = blocks
            .iter()
            .enumerate()
            .find(|(_, b)| b.name == name)
            .ok_or_else(|| anyhow!("`{l}`: no table of that name is generated"))?;
        if let Some(n) = seen.get_mut(i) {
            *n += 1;
        }
        let close = end(name);
        let closing = lines
            .by_ref()
            .find(|l| l.trim() == close)
            .ok_or_else(|| anyhow!("`{l}` has no `{close}` after it"))?;
        out.push('\n');
        out.push_str(block.markdown.trim_end());
        out.push_str("\n\n");
        out.push_str(closing);
    }
    for (b, n) in blocks.iter().zip(&seen) {
        if *n != 1 {
            return Err(anyhow!(
                "`{}` must appear once, alone on a line, followed by `{}` (found {n})",
                begin(b.name),
                end(b.name)
            ));
        }
    }
    Ok(out)
}

/// Measures everything and rewrites the blocks of the document at `path`.
pub fn generate(path: &Path) -> Result<Generated> {
    let start = Instant::now();
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read `{}`", path.display()))?;
    let (blocks, runs) = blocks()?;
    let new = splice(&text, &blocks).with_context(|| format!("in `{}`", path.display()))?;
    std::fs::write(path, new).with_context(|| format!("cannot write `{}`", path.display()))?;
    Ok(Generated {
        blocks,
        runs,
        wall_s: start.elapsed().as_secs_f64(),
    })
}

#[cfg(test)]
mod tests {
    use super::{splice, Block};

    fn block(name: &'static str, md: &str) -> Block {
        Block {
            name,
            markdown: md.to_owned(),
        }
    }

    #[test]
    fn splice_replaces_between_the_markers_only() {
        let text = "a\n<!-- generated: t -->\nold\n<!-- end generated: t -->\nb\n";
        let out = splice(text, &[block("t", "| x |\n")]).unwrap();
        assert_eq!(
            out,
            "a\n<!-- generated: t -->\n\n| x |\n\n<!-- end generated: t -->\nb\n"
        );
        // Idempotent.
        assert_eq!(splice(&out, &[block("t", "| x |\n")]).unwrap(), out);
    }

    #[test]
    fn splice_names_a_missing_repeated_or_unknown_marker() {
        let e = splice("a\n", &[block("t", "x")]).unwrap_err().to_string();
        assert!(e.contains("<!-- generated: t -->"), "{e}");
        let twice = "<!-- generated: t -->\n<!-- end generated: t -->\n".repeat(2);
        assert!(splice(&twice, &[block("t", "x")]).is_err());
        let unclosed = "<!-- generated: t -->\nx\n";
        assert!(splice(unclosed, &[block("t", "x")]).is_err());
        let unknown = "<!-- generated: u -->\n<!-- end generated: u -->\n";
        let e = splice(unknown, &[]).unwrap_err().to_string();
        assert!(e.contains("generated: u"), "{e}");
    }
}
