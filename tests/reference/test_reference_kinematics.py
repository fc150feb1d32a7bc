"""The shared discrete kinematics (docs/model.md#kinematics, its rules 1-4)."""

import pytest

from harness.motion.kinematics import (DriveState, extension_limits, initial_drive_state, kinematic_step,
                                overlap_mass, overlap_mass_rate)
from harness.reference.solver import resolve_parameters

P = resolve_parameters({})
L1, H = P["L1"], 1e-3
LO, HI = extension_limits(P)


def test_extension_limits_and_overlap_mass():
    assert (LO, HI) == (0.5, pytest.approx(9.3))
    # Eq. 4 at the fully retracted end of the overlap (a = 0): 3/8 rhoA2 L1
    p = dict(P, L2=10.7)
    assert overlap_mass(p, 0.0) == pytest.approx(3 / 8 * 46 * 10.7)
    d = 1e-6
    assert overlap_mass_rate(P, 7.0) == pytest.approx((overlap_mass(P, 7 + d) - overlap_mass(P, 7 - d)) / (2 * d), rel=1e-7)


def test_trapezoidal_positions_and_ground_speed_on_each_beam():
    s = DriveState(L2e=7.0, v_B=0.5, x_P=3.0, v=1.5)
    s1, a_B, a, hit = kinematic_step(P, s, H, 1.5, 0.3)
    assert s1.L2e == pytest.approx(7.0 + H / 2 * (0.5 + 0.3))
    assert s1.v == 1.5 and s1.x_P == pytest.approx(3.0 + H * 1.5)      # constant beam: v = v_P
    assert a_B == pytest.approx((0.3 - 0.5) / H) and a == 0.0 and not hit
    s = DriveState(L2e=7.0, v_B=0.5, x_P=13.0, v=2.0)
    s1, _, _, _ = kinematic_step(P, s, H, 1.5, 0.5)
    assert s1.v == 2.0 and s1.x_P == pytest.approx(13.0 + H * 2.0)      # telescopic: v = v_P + v_B


def test_crossing_the_joint_switches_the_ground_speed_within_the_step():
    s = DriveState(L2e=7.0, v_B=0.5, x_P=L1 - 1e-4, v=1.5)
    s1, _, a, _ = kinematic_step(P, s, H, 1.5, 0.5)
    assert s1.v == 2.0 and s1.x_P == pytest.approx(L1 - 1e-4 + H / 2 * (1.5 + 2.0))
    assert a == pytest.approx(0.5 / H)        # the jump of v spread over one step
    back = DriveState(L2e=7.0, v_B=-0.5, x_P=L1 + 1e-4, v=1.0)
    s2, _, _, _ = kinematic_step(P, back, H, -1.5, -0.5)
    assert s2.v == -1.5 and s2.x_P == pytest.approx(L1 + 1e-4 + H / 2 * (1.0 - 1.5))
    assert s2.x_P <= L1


def test_mass_pushed_against_the_joint_from_both_sides_stays_there():
    # v_P > 0 on the constant beam, but v_P + v_B < 0 on the telescopic beam
    s = DriveState(L2e=7.0, v_B=-2.0, x_P=L1, v=0.0)
    for _ in range(3):
        s, _, _, _ = kinematic_step(P, s, H, 1.5, -2.0)
        assert s.x_P == L1 and s.v == 0.0


def test_extension_end_stop_clamps_and_holds():
    s = DriveState(L2e=HI - 1e-4, v_B=0.5, x_P=3.0, v=0.0)
    s1, a_B, _, hit = kinematic_step(P, s, H, 0.0, 0.5)
    assert hit and s1.L2e == HI and s1.v_B == 0.0 and s1.extension_held
    assert a_B == pytest.approx(-0.5 / H)
    s2, a_B, _, hit = kinematic_step(P, s1, H, 0.0, 0.5)      # still pushing: applied as 0, no new hit
    assert s2.L2e == HI and s2.v_B == 0.0 and s2.extension_held and a_B == 0.0 and not hit
    s3, _, _, _ = kinematic_step(P, s2, H, 0.0, -0.5)         # reversing leaves the stop
    assert s3.L2e < HI and s3.v_B == -0.5 and not s3.extension_held
    low = DriveState(L2e=LO + 1e-4, v_B=-0.5, x_P=3.0, v=0.0)
    s4, _, _, hit = kinematic_step(P, low, H, 0.0, -0.5)
    assert hit and s4.L2e == LO and s4.v_B == 0.0
    exact = DriveState(L2e=HI - 0.5 * H * 0.5, v_B=0.25, x_P=3.0, v=0.0)   # lands on HI, still pushing
    s5, _, _, hit = kinematic_step(P, exact, H, 0.0, 0.25)
    assert s5.L2e == HI and s5.v_B == 0.0 and s5.extension_held and hit


def test_mass_end_stops():
    s = DriveState(L2e=7.0, v_B=0.0, x_P=1e-4, v=-1.5)
    s1, _, _, hit = kinematic_step(P, s, H, -1.5, 0.0)
    assert hit and s1.x_P == 0.0 and s1.v == 0.0 and s1.mass_held
    tip = L1 + 7.0
    s = DriveState(L2e=7.0, v_B=0.5, x_P=tip - 1e-4, v=2.0)
    s1, _, _, hit = kinematic_step(P, s, H, 1.5, 0.5)
    assert hit and s1.x_P == L1 + s1.L2e and s1.v == 0.5 and s1.mass_held   # rides with the beam
    s2, _, _, hit = kinematic_step(P, s1, H, 1.5, 0.5)
    assert not hit and s2.mass_held and s2.x_P == L1 + s2.L2e and s2.v == 0.5
    s3, _, _, hit = kinematic_step(P, s2, H, 0.0, 0.5)      # drive off: kept on the tip, not held
    assert not s3.mass_held and s3.x_P == pytest.approx(L1 + s3.L2e, abs=1e-12) and s3.v == 0.5


def test_initial_state_drives_at_speed_and_stops_apply():
    s = initial_drive_state(dict(P, xP0=12.0), 1.5, 0.5)
    assert (s.v_B, s.v) == (0.5, 2.0)
    s = initial_drive_state(dict(P, xP0=L1), 1.5, 0.5)
    assert s.v == 1.5                         # at the joint the mass is on the constant beam
    s = initial_drive_state(dict(P, L2e0=HI), 0.0, 0.5)
    assert s.v_B == 0.0 and s.extension_held
