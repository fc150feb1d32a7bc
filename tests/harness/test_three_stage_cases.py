"""The three-stage scenario set (harness.paper.cases.THREE_STAGE_CASES) on the boom of
docs/model.md#more-stages: every motion inside the boom's limits and on one stage, its
duration from the ground-speed rule worked by hand, and crossings of both joints."""

import numpy as np
import pytest

from harness.errors import HarnessError
from harness.motion import stages
from harness.motion.geometry import JOINT_OFFSET, motion_duration
from harness.motion.kinematics import initial_drive_state, kinematic_step
from harness.motion.profiles import drive_table, plan_motion
from harness.paper.cases import BOOMS, CASES, THREE_STAGE_CASES, boom_parameters, case_set

BOOM = dict(BOOMS["three-stage"])
# docs/model.md#more-stages, by hand: L3e = L2e - 0.5 >= L3e_min = 0.5 gives L2e >= 1.0; the tip
# 7.5 + L2e + L3e = 7 + 2 L2e <= L_max = 20 gives L2e <= 6.5 (L2e <= L2 = 7.2, L3e <= L3 = 6.9 and
# the hidden parts' rules a_k >= a_(k-1) bind later).
LO, HI = 1.0, 6.5
L1 = 7.5


def _tip(L2e):
    return L1 + L2e + (L2e - 0.5)


def _joint_2(L2e):
    return L1 + L2e


# The motion's duration by hand: the distance over the ground speed, v_P on the constant beam,
# v_P + 2 v_B on stage 3 (no case crosses a joint or reaches a stop).
def _by_hand(case):
    speed = case.v_P + (2 * case.v_B if case.name.startswith("3S-MOTB") else 0.0)
    return abs(case.z_a - case.z_P0) / abs(speed)


def test_the_limits_by_hand_are_the_geometry_s():
    assert stages.extension_limits(BOOM) == pytest.approx((LO, HI), abs=1e-12)


def test_fourteen_strategies_of_table_1():
    assert [(c.figure, c.v_P, c.v_B) for c in THREE_STAGE_CASES] == [(c.figure, c.v_P, c.v_B) for c in CASES]
    assert len({c.name for c in THREE_STAGE_CASES}) == 14
    assert case_set("three-stage") is THREE_STAGE_CASES and case_set("paper") is CASES


@pytest.mark.parametrize("case", THREE_STAGE_CASES, ids=lambda c: c.name)
def test_duration_and_start_values(case):
    m = plan_motion(case.name, case.v_P, case.v_B, case.z_P0, case.z_a, case.tip0, BOOM)
    assert m.t_arrival == pytest.approx(_by_hand(case), abs=1e-12)
    L2e0 = (case.tip0 - 7.0) / 2   # the tip 7 + 2 L2e
    assert m.parameters["L2e0"] == pytest.approx(L2e0, abs=1e-12)
    assert m.parameters["L3e0"] == pytest.approx(L2e0 - 0.5, abs=1e-12)
    # forward from the joint X_2: just past it, on stage 3
    on_joint = abs(case.z_P0 - _joint_2(L2e0)) < 1e-9
    assert m.parameters["xP0"] == pytest.approx(case.z_P0 + (JOINT_OFFSET if on_joint else 0.0), abs=1e-12)


@pytest.mark.parametrize("case", THREE_STAGE_CASES, ids=lambda c: c.name)
def test_each_motion_stays_inside_the_limits_and_on_its_stage(case):
    """The drives through the shared discrete kinematics, motion and ramp: the extension
    clear of both stops, the mass on its stage (1 or 3) the whole way."""
    m = plan_motion(case.name, case.v_P, case.v_B, case.z_P0, case.z_a, case.tip0, BOOM, ramp=0.2, settle=0.0)
    p = {**BOOM, **m.parameters}
    table = drive_table(m)
    h = 1e-3
    times = np.arange(0.0, m.t_end + h / 2, h)
    v_P, v_B = np.interp(times, table["time"], table["v_P"]), np.interp(times, table["time"], table["v_B"])
    s = initial_drive_state(p, v_P[0], v_B[0])
    stage = 3 if case.name.startswith("3S-MOTB") else 1
    margin = 0.1   # m: the closest a case comes to a stop or to a joint it must not cross
    for k in range(1, len(times)):
        s, _, _, stop_hit = kinematic_step(p, s, h, v_P[k], v_B[k])
        assert not stop_hit and not s.extension_held and not s.mass_held
        assert LO + margin <= s.L2e <= HI - margin
        assert stages.stage_of(p, s.x_P, s.L2e) == stage
        if stage == 3:
            assert _joint_2(s.L2e) - 1e-9 <= s.x_P <= _tip(s.L2e)
        else:
            assert s.x_P <= L1 - 0.1
    # at arrival the mass is at its destination (JOINT_OFFSET further for a start on the joint); the
    # ramp carries it on by half its ground speed x 0.2 s
    speed = case.v_P + (2 * case.v_B if stage == 3 else 0.0)
    assert s.x_P == pytest.approx(case.z_a + speed * 0.1, abs=1e-9 + JOINT_OFFSET)


def test_crossing_both_joints_outward():
    # v_P = 1, v_B = 0.1 from x = 7 with the tip at 16 m (L2e = 4.5): 0.5 m on the constant beam at
    # 1 m/s; on stage 2 at 1.1 m/s, 1 m/s relative to X_2, across L2e(0.5 s) = 4.55 m; on stage 3 at
    # 1.2 m/s from X_2 = 7.5 + L2e(5.05 s) = 12.505 m to 15 m.
    expected = 0.5 + 4.55 + (15.0 - 12.505) / 1.2
    assert motion_duration(1.0, 0.1, 7.0, 15.0, 16.0, BOOM) == pytest.approx(expected, abs=1e-12)


def test_crossing_both_joints_inward():
    # v_P = -1, v_B = -0.1 from x = 15 with the tip at 18 m (L2e = 5.5, X_2 = 13): on stage 3 at
    # -1.2 m/s, -1.1 m/s relative to X_2; on stage 2 at -1.1 m/s across L2e(t1); 0.5 m at -1 m/s.
    t1 = 2.0 / 1.1
    t2 = (5.5 - 0.1 * t1) / 1.1
    assert motion_duration(-1.0, -0.1, 15.0, 7.0, 18.0, BOOM) == pytest.approx(t1 + t2 + 0.5, abs=1e-12)


def test_mass_held_at_the_joint_then_stopped_at_the_tip():
    # From the joint X_2 = 13 m (tip 18 m, L2e = 5.5) v_P = 0.2 outward while v_B = -0.5 would carry
    # it back (v_P + v_B < 0): held on the joint, riding back with it, until the retraction stops at
    # L2e = 1.0 after 9 s (X_2 = 8.5 m, the tip 9 m); then it moves out on stage 3 and stops at the
    # tip, short of 13.5 m.
    with pytest.raises(HarnessError, match="never reached"):
        motion_duration(0.2, -0.5, 13.0, 13.5, 18.0, BOOM)
    # held on the joint it reaches 12 m when X_2 does: after 1 m at 0.5 m/s
    assert motion_duration(0.2, -0.5, 13.0, 12.0, 18.0, BOOM) == pytest.approx(2.0, abs=1e-12)
    # the same on two stages (Table 1's boom): from the joint x = L1 = 10.7 with the tip at 15 m the
    # mass stops at the tip, short of 16 m
    with pytest.raises(HarnessError, match="never reached"):
        motion_duration(1.5, 0.0, 10.7, 16.0, 15.0, dict(L1=10.7, L2=10.7, L_max=20.0, L2e_min=0.5))


def test_extension_onto_the_tip_stop():
    # from 16 m (L2e = 4.5) at 0.5 m/s the stop L2e = 6.5 comes after 4 s; the mass, riding at the
    # tip (v_P = 0 on stage 3 at 2 v_B = 1 m/s), reaches 19 m after 3 s, and 20 m only at the stop
    assert motion_duration(0.0, 0.5, 16.0, 19.0, 16.0, BOOM) == pytest.approx(3.0, abs=1e-12)
    assert motion_duration(0.0, 0.5, 16.0, 20.0, 16.0, BOOM) == pytest.approx(4.0, abs=1e-12)
    with pytest.raises(HarnessError, match="never reached"):
        motion_duration(0.0, 0.5, 15.0, 19.5, 16.0, BOOM)   # 1 m behind the tip: it ends at 19 m


@pytest.mark.parametrize("args, fragment", [
    ((1.5, 0.0, 2.0, 5.0, 21.0), "initial tip 21 m is outside the extension range \\[9, 20\\] m"),
    ((1.5, 0.0, 2.0, 20.5, 16.0), "off the boom \\[0, 20\\] m"),
])
def test_off_the_three_stage_boom(args, fragment):
    with pytest.raises(HarnessError, match=fragment):
        motion_duration(*args, BOOM)


class _Fmu:
    path = "old.fmu"
    parameters = {name: None for name in ("L1", "L2", "rhoA1", "rhoA2", "EI1", "EI2", "m_P", "L_max", "L2e0",
                                          "L2e_min", "xP0")}


def test_a_three_stage_boom_needs_an_fmu_with_stages():
    with pytest.raises(HarnessError, match="boom 'three-stage' needs the FMU parameters n_stages, L3, "):
        boom_parameters(_Fmu(), "three-stage")
    assert boom_parameters(_Fmu(), "paper") == {}
