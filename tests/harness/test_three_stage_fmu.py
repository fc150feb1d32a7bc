"""One three-stage case through the FMU against the finite-element reference, to the
tolerances `validate` holds Table 1 to (harness/paper/validate.py: TOLERANCE on u_tip,
LOAD_TOLERANCE on the averaged loads, AXIAL_TOLERANCE on the rigid axial balances), not
wider. They carry over: the three-stage boom's f1 (1.2-2.3 Hz over its reach,
docs/model.md#more-stages-figures) lies in the paper's boom's band (1.2-1.7 Hz), and the
reference's default mesh (10 elements per segment) is as converged on it as on two stages:
on this case it differs from 40 elements per segment by 1.1e-7 m on u_tip and, unaveraged,
8.3 N on F_root and 102 N m on M_root (measured when the set was made), inside the
tolerances with room for the FMU's own modal error."""

import numpy as np
import pytest

from harness.master.simulate import load_fmu, run_parameters, simulate_motion
from harness.paper.validate import (AXIAL_TOLERANCE, LOAD_TOLERANCE, THREE_STAGE_SETTLE, TOLERANCE, compare,
                                    reference_run, takes_stages, three_stage_motions)

CASE = "3S-MOTB-PBM-3"   # the mass backward on stage 3 while both stages retract: v = -2.5 m/s


@pytest.fixture(scope="module")
def fmu(fmu_path):
    fmu = load_fmu(fmu_path)
    if not takes_stages(fmu):
        pytest.skip(f"{fmu_path} has no parameter n_stages yet (issue 27)")
    return fmu


@pytest.fixture(scope="module")
def runs(fmu):
    (motion,) = three_stage_motions(fmu, 0.2, THREE_STAGE_SETTLE, (CASE,))
    return motion, simulate_motion(fmu, motion), reference_run(run_parameters(fmu, {}), motion)


def test_fmu_agrees_with_the_reference_on_three_stages(runs):
    motion, fmu_series, ref = runs
    c = compare(CASE, 1, fmu_series, ref, "three-stage", motion)
    assert not c.velocity_jump
    assert c.max_du_tip <= TOLERANCE
    assert c.max_dF_root <= LOAD_TOLERANCE["F_root"] and c.max_dM_root <= LOAD_TOLERANCE["M_root"]
    assert c.max_daxial <= AXIAL_TOLERANCE
    # the same discrete kinematics (docs/model.md#more-stages-kinematics) in both
    assert c.max_dx_P <= 1e-9 and c.max_dL2e <= 1e-9 and c.max_dL3e <= 1e-9
    assert c.stage_mismatches == 0


def test_the_mass_stays_on_stage_3_and_the_exposed_lengths_keep_their_offset(runs):
    motion, fmu_series, _ = runs
    assert set(np.asarray(fmu_series["stage_P"]).tolist()) == {3}
    # synchronous telescoping: L3e - L2e stays at the boom's -0.5 m; L4e of a stage that does not exist is 0
    assert np.max(np.abs(np.asarray(fmu_series["L3e"]) - np.asarray(fmu_series["L2e"]) + 0.5)) <= 1e-12
    assert np.all(np.asarray(fmu_series["L4e"]) == 0.0)
    # the tip X_3 = 7.5 + L2e + L3e: from 16 m, retracting 0.5 m/s per stage over 0.6 s and the ramp
    assert fmu_series["L_tip"][0] == pytest.approx(16.0, abs=1e-12)
    assert fmu_series["L_tip"][-1] == pytest.approx(16.0 - 2 * 0.5 * (0.6 + 0.1), abs=1e-9)
