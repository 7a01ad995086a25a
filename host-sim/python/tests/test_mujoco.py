"""The MuJoCo arm against the simulator's arm: the model terms at random states, free motion
under one torque sequence, and the closed loop of FOAIC on the paper's plane and sine
surfaces."""

from __future__ import annotations

import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

import foaic  # noqa: E402
from foaic import mujoco_arm, sim  # noqa: E402


def states(n: int, seed: int = 7):
    """Random joint states in the arm's working range (elbow 20°–160°, rates ≤ 3 rad/s)."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        q = (rng.uniform(-math.pi, math.pi), rng.uniform(0.35, 2.8))
        qd = tuple(rng.uniform(-3.0, 3.0, 2))
        yield q, qd


def test_mjcf_terms_equal_the_simulators_arm():
    """M, C q̇ + G, J, J̇ q̇ and the tip position from MuJoCo (mj_fullM, qfrc_bias, mj_jacSite,
    mj_jacDot, site_xpos) against the closed forms of host-sim/src/arm.rs. Bounds: M differs by
    the MJCF's 1e-9 kg·m² tip inertias (M11 by 2e-9, M12 and M22 by 1e-9), plus rounding;
    everything else agrees to rounding of O(1) quantities (1e-12)."""
    model = mujoco_arm.load_model()
    data = mujoco.MjData(model)
    site, body = model.site("tool").id, model.body("link2").id
    mass, jacp, jdot = np.zeros((2, 2)), np.zeros((3, 2)), np.zeros((3, 2))
    for q, qd in states(50):
        data.qpos[:], data.qvel[:] = q, qd
        mujoco.mj_forward(model, data)
        mujoco.mj_fullM(model, data, mass)
        mujoco.mj_jacSite(model, data, jacp, None, site)
        mujoco.mj_jacDot(model, data, jdot, None, data.site_xpos[site], body)
        ours = sim.arm_model(q, qd)
        extra = np.array([[2e-9, 1e-9], [1e-9, 1e-9]])
        np.testing.assert_allclose(mass, ours["inertia"] + extra, rtol=0, atol=1e-12)
        np.testing.assert_allclose(
            data.qfrc_bias, ours["coriolis"] + ours["gravity"], rtol=0, atol=1e-12
        )
        np.testing.assert_allclose(jacp[:2], ours["jacobian"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(jdot[:2] @ qd, ours["jacobian_dot_qd"], rtol=0, atol=1e-11)
        np.testing.assert_allclose(data.site_xpos[site][:2], ours["tip"], rtol=0, atol=1e-12)


def test_free_motion_matches_over_one_second():
    """Both arms from the simulator's start pose (tip at (0.3, −1) m, at rest), one torque
    sequence for 1 s held over each 50 µs RK4 step: half the start pose's gravity torque plus
    10 and 5 N·m sines. The arm swings through about 2 rad at up to 4 rad/s.

    Bound 1e-7 rad on every joint angle, 1e-6 rad/s on every rate. Reason: both integrate the
    same ODE with the same classical RK4 and the same step, so their truncation errors
    coincide; what differs is the MJCF's 1e-9 kg·m² tip inertias (the simulator's are 0): a
    1e-9 relative change of M and q̈, about 1e-9 of a 2 rad swing (measured 2.2e-9 rad), and
    rounding (2e4 steps × ~1e-16). The bound leaves 45× for the growth of that difference.
    The second half shows where the difference comes from: with 1e-13 kg·m² tip inertias it
    falls 10^4-fold, to rounding (measured 2.2e-13 rad; bound 1e-11)."""
    h, n = 5e-5, 20_000
    q0 = sim.arm_inverse(0.3, -1.0)
    g0 = sim.arm_model(q0, (0.0, 0.0))["gravity"]
    t = np.arange(n) * h
    tau = np.column_stack(
        [0.5 * g0[0] + 10.0 * np.sin(2 * np.pi * 1.5 * t),
         0.5 * g0[1] + 5.0 * np.cos(2 * np.pi * 2.5 * t)]
    )
    q_mj, qd_mj = mujoco_arm.free_motion(q0, (0.0, 0.0), tau, h)
    q_rs, qd_rs = sim.arm_free_motion(q0, (0.0, 0.0), tau, h)
    swing = np.max(np.abs(q_rs - q_rs[0]))
    err_q = np.max(np.abs(q_mj - q_rs))
    err_qd = np.max(np.abs(qd_mj - qd_rs))
    print(f"free motion 1 s: swing {swing:.3f} rad, max |dq| {err_q:.3e} rad, "
          f"max |dqd| {err_qd:.3e} rad/s")
    assert swing > 1.5
    assert err_q < 1e-7
    assert err_qd < 1e-6
    light = mujoco_arm.load_model()
    light.body_inertia[1:] = 1e-13
    q_light, _ = mujoco_arm.free_motion(q0, (0.0, 0.0), tau, h, model=light)
    err_light = np.max(np.abs(q_light - q_rs))
    print(f"free motion 1 s with 1e-13 kg m^2 tip inertias: max |dq| {err_light:.3e} rad")
    assert err_light < 1e-11


@pytest.mark.parametrize("scenario", ["plane-constant", "sine-constant"])
def test_closed_loop_foaic_matches_the_two_link_plant(scenario):
    """FOAIC (from the package, T = 0.2 ms) on the MuJoCo arm under the same inner loop and
    the paper's spring as an external force, against foaic-sim's two-link plant: after the
    contact transient (t ≥ 0.2 s) the contact forces differ by at most 0.5 % of f_r RMS and
    2 % of f_r at any sample (the acceptance bounds: two engines integrating the same model
    differently; a modelling error shows as tens of per cent)."""
    mj = mujoco_arm.run(scenario, "foaic")
    rs = sim.run(scenario, "foaic", "two-link")
    assert np.array_equal(mj["t"], rs["t"])
    late = mj["t"] >= 0.2
    diff = mj["f_true"][late] - rs["f_e"][late]
    f_r = rs["f_r"][late]
    rms = float(np.sqrt(np.mean(diff**2)))
    worst = float(np.max(np.abs(diff)))
    f_r_rms = float(np.sqrt(np.mean(f_r**2)))
    print(f"{scenario}: MuJoCo vs two-link after 0.2 s: RMS {rms:.3e} N "
          f"({100 * rms / f_r_rms:.4f} % of f_r), max {worst:.3e} N "
          f"({100 * worst / np.max(np.abs(f_r)):.4f} % of f_r); whole run max "
          f"{np.max(np.abs(mj['f_true'] - rs['f_e'])):.3e} N")
    # An ideal sensor: the controller reads the true force.
    assert np.array_equal(mj["f_e"], mj["f_true"])
    assert rms <= 0.005 * f_r_rms
    assert worst <= 0.02 * np.max(np.abs(f_r))


def test_mujoco_plant_errors():
    with pytest.raises(ValueError) as info:
        mujoco_arm.run("plane-constant", contact="elastic")
    assert info.value.field == "contact"
    with pytest.raises(ValueError) as info:
        mujoco_arm.free_motion((0.0, 1.0), (0.0, 0.0), np.zeros(5))
    assert info.value.field == "tau"


def press(solref, solimp=None, depths=(0.2e-3, 2e-3)):
    """The servo holds x_d = x_e + δ against MuJoCo's native contact for 0.5 s (no force
    loop): (MuJoCo's normal force, penetration) at rest for each δ."""
    sc = sim.Scenario("plane-constant")
    arm = mujoco_arm.MujocoArm(sc.servo(), mujoco_arm.load_model(contact=True))
    arm.place_surface(sc.x_e(0.0), solref, solimp)
    out = []
    for delta in depths:
        arm.reset(sc.x_e(0.0) - 0.01)
        for k in range(2500):
            arm.advance(k * 2e-4, 2e-4, sc.x_e(0.0) + delta, None)
        out.append(arm.native_contact())
    return out


def test_native_contact_with_the_springs_number_is_not_that_spring():
    """MuJoCo's contact with solref = (−k_e, −0) ("direct" stiffness 5000, the plane's k_e)
    and the default solimp (0.9, 0.95, 1 mm): at rest beyond the 1 mm width its force is
    k_e·r/((1 − 0.95)·A) = 60·k_e·r (A = 1/3 kg⁻¹, MuJoCo's approximate inverse mass of the
    tool), to rounding; at 0.2 mm, inside the width, the impedance ramp makes it 28·k_e·r.
    With it in the loop FOAIC's force jumps by more than the guard's 10 N per sample and the
    guard enters its safe state (retracts)."""
    model = mujoco_arm.load_model(contact=True)
    a = model.body_invweight0[model.body("link2").id][0]
    (f_in, r_in), (f_out, r_out) = press((-5000.0, -0.0))
    ratio_in, ratio_out = f_in / (5000.0 * r_in), f_out / (5000.0 * r_out)
    print(f"native contact, solref (-5000, 0): f / (k_e r) = {ratio_in:.2f} at "
          f"{1e3 * r_in:.3f} mm, {ratio_out:.4f} at {1e3 * r_out:.3f} mm")
    assert ratio_out == pytest.approx(1.0 / ((1.0 - 0.95) * a), rel=1e-9)
    assert 20.0 < ratio_in < 40.0
    run = mujoco_arm.run("plane-constant", contact="native")
    assert run["safe_state"].any()
    entered = {foaic.MODES[m] for m in np.unique(run["mode"])}
    print(f"native contact, solref (-5000, 0): the supervisor's modes {sorted(entered)}")
    assert entered & {"overload", "retracting", "released-holding", "faulted"}


def test_native_contact_calibrated_to_the_spring():
    """With `linear_spring_solref` (solref = (−k_e·(1 − d)·A, −0), solimp d = 1e-4 constant)
    MuJoCo's contact is the plane's 5000 N/m spring at rest to rounding, and the closed loop
    of FOAIC on it matches foaic-sim's two-link plant within the acceptance bounds (0.5 % of f_r
    RMS, 2 % max after 0.2 s; measured 9e-5 N RMS, 4e-4 N max)."""
    model = mujoco_arm.load_model(contact=True)
    solref, solimp = mujoco_arm.linear_spring_solref(model, 5000.0)
    for f, r in press(solref, solimp):
        assert f == pytest.approx(5000.0 * r, rel=1e-8)
    mj = mujoco_arm.run("plane-constant", contact="native", solref=solref, solimp=solimp)
    rs = sim.run("plane-constant", "foaic", "two-link")
    late = mj["t"] >= 0.2
    diff = mj["f_true"][late] - rs["f_e"][late]
    rms, worst = float(np.sqrt(np.mean(diff**2))), float(np.max(np.abs(diff)))
    print(f"calibrated native contact vs two-link after 0.2 s: RMS {rms:.3e} N, max {worst:.3e} N")
    assert rms <= 0.005 * 12.0
    assert worst <= 0.02 * 12.0
    assert not mj["safe_state"].any()


def test_fault_overload_on_the_mujoco_arm():
    """fault-overload (the 20 000 N/m plane jumps 20 mm toward the tool at t = 2 s, 412 N) on
    the MuJoCo arm, FOAIC behind the paper's guard: the protective retraction starts within 2
    samples of the jump (the jump is confirmed on the second), the true force is below 0.5 N
    within 0.3 s, and the supervisor ends released-holding, as on the simulator's two-link arm.
    The two arms' modes agree sample for sample (their forces differ by far less than any
    threshold: see the closed-loop test)."""
    mj = mujoco_arm.run("fault-overload", "foaic")
    two = sim.run("fault-overload", "foaic", "two-link")
    k = int(round(2.0 / 2e-4))
    overload = foaic.MODES.index("overload")
    first = int(np.argmax(mj["mode"] >= overload))
    assert k <= first <= k + 2
    below = np.nonzero(mj["f_spring"][k:] < 0.5)[0]
    print(f"MuJoCo fault-overload: retraction at sample {first - k} after the jump, peak "
          f"{mj['f_spring'].max():.1f} N, f_e < 0.5 N after {below[0] * 2e-4 * 1e3:.1f} ms")
    assert below.size and below[0] * 2e-4 <= 0.3
    assert foaic.MODES[mj["mode"][-1]] == "released-holding"
    assert np.array_equal(mj["mode"], two["mode"])


@pytest.mark.parametrize(
    "scenario", ["fault-sensor-bias", "fault-spike", "fault-nan-burst", "fault-dropout"]
)
def test_sensor_faults_on_the_mujoco_arm(scenario):
    """The scenario's sensor model (the simulator's, through ``Scenario.sensor()``) between the
    MuJoCo arm and FOAIC behind the scenario's guard, against the simulator's two-link arm:
    the same samples are NaN or silent (missing), the additive errors (fault-sensor-bias: 1 N
    bias, 0.2 N noise from seed 11) are the same to rounding (bound 1e-12 N: (f + e) − f
    against e rounds by about an ulp of the force, 7e-15 N at 50 N; measured 1.8e-15 N), and
    the supervisor's modes agree sample for sample (the arms' true forces differ by far less
    than any of the guard's thresholds: see the closed-loop test)."""
    mj = mujoco_arm.run(scenario, "foaic")
    two = sim.run(scenario, "foaic", "two-link")
    missing = np.isnan(mj["f_e"])
    assert np.array_equal(missing, np.isnan(two["f_meas"]))
    if scenario in ("fault-nan-burst", "fault-dropout"):
        assert missing.sum() >= 50
    silent = sim.Scenario(scenario).sensor_silent()
    assert not (silent & ~missing).any()
    if scenario == "fault-sensor-bias":
        err_mj = mj["f_e"] - mj["f_true"]
        err_two = two["f_meas"] - two["f_e"]
        worst = float(np.max(np.abs(err_mj - err_two)))
        print(f"{scenario}: sensor error MuJoCo vs two-link, max difference {worst:.2e} N")
        assert worst <= 1e-12
        assert abs(float(np.mean(err_mj)) - 1.0) < 0.01
    entered = sorted({foaic.MODES[m] for m in np.unique(mj["mode"])})
    print(f"{scenario} on the MuJoCo arm: modes {entered}, "
          f"x_d finite {bool(np.isfinite(mj['x_d']).all())}")
    assert np.isfinite(mj["x_d"]).all()
    assert np.array_equal(mj["mode"], two["mode"])
