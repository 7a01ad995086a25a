//! The committed fixtures are what the f64 reference code produces today: a subset of them is
//! regenerated the way `cargo run --release -p foaic-sim --example bless` writes them and must
//! equal the committed files byte for byte (the writer is deterministic: no time stamp, fixed
//! compression). Without this, a change of the reference code (or of a built-in scenario) would
//! leave the conformance tests comparing the core against a stale reference.
//!
//! The subset covers every strategy and both plants, and each kind of scenario (a step of the
//! stiffness, the surface position and the desired force; a moving surface; a varying f_r),
//! at a fraction of the cost of all 88 traces.

use anyhow::{anyhow, Context, Result};
use foaic_sim::experiment::{BuiltinScenario, StrategyKind};
use foaic_sim::f64ref::adapter::bless;
use foaic_sim::f64ref::adapter::two_link;
use foaic_sim::f64ref::fixture::{self, Row};
use foaic_tests::DECIMATION;
use std::path::{Path, PathBuf};

/// Ideal-plant fixtures regenerated: (scenario, strategy).
const IDEAL: [(BuiltinScenario, &str); 4] = [
    (BuiltinScenario::StiffnessStep, "cic"),
    (BuiltinScenario::SineVariable, "aic"),
    (BuiltinScenario::PositionStep, "vic"),
    (BuiltinScenario::ForceStep, "foaic"),
];

/// Two-link fixtures regenerated: (scenario, strategy).
const TWO_LINK: [(BuiltinScenario, StrategyKind); 2] = [
    (BuiltinScenario::ComplexConstant, StrategyKind::Foaic),
    (BuiltinScenario::InclineVariable, StrategyKind::Cic),
];

/// Writes `rows` with the fixture writer under `dir` and compares the bytes with `committed`;
/// on a difference, names the first row that differs.
fn same_as_committed(rows: &[Row], committed: &Path, dir: &Path) -> Result<Option<String>> {
    let fresh = dir.join(
        committed
            .file_name()
            .ok_or_else(|| anyhow!("no file name in {}", committed.display()))?,
    );
    fixture::write(&fresh, rows)?;
    let a = std::fs::read(&fresh).with_context(|| format!("reading {}", fresh.display()))?;
    let b = std::fs::read(committed).with_context(|| format!("reading {}", committed.display()))?;
    if a == b {
        return Ok(None);
    }
    let old = fixture::read(committed)?;
    let new = fixture::read(&fresh)?;
    let first = old.iter().zip(&new).find(|(o, n)| o != n).map_or_else(
        || format!("{} rows committed, {} regenerated", old.len(), new.len()),
        |(o, n)| format!("at t = {} s: committed {o:?}, regenerated {n:?}", o.t),
    );
    Ok(Some(format!(
        "{} is stale ({first}); regenerate the fixtures with \
         `cargo run --release -p foaic-sim --example bless` and say why in the commit",
        committed.display()
    )))
}

#[test]
fn regenerated_fixtures_equal_the_committed_ones() -> Result<()> {
    let dir = std::env::temp_dir().join(format!("foaic-fixtures-fresh-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let fixtures: PathBuf = fixture::fixtures_dir();
    let mut stale = Vec::new();
    for (scenario, variant) in IDEAL {
        let trace = bless::reference(scenario, variant)?;
        let committed = fixture::ideal_path(&fixtures, scenario.name(), variant);
        stale.extend(same_as_committed(&fixture::rows(&trace), &committed, &dir)?);
    }
    for (scenario, kind) in TWO_LINK {
        let sim = scenario.load().map_err(|e| anyhow!("{e}"))?;
        let rows = two_link::run(&sim, kind, DECIMATION)?;
        let committed = fixture::plant_path(&fixtures, "two-link", scenario.name(), kind.name());
        stale.extend(same_as_committed(&rows, &committed, &dir)?);
    }
    std::fs::remove_dir_all(&dir)?;
    assert!(stale.is_empty(), "{}", stale.join("\n"));
    Ok(())
}
