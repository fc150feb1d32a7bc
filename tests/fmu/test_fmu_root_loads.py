"""F_root and M_root at the FMU's defaults against the finite-element reference (harness/paper/
load_accuracy.py; docs/verification.md has the reference's own convergence and the study of n_modes
and dt that chose the defaults, docs/model.md#defaults): within la.TARGET, 0.1 % of each load's
range, on 20 ms averages, on the study's three runs: a heave above f1 and a pitch near f1 while the
mass moves, and HEAVE-PARKED (the base heaving 2 m/s2 at 2.5 Hz from t = 0 while the beam extends,
the mass parked).

The reference here is 20 elements at 0.25 ms, not the study's yardsticks (40 elements at 0.0625 or
0.03125 ms, minutes each). On HEAVE-PARKED it is 0.025 % (F_root) of the range from its yardstick;
on the heave above f1 it converges more slowly (0.05-0.08 % from its yardstick). At the defaults
(9 modes, 0.5 ms) the FMU is 0.091 % (HEAVE-PARKED), 0.045 % and 0.011 % (F_root) from this
reference and 0.079 %, 0.094 % and 0.009 % from the yardsticks (the study's pitch runs 4.1 s,
this one 1.3 s); 8 modes at 0.5 ms, the earlier defaults, are 0.167 % from it on HEAVE-PARKED.

Cost: the reference is nearly all of it, about 55 s for the 5 s heave, 15 s for the 1.3 s pitch and
32 s for the 4 s parked heave on the 2-core machine shared by many (about a third of that when it is
idle). The heave needs its 5 s: the error grows over the settle."""

import numpy as np
import pytest

from harness.master.simulate import load_fmu, run_parameters
from harness.motion.profiles import drive_table
from harness.paper import load_accuracy as la


@pytest.fixture(scope="module")
def fmu(fmu_path):
    return load_fmu(fmu_path)


RUNS = {"heave-above-f1": la.heave_motion, "pitch-near-f1": la.pitch_motion, "heave-parked": la.parked_heave_motion}


@pytest.mark.parametrize("build", RUNS.values(), ids=RUNS.keys())
def test_loads_at_the_defaults_follow_the_converged_reference(fmu, build):
    motion = build(run_parameters(fmu, {}))
    errors = la.load_errors(la.fmu_run(fmu, motion), la.reference(fmu, motion))
    assert errors["F_root"] <= la.TARGET, errors
    assert errors["M_root"] <= la.TARGET, errors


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
