//! The `stability` and `tune` subcommands end to end on the built binary: output, files
//! written, errors that name the problem and a non-zero exit.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

mod common;

use common::{sim, stderr, stdout};
use std::ffi::OsStr;

#[test]
fn stability_prints_per_stiffness_verdicts_and_draws_a_map() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("map.png");
    let o = sim([
        OsStr::new("stability"),
        "--scenario".as_ref(),
        "sine-constant".as_ref(),
        "--ke-range".as_ref(),
        "2000:50000".as_ref(),
        "--samples".as_ref(),
        "3".as_ref(),
        "--map".as_ref(),
        "lambda:mu".as_ref(),
        "--out".as_ref(),
        png.as_os_str(),
    ]);
    let text = stdout(&o);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(text.contains("50000.0"), "{text}");
    assert!(
        text.contains("overall: stable by Matignon, stable by eq. 43"),
        "{text}"
    );
    assert!(text.contains("boundary in ki"), "{text}");
    // The built-in scenarios run FOAIC with the core preset's 100 rad/s roll-off: the checks
    // say they model it.
    assert!(
        text.contains("derivative checked: kd s^mu rolled off at 100 rad/s"),
        "{text}"
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..4], b"\x89PNG");
}

#[test]
fn stability_rejects_bad_ranges_and_axes() {
    let o = sim([
        "stability",
        "--scenario",
        "plane-constant",
        "--ke-range",
        "5:1",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("0 < LO <= HI"), "{}", stderr(&o));
    let o = sim([
        "stability",
        "--scenario",
        "plane-constant",
        "--map",
        "kp:zeta",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("zeta"), "{}", stderr(&o));
}

#[test]
fn tune_writes_a_scenario_that_run_accepts() {
    let dir = tempfile::tempdir().unwrap();
    let toml = dir.path().join("tuned.toml");
    // A minimal budget (3 particles × 2 generations, no polish): this checks the plumbing, not
    // the optimum; a few seconds in a debug build.
    let mut args: Vec<&OsStr> = [
        "tune",
        "--scenario",
        "plane-constant",
        "--plant",
        "ideal",
        "--particles",
        "3",
        "--iterations",
        "1",
        "--polish",
        "0",
        "--bounds",
        "kp=1:5",
        "--bounds",
        "lambda=0.5:0.5",
        "--quiet",
        "--out",
    ]
    .iter()
    .map(OsStr::new)
    .collect();
    args.push(toml.as_os_str());
    let o = sim(args);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("| plane-constant ideal 5000 |"), "{text}");
    let written = std::fs::read_to_string(&toml).unwrap();
    assert!(
        written.contains("name = \"plane-constant-tuned\""),
        "{written}"
    );
    assert!(
        written.contains("--bounds kp=1:5 --bounds lambda=0.5:0.5`"),
        "{written}"
    );
    assert!(
        written.contains(
            "# Search box (as --bounds): kp=1:5 ki=0.01:50 kd=0.005:3 lambda=0.5:0.5 mu=0.1:1"
        ),
        "{written}"
    );
    // The tuned gains lie in the custom box (the paper's kp = 0.85 does not).
    let tuned = foaic_sim::scenario::Scenario::from_toml(&written, "tuned").unwrap();
    let f = &tuned.file.controller.fopid;
    assert!((1.0..=5.0).contains(&f.kp) && f.lambda == 0.5, "{f:?}");
    let o = sim([
        OsStr::new("run"),
        "--strategy".as_ref(),
        "foaic".as_ref(),
        "--plant".as_ref(),
        "ideal".as_ref(),
        "--scenario".as_ref(),
        toml.as_os_str(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn tune_names_a_missing_scenario() {
    let o = sim(["tune", "--scenario", "no-such-scenario", "--quiet"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no-such-scenario"), "{}", stderr(&o));
}

/// `tune --scenario plane-constant FLAG SPEC` fails, and its error names the flag, the
/// scenario where `scenario` says so, and `needle`.
fn assert_tune_rejects(flag: &str, spec: &str, needle: &str, scenario: bool) {
    let o = sim([
        "tune",
        "--scenario",
        "plane-constant",
        flag,
        spec,
        "--quiet",
    ]);
    assert!(!o.status.success(), "{spec}");
    let e = stderr(&o);
    assert!(
        e.contains(flag) && e.contains(needle) && (!scenario || e.contains("plane-constant")),
        "{spec}: {e}"
    );
}

#[test]
fn tune_rejects_bad_bounds_naming_the_key() {
    for (spec, needle) in [
        ("zeta=1:2", "unknown key `zeta`"),
        ("kp=5:1", "`kp`: LO must be below HI"),
        ("kd=0:1", "`kd`: must be > 0"),
        ("mu=0.5:2", "`mu`: the orders must lie in (0, 1]"),
    ] {
        assert_tune_rejects("--bounds", spec, needle, false);
    }
}

#[test]
fn tune_rejects_bad_overrides_naming_the_key() {
    for (spec, needle) in [
        ("controller.bogus=1", "unknown field `bogus`"),
        (
            "controller.derivative_input=\"sideways\"",
            "unknown variant `sideways`",
        ),
    ] {
        assert_tune_rejects("--set", spec, needle, true);
    }
}
