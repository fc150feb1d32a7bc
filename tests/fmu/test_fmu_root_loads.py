"""F_root and M_root at the FMU's defaults against the finite-element reference converged in
mesh and dt (harness/paper/load_accuracy.py; docs/verification.md has the reference's own
convergence and the study that chose n_modes and dt): within 0.15 % of each load's range, on
20 ms averages, on a heave above f1 and a pitch near f1 while the mass moves.

Cost: the reference at 20 elements and 0.25 ms is nearly all of it, about 55 s for the 5 s
heave and 15 s for the 1.3 s pitch on the 2-core machine shared by many (about a third of that
when it is idle). The heave needs its 5 s: the error grows over the settle, and the old defaults
(6 modes, 1 ms) fail it only in its last seconds."""

import pytest

from harness.master.simulate import load_fmu, run_parameters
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
