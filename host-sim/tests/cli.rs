//! The command line's error paths and main outputs, run on the built binary: bad TOML key,
//! bad value, wrong type, missing key, missing file, bad figure extension, bad operator size;
//! every error names the file, the key and the problem, exits non-zero and never panics.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

mod common;

use common::{sim, sim_with_closed_stdout, stderr};
use std::path::Path;
use std::process::Output;

/// Writes the built-in `plane-constant` with `edit` applied to a temporary file.
fn edited(dir: &Path, name: &str, edit: impl Fn(String) -> String) -> String {
    let base = sim(["scenario", "show", "plane-constant"]);
    assert!(base.status.success());
    let text = edit(String::from_utf8(base.stdout).unwrap());
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_owned()
}

fn assert_clean_failure(o: &Output, must_contain: &[&str]) {
    let err = stderr(o);
    assert!(
        !o.status.success(),
        "expected failure, got success; stderr: {err}"
    );
    assert_eq!(o.status.code(), Some(1), "exit code; stderr: {err}");
    assert!(!err.contains("panicked"), "panicked: {err}");
    for s in must_contain {
        assert!(err.contains(s), "stderr should mention {s:?}: {err}");
    }
}

#[test]
fn unknown_key_is_rejected_with_file_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let f = edited(dir.path(), "typo.toml", |t| {
        t.replace("stiffness = 5000.0", "stifness = 5000.0")
    });
    let o = sim([
        "run",
        "--scenario",
        &f,
        "--strategy",
        "foaic",
        "--plant",
        "ideal",
    ]);
    assert_clean_failure(&o, &[&f, "stifness", "unknown field"]);
    let f = edited(dir.path(), "top.toml", |t| format!("colour = \"red\"\n{t}"));
    let o = sim(["run", "--scenario", &f, "--strategy", "cic"]);
    assert_clean_failure(&o, &[&f, "colour"]);
}

#[test]
fn bad_values_name_the_key_and_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &str, &str, &[&str]); 5] = [
        (
            "neg.toml",
            "stiffness = 5000.0",
            "stiffness = -5000.0",
            &["surface.stiffness", "> 0"],
        ),
        (
            "order.toml",
            "mu = 0.8",
            "mu = 1.5",
            &["controller.fopid.mu", "(0, 1]"],
        ),
        (
            "window.toml",
            "error_window = [1.0, 5.0]",
            "error_window = [5.0, 1.0]",
            &["error_window"],
        ),
        (
            "type.toml",
            "duration = 5.0",
            "duration = \"long\"",
            &["duration", "invalid type"],
        ),
        (
            "shape.toml",
            "shape = { kind = \"plane\" }",
            "shape = { kind = \"wavy\" }",
            &["wavy", "unknown variant"],
        ),
    ];
    for (name, from, to, needles) in cases {
        let f = edited(dir.path(), name, |t| {
            assert!(t.contains(from), "{from} in plane-constant");
            t.replacen(from, to, 1)
        });
        let o = sim([
            "run",
            "--scenario",
            &f,
            "--strategy",
            "foaic",
            "--plant",
            "ideal",
        ]);
        let mut all = vec![f.as_str()];
        all.extend_from_slice(needles);
        assert_clean_failure(&o, &all);
    }
}

#[test]
fn missing_key_and_bad_fault_are_reported() {
    let dir = tempfile::tempdir().unwrap();
    let f = edited(dir.path(), "nodur.toml", |t| {
        t.replace("duration = 5.0\n", "")
    });
    assert_clean_failure(
        &sim(["run", "--scenario", &f, "--strategy", "aic"]),
        &[&f, "missing field", "duration"],
    );
    let f = edited(dir.path(), "fault.toml", |t| {
        format!("{t}\n[[faults]]\nkind = \"nan-burst\"\nstart = 2.0\nduration = 0.0\n")
    });
    assert_clean_failure(
        &sim(["run", "--scenario", &f, "--strategy", "aic"]),
        &[&f, "faults[0]", "duration"],
    );
}

#[test]
fn missing_file_and_unknown_name_fail_cleanly() {
    let o = sim([
        "run",
        "--scenario",
        "/nonexistent/dir/s.toml",
        "--strategy",
        "foaic",
    ]);
    assert_clean_failure(&o, &["/nonexistent/dir/s.toml", "not a built-in scenario"]);
    let o = sim(["scenario", "show", "plane-constnat"]);
    assert_clean_failure(&o, &["plane-constnat", "foaic-sim list"]);
}

#[test]
fn bad_plot_extension_and_operator_size_fail_before_work() {
    let o = sim([
        "run",
        "--scenario",
        "plane-constant",
        "--strategy",
        "foaic",
        "--plot",
        "x.jpg",
    ]);
    assert_clean_failure(&o, &["x.jpg", ".png or .svg"]);
    let o = sim(["operator", "--order", "0.5", "--input", "step", "--n", "13"]);
    assert_clean_failure(&o, &["--n", "1..=12", "13"]);
    let o = sim(["bode", "--order", "0.5", "--wh", "20000"]);
    assert_clean_failure(&o, &["--wh", "Nyquist"]);
    // clap's own errors (unknown strategy) exit with 2 and no panic.
    let o = sim(["run", "--scenario", "plane-constant", "--strategy", "pid"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!stderr(&o).contains("panicked"));
}

#[test]
fn list_names_every_issue_scenario() {
    let o = sim(["list"]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    let mut names = vec!["stiffness-step", "position-step", "force-step"];
    let tracking: Vec<String> = ["plane", "incline", "sine", "complex"]
        .iter()
        .flat_map(|s| ["constant", "variable"].map(|f| format!("{s}-{f}")))
        .collect();
    names.extend(tracking.iter().map(String::as_str));
    names.extend([
        "fault-nan-burst",
        "fault-spike",
        "fault-contact-loss",
        "fault-stiffness-jump",
    ]);
    for n in names {
        assert!(
            out.lines().any(|l| l.split_whitespace().next() == Some(n)),
            "{n} missing from list"
        );
    }
}

#[test]
fn run_writes_the_trace_csv_and_figures() {
    let dir = tempfile::tempdir().unwrap();
    let csv_path = dir.path().join("trace.csv");
    let png = dir.path().join("trace.png");
    let svg = dir.path().join("trace.svg");
    for plot in [&png, &svg] {
        let o = sim([
            "run",
            "--scenario",
            "sine-constant",
            "--strategy",
            "foaic",
            "--plant",
            "ideal",
            "--out",
            csv_path.to_str().unwrap(),
            "--plot",
            plot.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(out.contains("MAE (eq. 45)") && out.contains("settling time"));
    }
    let text = std::fs::read_to_string(&csv_path).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    for col in [
        "t", "f_r", "f_e", "f_meas", "x", "x_d", "x_r", "x_e", "k_e_hat", "x_e_hat",
    ] {
        assert!(header.contains(&col), "column {col} missing: {header:?}");
    }
    // 5 s at 0.2 ms: 25 000 steps plus the row at t = 0, plus the header.
    assert_eq!(text.lines().count(), 25_002);
    assert!(
        std::fs::read(&png).unwrap().starts_with(b"\x89PNG"),
        "a PNG file"
    );
    let svg_text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        svg_text.contains("<svg") && svg_text.contains("FOAIC"),
        "an SVG with its title text"
    );
}

#[test]
fn operator_and_bode_write_their_csv() {
    let o = sim([
        "operator",
        "--order",
        "-0.5",
        "--input",
        "step",
        "--duration",
        "0.01",
        "--n",
        "7",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(out.lines().next(), Some("t,u,y"));
    // 0.01 s at 0.2 ms: 51 samples (t = 0 included) plus the header.
    assert_eq!(out.lines().count(), 52);
    let o = sim(["bode", "--order", "0.8"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.starts_with("omega_rad_s,mag_db,phase_deg,ideal_mag_db,ideal_phase_deg"));
}

#[test]
fn set_overrides_keys_and_rejects_unknown_ones() {
    let o = sim([
        "run",
        "--scenario",
        "plane-constant",
        "--strategy",
        "foaic",
        "--plant",
        "ideal",
        "--set",
        "duration=1.5",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // 1.5 s at 0.2 ms.
    assert!(String::from_utf8_lossy(&o.stdout).contains("7500 steps"));
    let o = sim([
        "run",
        "--scenario",
        "plane-constant",
        "--strategy",
        "foaic",
        "--set",
        "controller.omega_hh=100",
    ]);
    assert_clean_failure(
        &o,
        &["--set controller.omega_hh=100", "omega_hh", "unknown field"],
    );
    let o = sim([
        "run",
        "--scenario",
        "plane-constant",
        "--strategy",
        "foaic",
        "--set",
        "surface.stiffness=0",
    ]);
    assert_clean_failure(&o, &["surface.stiffness", "> 0"]);
}

#[test]
fn a_closed_stdout_ends_quietly_instead_of_panicking() {
    // `foaic-sim list | head -0`: stdout is a pipe whose reader is already gone. `println!` would
    // panic ("failed printing to stdout"); the CLI must exit 141 (128 + SIGPIPE) with no message.
    let out = sim_with_closed_stdout(["list"]);
    let err = stderr(&out);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(out.status.code(), Some(141), "stderr: {err}");
}

#[test]
fn every_command_that_writes_to_stdout_ends_quietly_when_it_is_closed() {
    // `scenario show` prints the whole file at once, `tune` its comparison table, `stability`
    // its verdicts and `operator` its CSV (to stdout when no --out): all must go through the
    // CLI's writer, whose EPIPE error returns to `main` and becomes exit 141, not a panic.
    let tune = [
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
        "--quiet",
    ];
    let stability = [
        "stability",
        "--scenario",
        "plane-constant",
        "--samples",
        "2",
    ];
    let operator = [
        "operator",
        "--order",
        "0.5",
        "--input",
        "step",
        "--duration",
        "0.01",
    ];
    for args in [
        &["scenario", "show", "plane-constant"][..],
        &tune[..],
        &stability[..],
        &operator[..],
    ] {
        let out = sim_with_closed_stdout(args);
        let err = stderr(&out);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_eq!(out.status.code(), Some(141), "{args:?}: stderr: {err}");
    }
}

#[test]
fn scenario_show_prints_the_file_unchanged() {
    // The writer must not change what `show` prints: the built-in's text, byte for byte.
    let o = sim(["scenario", "show", "fault-spike"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let builtin = foaic_sim::scenario::Scenario::load("fault-spike").unwrap();
    assert_eq!(String::from_utf8(o.stdout).unwrap(), builtin.text);
}

#[test]
fn compare_writes_the_summary_of_every_scenario_and_strategy() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("compare");
    let o = sim([
        "compare",
        "--plant",
        "ideal",
        "--out-dir",
        out_dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out_dir.join("summary.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in ["scenario", "strategy", "plant"] {
        assert!(header.contains(&col), "column {col} missing: {header:?}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // Every built-in scenario with every strategy, on the one plant asked for.
    let strategies = ["cic", "aic", "vic", "foaic"];
    assert_eq!(
        rows.len(),
        foaic_sim::experiment::BuiltinScenario::ALL.len() * strategies.len(),
        "{csv}"
    );
    let col = |name: &str| header.iter().position(|c| *c == name).unwrap();
    for builtin in foaic_sim::experiment::BuiltinScenario::ALL {
        let name = builtin.name();
        for s in strategies {
            assert!(
                rows.iter()
                    .any(|r| r[col("scenario")] == name && r[col("strategy")] == s),
                "{name} {s} missing from summary.csv"
            );
        }
    }
    assert!(rows.iter().all(|r| r[col("plant")] == "ideal"), "{csv}");
    let md = std::fs::read_to_string(out_dir.join("summary.md")).unwrap();
    assert!(md.contains("plane-constant"), "{md}");
}

#[test]
fn an_unwritable_output_is_named_with_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("no-such-dir").join("trace.csv");
    let missing = missing.to_str().unwrap();
    let o = sim([
        "run",
        "--scenario",
        "plane-constant",
        "--strategy",
        "cic",
        "--plant",
        "ideal",
        "--set",
        "duration=0.01",
        "--out",
        missing,
    ]);
    assert_clean_failure(&o, &[missing, "cannot create", "No such file or directory"]);
    // An output directory below a regular file cannot be created.
    let file = dir.path().join("a-file");
    std::fs::write(&file, "").unwrap();
    let below = file.join("compare");
    let below = below.to_str().unwrap();
    let o = sim(["compare", "--plant", "ideal", "--out-dir", below]);
    assert_clean_failure(
        &o,
        &[below, "cannot create output directory", "Not a directory"],
    );
    let o = sim([
        "operator", "--order", "0.5", "--input", "step", "--out", missing,
    ]);
    assert_clean_failure(&o, &[missing, "cannot create", "No such file or directory"]);
}

#[test]
fn operator_order_and_bode_figure_errors_name_the_flag_and_the_problem() {
    let o = sim(["operator", "--order", "1.5", "--input", "step"]);
    assert_clean_failure(&o, &["--order", "must lie in [-1, 1]", "1.5"]);
    let o = sim(["bode", "--order", "0.5", "--plot", "x.jpg"]);
    assert_clean_failure(&o, &["x.jpg", ".png or .svg"]);
}

/// The shaping limits are `controller.shaping_*` keys: with `controller.shaping = true` they
/// replace the preset's limits (0.25 m/s, 2.5 m/s² bind on the plane: a later first contact and
/// a larger peak than with the preset, which does not bind there), and a bad value is an error
/// naming the origin, the key and what the core's `Shaping::new` (or the guard's retraction
/// rule) says is wrong, from `--set` and from a file.
#[test]
fn shaping_limits_are_keys_checked_by_the_core() {
    let run = |sets: &[&str]| {
        let mut args = vec![
            "run",
            "--scenario",
            "plane-constant",
            "--strategy",
            "foaic",
            "--plant",
            "ideal",
            "--set",
            "duration=1",
        ];
        for s in sets {
            args.extend(["--set", s]);
        }
        sim(args)
    };
    let first_contact = |o: &Output| -> f64 {
        assert!(o.status.success(), "{}", stderr(o));
        let out = String::from_utf8_lossy(&o.stdout).into_owned();
        let line = out
            .lines()
            .find(|l| l.contains("time to first contact"))
            .expect("the run prints the time to first contact");
        line.split_whitespace().nth(4).unwrap().parse().unwrap()
    };
    let preset = first_contact(&run(&["controller.shaping=true"]));
    let limited = first_contact(&run(&[
        "controller.shaping=true",
        "controller.shaping_max_velocity=0.25",
        "controller.shaping_max_acceleration=2.5",
        "controller.shaping_force_rate=50",
    ]));
    assert!(limited > preset, "{limited} vs {preset}");
    for (sets, must) in [
        (
            &[
                "controller.shaping=true",
                "controller.shaping_max_velocity=0",
            ][..],
            &[
                "--set controller.shaping_max_velocity=0",
                "key `controller.shaping_max_velocity`",
                "must be > 0",
                "got 0.0",
            ][..],
        ),
        (
            &[
                "controller.shaping=true",
                "controller.shaping_force_rate=nan",
            ],
            &["key `controller.shaping_force_rate`", "is not finite"],
        ),
        (
            &[
                "controller.shaping=true",
                "controller.shaping_max_velocity=1e300",
            ],
            &["key `controller.shaping_max_velocity`", "f32", "got 1e300"],
        ),
        (
            &[
                "controller.shaping=true",
                "controller.shaping_max_acceleration=1",
            ],
            &[
                "key `controller.shaping_max_acceleration`",
                "retraction's 2 m/s²",
                "got 1",
            ],
        ),
        (
            &["controller.shaping_max_velocity=0.5"],
            &[
                "key `controller.shaping_max_velocity`",
                "no effect unless `controller.shaping = true`",
            ],
        ),
    ] {
        assert_clean_failure(&run(sets), must);
    }
    let dir = tempfile::tempdir().unwrap();
    let file = edited(dir.path(), "slow.toml", |t| {
        t.replace(
            "[controller]\n",
            "[controller]\nshaping = true\nshaping_max_velocity = 0.1\n",
        )
    });
    let o = sim(["run", "--scenario", &file, "--strategy", "foaic"]);
    assert_clean_failure(
        &o,
        &[
            &format!("scenario file `{file}`"),
            "key `controller.shaping_max_velocity`",
            "retraction's 0.2 m/s",
            "got 0.1",
        ],
    );
}
