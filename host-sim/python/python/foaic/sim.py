"""The host simulator: the paper's Section 5 scenarios (and the fault scenarios) run in closed
loop on the ideal position loop or the two-link arm, returned as NumPy arrays.

- :func:`controller` — the strategy object the simulator builds for a scenario;
- :func:`run` — one scenario × strategy × plant, the CLI's ``foaic-sim run`` (the same arrays
  as its CSV, bit for bit) plus the metrics;
- :func:`compare` — every built-in scenario × strategy on both plants, in parallel (the CLI's
  ``summary.csv``);
- :func:`scenarios`, :class:`Scenario` — the built-ins, and a loaded scenario whose schedules
  (x_e(t), k_e(t), f_r(t), the contact force) and force sensor (:class:`ForceSensor`) a plant
  written in Python can evaluate;
- :func:`operator`, :func:`bode` — the core's Oustaloup operator s^α;
- :func:`arm_model`, :func:`arm_inverse`, :func:`arm_free_motion` — the simulator's two-link arm.

Every simulation releases the GIL: a ``concurrent.futures.ThreadPoolExecutor`` sweep runs on
all cores.
"""

from typing import Any

from . import _foaic
from ._foaic import (
    COLUMNS,
    METRICS,
    ForceSensor,
    Scenario,
    arm_free_motion,
    arm_inverse,
    arm_model,
    bode,
    compare,
    operator,
    run,
    scenarios,
)

__all__ = [
    "COLUMNS",
    "METRICS",
    "ForceSensor",
    "Scenario",
    "arm_free_motion",
    "arm_inverse",
    "arm_model",
    "controller",
    "bode",
    "compare",
    "operator",
    "run",
    "scenarios",
]


def config_error(field: str, problem: str) -> _foaic.ConfigError:
    """A :class:`foaic.ConfigError` for ``field``, as the native module raises them: the
    message ``"`field`: problem"`` and the attribute ``field``."""
    err = _foaic.ConfigError(f"`{field}`: {problem}")
    err.field = field
    return err


def controller(scenario: Scenario, strategy: str) -> Any:
    """The strategy object that ``foaic.sim.run`` would drive for ``scenario``: the scenario's
    configuration of ``strategy`` (``"cic"``, ``"aic"``, ``"vic"``, ``"foaic"``; FOAIC on the
    measurement when the scenario says ``controller.derivative_input = "measurement"``),
    behind the guard when ``controller.guard`` is true."""
    configs = scenario.configs()
    guard = configs["guard"] if scenario.guarded else None
    classes = {
        "cic": _foaic.Cic,
        "aic": _foaic.Aic,
        "vic": _foaic.Vic,
        "foaic": _foaic.FoaicOnMeasurement
        if scenario.derivative_input == "measurement"
        else _foaic.Foaic,
    }
    if strategy not in classes:
        raise config_error("strategy", f"expected one of {sorted(classes)}, got {strategy!r}")
    return classes[strategy](configs[strategy], guard)
