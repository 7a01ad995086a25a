//! Scenario files: the TOML schema (unknown keys rejected), loading by built-in name
//! ([`crate::experiment::BuiltinScenario`]) or path, edits and `--set` overrides, and validation
//! with errors that name the file, the key and the problem.

use crate::contact::Environment;
use crate::experiment::{BuiltinScenario, Gains};
use crate::reference::{ForceReference, ForceShape};
use crate::sensor::{Fault, SensorConfig};
use crate::servo::ServoGains;
use crate::surface::{Schedule, Step, SurfaceShape};
use foaic::paper;
use foaic::safety::{Shaping, ShapingConfig};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Why a scenario could not be loaded. Every variant names where it came from.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The argument is neither a built-in name nor a readable file.
    #[error("scenario `{arg}`: not a built-in scenario (see `foaic-sim list`) and not a readable file: {source}")]
    NotFound {
        /// The name or path given.
        arg: String,
        /// The I/O error of opening it as a file.
        source: std::io::Error,
    },
    /// The TOML text does not parse into the schema (syntax, unknown key, wrong type, missing
    /// key); toml's message names the key and shows the line.
    #[error("scenario file `{origin}`: {message}")]
    Parse {
        /// File path or `builtin:NAME`.
        origin: String,
        /// toml's description, with line and column.
        message: String,
    },
    /// A key parsed but its value is not acceptable.
    #[error("scenario file `{origin}`: key `{key}`: {problem}")]
    Invalid {
        /// File path or `builtin:NAME`.
        origin: String,
        /// Dotted key path, e.g. `surface.stiffness`.
        key: String,
        /// What is wrong with it.
        problem: String,
    },
}

/// The contact surface: base position, stiffness, damping, shape and step schedules.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfaceSection {
    /// Base position x0 of the surface at t = 0, m.
    pub x0: f64,
    /// Stiffness k_e at t = 0, N/m.
    pub stiffness: f64,
    /// Contact damping c_e, N·s/m (eq. 5; default 0).
    #[serde(default)]
    pub damping: f64,
    /// Time-varying shape added to the base position.
    pub shape: SurfaceShape,
    /// Steps of the base position x0 (m) at given times.
    #[serde(default)]
    pub position_steps: Vec<Step>,
    /// Steps of the stiffness k_e (N/m) at given times.
    #[serde(default)]
    pub stiffness_steps: Vec<Step>,
}

/// The desired force f_r(t).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceSection {
    /// Base value at t = 0, N.
    pub f0: f64,
    /// Shape added to the base value.
    pub shape: ForceShape,
    /// Steps of the base value (N) at given times.
    #[serde(default)]
    pub steps: Vec<Step>,
}

/// Controller parameters common to the four strategies (Section 5.2.2) plus the FOAIC gains.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerSection {
    /// Impedance mass m_r, kg (eq. 4).
    pub m: f64,
    /// Impedance damping b_r, N·s/m.
    pub b: f64,
    /// Impedance stiffness k_r, N/m.
    pub k: f64,
    /// Initial stiffness estimate k̂_e(0), N/m.
    pub k_e_hat0: f64,
    /// Initial surface-position estimate x̂_e(0), m.
    pub x_e_hat0: f64,
    /// Estimator gain η1 (eq. 23).
    pub eta1: f64,
    /// Estimator gain η2 (eq. 23).
    pub eta2: f64,
    /// Lower edge ω_b of the Oustaloup band, rad/s (default 1e-3).
    #[serde(default = "default_omega_b")]
    pub omega_b: f64,
    /// Upper edge ω_h of the Oustaloup band, rad/s (default 1e3).
    #[serde(default = "default_omega_h")]
    pub omega_h: f64,
    /// VIC's adaptation gain σ (default: the core's `paper::vic()` value).
    #[serde(default)]
    pub vic_sigma: Option<f64>,
    /// FOAIC's derivative roll-off ω_r/(s + ω_r): a corner in rad/s, or `"none"` for the paper's
    /// bare s^μ. Absent: the core preset (`foaic::paper::FOAIC_DERIVATIVE_ROLLOFF`).
    #[serde(default)]
    pub derivative_rolloff: Option<Rolloff>,
    /// Realization of FOAIC's fractional integral D^−λ (default: the core's default).
    #[serde(default)]
    pub integral: Option<IntegralChoice>,
    /// What FOAIC's derivative differentiates: `"error"` (Δf, eq. 36/37, the default) or
    /// `"measurement"` (−f_e, derivative on the measurement; not in the paper).
    #[serde(default)]
    pub derivative_input: Option<DerivativeInputChoice>,
    /// Wrap every strategy in the core's input guard (default true).
    #[serde(default = "default_true")]
    pub guard: bool,
    /// The guard's set-point shaping (`foaic::paper::shaping`: x_d velocity and acceleration
    /// limits, f_r ramp); default false, the paper's configuration.
    #[serde(default, skip_serializing_if = "is_false")]
    pub shaping: bool,
    /// The shaping's largest |ẋ_d|, m/s (> 0, at least the retraction's speed); absent: the
    /// preset's. Only with `shaping = true`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shaping_max_velocity: Option<f64>,
    /// The shaping's largest |ẍ_d|, m/s² (> 0, at least the retraction's acceleration);
    /// absent: the preset's. Only with `shaping = true`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shaping_max_acceleration: Option<f64>,
    /// The shaping's largest |ḟ_r|, N/s (> 0); absent: the preset's. Only with
    /// `shaping = true`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shaping_force_rate: Option<f64>,
    /// The guard's tare in free space before the first contact (`foaic::paper::tare`);
    /// default false.
    #[serde(default, skip_serializing_if = "is_false")]
    pub tare: bool,
    /// Corner of the guard's low-pass on the measured force, rad/s; absent: no low-pass.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub force_low_pass: Option<f64>,
    /// FOAIC's FOPID gains (`[controller.fopid]`).
    pub fopid: Gains,
}

impl ControllerSection {
    /// The guard's set-point shaping: `None` when `shaping` is false, else
    /// `foaic::paper::shaping()` with the `shaping_*` limits that are set (validated by
    /// [`Scenario::from_toml`] through `foaic::safety::Shaping::new`).
    pub fn shaping_config(&self) -> Option<ShapingConfig> {
        let preset = paper::shaping();
        self.shaping.then(|| ShapingConfig {
            max_velocity: self
                .shaping_max_velocity
                .map_or(preset.max_velocity, |v| v as f32),
            max_acceleration: self
                .shaping_max_acceleration
                .map_or(preset.max_acceleration, |v| v as f32),
            force_rate: self
                .shaping_force_rate
                .map_or(preset.force_rate, |v| v as f32),
        })
    }

    /// The `shaping_*` keys with their values, as `controller.<key>`.
    fn shaping_limits(&self) -> [(&'static str, Option<f64>); 3] {
        [
            ("controller.shaping_max_velocity", self.shaping_max_velocity),
            (
                "controller.shaping_max_acceleration",
                self.shaping_max_acceleration,
            ),
            ("controller.shaping_force_rate", self.shaping_force_rate),
        ]
    }
}

/// A derivative roll-off setting: a corner frequency (rad/s) or the word `"none"`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Rolloff {
    /// Corner ω_r, rad/s.
    Corner(f64),
    /// Must be `"none"`: no roll-off.
    Off(String),
}

/// How FOAIC realizes D^−λ (mirrors `foaic::IntegralRealization`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum IntegralChoice {
    /// The Oustaloup of s^−λ (finite DC gain ω_b^−λ).
    Literal,
    /// (1/s)·s^(1−λ): true integral action.
    Split,
}

/// What FOAIC's derivative acts on: the force error Δf (`foaic::strategy::Foaic`) or the
/// measured force −f_e (`foaic::strategy::FoaicOnMeasurement`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DerivativeInputChoice {
    /// The force error Δf = f_r − f_e (the paper's eq. 36/37).
    Error,
    /// The measured force, −f_e.
    Measurement,
}

/// Optional overrides of the two-link arm's inner loop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct ServoSection {
    /// Natural frequency ω_n, rad/s.
    pub omega_n: Option<f64>,
    /// Damping ratio ζ.
    pub zeta: Option<f64>,
    /// Joint torque limits, N·m.
    pub torque_limit: Option<[f64; 2]>,
    /// Bound on the fed-forward set-point speed, m/s.
    pub max_feedforward_speed: Option<f64>,
    /// Servo updates per control period.
    pub substeps: Option<usize>,
}

fn default_omega_b() -> f64 {
    1e-3
}
fn default_omega_h() -> f64 {
    1e3
}

/// `skip_serializing_if` for the off-by-default switches.
fn is_false(b: &bool) -> bool {
    !*b
}

fn default_true() -> bool {
    true
}
fn default_sample_period() -> f64 {
    2e-4
}
fn default_window() -> [f64; 2] {
    [1.0, 5.0]
}

/// The TOML schema of a scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Short name (a built-in's is its [`BuiltinScenario::name`]).
    pub name: String,
    /// One line saying what the scenario tests.
    #[serde(default)]
    pub description: String,
    /// Simulated time, s.
    pub duration: f64,
    /// Control period T, s (default 2e-4, the paper's step).
    #[serde(default = "default_sample_period")]
    pub sample_period: f64,
    /// Window [t0, t1] of the MAE/RMSE/MSE of eq. 45, s (default [1, 5]).
    #[serde(default = "default_window")]
    pub error_window: [f64; 2],
    /// The tool starts this far short of x_r(0) (m, ≥ 0; default 0: at rest at x_r(0)).
    #[serde(default)]
    pub approach_distance: f64,
    /// The contact surface.
    pub surface: SurfaceSection,
    /// The desired force.
    pub reference: ReferenceSection,
    /// The controller parameters.
    pub controller: ControllerSection,
    /// The force-sensor model.
    #[serde(default)]
    pub sensor: SensorConfig,
    /// The inner-loop overrides (two-link plant only).
    #[serde(default)]
    pub servo: ServoSection,
    /// Injected sensor faults.
    #[serde(default)]
    pub faults: Vec<Fault>,
}

/// A loaded, validated scenario.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Where it came from: a path or `builtin:NAME`.
    pub origin: String,
    /// The TOML text it was read from.
    pub text: String,
    /// The parsed file.
    pub file: ScenarioFile,
    /// The environment model built from `[surface]`.
    pub environment: Environment,
    /// The desired-force profile built from `[reference]`.
    pub reference: ForceReference,
    /// The inner-loop gains (defaults with the `[servo]` overrides).
    pub servo: ServoGains,
}

impl Scenario {
    /// Resolves `arg` as a built-in name first, then as a file path.
    pub fn load(arg: &str) -> Result<Self, ScenarioError> {
        if let Some(builtin) = BuiltinScenario::from_name(arg) {
            return builtin.load();
        }
        let text =
            std::fs::read_to_string(Path::new(arg)).map_err(|source| ScenarioError::NotFound {
                arg: arg.to_owned(),
                source,
            })?;
        Self::from_toml(&text, arg)
    }

    /// The built-in scenario `name`, if there is one.
    pub fn builtin(name: &str) -> Option<Result<Self, ScenarioError>> {
        BuiltinScenario::from_name(name).map(BuiltinScenario::load)
    }

    /// A copy with `edit` applied to its parsed file, re-serialized to TOML and validated
    /// again through [`Scenario::from_toml`] (so an edited scenario passes the same checks as
    /// a user's file, and its `text` is what it holds); `origin` names it in errors.
    pub fn edited(
        &self,
        origin: &str,
        edit: impl FnOnce(&mut ScenarioFile),
    ) -> Result<Self, ScenarioError> {
        let mut file = self.file.clone();
        edit(&mut file);
        let text = toml::to_string(&file).map_err(|e| ScenarioError::Invalid {
            origin: origin.to_owned(),
            key: "(all)".to_owned(),
            problem: format!("cannot re-serialize the edited scenario: {e}"),
        })?;
        Self::from_toml(&text, origin)
    }

    /// A copy with `overrides` (`dotted.key=VALUE`, VALUE in TOML syntax, a bare word taken as a
    /// string) applied to its TOML text and validated again, e.g. `controller.omega_h=100`.
    /// Intermediate tables are created as needed; unknown keys are still rejected.
    pub fn with_overrides(&self, overrides: &[String]) -> Result<Self, ScenarioError> {
        if overrides.is_empty() {
            return Ok(self.clone());
        }
        let origin = format!("{} with --set {}", self.origin, overrides.join(" --set "));
        let bad = |key: &str, problem: String| ScenarioError::Invalid {
            origin: origin.clone(),
            key: key.to_owned(),
            problem,
        };
        let mut table: toml::Table =
            toml::from_str(&self.text).map_err(|e| ScenarioError::Parse {
                origin: self.origin.clone(),
                message: e.to_string(),
            })?;
        for ov in overrides {
            let Some((key, raw)) = ov.split_once('=') else {
                return Err(bad(ov, "expected KEY=VALUE".into()));
            };
            let key = key.trim();
            let value = toml::from_str::<toml::Table>(&format!("v = {}", raw.trim()))
                .ok()
                .and_then(|mut t| t.remove("v"))
                .unwrap_or_else(|| toml::Value::String(raw.trim().to_owned()));
            let mut parts: Vec<&str> = key.split('.').collect();
            let Some(last) = parts.pop().filter(|l| !l.is_empty()) else {
                return Err(bad(key, "empty key".into()));
            };
            let mut node = &mut table;
            for part in parts {
                let entry = node
                    .entry(part.to_owned())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()));
                node = match entry {
                    toml::Value::Table(t) => t,
                    _ => return Err(bad(key, format!("`{part}` is not a table"))),
                };
            }
            node.insert(last.to_owned(), value);
        }
        let text = toml::to_string(&table).map_err(|e| bad("(all)", e.to_string()))?;
        Self::from_toml(&text, &origin)
    }

    /// Every built-in scenario, in the order of [`BuiltinScenario::ALL`].
    pub fn all_builtin() -> Result<Vec<Self>, ScenarioError> {
        BuiltinScenario::ALL
            .into_iter()
            .map(BuiltinScenario::load)
            .collect()
    }

    /// Parses and validates TOML `text`; `origin` names the source in errors.
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, ScenarioError> {
        let file: ScenarioFile = toml::from_str(text).map_err(|e| ScenarioError::Parse {
            origin: origin.to_owned(),
            message: e.to_string().trim_end().to_owned(),
        })?;
        let invalid = |key: &str, problem: String| ScenarioError::Invalid {
            origin: origin.to_owned(),
            key: key.to_owned(),
            problem,
        };
        let positive = |key: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(invalid(
                    key,
                    format!("must be a finite number > 0, got {v}"),
                ))
            }
        };
        let finite = |key: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(invalid(key, format!("must be a finite number, got {v}")))
            }
        };
        positive("duration", file.duration)?;
        positive("sample_period", file.sample_period)?;
        if file.duration / file.sample_period > 1e8 {
            return Err(invalid("duration", "more than 1e8 control steps".into()));
        }
        let [w0, w1] = file.error_window;
        if !(w0.is_finite() && w1.is_finite() && 0.0 <= w0 && w0 < w1) {
            return Err(invalid(
                "error_window",
                format!("must be [t0, t1] with 0 <= t0 < t1, got [{w0}, {w1}]"),
            ));
        }
        if !(file.approach_distance.is_finite() && file.approach_distance >= 0.0) {
            return Err(invalid(
                "approach_distance",
                format!(
                    "must be a finite number >= 0 m, got {}",
                    file.approach_distance
                ),
            ));
        }
        let s = &file.surface;
        finite("surface.x0", s.x0)?;
        positive("surface.stiffness", s.stiffness)?;
        if !(s.damping.is_finite() && s.damping >= 0.0) {
            return Err(invalid(
                "surface.damping",
                format!("must be a finite number >= 0, got {}", s.damping),
            ));
        }
        s.shape
            .validate()
            .map_err(|p| invalid("surface.shape", p))?;
        let position = Schedule::new(s.x0, &s.position_steps)
            .map_err(|p| invalid("surface.position_steps", p))?;
        let stiffness = Schedule::new(s.stiffness, &s.stiffness_steps)
            .map_err(|p| invalid("surface.stiffness_steps", p))?;
        if let Some(bad) = s.stiffness_steps.iter().find(|st| st.value <= 0.0) {
            return Err(invalid(
                "surface.stiffness_steps",
                format!("stiffness must be > 0, got {} at t = {}", bad.value, bad.t),
            ));
        }
        let r = &file.reference;
        finite("reference.f0", r.f0)?;
        if let ForceShape::Sine { amplitude, period } = r.shape {
            finite("reference.shape.amplitude", amplitude)?;
            positive("reference.shape.period", period)?;
        }
        let base = Schedule::new(r.f0, &r.steps).map_err(|p| invalid("reference.steps", p))?;
        let c = &file.controller;
        for (key, v) in [
            ("controller.m", c.m),
            ("controller.b", c.b),
            ("controller.k_e_hat0", c.k_e_hat0),
            ("controller.eta1", c.eta1),
            ("controller.eta2", c.eta2),
            ("controller.omega_b", c.omega_b),
            ("controller.omega_h", c.omega_h),
        ] {
            positive(key, v)?;
        }
        for (key, v) in [
            ("controller.k", c.k),
            ("controller.x_e_hat0", c.x_e_hat0),
            ("controller.fopid.kp", c.fopid.kp),
            ("controller.fopid.ki", c.fopid.ki),
            ("controller.fopid.kd", c.fopid.kd),
        ] {
            finite(key, v)?;
        }
        for (key, v) in [
            ("controller.fopid.lambda", c.fopid.lambda),
            ("controller.fopid.mu", c.fopid.mu),
        ] {
            if !(v > 0.0 && v <= 1.0) {
                return Err(invalid(key, format!("order must lie in (0, 1], got {v}")));
            }
        }
        if c.omega_b >= c.omega_h {
            return Err(invalid(
                "controller.omega_b",
                format!("must be below omega_h = {}, got {}", c.omega_h, c.omega_b),
            ));
        }
        if let Some(w) = c.force_low_pass {
            positive("controller.force_low_pass", w)?;
        }
        match &c.derivative_rolloff {
            Some(Rolloff::Corner(w)) => positive("controller.derivative_rolloff", *w)?,
            Some(Rolloff::Off(word)) if word != "none" => {
                return Err(invalid(
                    "controller.derivative_rolloff",
                    format!("must be a corner in rad/s or \"none\", got \"{word}\""),
                ))
            }
            _ => {}
        }
        if let Some(shaping) = c.shaping_config() {
            // The core's constructor is the check; its field `shaping.<f>` is the key
            // `controller.shaping_<f>`.
            Shaping::new(&shaping, file.sample_period as f32).map_err(|e| {
                let key = format!("controller.{}", e.field().replace('.', "_"));
                let value = c
                    .shaping_limits()
                    .into_iter()
                    .find(|(k, _)| *k == key)
                    .and_then(|(_, v)| v);
                let got =
                    value.map_or_else(|| "the preset's value".to_owned(), |v| format!("{v:?}"));
                invalid(
                    &key,
                    format!("rejected by the core ({e}; its limits are f32), got {got}"),
                )
            })?;
            // The guard runs its protective retraction through the same follower, so the
            // core requires the retraction's limits inside the shaping ones.
            let r = paper::guard().retraction;
            for (key, v, min, unit) in [
                (
                    "controller.shaping_max_velocity",
                    shaping.max_velocity,
                    r.speed,
                    "m/s",
                ),
                (
                    "controller.shaping_max_acceleration",
                    shaping.max_acceleration,
                    r.acceleration,
                    "m/s²",
                ),
            ] {
                if v < min {
                    return Err(invalid(
                        key,
                        format!(
                            "must be at least the protective retraction's {min} {unit} \
                             (`foaic::paper::retraction`, which runs through the same limits), got {v}"
                        ),
                    ));
                }
            }
        } else if let Some((key, _)) = c.shaping_limits().into_iter().find(|(_, v)| v.is_some()) {
            return Err(invalid(
                key,
                "has no effect unless `controller.shaping = true`".into(),
            ));
        }
        if let Some(sig) = c.vic_sigma {
            finite("controller.vic_sigma", sig)?;
        }
        file.sensor.validate().map_err(|p| invalid("sensor", p))?;
        for (i, f) in file.faults.iter().enumerate() {
            f.validate()
                .map_err(|p| invalid(&format!("faults[{i}]"), p))?;
        }
        let mut servo = ServoGains::default();
        let sv = &file.servo;
        if let Some(w) = sv.omega_n {
            positive("servo.omega_n", w)?;
            servo.omega_n = w;
        }
        if let Some(z) = sv.zeta {
            positive("servo.zeta", z)?;
            servo.zeta = z;
        }
        if let Some(l) = sv.torque_limit {
            positive("servo.torque_limit", l[0])?;
            positive("servo.torque_limit", l[1])?;
            servo.torque_limit = l;
        }
        if let Some(v) = sv.max_feedforward_speed {
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid(
                    "servo.max_feedforward_speed",
                    format!("must be a finite number >= 0 m/s, got {v}"),
                ));
            }
            servo.max_feedforward_speed = v;
        }
        if let Some(n) = sv.substeps {
            if !(1..=1000).contains(&n) {
                return Err(invalid(
                    "servo.substeps",
                    format!("must lie in 1..=1000, got {n}"),
                ));
            }
            servo.substeps = n;
        }
        let environment = Environment {
            position,
            shape: s.shape,
            stiffness,
            damping: s.damping,
        };
        let reference = ForceReference {
            base,
            shape: r.shape,
        };
        Ok(Self {
            origin: origin.to_owned(),
            text: text.to_owned(),
            file,
            environment,
            reference,
            servo,
        })
    }

    /// The scenario's name.
    pub fn name(&self) -> &str {
        &self.file.name
    }
}
