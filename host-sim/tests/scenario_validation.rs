//! Every validation check of a scenario file, one table row each: the built-in `plane-constant`
//! with one key set to a bad value is written to a file and loaded by path, and the error must
//! name that file, the key, and what is wrong with the value. Plus the three rejections of a
//! `--set KEY=VALUE` override.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic_sim::scenario::Scenario;

/// One check: set `key` (a dotted path into the TOML) to `value` (TOML syntax), with
/// `controller.shaping = true` too when `shaped`; loading must fail naming `reported` as the
/// key and saying `problem`.
struct Case {
    key: &'static str,
    value: &'static str,
    reported: &'static str,
    problem: &'static str,
    shaped: bool,
}

const fn case(
    key: &'static str,
    value: &'static str,
    reported: &'static str,
    problem: &'static str,
) -> Case {
    Case {
        key,
        value,
        reported,
        problem,
        shaped: false,
    }
}

/// `c` with `controller.shaping = true`: a check of a set-point shaping limit, which only
/// counts with the shaping on.
const fn shaped(c: Case) -> Case {
    Case { shaped: true, ..c }
}

/// Every check, in the order the scenario module applies them.
const CASES: &[Case] = &[
    // Top level.
    case(
        "duration",
        "0.0",
        "duration",
        "must be a finite number > 0, got 0",
    ),
    case(
        "duration",
        "inf",
        "duration",
        "must be a finite number > 0, got inf",
    ),
    case(
        "sample_period",
        "-2e-4",
        "sample_period",
        "must be a finite number > 0, got -0.0002",
    ),
    // 1e5 s at 0.2 ms is 5e8 steps.
    case(
        "duration",
        "1e5",
        "duration",
        "more than 1e8 control steps",
    ),
    case(
        "error_window",
        "[2.0, 1.0]",
        "error_window",
        "must be [t0, t1] with 0 <= t0 < t1, got [2, 1]",
    ),
    case(
        "error_window",
        "[-1.0, 1.0]",
        "error_window",
        "must be [t0, t1] with 0 <= t0 < t1, got [-1, 1]",
    ),
    case(
        "approach_distance",
        "-0.01",
        "approach_distance",
        "must be a finite number >= 0 m, got -0.01",
    ),
    // [surface]
    case(
        "surface.x0",
        "nan",
        "surface.x0",
        "must be a finite number, got NaN",
    ),
    case(
        "surface.stiffness",
        "0.0",
        "surface.stiffness",
        "must be a finite number > 0, got 0",
    ),
    case(
        "surface.damping",
        "-1.0",
        "surface.damping",
        "must be a finite number >= 0, got -1",
    ),
    case(
        "surface.shape",
        "{ kind = \"incline\", rate = inf }",
        "surface.shape",
        "`rate` must be a finite number, got inf",
    ),
    case(
        "surface.shape",
        "{ kind = \"sine\", amplitude = nan, period = 7.0 }",
        "surface.shape",
        "`amplitude` must be a finite number, got NaN",
    ),
    case(
        "surface.shape",
        "{ kind = \"sine\", amplitude = 0.01, period = 0.0 }",
        "surface.shape",
        "`period` must be > 0 s, got 0",
    ),
    case(
        "surface.shape",
        "{ kind = \"complex\", rate = 0.015, omega = inf, decay = 0.5 }",
        "surface.shape",
        "`omega` must be a finite number, got inf",
    ),
    case(
        "surface.shape",
        "{ kind = \"complex\", rate = 0.015, omega = 1.0, decay = -inf }",
        "surface.shape",
        "`decay` must be a finite number, got -inf",
    ),
    case(
        "surface.position_steps",
        "[{ t = 2.0, value = 0.31 }, { t = 2.0, value = 0.32 }]",
        "surface.position_steps",
        "step 1: times must be strictly increasing (t = 2)",
    ),
    case(
        "surface.position_steps",
        "[{ t = 2.0, value = nan }]",
        "surface.position_steps",
        "step 0: `t` and `value` must be finite numbers",
    ),
    case(
        "surface.stiffness_steps",
        "[{ t = 3.0, value = 1e4 }, { t = 1.0, value = 2e4 }]",
        "surface.stiffness_steps",
        "step 1: times must be strictly increasing (t = 1)",
    ),
    case(
        "surface.stiffness_steps",
        "[{ t = 4.0, value = 0.0 }]",
        "surface.stiffness_steps",
        "stiffness must be > 0, got 0 at t = 4",
    ),
    case(
        "surface.stiffness_steps",
        "[{ t = 4.0, value = -5000.0 }]",
        "surface.stiffness_steps",
        "stiffness must be > 0, got -5000 at t = 4",
    ),
    // [reference]
    case(
        "reference.f0",
        "inf",
        "reference.f0",
        "must be a finite number, got inf",
    ),
    case(
        "reference.shape",
        "{ kind = \"sine\", amplitude = nan, period = 6.0 }",
        "reference.shape.amplitude",
        "must be a finite number, got NaN",
    ),
    case(
        "reference.shape",
        "{ kind = \"sine\", amplitude = 3.0, period = 0.0 }",
        "reference.shape.period",
        "must be a finite number > 0, got 0",
    ),
    case(
        "reference.steps",
        "[{ t = 4.0, value = 100.0 }, { t = 4.0, value = 50.0 }]",
        "reference.steps",
        "step 1: times must be strictly increasing (t = 4)",
    ),
    // [controller]: the positive ones.
    case(
        "controller.m",
        "0.0",
        "controller.m",
        "must be a finite number > 0, got 0",
    ),
    case(
        "controller.b",
        "-300.0",
        "controller.b",
        "must be a finite number > 0, got -300",
    ),
    case(
        "controller.k_e_hat0",
        "0.0",
        "controller.k_e_hat0",
        "must be a finite number > 0, got 0",
    ),
    case(
        "controller.eta1",
        "nan",
        "controller.eta1",
        "must be a finite number > 0, got NaN",
    ),
    case(
        "controller.eta2",
        "-13.0",
        "controller.eta2",
        "must be a finite number > 0, got -13",
    ),
    case(
        "controller.omega_b",
        "0.0",
        "controller.omega_b",
        "must be a finite number > 0, got 0",
    ),
    case(
        "controller.omega_h",
        "inf",
        "controller.omega_h",
        "must be a finite number > 0, got inf",
    ),
    // The finite ones.
    case(
        "controller.k",
        "inf",
        "controller.k",
        "must be a finite number, got inf",
    ),
    case(
        "controller.x_e_hat0",
        "nan",
        "controller.x_e_hat0",
        "must be a finite number, got NaN",
    ),
    case(
        "controller.fopid.kp",
        "inf",
        "controller.fopid.kp",
        "must be a finite number, got inf",
    ),
    case(
        "controller.fopid.ki",
        "-inf",
        "controller.fopid.ki",
        "must be a finite number, got -inf",
    ),
    case(
        "controller.fopid.kd",
        "nan",
        "controller.fopid.kd",
        "must be a finite number, got NaN",
    ),
    // The fractional orders.
    case(
        "controller.fopid.lambda",
        "0.0",
        "controller.fopid.lambda",
        "order must lie in (0, 1], got 0",
    ),
    case(
        "controller.fopid.mu",
        "1.5",
        "controller.fopid.mu",
        "order must lie in (0, 1], got 1.5",
    ),
    // The Oustaloup band: omega_b = omega_h and omega_b above it.
    case(
        "controller.omega_b",
        "1e3",
        "controller.omega_b",
        "must be below omega_h = 1000, got 1000",
    ),
    case(
        "controller.omega_b",
        "2e3",
        "controller.omega_b",
        "must be below omega_h = 1000, got 2000",
    ),
    case(
        "controller.derivative_rolloff",
        "0.0",
        "controller.derivative_rolloff",
        "must be a finite number > 0, got 0",
    ),
    case(
        "controller.derivative_rolloff",
        "\"off\"",
        "controller.derivative_rolloff",
        "must be a corner in rad/s or \"none\", got \"off\"",
    ),
    // The guard's low-pass on the measured force.
    case(
        "controller.force_low_pass",
        "0.0",
        "controller.force_low_pass",
        "must be a finite number > 0, got 0",
    ),
    case(
        "controller.force_low_pass",
        "nan",
        "controller.force_low_pass",
        "must be a finite number > 0, got NaN",
    ),
    // The guard's set-point shaping: the core's constructor checks each limit, the retraction
    // bounds two from below, and a limit without `shaping = true` would be silently unused.
    shaped(case(
        "controller.shaping_max_velocity",
        "0.0",
        "controller.shaping_max_velocity",
        "rejected by the core (`shaping.max_velocity` must be > 0; its limits are f32), got 0.0",
    )),
    shaped(case(
        "controller.shaping_force_rate",
        "nan",
        "controller.shaping_force_rate",
        "rejected by the core (`shaping.force_rate` is not finite; its limits are f32), got NaN",
    )),
    shaped(case(
        "controller.shaping_max_acceleration",
        // Finite as the file's f64, infinite as the core's f32.
        "1e300",
        "controller.shaping_max_acceleration",
        "rejected by the core (`shaping.max_acceleration` is not finite; its limits are f32), got 1e300",
    )),
    shaped(case(
        "controller.shaping_max_velocity",
        "0.1",
        "controller.shaping_max_velocity",
        "must be at least the protective retraction's 0.2 m/s (`foaic::paper::retraction`, which runs through the same limits), got 0.1",
    )),
    shaped(case(
        "controller.shaping_max_acceleration",
        "1.0",
        "controller.shaping_max_acceleration",
        "must be at least the protective retraction's 2 m/s² (`foaic::paper::retraction`, which runs through the same limits), got 1",
    )),
    case(
        "controller.shaping_force_rate",
        "50.0",
        "controller.shaping_force_rate",
        "has no effect unless `controller.shaping = true`",
    ),
    case(
        "controller.vic_sigma",
        "nan",
        "controller.vic_sigma",
        "must be a finite number, got NaN",
    ),
    // [sensor]
    case(
        "sensor.noise_std",
        "-0.2",
        "sensor",
        "`noise_std` must be a finite number >= 0 N, got -0.2",
    ),
    case(
        "sensor.bias",
        "inf",
        "sensor",
        "`bias` must be a finite number, got inf",
    ),
    case(
        "sensor.delay",
        "-1e-3",
        "sensor",
        "`delay` must be a finite number >= 0 s, got -0.001",
    ),
    case(
        "sensor.dropout_probability",
        "1.5",
        "sensor",
        "`dropout_probability` must lie in [0, 1], got 1.5",
    ),
    // [[faults]]: the index names the entry.
    case(
        "faults",
        "[{ kind = \"spike\", start = 1.0, period = 0.5, factor = 10.0 }, { kind = \"nan-burst\", start = inf, duration = 0.01 }]",
        "faults[1]",
        "`start` must be finite, got inf",
    ),
    case(
        "faults",
        "[{ kind = \"nan-burst\", start = 2.0, duration = 0.0 }]",
        "faults[0]",
        "`duration` must be > 0 s, got 0",
    ),
    case(
        "faults",
        "[{ kind = \"spike\", start = nan, period = 0.5, factor = 10.0 }]",
        "faults[0]",
        "`start` must be finite, got NaN",
    ),
    case(
        "faults",
        "[{ kind = \"spike\", start = 1.0, period = 0.0, factor = 10.0 }]",
        "faults[0]",
        "`period` must be > 0 s, got 0",
    ),
    case(
        "faults",
        "[{ kind = \"spike\", start = 1.0, period = 0.5, factor = inf }]",
        "faults[0]",
        "`factor` must be finite, got inf",
    ),
    // [servo]
    case(
        "servo.omega_n",
        "0.0",
        "servo.omega_n",
        "must be a finite number > 0, got 0",
    ),
    case(
        "servo.zeta",
        "-0.7",
        "servo.zeta",
        "must be a finite number > 0, got -0.7",
    ),
    case(
        "servo.torque_limit",
        "[0.0, 50.0]",
        "servo.torque_limit",
        "must be a finite number > 0, got 0",
    ),
    case(
        "servo.torque_limit",
        "[50.0, inf]",
        "servo.torque_limit",
        "must be a finite number > 0, got inf",
    ),
    case(
        "servo.max_feedforward_speed",
        "-1.0",
        "servo.max_feedforward_speed",
        "must be a finite number >= 0 m/s, got -1",
    ),
    case(
        "servo.substeps",
        "0",
        "servo.substeps",
        "must lie in 1..=1000, got 0",
    ),
    case(
        "servo.substeps",
        "1001",
        "servo.substeps",
        "must lie in 1..=1000, got 1001",
    ),
];

/// `text` with `key` set to `value` (TOML syntax), intermediate tables created.
fn with_key(text: &str, key: &str, value: &str) -> String {
    let mut table: toml::Table = toml::from_str(text).unwrap();
    let value = toml::from_str::<toml::Table>(&format!("v = {value}"))
        .unwrap()
        .remove("v")
        .unwrap();
    let mut parts: Vec<&str> = key.split('.').collect();
    let last = parts.pop().unwrap();
    let mut node = &mut table;
    for part in parts {
        node = node
            .entry(part)
            .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            .as_table_mut()
            .unwrap();
    }
    node.insert(last.to_owned(), value);
    toml::to_string(&table).unwrap()
}

#[test]
fn every_check_names_the_file_the_key_and_the_problem() {
    let base = Scenario::load("plane-constant").unwrap();
    let dir = tempfile::tempdir().unwrap();
    // The unchanged base written the same way must load: a failure below is the edit's.
    let path = dir.path().join("base.toml");
    std::fs::write(&path, with_key(&base.text, "duration", "5.0")).unwrap();
    Scenario::load(path.to_str().unwrap()).unwrap();
    let mut wrong = Vec::new();
    for (i, c) in CASES.iter().enumerate() {
        let path = dir.path().join(format!("case-{i}.toml"));
        let text = if c.shaped {
            with_key(&base.text, "controller.shaping", "true")
        } else {
            base.text.clone()
        };
        std::fs::write(&path, with_key(&text, c.key, c.value)).unwrap();
        let file = path.to_str().unwrap();
        let shaped = if c.shaped { " (shaping = true)" } else { "" };
        let label = format!("{} = {}{shaped}", c.key, c.value);
        let message = match Scenario::load(file) {
            Ok(_) => {
                wrong.push(format!("{label}: accepted"));
                continue;
            }
            Err(e) => e.to_string(),
        };
        let expected = format!(
            "scenario file `{file}`: key `{}`: {}",
            c.reported, c.problem
        );
        if message != expected {
            wrong.push(format!(
                "{label}:\n  got      {message}\n  expected {expected}"
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn overrides_name_the_bad_override() {
    let base = Scenario::load("plane-constant").unwrap();
    for (set, key, problem) in [
        ("duration", "duration", "expected KEY=VALUE"),
        ("=5", "", "empty key"),
        ("surface.=5", "surface.", "empty key"),
        ("name.x=1", "name.x", "`name` is not a table"),
    ] {
        let e = base.with_overrides(&[set.to_owned()]).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "scenario file `builtin:plane-constant with --set {set}`: key `{key}`: {problem}"
            ),
            "--set {set}"
        );
    }
    // A value that parses but is invalid: the origin names the override, the key its key.
    let e = base
        .with_overrides(&["controller.omega_b=5e3".to_owned()])
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "scenario file `builtin:plane-constant with --set controller.omega_b=5e3`: key \
         `controller.omega_b`: must be below omega_h = 1000, got 5000"
    );
}
