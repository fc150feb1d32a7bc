"""The axial load on the base and the drive forces through the FMI interface
(docs/model.md#axial-load): ax_base and theta_base in, N_root, F_drive_P and
F_drive_B out.

The numbers come from outside the code: the contract's table, the equivalence
of a constant ax_base with g sin(theta_base), and the boom's axial momentum
computed here from the drive histories the test itself commands."""

import math

import numpy as np
import pytest
AXIAL_OUTPUTS = ("N_root", "F_drive_P", "F_drive_B")
# The paper's boom (docs/model.md#geometry).
L1, L2, RHOA1, RHOA2, M_P, G = 10.7, 10.7, 85.0, 46.0, 400.0, 9.81
M_2 = RHOA2 * L2
M_BOOM = RHOA1 * L1 + M_2 + M_P


def at_rest(slave, steps=10, **values):
    slave.initialize(n_modes=8, **values)
    for k in range(steps):
        slave.fmu.doStep(k * 0.01, 0.01)
    return dict(zip(AXIAL_OUTPUTS, slave.real(*AXIAL_OUTPUTS)))


# docs/model.md#axial-load, "Figures for tests" (printed to 4 decimals).
@pytest.mark.parametrize("values, expected", [
    (dict(theta_base=0.05, L2e0=9.3, xP0=15.5), (883.3657, 196.1183, 437.4418)),
    (dict(theta_base=0.05, L2e0=8.3, xP0=2.0), (883.3657, 196.1183, 241.3235)),
    (dict(L2e0=8.3, xP0=2.0, omega_base=0.2), (-495.3742, -32.0, -268.7412)),
], ids=["pitched-mass-on-telescopic", "pitched-mass-on-constant", "pitch-rate"])
def test_contract_table_at_rest(new_slave, values, expected):
    got = at_rest(new_slave(), **values)
    assert tuple(got[n] for n in AXIAL_OUTPUTS) == pytest.approx(expected, abs=6e-5)


def test_contract_table_extension_accelerating(new_slave):
    # a_B = 0.5 m/s2 through the input derivative of v_B, the mass on the
    # telescopic beam at rest on it (a_P = 0), the base at rest.
    s = new_slave()
    s.initialize(n_modes=8, L2e0=6.3, xP0=15.0)
    for k in range(10):
        t = k * 0.01
        s.set(v_B=0.5 * t)
        s.fmu.setRealInputDerivatives([s.vr["v_B"]], [1], [0.5])
        s.fmu.doStep(t, 0.01)
    assert s.boolean("on_telescopic")
    assert s.real(*AXIAL_OUTPUTS) == pytest.approx((446.1, 200.0, 446.1), rel=1e-9)


def table1_case(slave, **extra):
    """MOTB-PFM-2 (the mass crosses onto the moving telescopic beam), 0.6 s of 0.01 s steps."""
    slave.initialize(xP0=10.7 - 0.6, L2e0=6.3, v_P=1.5, v_B=0.5, **extra)
    rows = []
    for k in range(60):
        slave.fmu.doStep(k * 0.01, 0.01)
        rows.append(slave.real("u_tip", "a_tip", "F_root", "M_root", *AXIAL_OUTPUTS))
    return np.array(rows)


def test_constant_ax_base_acts_like_g_sin_theta(new_slave):
    c = 1.3
    pushed = table1_case(new_slave("pushed"), ax_base=c)
    pitched = table1_case(new_slave("pitched"), theta_base=math.asin(c / G))
    level = table1_case(new_slave("level"))
    assert np.all(np.abs(pushed - pitched) <= 1e-12 * np.maximum(1.0, np.abs(pitched)))
    # The transverse response does not see either, bit for bit ...
    assert np.array_equal(pushed[:, :4], level[:, :4])
    # ... and each body's axial load grows by its mass times c.
    # The mass reaches the joint at t = 0.6 m / 1.5 m/s = 0.4 s (rows 0..59 end at 0.01..0.6 s).
    grow = pushed[:, 4:] - level[:, 4:]
    assert grow[:, 0] == pytest.approx(M_BOOM * c, rel=1e-12)
    assert grow[:, 1] == pytest.approx(M_P * c, rel=1e-12)
    assert grow[:38, 2] == pytest.approx(M_2 * c, rel=1e-12)
    assert grow[41:, 2] == pytest.approx((M_2 + M_P) * c, rel=1e-12)


def piecewise_linear(t, corners):
    """The value at t of the polyline through corners [(t_i, y_i)], held after the last."""
    ts, ys = zip(*corners)
    return float(np.interp(t, ts, ys))


# The commanded histories of the momentum test: v_B rises, holds (while the
# mass crosses the joint) and falls; v_P rises and holds; ax_base is held over
# each communication step; theta_base is constant.
V_B = [(0.0, 0.0), (0.3, 0.4), (0.8, 0.4), (1.0, 0.2)]
V_P = [(0.0, 0.0), (0.4, 1.5), (1.0, 1.5)]
XP0, L2E0, THETA, H = 10.0, 6.3, 0.1, 0.01


def ax_base(k):
    return 0.5 if k < 50 else -0.3


def momentum_history():
    """Axial momentum of the boom relative to a frame at rest, from the
    commanded histories alone: m_boom V_base + m_2 v_B + m_P v, with the
    mass's ground speed v = v_P, or v_P + v_B once its position (the exact
    integral of the piecewise-linear v) is past L1. Returns p at the
    communication points and the step in which the mass crosses."""
    fine = 1e-4
    x, V, crossing = XP0, 0.0, None
    p = [0.0]
    for k in range(100):
        for j in range(int(round(H / fine))):
            t0 = k * H + j * fine
            v0, v1 = (piecewise_linear(t, V_P) + (piecewise_linear(t, V_B) if x > L1 else 0.0)
                      for t in (t0, t0 + fine))
            before = x > L1
            x += 0.5 * fine * (v0 + v1)
            if (x > L1) != before:
                crossing = k
        V += ax_base(k) * H
        t = (k + 1) * H
        v = piecewise_linear(t, V_P) + (piecewise_linear(t, V_B) if x > L1 else 0.0)
        p.append(M_BOOM * V + M_2 * piecewise_linear(t, V_B) + M_P * v)
    return np.array(p), crossing


def test_N_root_is_the_rate_of_the_axial_momentum(new_slave):
    s = new_slave(logging_on=True)
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.initialize(L2e0=L2E0, xP0=XP0, theta_base=THETA, ax_base=ax_base(0))
    N = []
    for k in range(100):
        t = k * H
        s.set(v_P=piecewise_linear(t, V_P), v_B=piecewise_linear(t, V_B), ax_base=ax_base(k))
        slopes = [(piecewise_linear(t + H, c) - piecewise_linear(t, c)) / H for c in (V_P, V_B)]
        s.fmu.setRealInputDerivatives([s.vr["v_P"], s.vr["v_B"]], [1, 1], slopes)
        s.fmu.doStep(t, H)
        N.append(s.real("N_root"))
    p, crossing = momentum_history()
    # dp/dt = N_root - m_boom g sin(theta): the base pushes, gravity pulls back.
    rate = np.diff(p) / H + M_BOOM * G * math.sin(THETA)
    impulse = M_P * 0.4  # v_B is held at 0.4 m/s while the mass crosses
    assert crossing is not None and 30 < crossing < 80
    expected = rate.copy()
    expected[crossing] -= impulse / H  # the impulse stays out of N_root
    # Both sides are exact for piecewise-linear drives: equal to rounding.
    assert np.max(np.abs(np.array(N) - expected)) < 1e-10 * np.max(np.abs(expected))
    # The impulse itself: one event, with its value.
    events = [m for _, cat, m in s.messages if cat == "logEvents" and "impulse" in m]
    assert len(events) == 1
    assert f"impulse m_P v_B = {impulse:.6f} N s along +x" in events[0]


# ---------------------------------------------------------------- a sample-and-hold master

def ax_base_held(t):
    """ax_base in 10 ms pieces, so every H below holds the same values."""
    return 0.5 if t < 0.5 - 1e-9 else -0.3


@pytest.mark.parametrize("H", [1e-3, 5e-3, 10e-3])
def test_held_N_root_passes_the_axial_momentum_change_for_any_step(new_slave, H):
    # No input derivatives: each drive velocity is reached after the first
    # internal step of the communication step, its ramp invisible to the point
    # value of the last one. The means over the step pass sum N_root H =
    # the axial momentum's change (from the velocities the test commands) +
    # gravity's and the base's parts, minus the joint's impulse m_P v_B (an
    # event), whatever H.
    s = new_slave(logging_on=True)
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.initialize(L2e0=L2E0, xP0=XP0, theta_base=THETA, ax_base=ax_base_held(0.0))
    T = 1.0
    impulse = {"N_root": 0.0, "F_drive_P": 0.0, "F_drive_B": 0.0}
    for k in range(round(T / H)):
        t = k * H
        s.set(v_P=piecewise_linear(t, V_P), v_B=piecewise_linear(t, V_B), ax_base=ax_base_held(t))
        s.fmu.doStep(t, H)
        for name, value in zip(impulse, s.real(*impulse)):
            impulse[name] += value * H
    assert s.boolean("on_telescopic")
    joint = M_P * 0.4  # v_B is held at 0.4 m/s while the mass crosses (at about 0.67 s)
    events = [m for _, cat, m in s.messages if cat == "logEvents" and "impulse" in m]
    assert len(events) == 1 and f"impulse m_P v_B = {joint:.6f} N s" in events[0]
    # the velocities of the last command, set at T - H: v_B is still falling there
    v_B_end, v_P_end = piecewise_linear(T - H, V_B), piecewise_linear(T - H, V_P)
    base = M_BOOM * (0.5 * 0.5 - 0.3 * 0.5 + G * math.sin(THETA) * T)
    momentum = M_2 * v_B_end + M_P * (v_P_end + v_B_end)  # from rest
    assert impulse["N_root"] == pytest.approx(base + momentum - joint, rel=1e-10)
    # the mass's own balance: its drive passes its momentum (less the joint's step)
    along = M_P * (0.5 * 0.5 - 0.3 * 0.5 + G * math.sin(THETA) * T)
    assert impulse["F_drive_P"] == pytest.approx(along + M_P * (v_P_end + v_B_end) - joint, rel=1e-10)


@pytest.mark.parametrize("H", [1e-3, 5e-3, 10e-3])
def test_an_end_stop_passes_its_impulse_to_a_held_exchange_for_any_step(new_slave, H):
    # The extension runs into its stop L2e_max = 9.3 m at 0.5 m/s, the mass
    # riding on the telescopic beam, base at rest: the stop takes the momentum
    # (m_2 + m_P) v_B within one internal step. Held over H, N_root passes
    # that impulse for every H: its largest value is the impulse over H (a
    # point value would pass H/dt times the impulse, or nothing).
    s = new_slave()
    s.initialize(L2e0=9.0, xP0=15.0, v_B=0.5)
    J = {"N_root": 0.0, "F_drive_P": 0.0, "F_drive_B": 0.0}
    largest = 0.0
    for k in range(round(0.7 / H)):
        s.fmu.doStep(k * H, H)
        values = s.real(*J)
        for name, value in zip(J, values):
            J[name] += value * H
        largest = min(largest, values[0])
    assert s.boolean("at_end_stop") and s.real("L2e") == 9.3
    stop = (M_2 + M_P) * 0.5
    assert (J["N_root"], J["F_drive_B"], J["F_drive_P"]) == pytest.approx((-stop, -stop, -M_P * 0.5), rel=1e-9)
    assert largest == pytest.approx(-stop / H, rel=1e-9)


def test_drive_forces_add_up_to_N_root(new_slave):
    # docs/model.md#axial-load: N_root is the constant beam's balance plus the
    # drive forces' reactions on it, here with every axial term moving. The
    # outputs are means over the step: in the step where the mass crosses the
    # joint F_drive_P reacts on the constant beam for part of it only.
    s = new_slave()
    s.initialize(L2e0=L2E0, xP0=XP0, v_P=1.5, v_B=0.5, theta_base=0.2, ax_base=0.7, omega_base=0.1)
    x_before, checked = XP0, 0
    for k in range(80):
        t = k * H
        s.set(v_B=0.5 - 0.8 * t, omega_base=0.1 + 0.2 * t)
        s.fmu.doStep(t, H)
        N, F_P, F_B, x_P = s.real("N_root", "F_drive_P", "F_drive_B", "x_P")
        crossing, x_before = (x_P > L1) != (x_before > L1), x_P
        if crossing:
            continue
        omega = 0.1 + 0.2 * t  # held over the step
        constant_beam = RHOA1 * L1 * (0.7 + G * math.sin(0.2) - omega ** 2 * L1 / 2)
        assert N == pytest.approx(constant_beam + F_B + (F_P if x_P <= L1 else 0.0), rel=1e-11, abs=1e-9)
        checked += 1
    assert checked == 79


def test_axial_inputs_are_continuous_inputs_with_derivatives_and_the_outputs_declared(model_description):
    md = model_description
    variables = {v.name: v for v in md.modelVariables}
    for name, unit, vr in (("ax_base", "m/s2", 6), ("theta_base", "rad", 7)):
        v = variables[name]
        assert (v.causality, v.variability, float(v.start), v.unit, v.valueReference) == (
            "input", "continuous", 0.0, unit, vr)
    outputs = {u.variable.name: u for u in md.outputs}
    for name, vr in (("N_root", 27), ("F_drive_P", 28), ("F_drive_B", 29)):
        v = variables[name]
        assert (v.causality, v.unit, v.valueReference) == ("output", "N", vr)
        assert outputs[name].dependencies == []  # like F_root: they change only in fmi2DoStep
    assert {u.variable.name for u in md.initialUnknowns} >= set(AXIAL_OUTPUTS)


def test_axial_outputs_change_only_in_the_next_step(new_slave):
    s = new_slave()
    s.initialize()
    s.fmu.doStep(0.0, 0.01)
    before = s.real(*AXIAL_OUTPUTS)
    s.set(ax_base=2.0, theta_base=0.3)
    assert s.real(*AXIAL_OUTPUTS) == before
    s.fmu.doStep(0.01, 0.01)
    assert s.real("N_root") - before[0] == pytest.approx(M_BOOM * (2.0 + G * math.sin(0.3)), rel=1e-12)


def test_input_derivatives_of_the_axial_inputs_ramp_them(new_slave):
    # ax_base rising at 4 m/s3 and theta_base at 0.5 rad/s over one step: each
    # internal step takes the base's motion at its end (docs/model.md#base-coupling),
    # and the output is the mean over the step's 100 internal steps of 1 ms.
    s = new_slave()
    s.initialize(dt=1e-3)
    s.fmu.setRealInputDerivatives([s.vr["ax_base"], s.vr["theta_base"]], [1, 1], [4.0, 0.5])
    s.fmu.doStep(0.0, 0.1)
    ends = np.arange(1, 101) * 1e-3
    assert s.real("N_root") == pytest.approx(M_BOOM * np.mean(4.0 * ends + G * np.sin(0.5 * ends)), rel=1e-12)
    # The continuous ramp's mean, to the right-end rule's bias: the slope times dt / 2.
    exact = 4.0 * 0.1 / 2 + G * (1 - math.cos(0.05)) / (0.5 * 0.1)
    assert abs(s.real("N_root") - M_BOOM * exact) <= M_BOOM * (4.0 + G * 0.5) * 1e-3 / 2


def test_pitch_beyond_a_quarter_turn_is_logged_once_as_an_event(new_slave):
    s = new_slave(logging_on=True)
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.initialize()
    s.set(theta_base=2.0)
    for k in range(5):
        s.fmu.doStep(k * 0.1, 0.1)  # raises on anything but fmi2OK
    events = [m for _, cat, m in s.messages if "theta_base" in m]
    assert len(events) == 1
    assert "theta_base = 2.000000 rad is beyond a quarter turn (1.570796 rad)" in events[0]
    assert all(status == 0 for status, _, _ in s.messages)
    assert s.real("N_root") == pytest.approx(M_BOOM * G * math.sin(2.0), rel=1e-12)  # still computed
    s.set(theta_base=1.0)
    s.fmu.doStep(0.5, 0.1)
    s.set(theta_base=-1.6)
    s.fmu.doStep(0.6, 0.1)
    assert len([m for _, _, m in s.messages if "theta_base" in m]) == 2


def test_state_with_axial_inputs_continues_bit_for_bit(new_slave):
    s = new_slave()
    s.initialize(v_P=1.5, v_B=0.5, xP0=10.2, L2e0=6.3)
    s.set(ax_base=0.5, theta_base=0.1, omega_base=0.05)
    s.fmu.setRealInputDerivatives([s.vr["ax_base"], s.vr["v_P"]], [1, 1], [0.2, -0.5])
    s.fmu.doStep(0.0, 0.05)
    saved = s.real(*AXIAL_OUTPUTS)  # the means over [0, 0.05]
    state = s.fmu.getFMUstate()
    s.fmu.doStep(0.05, 0.05)
    first = s.real("u_tip", *AXIAL_OUTPUTS)
    s.fmu.setFMUstate(state)
    assert s.real(*AXIAL_OUTPUTS) == saved  # the means of the saved step again, bit for bit
    s.fmu.doStep(0.05, 0.05)
    assert s.real("u_tip", *AXIAL_OUTPUTS) == first
    blob = s.fmu.serializeFMUstate(state)
    other = new_slave("other")
    other.initialize()
    other.fmu.setFMUstate(other.fmu.deSerializeFMUstate(blob))
    assert other.real(*AXIAL_OUTPUTS) == saved
    other.fmu.doStep(0.05, 0.05)
    assert other.real("u_tip", *AXIAL_OUTPUTS) == first
    s.fmu.freeFMUstate(state)
