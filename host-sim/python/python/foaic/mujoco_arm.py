"""The simulator's two-link arm as a MuJoCo plant: an independent physics engine for the same
arm, the same inner loop and the same contact, driven by the package's strategies.

- :func:`load_model` — the MJCF model ``two_link_arm.xml`` (masses, lengths and gravity of the
  simulator's arm; 50 µs RK4 physics step).
- :class:`MujocoArm` — the model under the simulator's task-space computed-torque inner loop
  (``host-sim/src/servo.rs``), written from MuJoCo's mass matrix (``mj_fullM``), bias forces
  (``qfrc_bias``), site Jacobian (``mj_jacSite``) and its time derivative (``mj_jacDot``):
  gains K_p = ω_n², K_d = 2ζω_n, velocity feed-forward of x_d by backward difference bounded
  to ``max_feedforward_speed``, joint torques scaled as a vector into the limits, recomputed
  ``substeps`` times per control period (4: every 50 µs physics step).
- :func:`run` — a scenario's closed loop, the Python twin of ``foaic.sim.run(...,
  plant="two-link")``: the strategy from the package at the scenario's T (0.2 ms), the contact
  force either the paper's spring f_e = k_e·max(x − x_e, 0) applied as an external force at
  the tool (``contact="spring"``), or MuJoCo's own soft contact with ``solref = (−k, −b)``
  (``contact="native"``).
- :func:`free_motion` — the arm under a given joint-torque sequence, no contact.

Needs ``pip install mujoco`` (3.2 or later; written against the 4.x API).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from ._foaic import MODES
from .sim import Scenario, arm_inverse, config_error, controller

MODEL_PATH = Path(__file__).with_name("two_link_arm.xml")
"""The MJCF file of the arm."""

TOOL_RADIUS = 0.01
"""Radius of the tool sphere of the native contact, m (the MJCF's ``tool`` geom)."""

SURFACE_HALF_THICKNESS = 0.05
"""Half thickness of the surface box of the native contact along x, m (the MJCF's ``surface``)."""


def load_model(contact: bool = False) -> mujoco.MjModel:
    """The arm's MJCF model. MuJoCo's contact is disabled unless ``contact`` is true (the
    paper's spring contact is applied as an external force instead)."""
    model = mujoco.MjModel.from_xml_path(str(MODEL_PATH))
    if not contact:
        model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    return model


class MujocoArm:
    """The MJCF arm under the simulator's task-space computed-torque loop.

    ``servo`` is the dict of ``Scenario.servo()``: ``omega_n`` (rad/s), ``zeta``,
    ``torque_limit`` (N·m per joint), ``max_feedforward_speed`` (m/s), ``substeps`` per
    control period, ``y_hold`` (m, the line the loop holds).
    """

    def __init__(self, servo: dict[str, Any], model: mujoco.MjModel | None = None) -> None:
        self.model = model if model is not None else load_model()
        self.data = mujoco.MjData(self.model)
        self.site = self.model.site("tool").id
        self.body = self.model.body("link2").id
        omega_n = float(servo["omega_n"])
        self.kp = omega_n * omega_n
        self.kd = 2.0 * float(servo["zeta"]) * omega_n
        self.torque_limit = tuple(float(v) for v in servo["torque_limit"])
        self.max_feedforward_speed = float(servo["max_feedforward_speed"])
        self.substeps = max(int(servo["substeps"]), 1)
        self.y_hold = float(servo["y_hold"])
        self.tau = (0.0, 0.0)
        self.torque_saturated = False
        self.last_x_d = 0.0
        self._mass = np.zeros((2, 2))
        self._jacp = np.zeros((3, 2))
        self._jdot = np.zeros((3, 2))

    def reset(self, x0: float) -> None:
        """At rest with the tool at (x0, y_hold), elbow up, as the simulator starts its arm."""
        q = arm_inverse(x0, self.y_hold)
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = q
        self.data.qvel[:] = 0.0
        self.last_x_d = x0
        self._update()
        self.tau = tuple(float(v) for v in self.data.qfrc_bias)
        self.torque_saturated = False

    def _update(self) -> None:
        """Forward dynamics at the current state, then J, J̇ of the tool and the dense M."""
        m, d = self.model, self.data
        mujoco.mj_forward(m, d)
        mujoco.mj_jacSite(m, d, self._jacp, None, self.site)
        mujoco.mj_jacDot(m, d, self._jdot, None, d.site_xpos[self.site], self.body)
        mujoco.mj_fullM(m, d, self._mass)

    def tool(self) -> tuple[float, float, float, float]:
        """Tool position (x, y), m, and velocity (ẋ, ẏ), m/s, at the current state."""
        p = self.data.site_xpos[self.site]
        qd0, qd1 = float(self.data.qvel[0]), float(self.data.qvel[1])
        j = self._jacp
        return (
            float(p[0]),
            float(p[1]),
            j[0, 0] * qd0 + j[0, 1] * qd1,
            j[1, 0] * qd0 + j[1, 1] * qd1,
        )

    def servo_torque(self, x_d: float, v_d: float) -> tuple[float, float, bool]:
        """The joint torques (N·m) of the computed-torque law for the set-point x_d (m) moving
        at v_d (m/s) at the current state, and whether the limits clipped them::

            a  = [K_d (v_d − ẋ) + K_p (x_d − x),  K_d (0 − ẏ) + K_p (y_hold − y)]
            q̈* = J⁻¹ (a − J̇ q̇),   τ = M q̈* + qfrc_bias  (scaled into the limits)
        """
        x, y, xd, yd = self.tool()
        a0 = self.kd * (v_d - xd) + self.kp * (x_d - x)
        a1 = self.kd * (0.0 - yd) + self.kp * (self.y_hold - y)
        qd0, qd1 = float(self.data.qvel[0]), float(self.data.qvel[1])
        jd = self._jdot
        b0 = a0 - (jd[0, 0] * qd0 + jd[0, 1] * qd1)
        b1 = a1 - (jd[1, 0] * qd0 + jd[1, 1] * qd1)
        j = self._jacp
        j11, j12, j21, j22 = j[0, 0], j[0, 1], j[1, 0], j[1, 1]
        det = j11 * j22 - j12 * j21
        scale = max(abs(j11), abs(j12), abs(j21), abs(j22))
        if math.isfinite(det) and abs(det) > 1e-12 * scale * scale:
            qdd0 = (b0 * j22 - j12 * b1) / det
            qdd1 = (j11 * b1 - b0 * j21) / det
        else:  # at a singularity: gravity compensation only, as the simulator's servo
            qdd0 = qdd1 = 0.0
        mass = self._mass
        bias = self.data.qfrc_bias
        t0 = mass[0, 0] * qdd0 + mass[0, 1] * qdd1 + float(bias[0])
        t1 = mass[1, 0] * qdd0 + mass[1, 1] * qdd1 + float(bias[1])
        ratio = max(1.0, abs(t0) / self.torque_limit[0], abs(t1) / self.torque_limit[1])
        if ratio > 1.0:
            return t0 / ratio, t1 / ratio, True
        return t0, t1, False

    def advance(
        self, t: float, dt: float, x_d: float, spring: Scenario | None
    ) -> None:
        """One control period from ``t`` (s) of length ``dt`` holding the command ``x_d`` (m):
        ``substeps`` × (servo torques, contact force, one MuJoCo step). With ``spring`` (a
        scenario), its contact force f_e(t, x, ẋ) pushes the tool along −x as an external force
        (Jᵀ [−f_e, 0]), recomputed every physics step; without, MuJoCo's contact acts."""
        if not math.isfinite(x_d):
            x_d = self.last_x_d
        vmax = self.max_feedforward_speed
        v_d = min(max((x_d - self.last_x_d) / dt, -vmax), vmax)
        self.last_x_d = x_d
        h = dt / self.substeps
        d = self.data
        self.torque_saturated = False
        for i in range(self.substeps):
            t0, t1, clipped = self.servo_torque(x_d, v_d)
            self.tau = (t0, t1)
            self.torque_saturated |= clipped
            d.ctrl[0] = t0
            d.ctrl[1] = t1
            if spring is not None:
                x, _, xd, _ = self.tool()
                f_e = spring.contact_force(t + i * h, x, xd)
                d.qfrc_applied[0] = -f_e * self._jacp[0, 0]
                d.qfrc_applied[1] = -f_e * self._jacp[0, 1]
            mujoco.mj_step(self.model, d)
            self._update()

    def native_contact(self) -> tuple[float, float]:
        """MuJoCo's contact between the tool and the surface at the current state: the total
        normal force (N) and the deepest penetration (m, ≥ 0)."""
        force = 0.0
        depth = 0.0
        f6 = np.zeros(6)
        for i in range(self.data.ncon):
            mujoco.mj_contactForce(self.model, self.data, i, f6)
            force += float(f6[0])
            depth = max(depth, -float(self.data.contact[i].dist))
        return force, depth

    def place_surface(
        self,
        x_e: float,
        solref: tuple[float, float],
        solimp: tuple[float, float, float, float, float] | None = None,
    ) -> None:
        """Puts the surface box's face at x = x_e + the tool radius (so contact starts when the
        tool point reaches x_e) and gives both contact geoms ``solref`` (and ``solimp``)."""
        g = self.model.geom("surface").id
        tool = self.model.geom("tool").id
        self.model.geom_pos[g] = (x_e + TOOL_RADIUS + SURFACE_HALF_THICKNESS, self.y_hold, 0.0)
        for i in (g, tool):
            self.model.geom_solref[i] = solref
            if solimp is not None:
                self.model.geom_solimp[i] = solimp


def run(
    scenario: str | Scenario,
    strategy: str = "foaic",
    contact: str = "spring",
    solref: tuple[float, float] | None = None,
    overrides: Any = None,
    solimp: tuple[float, float, float, float, float] | None = None,
) -> dict[str, Any]:
    """The closed loop of ``scenario`` with ``strategy`` on the MuJoCo arm, one row per control
    step as ``foaic.sim.run`` (same start, same sampling, same strategy configuration).

    ``contact="spring"``: the scenario's contact law (the paper's f_e = k_e·max(x − x_e, 0),
    plus its damping if any) as an external force, and the controller reads it.
    ``contact="native"``: MuJoCo's soft contact between the tool sphere and a box whose face is
    at x_e(t), ``solref`` (default ``(−k_e(0), −0)``, MuJoCo's "direct" stiffness and damping),
    and the controller reads MuJoCo's normal force.

    The controller reads the true force (the spring's or MuJoCo's) through the scenario's
    force sensor, the simulator's model (``Scenario.sensor()``: noise, bias, delay, dropouts and
    faults from the same seed, read once per sample as in ``foaic.sim.run``); where the sensor
    is silent (a ``silent`` fault) the loop calls the controller's ``missed()`` instead of its
    ``step``, as the simulator does.

    Returns NumPy arrays ``t`` (s), ``f_r``, ``f_true`` (N; the true contact force: the
    spring's, or MuJoCo's normal force), ``f_e`` (N; the force the controller read: ``f_true``
    through the sensor, NaN where the sensor is silent), ``f_spring`` (N; the paper's spring at
    the same state), ``x``, ``x_d``, ``x_r``, ``y`` (m), ``penetration`` (m; native: MuJoCo's),
    ``tau1``, ``tau2`` (N·m), ``saturated``, ``safe_state`` (bool), ``mode`` (int8: the
    supervisor's mode as an index into ``foaic.MODES``, −1 unguarded, as ``foaic.sim.run``'s).
    ``solimp``: the contact geoms' solimp (native only; default MuJoCo's).
    """
    sc = scenario if isinstance(scenario, Scenario) else Scenario(scenario, overrides)
    if contact not in ("spring", "native"):
        raise config_error("contact", f"expected 'spring' or 'native', got {contact!r}")
    ctl = controller(sc, strategy)
    sensor = sc.sensor()
    dt = sc.sample_period
    n = sc.steps
    native = contact == "native"
    arm = MujocoArm(sc.servo(), load_model(contact=native))
    ref = solref if solref is not None else (-sc.k_e(0.0), -0.0)
    x0 = ctl.initial_command(sc.f_r(0.0)).x_r - sc.approach_distance
    if native:
        arm.place_surface(sc.x_e(0.0), ref, solimp)
    arm.reset(x0)
    cols = {
        k: np.zeros(n + 1)
        for k in (
            "t", "f_r", "f_true", "f_e", "f_spring", "x", "x_d", "x_r", "y", "penetration",
            "tau1", "tau2",
        )
    }
    saturated = np.zeros(n + 1, dtype=bool)
    safe_state = np.zeros(n + 1, dtype=bool)
    mode = np.full(n + 1, -1, dtype=np.int8)
    for k in range(n + 1):
        t = k * dt
        x, y, xd, _ = arm.tool()
        f_spring = sc.contact_force(t, x, xd)
        if native:
            f_true, depth = arm.native_contact()
        else:
            f_true, depth = f_spring, max(x - sc.x_e(t), 0.0)
        f_e = sensor.read(t, f_true)
        f_r = sc.f_r(t)
        if sensor.silent(t):
            f_e = float("nan")
            cmd = ctl.missed()
        else:
            cmd = ctl.step(f_e, x, f_r)
        for key, v in (
            ("t", t), ("f_r", f_r), ("f_true", f_true), ("f_e", f_e), ("f_spring", f_spring),
            ("x", x),
            ("x_d", cmd.x_d), ("x_r", cmd.x_r), ("y", y), ("penetration", depth),
            ("tau1", arm.tau[0]), ("tau2", arm.tau[1]),
        ):
            cols[key][k] = v
        saturated[k] = cmd.saturated or arm.torque_saturated
        safe_state[k] = cmd.safe_state
        if cmd.mode is not None:
            mode[k] = MODES.index(cmd.mode)
        if k < n:
            if native:
                arm.place_surface(sc.x_e(t), ref, solimp)
            arm.advance(t, dt, cmd.x_d, None if native else sc)
    out: dict[str, Any] = dict(cols)
    out["saturated"] = saturated
    out["safe_state"] = safe_state
    out["mode"] = mode
    return out


def linear_spring_solref(
    model: mujoco.MjModel, k_e: float, d: float = 1e-4
) -> tuple[tuple[float, float], tuple[float, float, float, float, float]]:
    """``(solref, solimp)`` that make MuJoCo's frictionless soft contact of the tool a linear
    spring of ``k_e`` N/m: at rest its normal force is f = K·d·r/R with K = k/d² ("direct"
    ``solref = (−k, 0)``, constant impedance d), R = (1 − d)/d·A and A MuJoCo's approximate
    inverse mass of the contact (the tool body's translational ``body_invweight0``), i.e.
    f = k·r/((1 − d)·A); so k = k_e·(1 − d)·A. A small d (the minimum, 1e-4) keeps R ≫ A, so
    that the servo's push on the contact (the a0/(A + R) part of the force) stays small and the
    contact stays a spring in motion, not only at rest (measured: README)."""
    a = float(model.body_invweight0[model.body("link2").id][0])
    return (-k_e * (1.0 - d) * a, -0.0), (d, d, 0.001, 0.5, 2.0)


def free_motion(
    q0: tuple[float, float],
    qd0: tuple[float, float],
    tau: np.ndarray,
    h: float = 5e-5,
    gravity: float = 9.8,
    model: mujoco.MjModel | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The MJCF arm (or ``model``, e.g. with other tip inertias) from (q0, qd0) (rad, rad/s)
    under the joint torques ``tau`` (N·m, shape (n, 2)), row k held over one physics step of
    ``h`` (s), no contact: ``(q, qd)`` of shape (n + 1, 2), row 0 the initial state — the twin
    of ``foaic.sim.arm_free_motion``."""
    tau = np.asarray(tau, dtype=float)
    if tau.ndim != 2 or tau.shape[1] != 2:
        raise config_error("tau", f"expected shape (n, 2), got {tau.shape}")
    model = model if model is not None else load_model()
    model.opt.timestep = h
    model.opt.gravity[:] = (0.0, -gravity, 0.0)
    data = mujoco.MjData(model)
    data.qpos[:] = q0
    data.qvel[:] = qd0
    q = np.empty((len(tau) + 1, 2))
    qd = np.empty((len(tau) + 1, 2))
    q[0], qd[0] = data.qpos, data.qvel
    for k, row in enumerate(tau):
        data.ctrl[:] = row
        mujoco.mj_step(model, data)
        q[k + 1], qd[k + 1] = data.qpos, data.qvel
    return q, qd
