"""With g = 0 and nothing moving, Newmark average acceleration keeps the energy
1/2 q'Mq' + 1/2 qKq of an initial vibration (M, K constant, C = 0)."""

import numpy as np

from harness.reference import solver as R
from harness.reference.mesh import displacement_dof


def test_energy_of_free_vibration_is_conserved():
    p = R.resolve_parameters({"g": 0.0, "xP0": 14.0, "L2e0": 7.0})   # mass at rest on the telescopic beam
    n = 8
    ops = R.make_operators(p, n)
    rng = np.random.default_rng(3)
    q0 = 1e-2 * rng.standard_normal(ops.mesh.n_dof)    # every mode, the stiffest too
    qd0 = 1e-1 * rng.standard_normal(ops.mesh.n_dof)
    run = R.start_run(None, 0.0, 0.0, n, q0=q0, qd0=qd0, p=p)
    E0 = R.energy(run)
    worst = 0.0
    for _ in range(100):
        R.advance(run, 0.1, 0.0, 0.0)   # 100 internal steps each: 10^4 steps
        worst = max(worst, abs(R.energy(run) / E0 - 1))
    tip = displacement_dof(ops.mesh.tip_node)
    assert abs(run.q[tip]) > 1e-4          # it is still vibrating
    assert worst < 1e-9, worst
