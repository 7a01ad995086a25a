//! `foaic.sim`: the simulator's scenarios and closed-loop runs. `run` goes through the one
//! function the CLI's `run` uses (`foaic_sim::experiment::run_strategy`: the one builder and
//! the one closed loop), so its arrays are the CSV's columns bit for bit; `compare` through
//! `foaic_sim::compare::run_all` (rayon, both cores). Both release the GIL while they simulate.

use crate::config;
use crate::errors::{config_error, sim_error};
use crate::strategies;
use foaic_sim::compare as compare_all;
use foaic_sim::experiment::{self, BuiltinScenario, Row, StrategyKind, Trace};
use foaic_sim::metrics::Metrics;
use foaic_sim::plant::{PlantKind, Y_HOLD};
use foaic_sim::scenario::{DerivativeInputChoice, Scenario};
use foaic_sim::sensor::ForceSensor;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

/// The columns of a run, in the order of the CLI's CSV header.
pub const COLUMNS: [&str; 19] = [
    "t",
    "f_r",
    "f_e",
    "f_meas",
    "x",
    "x_d",
    "x_r",
    "x_e",
    "k_e",
    "k_e_hat",
    "x_e_hat",
    "u",
    "y",
    "tau1",
    "tau2",
    "in_contact",
    "saturated",
    "rejected",
    "safe_state",
];

/// The metric names, in the order of `foaic_sim::metrics::Metrics`.
pub const METRICS: [&str; 9] = [
    "overshoot_pct",
    "contact_overshoot_pct",
    "settling_time_s",
    "steady_state_error",
    "mae",
    "rmse",
    "mse",
    "peak_force",
    "time_to_first_contact_s",
];

fn metric_values(m: &Metrics) -> [f64; 9] {
    [
        m.overshoot_pct,
        m.contact_overshoot_pct,
        m.settling_time_s,
        m.steady_state_error,
        m.mae,
        m.rmse,
        m.mse,
        m.peak_force,
        m.time_to_first_contact_s,
    ]
}

fn parse_strategy(name: &str) -> PyResult<StrategyKind> {
    StrategyKind::ALL
        .into_iter()
        .find(|k| k.name() == name)
        .ok_or_else(|| {
            config_error(
                "strategy",
                format!(
                    "expected one of {:?}, got {name:?} (FOAIC with the derivative on the \
                     measurement: strategy \"foaic\" with the override \
                     controller.derivative_input = \"measurement\")",
                    StrategyKind::ALL.map(StrategyKind::name)
                ),
            )
        })
}

fn parse_plant(name: &str) -> PyResult<PlantKind> {
    [PlantKind::Ideal, PlantKind::TwoLink]
        .into_iter()
        .find(|p| p.name() == name)
        .ok_or_else(|| {
            config_error(
                "plant",
                format!("expected \"ideal\" or \"two-link\", got {name:?}"),
            )
        })
}

/// A Python value as a TOML value (for `--set`-style overrides).
fn toml_value(path: &str, v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        let i: i64 = v
            .extract()
            .map_err(|_| config_error(path, "integer out of the 64-bit range"))?;
        return Ok(toml::Value::Integer(i));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract()?));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = v.extract()?;
        return items
            .iter()
            .map(|x| toml_value(path, x))
            .collect::<PyResult<Vec<_>>>()
            .map(toml::Value::Array);
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, x) in d.iter() {
            let k: String = k.str()?.extract()?;
            let sub = format!("{path}.{k}");
            t.insert(k, toml_value(&sub, &x)?);
        }
        return Ok(toml::Value::Table(t));
    }
    // NumPy scalars and other numbers.
    if let Ok(f) = v.extract::<f64>() {
        return Ok(toml::Value::Float(f));
    }
    Err(config_error(
        path,
        format!(
            "cannot express a {} as a scenario value",
            v.get_type().name()?
        ),
    ))
}

/// `overrides`: `None`, a dict `{dotted.key: value}` or a list of `"dotted.key=VALUE"`
/// strings (VALUE in TOML syntax, as the CLI's `--set`).
pub fn overrides(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<String>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(Vec::new());
    };
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut out = Vec::with_capacity(d.len());
        for (k, v) in d.iter() {
            let key: String = k
                .extract()
                .map_err(|_| config_error("overrides", "keys must be strings"))?;
            let value = toml_value(&key, &v)?;
            out.push(format!("{key}={value}"));
        }
        return Ok(out);
    }
    if obj.is_instance_of::<PyString>() {
        return Err(config_error(
            "overrides",
            "expected a dict or a list of \"KEY=VALUE\" strings, got one string",
        ));
    }
    obj.extract::<Vec<String>>().map_err(|_| {
        config_error(
            "overrides",
            "expected a dict or a list of \"KEY=VALUE\" strings",
        )
    })
}

/// A loaded, validated scenario: a built-in name or a TOML file path, with overrides applied.
/// Its schedules can be evaluated at any time (for a plant written in Python).
#[pyclass(module = "foaic.sim", name = "Scenario", frozen)]
pub struct PyScenario {
    /// The simulator's scenario.
    pub inner: Scenario,
}

fn load(name: &str, ov: &[String]) -> anyhow::Result<Scenario> {
    Ok(Scenario::load(name)?.with_overrides(ov)?)
}

/// The scenario argument of `run`: a name / path string or a `Scenario`.
fn scenario_arg(obj: &Bound<'_, PyAny>, ov: Vec<String>) -> PyResult<Scenario> {
    if let Ok(s) = obj.cast::<PyScenario>() {
        return s
            .get()
            .inner
            .with_overrides(&ov)
            .map_err(|e| sim_error(&e.into()));
    }
    let name: String = obj.extract().map_err(|_| {
        config_error(
            "scenario",
            "expected a built-in scenario name, a TOML file path or a foaic.sim.Scenario",
        )
    })?;
    load(&name, &ov).map_err(|e| sim_error(&e))
}

#[pymethods]
impl PyScenario {
    /// Loads `name` (a built-in scenario, see `scenarios()`, or a TOML file path) and applies
    /// `overrides` (a dict `{"controller.omega_h": 100}` or a list of `"KEY=VALUE"` strings).
    /// Raises `foaic.ConfigError` naming the file, the key and the problem.
    #[new]
    #[pyo3(signature = (name, overrides = None))]
    fn new(name: &str, overrides: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let ov = self::overrides(overrides)?;
        Ok(Self {
            inner: load(name, &ov).map_err(|e| sim_error(&e))?,
        })
    }

    /// The scenario's name.
    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }
    /// Where it came from: a path or `builtin:NAME` (with the overrides applied).
    #[getter]
    fn origin(&self) -> &str {
        &self.inner.origin
    }
    /// One line saying what it tests.
    #[getter]
    fn description(&self) -> &str {
        &self.inner.file.description
    }
    /// The TOML text (after the overrides).
    #[getter]
    fn toml(&self) -> &str {
        &self.inner.text
    }
    /// Simulated time, s.
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.file.duration
    }
    /// Control period T, s.
    #[getter]
    fn sample_period(&self) -> f64 {
        self.inner.file.sample_period
    }
    /// The number of control periods of a run (a run has `steps + 1` rows).
    #[getter]
    fn steps(&self) -> usize {
        (self.inner.file.duration / self.inner.file.sample_period).round() as usize
    }
    /// Window [t0, t1] of eq. 45's MAE/RMSE/MSE, s.
    #[getter]
    fn error_window(&self) -> (f64, f64) {
        let [a, b] = self.inner.file.error_window;
        (a, b)
    }
    /// The tool starts at rest this far short of x_r(0), m.
    #[getter]
    fn approach_distance(&self) -> f64 {
        self.inner.file.approach_distance
    }
    /// Whether the strategies run behind the input guard (`controller.guard`).
    #[getter]
    fn guarded(&self) -> bool {
        self.inner.file.controller.guard
    }
    /// FOAIC's derivative input: `"error"` (the paper's) or `"measurement"`.
    #[getter]
    fn derivative_input(&self) -> &'static str {
        match self.inner.file.controller.derivative_input {
            None | Some(DerivativeInputChoice::Error) => "error",
            Some(DerivativeInputChoice::Measurement) => "measurement",
        }
    }
    /// Whether the force sensor is ideal (no noise, bias, delay, dropouts or faults): then the
    /// controller reads the true contact force.
    #[getter]
    fn ideal_sensor(&self) -> bool {
        let s = &self.inner.file.sensor;
        s.noise_std == 0.0
            && s.bias == 0.0
            && s.delay == 0.0
            && s.dropout_probability == 0.0
            && self.inner.file.faults.is_empty()
    }

    /// The configurations the simulator builds for this scenario: a dict with the keys
    /// `"cic"`, `"aic"`, `"vic"`, `"foaic"` (dicts for the matching classes) and `"guard"`.
    fn configs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let c = experiment::configs(&self.inner);
        let d = PyDict::new(py);
        d.set_item("cic", config::cic_to_dict(py, &c.cic)?)?;
        d.set_item("aic", config::aic_to_dict(py, &c.aic)?)?;
        d.set_item("vic", config::vic_to_dict(py, &c.vic)?)?;
        d.set_item("foaic", config::foaic_to_dict(py, &c.foaic)?)?;
        d.set_item("guard", config::guard_to_dict(py, &c.guard)?)?;
        Ok(d)
    }

    /// The two-link arm's inner loop for this scenario: `omega_n` (rad/s), `zeta`,
    /// `torque_limit` (N·m, per joint), `max_feedforward_speed` (m/s), `substeps`, and the
    /// line `y_hold` (m) it holds.
    fn servo<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let g = &self.inner.servo;
        let d = PyDict::new(py);
        d.set_item("omega_n", g.omega_n)?;
        d.set_item("zeta", g.zeta)?;
        d.set_item("torque_limit", (g.torque_limit[0], g.torque_limit[1]))?;
        d.set_item("max_feedforward_speed", g.max_feedforward_speed)?;
        d.set_item("substeps", g.substeps)?;
        d.set_item("y_hold", Y_HOLD)?;
        Ok(d)
    }

    /// Surface position x_e(t), m.
    fn x_e(&self, t: f64) -> f64 {
        self.inner.environment.x_e(t)
    }
    /// Surface stiffness k_e(t), N/m.
    fn k_e(&self, t: f64) -> f64 {
        self.inner.environment.k_e(t)
    }
    /// Desired force f_r(t), N.
    fn f_r(&self, t: f64) -> f64 {
        self.inner.reference.at(t)
    }
    /// True contact force of the environment for the tool at `x` (m) moving at `x_rate` (m/s)
    /// at time `t` (s), N (≥ 0): f_e = k_e·(x − x_e) (+ c_e·(ẋ − ẋ_e)) while pressing.
    fn contact_force(&self, t: f64, x: f64, x_rate: f64) -> f64 {
        self.inner.environment.force(t, x, x_rate)
    }

    /// For each sample k = 0..=steps (t = k·T), whether the sensor is silent (a `silent`
    /// fault: no sample arrives, `run` makes the controller's missed-sample call instead of a
    /// step; its `f_meas` is NaN there). A NumPy bool array.
    fn sensor_silent<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let file = &self.inner.file;
        let dt = file.sample_period;
        let sensor = ForceSensor::new(file.sensor, &file.faults, dt)
            .map_err(|e| config_error("sensor", e))?;
        let steps = (file.duration / dt).round() as usize;
        let silent: Vec<bool> = (0..=steps).map(|k| sensor.silent(k as f64 * dt)).collect();
        Ok(PyArray1::from_vec(py, silent))
    }

    /// The scenario's force sensor as the simulator's closed loop runs it (noise, bias, delay,
    /// dropouts and faults, from its seed): a fresh `ForceSensor` at t = 0, for a plant written
    /// in Python (the MuJoCo arm) to read its true force through.
    fn sensor(&self) -> PyResult<PySensor> {
        let file = &self.inner.file;
        let inner = ForceSensor::new(file.sensor, &file.faults, file.sample_period)
            .map_err(|e| config_error("sensor", e))?;
        Ok(PySensor { inner })
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?}, origin={:?})",
            self.inner.name(),
            self.inner.origin
        )
    }
}

fn column<'py>(py: Python<'py>, rows: &[Row], f: impl Fn(&Row) -> f64) -> Bound<'py, PyAny> {
    PyArray1::from_vec(py, rows.iter().map(f).collect()).into_any()
}

fn flag<'py>(py: Python<'py>, rows: &[Row], f: impl Fn(&Row) -> bool) -> Bound<'py, PyAny> {
    PyArray1::from_vec(py, rows.iter().map(f).collect()).into_any()
}

fn metrics_dict<'py>(py: Python<'py>, m: &Metrics) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in METRICS.iter().zip(metric_values(m)) {
        d.set_item(k, v)?;
    }
    Ok(d)
}

/// A float column of the trace: its name and how to read it from a row.
type FloatColumn = (&'static str, fn(&Row) -> f64);
/// A flag column of the trace.
type FlagColumn = (&'static str, fn(&Row) -> bool);

/// The trace as a dict of NumPy arrays (float64, bool for the flags) in CSV order, then
/// `"mode"` (int8: the supervisor's mode as an index into `foaic.MODES`, −1 without a guard;
/// not a CSV column) and `"metrics"`.
pub fn trace_dict<'py>(py: Python<'py>, tr: &Trace) -> PyResult<Bound<'py, PyDict>> {
    let r = &tr.rows;
    let d = PyDict::new(py);
    let floats: [FloatColumn; 15] = [
        ("t", |r| r.t),
        ("f_r", |r| r.f_r),
        ("f_e", |r| r.f_e),
        ("f_meas", |r| r.f_meas),
        ("x", |r| r.x),
        ("x_d", |r| r.x_d),
        ("x_r", |r| r.x_r),
        ("x_e", |r| r.x_e),
        ("k_e", |r| r.k_e),
        ("k_e_hat", |r| r.k_e_hat),
        ("x_e_hat", |r| r.x_e_hat),
        ("u", |r| r.u),
        ("y", |r| r.y),
        ("tau1", |r| r.tau1),
        ("tau2", |r| r.tau2),
    ];
    for (k, f) in floats {
        d.set_item(k, column(py, r, f))?;
    }
    let flags: [FlagColumn; 4] = [
        ("in_contact", |r| r.in_contact),
        ("saturated", |r| r.saturated),
        ("rejected", |r| r.rejected),
        ("safe_state", |r| r.safe_state),
    ];
    for (k, f) in flags {
        d.set_item(k, flag(py, r, f))?;
    }
    let modes: Vec<i8> = r
        .iter()
        .map(|row| row.mode.map_or(-1, strategies::mode_code))
        .collect();
    d.set_item("mode", PyArray1::from_vec(py, modes))?;
    d.set_item("metrics", metrics_dict(py, &tr.metrics())?)?;
    Ok(d)
}

/// Runs `strategy` (`"cic"`, `"aic"`, `"vic"`, `"foaic"`) through `scenario` (a built-in name,
/// a TOML file path or a `Scenario`) on `plant` (`"two-link"`, the CLI's default, or
/// `"ideal"`), with `overrides` as the CLI's `--set`. Returns a dict of NumPy arrays, one per
/// column of the CLI's CSV (`COLUMNS`; t s, forces N, positions m, stiffnesses N/m, torques
/// N·m, flags bool), `"mode"` (int8, the supervisor's mode per row as an index into
/// `foaic.MODES`, −1 when the strategy runs without the guard) and `"metrics"` (a dict,
/// `METRICS`). Releases the GIL while it runs.
#[pyfunction]
#[pyo3(signature = (scenario, strategy, plant = "two-link", overrides = None))]
pub fn run<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    strategy: &str,
    plant: &str,
    overrides: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let kind = parse_strategy(strategy)?;
    let plant = parse_plant(plant)?;
    let sc = scenario_arg(scenario, self::overrides(overrides)?)?;
    let trace = py
        .detach(move || experiment::run_strategy(kind, &sc, plant))
        .map_err(|e| sim_error(&e))?;
    trace_dict(py, &trace)
}

/// Every built-in scenario × strategy on `plants` (default both), in parallel on every core
/// (rayon), with `overrides` applied to every scenario: the rows of the CLI's `summary.csv`
/// as a dict of columns (`"plant"`, `"scenario"`, `"strategy"`: lists of str; the metrics:
/// NumPy float64 arrays). Writes no files. Releases the GIL while it runs.
#[pyfunction]
#[pyo3(signature = (plants = None, overrides = None))]
pub fn compare<'py>(
    py: Python<'py>,
    plants: Option<Vec<String>>,
    overrides: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let plants = match plants {
        None => vec![PlantKind::Ideal, PlantKind::TwoLink],
        Some(p) => p
            .iter()
            .map(|n| parse_plant(n))
            .collect::<PyResult<Vec<_>>>()?,
    };
    let ov = self::overrides(overrides)?;
    let (scenarios, results) = py
        .detach(move || -> anyhow::Result<_> {
            let scenarios = Scenario::all_builtin()?
                .iter()
                .map(|s| s.with_overrides(&ov))
                .collect::<Result<Vec<_>, _>>()?;
            let results =
                compare_all::run_all(&scenarios, &plants, &indicatif::ProgressBar::hidden())?;
            Ok((scenarios, results))
        })
        .map_err(|e| sim_error(&e))?;
    let d = PyDict::new(py);
    d.set_item(
        "plant",
        results.iter().map(|r| r.plant.name()).collect::<Vec<_>>(),
    )?;
    d.set_item(
        "scenario",
        results
            .iter()
            .map(|r| scenarios.get(r.scenario).map_or("?", |s| s.name()))
            .collect::<Vec<_>>(),
    )?;
    d.set_item(
        "strategy",
        results
            .iter()
            .map(|r| r.strategy.name())
            .collect::<Vec<_>>(),
    )?;
    for (i, k) in METRICS.iter().enumerate() {
        let v: Vec<f64> = results
            .iter()
            .map(|r| {
                metric_values(&r.metrics)
                    .get(i)
                    .copied()
                    .unwrap_or(f64::NAN)
            })
            .collect();
        d.set_item(k, PyArray1::from_vec(py, v))?;
    }
    Ok(d)
}

/// The simulator's force sensor model of one scenario (`Scenario.sensor()`), stateful: call
/// `read` once per control sample, in order, as the simulator's closed loop does.
#[pyclass(module = "foaic.sim", name = "ForceSensor")]
pub struct PySensor {
    inner: ForceSensor,
}

#[pymethods]
impl PySensor {
    /// The reading at sample time `t` (s) for the true force `f_true` (N), N: delayed, biased,
    /// noisy, dropped (the last reading held) and faulted as the scenario says; NaN under a
    /// NaN fault. Advances the sensor's delay line and random stream by one sample.
    fn read(&mut self, t: f64, f_true: f64) -> f64 {
        self.inner.read(t, f_true)
    }

    /// Whether no sample arrives at sample time `t` (s) (a `silent` fault): the loop then calls
    /// the controller's `missed()` instead of its `step` (the reading is still taken, so that
    /// the delay line and the random stream advance as in the simulator).
    fn silent(&self, t: f64) -> bool {
        self.inner.silent(t)
    }
}

/// The built-in scenarios: a dict name → one-line description, in the CLI's `list` order.
#[pyfunction]
pub fn scenarios(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    for b in BuiltinScenario::ALL {
        let s = b.load().map_err(|e| sim_error(&e.into()))?;
        d.set_item(b.name(), s.file.description)?;
    }
    Ok(d)
}

/// Registers the simulator functions, `Scenario`, `COLUMNS` and `METRICS`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyScenario>()?;
    m.add_class::<PySensor>()?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(compare, m)?)?;
    m.add_function(wrap_pyfunction!(scenarios, m)?)?;
    m.add("COLUMNS", COLUMNS.to_vec())?;
    m.add("METRICS", METRICS.to_vec())?;
    Ok(())
}
