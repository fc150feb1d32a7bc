"""Table 1 as the harness reads it: durations against docs/model.md#table-1 (an
independent table), and the ground-speed rule across the joint and the stops."""

import pytest

from harness.motion.geometry import JOINT_OFFSET, motion_duration
from harness.paper.cases import CASES, case_by_name
from harness.errors import HarnessError
from harness.motion.profiles import plan_motion

GEOMETRY = dict(L1=10.7, L2=10.7, L_max=20.0, L2e_min=0.5)

# docs/model.md#table-1, column "motion"
MODEL_DURATIONS = {
    "MOCB-PFM-1": 2.0, "MOCB-PFM-2": 2.0, "MOCB-PFM-3": 2.0,
    "MOCB-PBM-1": 2.0, "MOCB-PBM-2": 2.0, "MOCB-PBM-3": 2.0,
    "MOTB-PFM-1": 2.0, "MOTB-PFM-2": 1.5, "MOTB-PFM-3": 3.0, "MOTB-PFM-4": 6.0,
    "MOTB-PBM-1": 2.0, "MOTB-PBM-2": 3.0, "MOTB-PBM-3": 1.5, "MOTB-PBM-4": 6.0,
}


def test_fourteen_cases_with_the_paper_figures():
    assert [c.name for c in CASES] == list(MODEL_DURATIONS)
    assert [c.figure for c in CASES] == [3] * 3 + [4] * 3 + [5] * 4 + [6] * 4


@pytest.mark.parametrize("name", list(MODEL_DURATIONS))
def test_motion_duration_matches_model_table(name):
    c = case_by_name(name)
    assert motion_duration(c.v_P, c.v_B, c.z_P0, c.z_a, c.tip0, GEOMETRY) == pytest.approx(
        MODEL_DURATIONS[name], abs=1e-12)


@pytest.mark.parametrize("name", list(MODEL_DURATIONS))
def test_plan_sets_initial_extension_and_start(name):
    c = case_by_name(name)
    m = plan_motion(c.name, c.v_P, c.v_B, c.z_P0, c.z_a, c.tip0, GEOMETRY)
    assert m.parameters["L2e0"] == pytest.approx(c.tip0 - 10.7, abs=1e-12)
    assert m.parameters["L2e0"] + 10.7 >= m.parameters["xP0"]
    expected = c.z_P0 + (JOINT_OFFSET if name.startswith("MOTB-PFM") else 0.0)
    assert m.parameters["xP0"] == pytest.approx(expected, abs=1e-12)
    assert m.t_arrival == pytest.approx(MODEL_DURATIONS[name], abs=1e-12)


def test_which_extending_cases_end_at_the_length_limit():
    # docs/model.md#table-1: the extending cases end at the 20 m limit, except, with the
    # ground-speed rule, MOTB-PFM-2 (1.5 s at 0.5 m/s from 17 m).
    ends = {c.name: c.tip0 + c.v_B * MODEL_DURATIONS[c.name] for c in CASES if c.v_B > 0}
    assert ends == pytest.approx({"MOCB-PFM-2": 20.0, "MOCB-PBM-2": 20.0, "MOTB-PFM-2": 17.75,
                                  "MOTB-PFM-4": 20.0, "MOTB-PBM-2": 20.0}, abs=1e-12)


def test_crossing_the_joint_switches_ground_speed():
    # 8 -> 10.7 at 1.5 m/s (1.8 s), then 10.7 -> 13 at 2.0 m/s (1.15 s)
    assert motion_duration(1.5, 0.5, 8.0, 13.0, 17.0, GEOMETRY) == pytest.approx(2.95, abs=1e-12)
    # 14 -> 10.7 at 2.0 m/s (1.65 s), then 10.7 -> 8 at 1.5 m/s (1.8 s)
    assert motion_duration(-1.5, -0.5, 14.0, 8.0, 18.5, GEOMETRY) == pytest.approx(3.45, abs=1e-12)


def test_end_stop_on_the_telescopic_beam_slows_the_mass():
    # From 13 m with the tip at 19 m: the extension stops at 20 m after 2 s (x = 17 m at
    # 2 m/s), then the mass covers the last 2.9 m at v_P = 1.5 m/s alone.
    assert motion_duration(1.5, 0.5, 13.0, 19.9, 19.0, GEOMETRY) == pytest.approx(2 + 2.9 / 1.5, abs=1e-12)


def test_mass_at_the_tip_rides_with_the_beam():
    # 18.5 at the tip, v_P = 0, retraction 0.5 m/s: MOTB-PBM-4
    assert motion_duration(0.0, -0.5, 18.5, 15.5, 18.5, GEOMETRY) == pytest.approx(6.0, abs=1e-12)


@pytest.mark.parametrize("args, fragment", [
    ((1.5, 0.0, 2.0, 25.0, 19.0), "off the boom"),
    ((1.5, 0.0, 2.0, -1.0, 19.0), "off the boom"),
    ((1.5, 0.0, 19.5, 5.0, 19.0), "start"),
    ((1.5, 0.0, 2.0, 5.0, 21.0), "initial tip"),
    ((-1.5, 0.0, 2.0, 5.0, 19.0), "never reached"),
    ((0.0, 0.5, 2.0, 5.0, 19.0), "never reached"),
    ((1.5, 0.0, 12.0, 19.5, 19.0), "never reached"),   # the mass stops at the tip, 19 m
])
def test_impossible_motions_are_errors(args, fragment):
    with pytest.raises(HarnessError, match=fragment):
        motion_duration(*args, GEOMETRY)


def test_unknown_case_name():
    with pytest.raises(HarnessError, match="unknown case 'MOCB-XYZ'"):
        case_by_name("MOCB-XYZ")
