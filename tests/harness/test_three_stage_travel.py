"""Rest-to-rest travels on the three-stage boom (docs/model.md#more-stages): the drives'
distances of each three-stage case, the stage the mass is on, the f1 map on its own
stage's coordinate, and the refusals; no FMU needed."""

import pytest

from harness.errors import HarnessError
from harness.master.frequency import FrequencyMap, travel_map
from harness.motion.geometry import JOINT_OFFSET
from harness.motion.rest_to_rest import STOP_MARGIN, drive_distances
from harness.paper.cases import BOOMS, THREE_STAGE_CASES
from harness.planning.problem import Limits, custom_travel

BOOM = dict(BOOMS["three-stage"])


def _duration(case):
    """By hand: distance over the ground speed (v_P, or v_P + 2 v_B on stage 3)."""
    on_3 = case.name.startswith("3S-MOTB")
    return abs(case.z_a - case.z_P0) / abs(case.v_P + (2 * case.v_B if on_3 else 0.0))


@pytest.mark.parametrize("case", THREE_STAGE_CASES, ids=lambda c: c.name)
def test_each_drive_covers_its_own_speed_times_the_duration(case):
    travel = drive_distances(case.v_P, case.v_B, case.z_P0, case.z_a, case.tip0, BOOM)
    T = _duration(case)
    assert travel.stage == (3 if case.name.startswith("3S-MOTB") else 1)
    assert travel.L2e0 == pytest.approx((case.tip0 - 7.0) / 2, abs=1e-12)
    # the extension by v_B T, the mass's drive by v_P T (a start on the joint 1 um short)
    assert travel.D_B == pytest.approx(case.v_B * T, abs=1e-12)
    assert travel.D_P == pytest.approx(case.v_P * T, abs=JOINT_OFFSET + 1e-12)


def test_a_crossing_of_the_second_joint_while_the_boom_moves_is_refused():
    # the tip at 16 m: X_2 = 12 m; from 11 m (stage 2) to 13 m (stage 3)
    with pytest.raises(HarnessError, match="crosses the joint x = 12 m while the beam moves"):
        custom_travel(11.0, 13.0, 16.0, 17.0, BOOM, Limits())
    # with the tip still it is one drive's travel
    travel = custom_travel(11.0, 13.0, 16.0, 16.0, BOOM, Limits())
    assert (travel.D_P, travel.D_B, travel.stage) == (pytest.approx(2.0), 0.0, 2)


def test_the_final_tip_is_held_inside_the_three_stage_limits():
    with pytest.raises(HarnessError, match=r"final tip 20.5 m is outside the extension range \[9, 20\] m"):
        custom_travel(14.0, 15.0, 16.0, 20.5, BOOM, Limits())
    # to the 20 m tip: L2e from 4.5 to 6.5, held STOP_MARGIN inside; on stage 3 the mass is carried 2 D_B
    travel = custom_travel(14.0, 18.0, 16.0, 20.0, BOOM, Limits())
    assert travel.D_B == pytest.approx(2.0 - STOP_MARGIN, abs=1e-12)
    assert travel.D_P == pytest.approx(4.0 - 2 * travel.D_B, abs=1e-12)


def test_the_f1_map_runs_on_the_mass_s_place_on_stage_3():
    # a made-up f1 that is linear in L2e and in the place on stage 3, x_P - 2 L2e: the spline is exact
    asked = []

    def f1(L2e, x_P):
        asked.append((L2e, x_P))
        return 1.0 + 0.1 * L2e + 0.01 * (x_P - 2 * L2e)

    travel = drive_distances(1.5, 0.5, 13.0, 14.5, 18.0, BOOM)
    fmap = travel_map(f1, travel)
    assert fmap.carried == 2
    # the look-ups cover the motion's box: L2e from 5.5 to 5.8, the place x_P - 2 L2e from the joint
    # X_2 = 13 m (1 um past it) less 2 x 5.5 m to the destination's
    L2e = [a for a, _ in asked]
    assert min(L2e) == pytest.approx(5.5) and max(L2e) == pytest.approx(5.8)
    places = sorted({round(x - 2 * a, 9) for a, x in asked})
    assert places[0] == pytest.approx(13.0 + JOINT_OFFSET - 11.0, abs=1e-9)
    assert places[-1] == pytest.approx(13.0 + JOINT_OFFSET + travel.D_P - 11.0, abs=1e-9)
    for s in (0.0, 0.5, 1.0):
        a = 5.5 + 0.3 * s
        x = 13.0 + JOINT_OFFSET + travel.D_P * s + 2 * 0.3 * s
        assert fmap(a, x) == pytest.approx(1.0 + 0.1 * a + 0.01 * (x - 2 * a), abs=1e-12)


def test_the_two_stage_map_keeps_its_keyword():
    fmap = FrequencyMap(lambda a, x: 2.0, (1.0, 2.0), (0.0, 1.0), telescopic=True)
    assert fmap.carried == 1 and fmap(1.5, 2.0) == pytest.approx(2.0)


def test_plan_reports_the_last_stage_s_tip():
    from types import SimpleNamespace
    from harness.planning.job import final_tip
    # 3S-MOTB-PBM-3: 0.6 s retracting at 0.5 m/s per stage, the tip X_3 moves twice that: 16 -> 15.4 m
    travel = drive_distances(-1.5, -0.5, 16.0, 14.5, 16.0, BOOM)
    assert final_tip(SimpleNamespace(geometry=BOOM, travel=travel)) == pytest.approx(15.4, abs=1e-12)
