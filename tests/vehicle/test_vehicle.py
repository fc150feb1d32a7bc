"""The coupled vehicle example: its frame, its statics, and where its explicit exchange is stable.

Numbers from outside the example: docs/model.md#base-coupling's loads at rest (F_root,
M_root of the paper's boom at tip 19 m, x_P = 2 m) and the closed-form statics
of a truck on two springs; the stability verdicts are the documented finding
(docs/vehicle.md), held at one step either side of it.
"""

import numpy as np
import pytest

from harness import cli
from harness.master.simulate import load_fmu, run_parameters
from harness.motion.profiles import plan_motion
from harness.vehicle.chassis import Chassis, static_wheel_loads
from harness.vehicle.cosim import cosimulate
from harness.vehicle.study import DEFAULT_ZETA

F_REST, M_REST, S_REST = 17674.677, 121490.523, 12384.355   # docs/model.md#base-coupling, tip 19 m, x_P = 2 m


@pytest.fixture(scope="module")
def fmu(fmu_path, chassis_fmu_path):
    return load_fmu(fmu_path)


def _motion(fmu):
    damped = {"zeta": DEFAULT_ZETA}
    return plan_motion("MOCB-PFM-1", 1.5, 0.0, 2.0, 5.0, 19.0, run_parameters(fmu, damped), 0.2, 3.0, damped)


def test_the_run_starts_in_the_static_equilibrium_of_two_springs(fmu):
    """phi0 = -(M + e F) / (2 k b^2 - h m_boom g), z0 = -F / (2 k), and the far-side wheel load
    m_c g / 2 - k (z0 - b phi0), with the FMU's loads at t0. Those are docs/model.md#base-coupling's weight and
    moment up to the moving mass's share (m_P v^2 u'' at 1.5 m/s, a few N)."""
    ch = Chassis()
    run = cosimulate(fmu, _motion(fmu), ch, 1e-2, t_end=0.0)
    s = run.series
    F, M = s["F_root"][0], s["M_root"][0]
    assert F == pytest.approx(F_REST, rel=1e-3) and M == pytest.approx(M_REST, rel=1e-3)
    phi0 = -(M + ch.turret_offset * F) / (2 * ch.spring * ch.half_track ** 2 - ch.turret_height * 1801.7 * ch.g)
    z0 = -F / (2 * ch.spring)
    assert s["phi"][0] == pytest.approx(phi0, rel=1e-9)
    assert s["z"][0] == pytest.approx(z0, rel=1e-9)
    far = ch.mass * ch.g / 2 - ch.spring * (z0 - ch.half_track * phi0)
    assert s["wheel_far"][0] == pytest.approx(far, rel=1e-9)
    # the rigid truck's statics from the static moment, with docs/model.md#base-coupling's numbers
    total, moment = ch.mass * ch.g + F_REST, M_REST + ch.turret_offset * F_REST
    rigid_far = total / 2 - moment / (2 * ch.half_track)
    assert s["static_far"][0] == pytest.approx(rigid_far, abs=1e-3)   # the table prints 3 decimals
    assert static_wheel_loads(ch, F_REST, M_REST)[0] == pytest.approx(rigid_far, rel=1e-12)
    # they differ from the springs' only by the turret height's softening of the roll (about 1 %)
    assert abs(far - rigid_far) < 0.02 * (ch.mass * ch.g / 2 - rigid_far)


def test_the_explicit_exchange_is_stable_at_short_steps_and_not_at_long_ones(fmu):
    """direct coupling: 10 ms keeps the roll within a fifth of its static value over 5 s, 50 ms
    leaves 0.2 rad within them; carrying the rigid inertia on the chassis already does at 10 ms
    (docs/vehicle.md: 10 ms is the limit of direct for runs of any length, 20 ms grows slowly)."""
    ch, motion = Chassis(), _motion(fmu)
    stable = cosimulate(fmu, motion, ch, 1e-2, "direct", t_end=5.0)
    phi = stable.series["phi"]
    assert not stable.diverged and stable.series["time"][-1] == pytest.approx(5.0)
    assert np.max(np.abs(phi - phi[0])) < 0.2 * abs(phi[0])
    assert cosimulate(fmu, motion, ch, 5e-2, "direct", t_end=5.0).diverged
    assert cosimulate(fmu, motion, ch, 1e-2, "rigid-on-chassis", t_end=5.0).diverged


def test_bad_chassis_option_is_one_line(capsys):
    assert cli.main(["vehicle", "--spring", "-1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "spring" in err[0] and "-1" in err[0]


def _replayed_chassis(ch, s, coupling):
    """The chassis of docs/vehicle.md advanced in the test from the boom's recorded outputs: the
    exact zero-order-hold transition from scipy's expm, the loads of t_k held over [t_k, t_k+1],
    the base inputs from the accelerations at t_k. The axial force given, N_chassis, acts at the
    turret height less the rigid part m_boom (g phi - h phi'') at the motion of the step before,
    which M and K hold (docs/vehicle.md, the axial force). The same exchange as cosimulate with the
    chassis FMU, from an independent integrator."""
    from scipy.linalg import expm
    b, e, h = ch.half_track, ch.turret_offset, ch.turret_height
    rows, x, u_held, theta_held = [], None, np.zeros(2), 0.0
    for k, t in enumerate(s["time"]):
        m, S, J = s["m_boom"][k], s["S_root"][k], s["J_root"][k]
        M = np.diag([ch.mass, ch.roll_inertia + m * h * h])
        if coupling == "rigid-on-chassis":
            M = M + np.array([[m, m * e + S], [m * e + S, m * e * e + 2 * e * S + J]])
        C = np.diag([2 * ch.damper, 2 * ch.damper * b * b])
        K = np.diag([2 * ch.spring, 2 * ch.spring * b * b - h * m * ch.g])
        F, Mr = s["F_root"][k], s["M_root"][k]
        if x is None:   # the static equilibrium under the loads at the start
            x = np.concatenate([np.linalg.solve(K, [-F, -(e * F + Mr) + h * s["N_chassis"][k]]), [0.0, 0.0]])
        if coupling == "rigid-on-chassis":
            F, Mr = F - m * u_held[0] - S * u_held[1], Mr - S * u_held[0] - J * u_held[1]
        N_rest = s["N_chassis"][k] - m * (ch.g * theta_held - h * u_held[1])
        Q = np.array([-F, -(e * F + Mr) + h * N_rest])
        acc = np.linalg.solve(M, Q - C @ x[2:] - K @ x[:2])
        u_held, theta_held = np.array([acc[0] + e * acc[1], acc[1]]), x[1]
        far = ch.mass * ch.g / 2 - ch.spring * (x[0] - b * x[1]) - ch.damper * (x[2] - b * x[3])
        rows.append((x[1], x[0], u_held[0], u_held[1], far))
        if k + 1 < len(s["time"]):
            H = s["time"][k + 1] - t
            A = np.zeros((6, 6))
            A[:2, 2:4] = np.eye(2)
            A[2:4, :2], A[2:4, 2:4], A[2:4, 4:] = -np.linalg.solve(M, K), -np.linalg.solve(M, C), np.linalg.inv(M)
            E = expm(A * H)
            x = E[:4, :4] @ x + E[:4, 4:] @ Q
    return np.array(rows)


@pytest.mark.parametrize("coupling, axial", [("direct", "fmu"), ("rigid-on-chassis", "fmu"), ("direct", "rigid")])
def test_the_chassis_fmu_in_the_exchange_is_the_chassis_of_the_docs(fmu, coupling, axial):
    """cosimulate's roll, heave, base inputs and wheel loads against the chassis replayed here from
    the boom's recorded loads. They agree to rounding (1e-9 of each quantity's scale): the chassis
    FMU adds no integration error, so the coupled runs differ from an exact chassis only by the
    exchange."""
    ch = Chassis()
    run = cosimulate(fmu, _motion(fmu), ch, 5e-3, coupling, t_end=1.5, axial=axial)
    s = run.series
    # what the chassis was given: the boom's N_root, or the rigid-body N_x at the held motion
    assert np.array_equal(s["N_chassis"], s["N_root"] if axial == "fmu" else s["N_rigid"])
    assert not run.diverged and len(s["time"]) == 301
    replay = _replayed_chassis(ch, s, coupling)
    for column, name in enumerate(("phi", "z", "a_base", "alpha_base", "wheel_far")):
        scale = np.max(np.abs(replay[:, column]))
        assert np.max(np.abs(s[name] - replay[:, column])) < 1e-9 * scale, name
