"""F_root and M_root at the FMU's defaults against the finite-element reference converged in
mesh and dt (harness/paper/load_accuracy.py; docs/verification.md has the reference's own
convergence and the study that chose n_modes and dt): within 0.15 % of each load's range, on
20 ms averages, on a heave above f1 and a pitch near f1 while the mass moves.

Cost: the reference at 20 elements and 0.25 ms is nearly all of it, about 55 s for the 5 s
heave and 15 s for the 1.3 s pitch on the 2-core machine shared by many (about a third of that
when it is idle). The heave needs its 5 s: the error grows over the settle, and the old defaults
(6 modes, 1 ms) fail it only in its last seconds.

HEAVE-PARKED (the base heaving 2 m/s2 at 2.5 Hz from t = 0 while the beam extends, the mass
parked) is held to la.TARGET (0.1 %) at the cheapest setting the study of docs/verification.md
found to meet it on all three runs, 10 modes at 0.25 ms, given explicitly (the defaults do not:
0.147 % on F_root). Its reference, 20 elements at 0.25 ms (about 17 s idle, 32 s on the shared
machine), is 0.025 % (F_root) and 0.011 % (M_root) of the range from the study's yardstick (40
elements, 0.0625 ms, itself within about 0.01 % of converged): the FMU is 0.081 % (F_root) from it
and 0.061 % from the yardstick, so the test judges it more strictly than the yardstick would, with
0.019 % to spare."""

import numpy as np
import pytest

from harness.master.simulate import load_fmu, run_parameters
from harness.motion.profiles import drive_table
from harness.paper import load_accuracy as la


@pytest.fixture(scope="module")
def fmu(fmu_path):
    return load_fmu(fmu_path)


@pytest.mark.parametrize("build", [la.heave_motion, la.pitch_motion], ids=["heave-above-f1", "pitch-near-f1"])
def test_loads_at_the_defaults_follow_the_converged_reference(fmu, build):
    motion = build(run_parameters(fmu, {}))
    errors = la.load_errors(la.fmu_run(fmu, motion), la.reference(fmu, motion))
    assert errors["F_root"] <= la.TOLERANCE, errors
    assert errors["M_root"] <= la.TOLERANCE, errors


# The cheapest setting of docs/verification.md's study that holds both loads within la.TARGET on all three runs.
STUDIED_SETTING = {"n_modes": 10, "dt": 2.5e-4}


def test_parked_heave_is_the_issue_case(fmu):
    motion = la.parked_heave_motion(run_parameters(fmu, {}))
    assert motion.t_end == 4.0 and motion.v_P == 0.0 and motion.parameters["xP0"] == 5.0
    assert motion.parameters["L2e0"] == pytest.approx(6.3) and motion.parameters["zeta"] == 0.0
    table = drive_table(motion)
    assert table["v_B"].tolist() == [0.5, 0.5] and table["time"].tolist() == [0.0, 4.0]
    assert motion.parameters["L2e0"] + 0.5 * motion.t_end < 9.3   # L2e_max = min(L2, L_max - L1)
    t = np.linspace(0.0, 4.0, 401)
    a, omega, alpha = motion.base.sample(t)
    assert np.allclose(a, 2.0 * np.sin(2 * np.pi * 2.5 * t), rtol=0, atol=1e-12)
    assert a[0] == 0.0 and not omega.any() and not alpha.any()


def test_parked_heave_loads_at_the_studied_setting_follow_the_reference(fmu):
    motion = la.parked_heave_motion(run_parameters(fmu, {}))
    errors = la.load_errors(la.fmu_run(fmu, motion, **STUDIED_SETTING), la.reference(fmu, motion))
    assert errors["F_root"] <= la.TARGET, errors
    assert errors["M_root"] <= la.TARGET, errors
