"""The FMU with n_stages = 3, and 4 (docs/model.md#more-stages): the illustrative boom's table of static
sags and frequencies, the mass crossing both joints out and back, the locked stages' end stops and a
base heave. The expected numbers come from outside the FMU: the table of docs/model.md (an
independent finite-element computation), the geometry and the drive histories worked out by hand,
and the harness's reference solver run on the same inputs."""

import math

import numpy as np
import pytest

from harness.master.session import FmuSession
from harness.paper.cases import boom_preset
from harness.paper.validate import AXIAL_TOLERANCE, LOAD_TOLERANCE, TOLERANCE, band_average
from harness.reference import solver as R

THREE = boom_preset("three-stage")
STAGE_MASS = (85.0 * 7.5, 55.0 * 7.2, 35.0 * 6.9)     # m_1, m_2, m_3 [kg]
M_P = 400.0

# docs/model.md#more-stages-figures: (L2e, L3e), f1 without m_P [Hz], and the tip sags [mm]
# without m_P, then with m_P at x_P = 2, X_1, mid segment 2, X_2 and the tip.
TABLE = (
    ((3.0, 2.5), 2.2947, (81.185, 83.950, 114.293, 126.964, 141.239, 167.607)),
    ((4.5, 4.0), 1.7361, (146.976, 150.414, 189.545, 216.220, 248.538, 316.246)),
    ((6.0, 5.5), 1.3344, (246.527, 250.637, 298.555, 345.452, 405.993, 543.291)),
    ((6.7, 5.8), 1.2166, (292.572, 296.907, 347.753, 404.920, 480.403, 642.705)),
)
# The core's convergence test (tests/cpp/test_more_stages.cpp) has the sags within 5e-5 and f1
# within 2e-4 (from above) at 16 modes; the table's own rounding is 5e-4 mm and 5e-5 Hz.
SAG_TOLERANCE = 5e-5
F1_TOLERANCE = 2e-4


def configured(new_slave, **values):
    s = new_slave()
    s.initialize(**{**THREE, **values})
    return s


@pytest.mark.parametrize("row", TABLE, ids=[f"L2e={r[0][0]}" for r in TABLE])
def test_static_sags_and_f1_are_the_table_of_more_stages(new_slave, row):
    """Through the FMU's parameters and outputs, at 16 modes without the table (the core's test
    has the same sags' convergence in the mode count)."""
    (L2e, L3e), f1, sags = row
    X1, X2 = 7.5, 7.5 + L2e
    tip = X2 + L3e
    positions = (None, 2.0, X1, X1 + L2e / 2, X2, tip)
    for x, sag in zip(positions, sags):
        values = dict(L2e0=L2e, L3e0=L3e, n_modes=16, tabulate=False)
        values.update(m_P=0.0, xP0=2.0) if x is None else values.update(xP0=x)
        s = configured(new_slave, **values)
        u_tip, u_static, L_tip, out3 = s.real("u_tip", "u_static", "L_tip", "L3e")
        assert L_tip == pytest.approx(tip, abs=1e-12)
        assert out3 == pytest.approx(L3e, abs=1e-12)
        assert -u_tip * 1e3 == pytest.approx(sag, rel=SAG_TOLERANCE, abs=5e-4), (x, u_tip)
        assert u_static == pytest.approx(u_tip, rel=1e-9)
        if x is None:
            got = s.real("f1")
            # from above (a Galerkin bound) up to the table's rounding of 5e-5 Hz
            assert -5e-5 <= got - f1 <= F1_TOLERANCE * f1 + 5e-5, got
        s.free()


def test_stage_p_follows_the_mass_onto_each_stage(new_slave):
    L2e, L3e = 4.5, 4.0
    for x, stage in ((7.5, 1), (7.5 + 1e-9, 2), (12.0, 2), (12.0 + 1e-9, 3), (16.0, 3)):
        s = configured(new_slave, L2e0=L2e, L3e0=L3e, xP0=x)
        got = s.fmu.getInteger([s.vr["stage_P"]])[0]
        assert got == stage, (x, got)
        assert s.boolean("on_telescopic") == (stage > 1)
        s.free()


# ------------------------------------------------------------ runs on the communication grid

def ramp(t, t0, t1, a, b):
    """a before t0, b after t1, linear between."""
    return np.where(t <= t0, a, np.where(t >= t1, b, a + (b - a) * (t - t0) / np.maximum(t1 - t0, 1e-300)))


def slopes(t, v):
    """The slope of v over each [t_k, t_k+1] (exact for ramps whose corners are on the grid)."""
    return np.append(np.diff(v) / np.diff(t), 0.0)


OUTPUTS = ("u_tip", "u_static", "x_P", "L2e", "L3e", "L_tip", "F_root", "M_root", "N_root", "F_drive_B")


def run_fmu(slave, t, v_P, v_B, a_base=None):
    """The FMU on the grid t: at each t_k the inputs and their slopes over [t_k, t_k+1] (input
    derivatives), as the reference takes them; the outputs at every t_k."""
    names = [("v_P", v_P), ("v_B", v_B)] + ([("a_base", a_base)] if a_base is not None else [])
    refs = [slave.vr[n] for n, _ in names]
    rates = [slopes(t, x) for _, x in names]
    out = {k: [] for k in OUTPUTS + ("stage_P", "at_end_stop")}

    def record():
        for k, v in zip(OUTPUTS, slave.real(*OUTPUTS)):
            out[k].append(v)
        out["stage_P"].append(slave.fmu.getInteger([slave.vr["stage_P"]])[0])
        out["at_end_stop"].append(slave.boolean("at_end_stop"))

    record()
    for k in range(len(t) - 1):
        slave.fmu.setReal(refs, [float(x[k]) for _, x in names])
        slave.fmu.setRealInputDerivatives(refs, [1] * len(refs), [float(r[k]) for r in rates])
        slave.step(float(t[k]), float(t[k + 1] - t[k]))
        record()
    return {k: np.asarray(v) for k, v in out.items()}


def start(new_slave, v_P0, v_B0, a_base0=0.0, **values):
    """An instance of the three-stage boom, its drives at speed at t = 0."""
    s = new_slave(logging_on=True)
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.enter_initialization(0.0)
    s.set(**{**THREE, **values}, v_P=v_P0, v_B=v_B0, a_base=a_base0)
    s.exit_initialization()
    return s


def axial_momentum(v_B, v_P, stage_P):
    """Rigid axial momentum: stage k's material at (k - 1) v_B, the mass at v_P + (k_P - 1) v_B."""
    return sum(m * k * v_B for k, m in enumerate(STAGE_MASS)) + M_P * (v_P + (stage_P - 1) * v_B)


# Out over both joints and back (the reference's own test, tests/reference/test_reference_stages_motion.py,
# works the path out): the tip at 13 m, the mass at 6.5 m at v_P = 2 m/s; v_B ramps to 0.5 m/s over
# [0, 0.4] s; the mass crosses X_1 at 0.5 s and X_2 at 2.075 s; over [2.6, 3.0] s v_P ramps to -2 and
# v_B to -0.5; back over X_2 at 3.525 s and X_1 at 5.1 s.
CROSSINGS = ((0.5, 2), (2.075, 3), (3.525, 2), (5.1, 1))
T_END, STEP = 5.4, 0.02


@pytest.fixture(scope="module")
def out_and_back(fmu_dir, model_description):
    t = np.round(np.arange(0.0, T_END + 1e-9, STEP), 10)
    v_B = ramp(t, 0.0, 0.4, 0.0, 0.5) + ramp(t, 2.6, 3.0, 0.0, -1.0)
    v_P = ramp(t, 2.6, 3.0, 2.0, -2.0)
    params = dict(L2e0=3.0, L3e0=2.5, xP0=6.5)
    s = FmuSession(fmu_dir, model_description, name="out-and-back", logging_on=True)
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.enter_initialization(0.0)
    s.set(**{**THREE, **params}, v_P=float(v_P[0]), v_B=float(v_B[0]))
    s.exit_initialization()
    fmu = run_fmu(s, t, v_P, v_B)
    messages = [m for _, _, m in s.messages]
    s.free()
    ref = R.simulate_reference({**THREE, **params}, t, v_P, v_B, dv_P=slopes(t, v_P), dv_B=slopes(t, v_B))
    return t, v_P, v_B, fmu, ref, messages


def test_the_mass_crosses_both_joints_out_and_back_where_the_geometry_says(out_and_back):
    t, _, _, fmu, _, _ = out_and_back
    stage = fmu["stage_P"]
    changes = np.nonzero(np.diff(stage))[0] + 1
    assert [int(stage[i]) for i in changes] == [k for _, k in CROSSINGS]
    dt = 5e-4
    for i, (t_cross, _) in zip(changes, CROSSINGS):
        assert t_cross - dt <= t[i] <= t_cross + STEP + dt, (t[i], t_cross)
    assert fmu["x_P"][-1] == pytest.approx(6.9, abs=1e-9)
    assert fmu["L2e"][-1] == pytest.approx(3.0, abs=1e-9)
    assert fmu["L3e"][-1] == pytest.approx(2.5, abs=1e-9)
    assert np.allclose(fmu["L_tip"], 7.5 + 2 * fmu["L2e"] - 0.5, rtol=0, atol=1e-12)
    assert not fmu["at_end_stop"].any()


def test_each_joint_impulse_is_logged_once(out_and_back):
    *_, messages = out_and_back
    impulses = [m for m in messages if "an impulse m_P v_B" in m]
    assert len(impulses) == len(CROSSINGS), impulses
    assert [("x = L1" in m) for m in impulses] == [True, False, False, True]
    for m in impulses:
        assert "impulse m_P v_B = 200.000000 N s along +x" in m, m  # 400 kg * 0.5 m/s


def test_axial_load_is_the_rate_of_axial_momentum_without_the_joint_impulses(out_and_back):
    """N_root is the mean over each communication step, so its integral is exact: the change of the
    rigid axial momentum less the four crossings' impulses m_P |v_B| = 200 N s each."""
    t, v_P, v_B, fmu, _, _ = out_and_back
    P0 = axial_momentum(v_B[0], v_P[0], 1)
    P1 = axial_momentum(v_B[-1], v_P[-1], 1)
    impulses = len(CROSSINGS) * M_P * 0.5
    integral = float(np.sum(fmu["N_root"][1:] * np.diff(t)))
    assert integral == pytest.approx(P1 - P0 - impulses, abs=1e-6)


def test_out_and_back_follows_the_reference(out_and_back):
    """u_tip within validate's tolerance over the whole history. The loads are not judged here, as
    validate does not judge them where a velocity jumps within one internal step (each crossing
    with the stages moving: docs/model.md#kinematics-rules)."""
    _, _, _, fmu, ref, _ = out_and_back
    assert np.max(np.abs(fmu["u_tip"] - ref["u_tip"])) <= TOLERANCE
    assert np.max(np.abs(fmu["u_static"] - ref["u_static"])) <= TOLERANCE
    # The same stage but within an internal step of a joint: at 0.5 s and 5.1 s the mass reaches
    # X_1 exactly at an internal step's end, where rounding decides whether the step lands on the
    # joint or a hair beyond it (and is then redone at the outer stage's speed, x_P 0.125 mm on).
    joints = np.stack([np.full(fmu["L2e"].shape, 7.5), 7.5 + fmu["L2e"]])
    clear = np.min(np.abs(fmu["x_P"] - joints), axis=0) > 1e-3
    assert clear.sum() >= len(clear) - len(CROSSINGS)
    assert np.array_equal(fmu["stage_P"][clear], ref["stage_P"][clear])
    # the same rigid balances of the same discrete kinematics (validate's axial tolerance)
    assert np.max(np.abs(fmu["N_root"] - ref["N_root"])) <= AXIAL_TOLERANCE


# ------------------------------------------------------------ the locked stages' end stops

def test_extension_stops_at_l_max_with_the_stages_locked(new_slave):
    """From the 16 m tip at v_B = 0.5 m/s the tip moves at (N - 1) v_B = 1 m/s and reaches L_max =
    20 m at 4 s (L2e = 6.5, L3e = 6.0); the stop takes the stages' momentum
    (m_2 + 2 m_3) v_B = 439.5 N s out through N_root."""
    t = np.round(np.arange(0.0, 5.0 + 1e-9, 0.01), 10)
    v_B, v_P = np.full(t.shape, 0.5), np.zeros(t.shape)
    s = start(new_slave, 0.0, 0.5)
    out = run_fmu(s, t, v_P, v_B)
    k = int(np.argmax(out["at_end_stop"]))
    assert t[k] == pytest.approx(4.0, abs=0.011)
    assert out["L_tip"][-1] == pytest.approx(20.0, abs=1e-9)
    assert out["L2e"][-1] == pytest.approx(6.5, abs=1e-9)
    assert out["L3e"][-1] == pytest.approx(6.0, abs=1e-9)
    integral = float(np.sum(out["N_root"][1:] * np.diff(t)))
    assert integral == pytest.approx(-(STAGE_MASS[1] + 2 * STAGE_MASS[2]) * 0.5, abs=1e-6)
    assert any("extension reached its end stop" in m for _, _, m in s.messages)


def test_retraction_stops_at_the_first_stage_limit(new_slave):
    """L3e = L2e - 0.5 reaches L3e_min = 0.5 m when L2e = 1.0 m, before L2e_min = 0.5 m: retracting
    at 1 m/s from L2e = 4.5 m the stages stop at 3.5 s."""
    t = np.round(np.arange(0.0, 4.0 + 1e-9, 0.01), 10)
    s = start(new_slave, 0.0, -1.0)
    out = run_fmu(s, t, np.zeros(t.shape), np.full(t.shape, -1.0))
    k = int(np.argmax(out["at_end_stop"]))
    assert t[k] == pytest.approx(3.5, abs=0.011)
    assert out["L2e"][-1] == pytest.approx(1.0, abs=1e-9)
    assert out["L3e"][-1] == pytest.approx(0.5, abs=1e-9)


# ------------------------------------------------------------ a base heave against the reference

def test_base_heave_loads_follow_the_reference(new_slave):
    """The base heaving at 2 m/s2 and 2.5 Hz (above f1 = 1.7 Hz) for 2 s while the boom extends at
    0.3 m/s and the mass sits at 5 m: u_tip and the 20 ms averages of F_root and M_root within
    validate's tolerances, against the reference on the same inputs."""
    t = np.round(np.arange(0.0, 2.0 + 1e-9, 0.01), 10)
    a_base = 2.0 * np.sin(2 * math.pi * 2.5 * t)
    v_B, v_P = np.full(t.shape, 0.3), np.zeros(t.shape)
    s = start(new_slave, 0.0, 0.3, xP0=5.0)
    fmu = run_fmu(s, t, v_P, v_B, a_base=a_base)
    ref = R.simulate_reference({**THREE, "xP0": 5.0}, t, v_P, v_B, a_base=a_base, da_base=slopes(t, a_base))
    assert np.max(np.abs(fmu["u_tip"] - ref["u_tip"])) <= TOLERANCE
    for key in ("F_root", "M_root"):
        worst = np.max(np.abs(band_average(t, fmu[key]) - band_average(t, ref[key])))
        assert worst <= LOAD_TOLERANCE[key], (key, worst, np.ptp(ref[key]))
    assert np.ptp(ref["F_root"]) > 20 * LOAD_TOLERANCE["F_root"]  # the heave moves the loads


# ------------------------------------------------------------ bad input (docs/model.md#more-stages-parameters)

FMI2_ERROR = 3
BAD_STAGES = [
    # (values over the three-stage boom, the variable the message names, a phrase of its rule)
    ({"formulation": 2}, "formulation", "two stages only"),
    ({"L3e0": 7.5}, "L3e0", "out of range [L3e_min, L3]"),
    ({"L3e0": 0.2}, "L3e0", "out of range [L3e_min, L3]"),
    # with L2 = 4.0 at L2e0 = 4.0, a_2 = 7.5 and a_3 = X_2 - L3 + L3e0 = 11.5 - 6.9 + 0.6 = 5.2:
    # stage 3 would leave stage 2
    ({"L2": 4.0, "L2e0": 4.0, "L3e0": 0.6, "L2e_min": 0.5}, "L3e0", "would leave stage 2"),
    ({"L2e0": 6.0, "L3e0": 6.9}, "L2e0", "beyond L_max"),      # 7.5 + 6 + 6.9 = 20.4
    ({"L3": -1.0}, "L3", "range"),
    ({"n_stages": 4, "L4e0": 6.5}, "L4e0", "out of range [L4e_min, L4]"),
]


@pytest.mark.parametrize("values, variable, rule", BAD_STAGES, ids=[v for _, v, _ in BAD_STAGES])
def test_bad_stage_parameters_fail_exit_initialization_with_their_rule(new_slave, values, variable, rule):
    from fmpy.fmi1 import FMICallException
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(**{**THREE, **values})
    with pytest.raises(FMICallException) as e:
        s.fmu.exitInitializationMode()
    assert e.value.status == FMI2_ERROR
    message = next(m for _, cat, m in s.messages if cat == "logStatusError" and m.startswith("fmi2ExitInitialization"))
    assert f"{variable} = " in message and rule in message, message


@pytest.mark.parametrize("n", [1, 5])
def test_n_stages_outside_two_to_four_is_refused_when_set(new_slave, n):
    from fmpy.fmi1 import FMICallException
    s = new_slave()
    with pytest.raises(FMICallException) as e:
        s.set(n_stages=n)
    assert e.value.status == FMI2_ERROR
    message = next(m for _, cat, m in s.messages if cat == "logStatusError")
    assert f"n_stages = {n}" in message and "[2, 4]" in message, message


def test_parameters_of_stages_that_do_not_exist_are_ignored(new_slave):
    """n_stages = 2 with nonsense for stages 3 and 4: accepted, and the run is the paper's boom's to
    the last bit."""
    runs = []
    for extra in ({}, {"L3": -1.0, "rhoA3": 0.0, "EI3": -5.0, "L3e0": 99.0, "L4e_min": -2.0}):
        s = new_slave()
        s.initialize(**extra)
        s.set(v_P=0.5, v_B=0.2)
        for k in range(20):
            s.step(k * 0.01, 0.01)
        runs.append(s.real("u_tip", "F_root", "L_tip", "L3e", "L4e"))
        s.free()
    assert runs[0] == runs[1]
    assert runs[0][3:] == [0.0, 0.0]


# ------------------------------------------------------------ four stages

FOUR = {**THREE, "n_stages": 4, "L4": 6.0, "rhoA4": 25.0, "EI4": 8e6, "L2e0": 3.0, "L3e0": 2.5, "L4e0": 2.0,
        "L4e_min": 0.5, "xP0": 6.0}


def test_four_stages_follow_the_reference(new_slave):
    """Four stages (the three-stage boom with a lighter fourth, 15 m tip): the mass driven out at
    2.5 m/s over two joints while the stages extend at 0.4 m/s, the extension reversed after 1.5 s;
    u_tip within validate's tolerance of the reference, the stages the same away from the joints,
    the tip where the geometry puts it, and N_root integrating to the axial momentum's change less
    the two crossings' impulses."""
    t = np.round(np.arange(0.0, 3.0 + 1e-9, 0.02), 10)
    v_B = ramp(t, 1.5, 1.7, 0.4, -0.4)
    v_P = np.full(t.shape, 2.5)
    s = start(new_slave, 2.5, 0.4, **FOUR)
    fmu = run_fmu(s, t, v_P, v_B)
    ref = R.simulate_reference(FOUR, t, v_P, v_B, dv_B=slopes(t, v_B))
    assert np.max(np.abs(fmu["u_tip"] - ref["u_tip"])) <= TOLERANCE
    L2e = fmu["L2e"]
    assert np.allclose(fmu["L_tip"], 7.5 + 3 * L2e - 0.5 - 1.0, rtol=0, atol=1e-12)
    joints = np.stack([np.full(L2e.shape, 7.5), 7.5 + L2e, 7.5 + 2 * L2e - 0.5])
    clear = np.min(np.abs(fmu["x_P"] - joints), axis=0) > 1e-3
    assert np.array_equal(fmu["stage_P"][clear], ref["stage_P"][clear])
    assert set(fmu["stage_P"]) == {1, 2, 3}
    # X_1 at 0.6 s with v_B = 0.4; X_2 (10.74 m at 0.6 s, then moving at 0.4 and after 1.7 s at -0.4
    # m/s) at 1.896 s with v_B = -0.4: the ground speed steps by v_B outward, an impulse m_P v_B each
    masses = STAGE_MASS + (25.0 * 6.0,)
    momentum = lambda vB, vP, k: sum(m * i * vB for i, m in enumerate(masses)) + M_P * (vP + (k - 1) * vB)
    crossings = np.nonzero(np.diff(fmu["stage_P"]))[0]
    assert [round(float(v_B[i]), 9) for i in crossings] == [0.4, -0.4]
    impulses = sum(M_P * v_B[i] * (fmu["stage_P"][i + 1] - fmu["stage_P"][i]) for i in crossings)
    expected = momentum(v_B[-1], v_P[-1], fmu["stage_P"][-1]) - momentum(v_B[0], v_P[0], 1) - impulses
    assert float(np.sum(fmu["N_root"][1:] * np.diff(t))) == pytest.approx(expected, abs=1e-6)
