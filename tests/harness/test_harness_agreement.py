"""The FMU against the harness's finite-element reference through the same
fmpy path the `validate` job uses, at the FMU's default n_modes.

Table 1 as specified (drives at speed from t = 0) on four cases that cover
the mass on each beam, extension and retraction, the 20 m end stop that
MOCB-PFM-2 reaches at arrival, and the start on the moving static shape with
v_B != 0; formulation 2 on one of them; a crossing of the joint x = L1; and one
run with the drives accelerating from rest. Short settle windows keep these fast.
The axial load and the drive forces are held on every one of them."""

import dataclasses

import pytest

from harness.paper.cases import case_by_name
from harness.motion.profiles import plan_motion
from harness.master.simulate import load_fmu, run_parameters, simulate_motion
from harness.paper.table import plan_case
from harness.paper.validate import AXIAL_TOLERANCE, STARTUP, TOLERANCE, compare, reference_run

SETTLE = 0.3  # s


def _check(fmu_path, motion, formulation=1):
    fmu = load_fmu(fmu_path)
    motion = dataclasses.replace(motion, parameters={**motion.parameters, "formulation": formulation})
    c = compare(motion.name, formulation, simulate_motion(fmu, motion),
                reference_run(run_parameters(fmu, {}), motion))
    # the shared kinematics: both moved the mass and the beam identically
    assert c.max_dx_P < 1e-9 and c.max_dL2e < 1e-9
    assert c.max_du_tip <= TOLERANCE, f"{motion.name}: {c.max_du_tip * 1e3:.3f} mm at t = {c.t_max_du_tip:.3f} s"
    # docs/model.md#axial-load: the drive forces and N_root, end stops and crossings included
    assert c.max_daxial <= AXIAL_TOLERANCE, f"{motion.name}: axial loads differ by {c.max_daxial:.2e} N"


def _case(fmu_path, name, startup=0.0):
    return plan_case(case_by_name(name), run_parameters(load_fmu(fmu_path), {}), settle=SETTLE, startup=startup)


@pytest.mark.parametrize("name", ["MOCB-PFM-2", "MOCB-PBM-3", "MOTB-PFM-2", "MOTB-PBM-1"])
def test_table_case_agrees(fmu_path, name):
    _check(fmu_path, _case(fmu_path, name))


def test_printed_formulation_agrees(fmu_path):
    _check(fmu_path, _case(fmu_path, "MOTB-PBM-3"), formulation=2)


def test_joint_crossing_agrees(fmu_path):
    motion = plan_motion("CROSS-OUT", 1.5, 0.5, 9.0, 12.0, 17.0, run_parameters(load_fmu(fmu_path), {}),
                         settle=SETTLE)
    _check(fmu_path, motion)


def test_start_from_rest_agrees(fmu_path):
    _check(fmu_path, _case(fmu_path, "MOCB-PFM-3", startup=STARTUP))
