"""Type stubs of the native module ``foaic._foaic`` (Rust, PyO3). Units: SI (N, m, s, N/m,
N·m, rad). Configuration dicts hold exactly the keys below; a missing or unknown key, a value
of the wrong type or out of range raises :class:`ConfigError` naming the field."""

from collections.abc import Mapping, Sequence
from typing import Any, Literal, TypedDict

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
Overrides = Mapping[str, object] | Sequence[str] | None

class ConfigError(ValueError):
    """A configuration was rejected; ``field`` is the dotted path of the bad field."""

    field: str

class ImpedanceConfig(TypedDict):
    m: float
    """Desired inertia m_r, kg (> 0)."""
    b: float
    """Desired damping b_r, N·s/m (> 0)."""
    k: float
    """Desired stiffness k_r, N/m (≥ 0)."""
    sample_period: float
    """T, s (> 0)."""
    max_displacement: float
    """Bound on |Δx|, m (> 0)."""
    max_velocity: float
    """Bound on |Δẋ|, m/s (> 0)."""

class EstimatorConfig(TypedDict):
    eta1: float
    """Adaptation rate η1 (eq. 26), > 0."""
    eta2: float
    """Adaptation rate η2 (eq. 25), > 0."""
    k_e_hat0: float
    """Initial stiffness estimate, N/m."""
    x_e_hat0: float
    """Initial surface-position estimate, m."""
    k_e_bounds: tuple[float, float]
    """Projection bounds of k̂_e, N/m."""
    x_e_bounds: tuple[float, float]
    """Projection bounds of x̂_e, m."""
    sample_period: float
    """T, s."""
    contact_threshold: float | None
    """Adapt only while f_e exceeds this, N; None always adapts (the paper)."""
    law: Literal["eq23", "eq25-printed"]
    """Sign of the x̂_e update (eq. 23 is correct; eq. 25 as printed diverges)."""

# Functional form: one key is the Python keyword "lambda". kp (N/N), ki (1/s^λ), kd (s^μ) ≥ 0;
# lambda, mu in (0, 1]; omega_b < omega_h < π/T rad/s; sample_period T s; output_limits N;
# derivative_rolloff rad/s or None.
FopidConfig = TypedDict(
    "FopidConfig",
    {
        "kp": float,
        "ki": float,
        "kd": float,
        "lambda": float,
        "mu": float,
        "omega_b": float,
        "omega_h": float,
        "sample_period": float,
        "integral": Literal["split", "literal"],
        "output_limits": tuple[float, float],
        "derivative_rolloff": float | None,
    },
)

class CicConfig(TypedDict):
    impedance: ImpedanceConfig
    k_e_hat: float
    """Fixed stiffness estimate, N/m (> 0)."""
    x_e_hat: float
    """Fixed surface-position estimate, m."""

class AicConfig(TypedDict):
    impedance: ImpedanceConfig
    estimator: EstimatorConfig

class VicConfig(TypedDict):
    impedance: ImpedanceConfig
    estimator: EstimatorConfig
    sigma: float
    """Damping adaptation rate σ per sample, 0 ≤ σ < bT/m."""
    max_adaptive_force: float
    """Bound on |bΦ|, N (> 0)."""

class FoaicConfig(TypedDict):
    impedance: ImpedanceConfig
    estimator: EstimatorConfig
    fopid: FopidConfig

class OverloadConfig(TypedDict):
    """Overload threshold min(absolute, relative·max(f_r, 0) + margin): a confirmed reading above
    it starts the protective retraction at once."""

    absolute: float
    """Absolute threshold, N (> 0, ≤ guard.force_limit)."""
    relative: float
    """Multiples of f_r (≥ 0)."""
    margin: float
    """Added to the relative threshold, N (≥ 0)."""

class RetractionConfig(TypedDict):
    """The protective retraction (along −x) until released, then a clearance, then hold."""

    speed: float
    """m/s (> 0; ≤ shaping.max_velocity when shaping is on)."""
    acceleration: float
    """m/s² (> 0; ≤ shaping.max_acceleration when shaping is on)."""
    release_force: float
    """The force counts as released below it, N (> 0)."""
    release_time: float
    """How long it must stay below release_force, s (≥ 0)."""
    clearance: float
    """Distance added after the release, m (≥ 0)."""
    max_distance: float
    """Largest retraction from where it started, m (> 0); reaching it unreleased faults."""

class MissedConfig(TypedDict):
    """Missed samples in a row: coast below hold_after, hold from it, fault at retract_after."""

    hold_after: int
    """≥ 1."""
    retract_after: int
    """> hold_after."""

class ShapingConfig(TypedDict):
    """Set-point shaping: limits on x_d and a ramp on f_r."""

    max_velocity: float
    """Largest |dx_d/dt|, m/s (> 0)."""
    max_acceleration: float
    """Largest |d²x_d/dt²|, m/s² (> 0)."""
    force_rate: float
    """Largest |df_r/dt| given to the strategy, N/s (> 0)."""

class TareConfig(TypedDict):
    """Tare in free space before the first contact."""

    samples: int
    """Readings averaged (≥ 2)."""
    max_std: float
    """Largest accepted standard deviation of those readings, N (> 0); above it the tare is
    refused and the supervisor faults."""

class GuardConfig(TypedDict):
    force_limit: float
    """Largest plausible |f_e|, N (> 0). A confirmed reading above it is an overload, one below
    −force_limit a rejection."""
    max_force_step: float
    """Largest plausible change of f_e in one sample, N (> 0)."""
    position_bounds: tuple[float, float]
    """Plausible range of x, m."""
    force_ref_bounds: tuple[float, float]
    """Admissible range of f_r, N."""
    max_rejected: int
    """Consecutive rejected samples that fault the supervisor (≥ 1)."""
    sample_period: float
    """T, s (> 0)."""
    overload: OverloadConfig
    retraction: RetractionConfig
    missed: MissedConfig
    shaping: ShapingConfig | None
    """None: off."""
    tare: TareConfig | None
    """None: off."""
    force_low_pass: float | None
    """Corner of the first-order low-pass on f_e, rad/s (> 0, < π/T); None: off."""

Mode = Literal["approach", "contact", "overload", "retracting", "released-holding", "faulted"]
FaultName = Literal[
    "rejected-samples",
    "missed-samples",
    "non-finite-command",
    "tare-refused",
    "retraction-exhausted",
]

MODES: list[str]
"""The supervisor's modes in order (the codes of ``run``'s ``"mode"`` column)."""
FAULTS: list[str]
"""Why the supervisor faulted."""

class Command:
    """What a strategy commands for one sample."""

    @property
    def x_d(self) -> float:
        """Commanded position x_d = x_r + Δx, m (eq. 3)."""
    @property
    def x_r(self) -> float:
        """Reference trajectory x_r, m (eq. 14 / 24)."""
    @property
    def k_e_hat(self) -> float:
        """Stiffness estimate k̂_e, N/m."""
    @property
    def x_e_hat(self) -> float:
        """Surface-position estimate x̂_e, m."""
    @property
    def u(self) -> float:
        """Impedance input u, N (eq. 4 / 37)."""
    @property
    def in_contact(self) -> bool: ...
    @property
    def saturated(self) -> bool: ...
    @property
    def rejected(
        self,
    ) -> (
        Literal[
            "force-not-finite",
            "force-out-of-range",
            "force-jump",
            "position-out-of-range",
            "reference-out-of-range",
            "missed",
        ]
        | None
    ): ...
    @property
    def safe_state(self) -> bool:
        """The supervisor is in a protective mode (overload, retracting, released-holding,
        faulted); always False without a guard."""
    @property
    def mode(self) -> Mode | None:
        """The supervisor's mode; None without a guard."""
    def as_dict(self) -> dict[str, Any]: ...

class _Strategy:
    def step(self, f_e: float, x: float, f_r: float) -> Command:
        """One sample: measured force f_e (N), position x (m), desired force f_r (N)."""
    def missed(self) -> Command:
        """No sample arrived in this period. Guarded: the core's missed-sample rule (coast,
        hold with rejected == "missed", then fault and retract; a retraction continues).
        Unguarded: the last command again, the state unchanged."""
    def initial_command(self, f_r: float) -> Command:
        """The command before the first sample for f_r (N): x_d = x_r(0)."""
    def reset(self) -> None:
        """Back to t = 0 (guarded: the supervisor back in "approach", the tare forgotten)."""
    @property
    def guard(self) -> GuardConfig | None: ...
    @property
    def mode(self) -> Mode | None:
        """The supervisor's mode; None without a guard."""
    @property
    def fault(self) -> FaultName | None:
        """Why the supervisor faulted; None before a fault or without a guard."""
    @property
    def bias(self) -> float | None:
        """The sensor bias found by the tare, N (0.0 before it or without one); None without a
        guard."""

class Cic(_Strategy):
    def __init__(self, config: CicConfig, guard: GuardConfig | None = None) -> None: ...
    def retune(self, config: CicConfig, guard: GuardConfig | None = None) -> None: ...
    @property
    def config(self) -> CicConfig: ...

class Aic(_Strategy):
    def __init__(self, config: AicConfig, guard: GuardConfig | None = None) -> None: ...
    def retune(self, config: AicConfig, guard: GuardConfig | None = None) -> None: ...
    @property
    def config(self) -> AicConfig: ...

class Vic(_Strategy):
    def __init__(self, config: VicConfig, guard: GuardConfig | None = None) -> None: ...
    def retune(self, config: VicConfig, guard: GuardConfig | None = None) -> None: ...
    @property
    def config(self) -> VicConfig: ...

class Foaic(_Strategy):
    def __init__(self, config: FoaicConfig, guard: GuardConfig | None = None) -> None: ...
    def retune(self, config: FoaicConfig, guard: GuardConfig | None = None) -> None:
        """Bumpless retuning (the FOPID state is folded so the next command does not jump)."""
    @property
    def config(self) -> FoaicConfig: ...

class FoaicOnMeasurement(_Strategy):
    def __init__(self, config: FoaicConfig, guard: GuardConfig | None = None) -> None: ...
    def retune(self, config: FoaicConfig, guard: GuardConfig | None = None) -> None: ...
    @property
    def config(self) -> FoaicConfig: ...

FOAIC_SECTIONS: int
"""Oustaloup sections per fractional operator of Foaic (5)."""

PaperSurface = Literal["plane", "incline", "sine", "complex"]

def paper_impedance() -> ImpedanceConfig: ...
def paper_estimator() -> EstimatorConfig: ...
def paper_fopid(surface: PaperSurface = "plane") -> FopidConfig: ...
def paper_cic() -> CicConfig: ...
def paper_aic() -> AicConfig: ...
def paper_vic() -> VicConfig: ...
def paper_foaic(surface: PaperSurface = "plane") -> FoaicConfig: ...
def paper_guard() -> GuardConfig: ...
def paper_overload() -> OverloadConfig: ...
def paper_retraction() -> RetractionConfig: ...
def paper_missed() -> MissedConfig: ...
def paper_shaping() -> ShapingConfig: ...
def paper_tare() -> TareConfig: ...

PAPER_SAMPLE_PERIOD: float
"""T of every simulation in the paper, s (2e-4 in f32)."""
PAPER_VIC_SIGMA: float
PAPER_FOPID_OUTPUT_LIMIT: float
"""N."""
PAPER_FOAIC_DERIVATIVE_ROLLOFF: float
"""rad/s."""
PAPER_SURFACES: list[str]
PAPER_FORCE_LOW_PASS: float
"""Corner of the optional force low-pass, rad/s."""

class ServoConfig(TypedDict):
    omega_n: float
    """rad/s."""
    zeta: float
    torque_limit: tuple[float, float]
    """N·m per joint."""
    max_feedforward_speed: float
    """m/s."""
    substeps: int
    y_hold: float
    """m."""

class ScenarioConfigs(TypedDict):
    cic: CicConfig
    aic: AicConfig
    vic: VicConfig
    foaic: FoaicConfig
    guard: GuardConfig

class Scenario:
    """A loaded, validated scenario (built-in name or TOML path, with overrides)."""

    def __init__(self, name: str, overrides: Overrides = None) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def origin(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def toml(self) -> str: ...
    @property
    def duration(self) -> float:
        """s."""
    @property
    def sample_period(self) -> float:
        """T, s."""
    @property
    def steps(self) -> int: ...
    @property
    def error_window(self) -> tuple[float, float]:
        """s."""
    @property
    def approach_distance(self) -> float:
        """m."""
    @property
    def guarded(self) -> bool: ...
    @property
    def derivative_input(self) -> Literal["error", "measurement"]: ...
    @property
    def ideal_sensor(self) -> bool: ...
    def configs(self) -> ScenarioConfigs: ...
    def servo(self) -> ServoConfig: ...
    def x_e(self, t: float) -> float:
        """Surface position at t (s), m."""
    def k_e(self, t: float) -> float:
        """Surface stiffness at t (s), N/m."""
    def f_r(self, t: float) -> float:
        """Desired force at t (s), N."""
    def contact_force(self, t: float, x: float, x_rate: float) -> float:
        """Contact force for the tool at x (m) moving at x_rate (m/s), N (≥ 0)."""
    def sensor_silent(self) -> BoolArray:
        """Per sample k = 0..steps: the sensor is silent (run calls missed() there)."""
    def sensor(self) -> ForceSensor:
        """The scenario's force sensor model at t = 0 (the simulator's, from its seed)."""

class ForceSensor:
    """The simulator's force sensor model of one scenario; stateful: read once per sample."""
    def read(self, t: float, f_true: float) -> float:
        """The reading at t (s) for the true force f_true (N), N (NaN under a NaN fault)."""
    def silent(self, t: float) -> bool:
        """No sample arrives at t (s): the loop calls missed() instead of step."""

COLUMNS: list[str]
METRICS: list[str]

StrategyName = Literal["cic", "aic", "vic", "foaic"]
PlantName = Literal["ideal", "two-link"]

def run(
    scenario: str | Scenario,
    strategy: StrategyName,
    plant: PlantName = "two-link",
    overrides: Overrides = None,
) -> dict[str, Any]:
    """One closed-loop run: the CSV's columns as arrays, ``"mode"`` (int8 index into MODES,
    −1 unguarded) and ``"metrics"``."""

def compare(
    plants: Sequence[PlantName] | None = None, overrides: Overrides = None
) -> dict[str, Any]:
    """Every built-in scenario × strategy: summary.csv's columns."""

def scenarios() -> dict[str, str]: ...
def operator(
    order: float,
    input: Literal["step", "ramp", "sine"] | FloatArray | None = None,
    dt: float = 2e-4,
    duration: float = 5.0,
    wb: float = 1e-3,
    wh: float = 1e3,
    n: int = 5,
) -> dict[str, FloatArray]: ...
def bode(
    order: float, dt: float = 2e-4, wb: float = 1e-3, wh: float = 1e3, n: int = 5
) -> dict[str, FloatArray]: ...
def arm_model(
    q: tuple[float, float], qd: tuple[float, float], gravity: float = 9.8
) -> dict[str, FloatArray]: ...
def arm_inverse(x: float, y: float, positive_elbow: bool = True) -> tuple[float, float]: ...
def arm_free_motion(
    q0: tuple[float, float],
    qd0: tuple[float, float],
    tau: FloatArray,
    h: float,
    gravity: float = 9.8,
) -> tuple[FloatArray, FloatArray]: ...
