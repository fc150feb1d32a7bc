"""The FMU against the harness's finite-element reference through the same
fmpy path the `validate` job uses, at the FMU's default n_modes.

Short settle windows keep these fast. Table 1 as specified (drives at speed
from t = 0) on the four cases with v_B = 0, which cover the mass on each beam
moving out and in; the moving-beam cases (extension, retraction, the 20 m end
stop that MOCB-PFM-2 reaches at arrival, formulation 2, a joint crossing) with
the drives accelerating from rest, see test_moving_beam_at_speed below."""

import dataclasses

import pytest

from harness.cases import case_by_name
from harness.inputs import plan_motion
from harness.simulate import load_fmu, run_parameters, simulate_motion
from harness.table import plan_case
from harness.validate import STARTUP, TOLERANCE, compare, reference_run

SETTLE = 0.3  # s


def _difference(fmu_path, motion, formulation=1):
    fmu = load_fmu(fmu_path)
    motion = dataclasses.replace(motion, parameters={**motion.parameters, "formulation": formulation})
    c = compare(motion.name, formulation, simulate_motion(fmu, motion),
                reference_run(run_parameters(fmu, {}), motion))
    # the shared kinematics: both moved the mass and the beam identically
    assert c.max_dx_P < 1e-9 and c.max_dL2e < 1e-9
    return c


def _case(fmu_path, name, startup=0.0):
    return plan_case(case_by_name(name), run_parameters(load_fmu(fmu_path), {}), settle=SETTLE, startup=startup)


@pytest.mark.parametrize("name", ["MOCB-PFM-1", "MOCB-PBM-1", "MOTB-PFM-1", "MOTB-PBM-1"])
def test_table_case_at_speed_agrees(fmu_path, name):
    c = _difference(fmu_path, _case(fmu_path, name))
    assert c.max_du_tip <= TOLERANCE, f"{name}: {c.max_du_tip * 1e3:.3f} mm at t = {c.t_max_du_tip:.3f} s"


@pytest.mark.parametrize("name, formulation", [("MOCB-PFM-2", 1), ("MOCB-PBM-3", 1), ("MOTB-PFM-2", 1),
                                               ("MOTB-PBM-3", 1), ("MOTB-PBM-3", 2)])
def test_moving_beam_case_from_rest_agrees(fmu_path, name, formulation):
    c = _difference(fmu_path, _case(fmu_path, name, startup=STARTUP), formulation)
    assert c.max_du_tip <= TOLERANCE, f"{name}: {c.max_du_tip * 1e3:.3f} mm at t = {c.t_max_du_tip:.3f} s"


def test_joint_crossing_from_rest_agrees(fmu_path):
    fmu = load_fmu(fmu_path)
    motion = plan_motion("CROSS-OUT", 1.5, 0.5, 9.0, 12.0, 17.0, run_parameters(fmu, {}), settle=SETTLE,
                         startup=STARTUP)
    c = _difference(fmu_path, motion)
    assert c.max_du_tip <= TOLERANCE, f"{c.max_du_tip * 1e3:.3f} mm at t = {c.t_max_du_tip:.3f} s"


@pytest.mark.xfail(strict=True, reason=(
    "known disagreement, reported in results/report.md: with v_B != 0 at t = 0, MODEL.md's initial "
    "condition q'(0) = 0 is a different physical velocity field in the FMU's eigenfunction basis and in the "
    "reference's stretching mesh (tip velocity 2.0 vs 0.0 mm/s here); remove this marker when MODEL.md "
    "defines the initial velocity physically and both solvers follow it"))
def test_moving_beam_at_speed_agrees(fmu_path):
    c = _difference(fmu_path, _case(fmu_path, "MOTB-PFM-2"))
    assert c.max_du_tip <= TOLERANCE, f"{c.max_du_tip * 1e3:.3f} mm at t = {c.t_max_du_tip:.3f} s"
