"""The step's matrices as band entries (harness.reference.banded) against the dense assembly of
harness.reference.matrices.system_matrices they replace in the time loop: the same M, C, K and F
to round-off, nothing off the band, for two, three and four stages, the mass on each kind of
beam, both formulations, a moving base; and the band products and solves against numpy's
dense ones."""

import numpy as np
import pytest

from harness.motion.base import BaseState
from harness.reference import banded
from harness.reference import solver as R
from harness.reference.matrices import BANDWIDTH, cholesky_banded, cholesky_solve, system_matrices

EI = 2.2e7
THREE = dict(n_stages=3, L1=7.5, L2=7.2, L3=6.9, rhoA1=85.0, rhoA2=55.0, rhoA3=35.0, EI1=EI, EI2=EI, EI3=EI,
             m_P=400.0, g=9.81, L_max=20.0, L2e_min=0.5, L3e_min=0.5, L2e0=3.0, L3e0=2.5)
FOUR = dict(THREE, n_stages=4, L4=5.0, rhoA4=30.0, EI4=1.3e7, L4e0=1.5, L4e_min=0.5)

# (name, parameters, L2e, x_P): the mass on the constant beam, on the joint, on each stage
CASES = [
    ("two stages, mass on the constant beam", {}, 8.3, 2.0),
    ("two stages, mass on the joint", {}, 8.3, 10.7),
    ("two stages, mass on the telescopic beam", {}, 6.1, 14.9),
    ("two stages, mass at the tip", {}, 9.3, 20.0),
    ("two stages, mass at the root", {}, 4.0, 0.0),
    ("three stages, mass on stage 3", THREE, 3.2, 7.5 + 3.2 + 1.9),
    ("four stages, mass on stage 2", FOUR, 2.7, 9.0),
    ("four stages, mass on stage 4", FOUR, 2.7, 7.5 + 2.7 + 2.2 + 0.7),
]
MOTIONS = [(0.0, 0.0, 0.0, 0.0, None), (0.4, -0.7, 1.3, 0.9, None),
           (-0.3, 0.2, -1.1, -2.0, BaseState(a=1.5, omega=0.2, alpha=-0.4, ax=0.3, theta=0.05))]


def relative(a, b):
    return np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300)


@pytest.mark.parametrize("formulation", [1, 2])
@pytest.mark.parametrize("name,params,L2e,x_P", CASES, ids=[c[0] for c in CASES])
def test_band_entries_are_the_dense_matrices(name, params, L2e, x_P, formulation):
    if formulation == 2 and params:
        pytest.skip("the printed formulation has two stages only")
    p = R.resolve_parameters(dict(params, formulation=formulation))
    ops = R.make_operators(p, 6)
    band = banded.banded_operators(ops)
    for v_B, a_B, v, a, base in MOTIONS:
        dense = system_matrices(ops, p, L2e, x_P, v_B, a_B, v, a, formulation, base)
        MCK, F = banded.step_matrices(ops, p, L2e, x_P, v_B, a_B, v, a, formulation, base)
        for got, want in zip(MCK, dense[:3]):
            off = np.abs(np.subtract.outer(np.arange(band.n), np.arange(band.n))) > BANDWIDTH
            assert not np.any(want[off]), "system_matrices has entries off the band"
            if np.any(want):
                assert relative(banded.dense(band, got), want) < 1e-14
            else:
                assert not np.any(got)
        assert relative(F, dense[3]) < 1e-14


def test_products_and_solves_are_numpys():
    p = R.resolve_parameters({})
    ops = R.make_operators(p, 8)
    band = banded.banded_operators(ops)
    (M, C, K), F = banded.step_matrices(ops, p, 7.7, 13.1, 0.5, 0.3, -1.2, 0.4)
    rng = np.random.default_rng(1)
    x = rng.standard_normal(band.n)
    for values in (M, C, K):
        A = banded.dense(band, values)
        assert relative(banded.BandMatrix(band, values) @ x, A @ x) < 1e-14
        assert relative(x @ banded.BandMatrix(band, values), x @ A) < 1e-14
        assert relative(banded.times(band, values, x), A @ x) < 1e-14
    A = M + 0.5e-3 * C + 0.25e-6 * K   # a step's matrix: unsymmetric through C and K
    assert relative(banded.solve(band, A, F), np.linalg.solve(banded.dense(band, A), F)) < 1e-12
    (_, _, K_bend), _ = banded.step_matrices(ops, p, 7.7, 13.1, 0.0, 0.0, 0.0, 0.0)
    assert relative(cholesky_solve(banded.cholesky(band, K_bend), F),
                    cholesky_solve(cholesky_banded(banded.dense(band, K_bend)), F)) < 1e-12


def test_a_singular_step_matrix_is_refused():
    p = R.resolve_parameters({})
    band = banded.banded_operators(R.make_operators(p, 4))
    with pytest.raises(np.linalg.LinAlgError, match="gbsv"):
        banded.solve(band, np.zeros(band.rows.size), np.ones(band.n))
    with pytest.raises(np.linalg.LinAlgError, match="positive definite"):
        banded.cholesky(band, -np.ones(band.rows.size))
