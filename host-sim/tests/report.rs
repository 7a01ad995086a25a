//! The reproduction report: `report::generate` runs into a temporary directory, writes
//! REPRODUCTION.md and every figure it links, and its Tables 2–3 are `compare`'s numbers for
//! the same runs (compared as the printed strings, so any difference in the runs or in the
//! formatting fails). Also: a scenario variant with no edit runs exactly like the built-in
//! (the TOML round trip of `report::runs::variant` loses nothing).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)] // a failing test is meant to panic

mod common;

use foaic_sim::compare;
use foaic_sim::experiment::{BuiltinScenario, StrategyKind};
use foaic_sim::paper_results::PAPER_TABLES;
use foaic_sim::plant::PlantKind;
use foaic_sim::report::runs::{run_controller, variant, Controller};
use foaic_sim::report::{self, sections, ReportOptions, COMMAND, FIGURE_DIR, REPORT_FILE};
use foaic_sim::scenario::Scenario;
use indicatif::ProgressBar;

fn builtin(name: &str) -> Scenario {
    match Scenario::builtin(name) {
        Some(Ok(s)) => s,
        other => panic!("built-in scenario {name}: {other:?}"),
    }
}

/// The rows `| STRATEGY | METRIC | paper | ideal | Δ | two-link | Δ |` of the table under the
/// heading that names `scenario`.
fn table_rows(md: &str, scenario: &str) -> Vec<Vec<String>> {
    let heading = format!("— `{scenario}`");
    let start = md
        .lines()
        .position(|l| l.starts_with("### Table") && l.contains(&heading))
        .unwrap_or_else(|| panic!("no table heading for {scenario}"));
    md.lines()
        .skip(start + 1)
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2) // header and separator
        .map(|l| {
            l.trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_owned())
                .collect()
        })
        .collect()
}

#[test]
fn report_runs_and_its_tables_are_compares_numbers() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = report::generate(&ReportOptions {
        out_dir: dir.path().to_path_buf(),
    })
    .expect("report generates");
    let md =
        std::fs::read_to_string(dir.path().join(REPORT_FILE)).expect("REPRODUCTION.md written");
    assert_eq!(md, out.markdown);
    // The prose's claims were checked against the numbers (`generate` fails on a false one):
    // the AIC probe, the approach scan, CIC on the incline, eq. 25, the roll-off, σ and the
    // summary each state some.
    assert!(
        out.claims.len() >= 20,
        "claims checked: {}",
        out.claims.len()
    );
    assert!(out.claims.iter().all(|c| c.holds));
    assert!(
        md.contains(COMMAND),
        "the header names the generating command"
    );

    // Every repository path the prose cites exists (item names are compiled: `sections::item!`).
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for prefix in ["host-sim/", "core/", "fixtures/", "tests/"] {
        for (i, _) in md.match_indices(prefix) {
            let path: String = md[i..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || "_./-".contains(*c))
                .collect();
            let path = path.trim_end_matches('.');
            assert!(
                root.join(path).exists(),
                "REPRODUCTION.md cites `{path}`, which does not exist"
            );
        }
    }

    // Every figure linked exists, is an SVG, and the set stays small.
    let mut total = 0u64;
    let prefix = format!("]({FIGURE_DIR}/");
    let links: Vec<&str> = md
        .match_indices(&prefix)
        .filter_map(|(i, _)| md.get(i + 2..).and_then(|rest| rest.split(')').next()))
        .collect();
    assert!(links.len() >= 14, "figures linked: {}", links.len());
    for link in &links {
        let path = dir.path().join(link);
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{link}: {e}"));
        assert!(text.contains("<svg"), "{link} is not an SVG");
        total += text.len() as u64;
    }
    // The brief's budget for the committed figures is about 3 MB.
    assert!(total < 3_000_000, "figures total {total} bytes");

    // Tables 2 and 3 against an independent `compare::run_all` of the same scenarios.
    let scenarios: Vec<Scenario> = sections::TABLE_SCENARIOS
        .iter()
        .map(|b| b.load().expect("built-in loads"))
        .collect();
    let results = compare::run_all(&scenarios, &sections::PLANTS, &ProgressBar::hidden())
        .expect("compare runs");
    let metric = |sc: BuiltinScenario, kind: StrategyKind, plant: PlantKind| {
        results
            .iter()
            .find(|r| {
                r.plant == plant && r.strategy == kind && scenarios[r.scenario].name() == sc.name()
            })
            .map(|r| r.metrics)
            .expect("compare ran it")
    };
    let mut checked = 0;
    for sc in sections::TABLE_SCENARIOS {
        let rows = table_rows(&md, sc.name());
        assert_eq!(rows.len(), 9, "{sc}: 3 strategies x 3 metrics");
        for (s, kind, mae, rmse, mse) in PAPER_TABLES {
            if s != sc {
                continue;
            }
            let ideal = metric(sc, kind, PlantKind::Ideal);
            let arm = metric(sc, kind, PlantKind::TwoLink);
            for (name, paper, i, a) in [
                ("MAE", mae, ideal.mae, arm.mae),
                ("RMSE", rmse, ideal.rmse, arm.rmse),
                ("MSE", mse, ideal.mse, arm.mse),
            ] {
                let strategy = kind.name().to_uppercase();
                let row = rows
                    .iter()
                    .find(|r| r[0] == strategy && r[1] == name)
                    .unwrap_or_else(|| panic!("{sc}: no row {strategy} {name}"));
                assert_eq!(
                    row[2],
                    format!("{paper:.4}"),
                    "{sc} {strategy} {name} paper"
                );
                assert_eq!(row[3], format!("{i:.4}"), "{sc} {strategy} {name} ideal");
                assert_eq!(row[4], sections::signed_pct(sections::rel(i, paper)));
                assert_eq!(row[5], format!("{a:.4}"), "{sc} {strategy} {name} two-link");
                assert_eq!(row[6], sections::signed_pct(sections::rel(a, paper)));
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 18);
}

#[test]
fn a_variant_without_edits_runs_like_the_builtin() {
    let base = builtin("sine-constant");
    let same = variant(&base, "unchanged", |_| {}).expect("round trip");
    assert_eq!(same.file, base.file, "the TOML round trip keeps every key");
    for c in [
        Controller::Strategy(StrategyKind::Foaic),
        Controller::Strategy(StrategyKind::Vic),
    ] {
        let a = run_controller(c, &base, PlantKind::Ideal).expect("base run");
        let b = run_controller(c, &same, PlantKind::Ideal).expect("variant run");
        assert_eq!(a.rows, b.rows, "{}: identical traces", c.name());
    }
}

#[test]
fn variants_are_validated_like_user_files() {
    let base = builtin("sine-constant");
    let err = variant(&base, "bad", |f| f.approach_distance = -1.0).expect_err("rejected");
    let msg = format!("{err:#}");
    assert!(msg.contains("approach_distance"), "{msg}");
    assert!(msg.contains("report:sine-constant:bad"), "{msg}");
}

#[test]
fn cli_report_with_an_unusable_out_dir_fails_cleanly() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("not-a-dir");
    std::fs::write(&file, "x").expect("write");
    let out = common::sim([
        std::ffi::OsStr::new("report"),
        "--out-dir".as_ref(),
        file.as_os_str(),
    ]);
    let stderr = common::stderr(&out);
    assert!(!out.status.success(), "must exit non-zero");
    assert!(stderr.contains("not-a-dir"), "names the path: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}
