"""The step's M, C, K as band entries (docs/model.md#galerkin, #time-integration).

matrices.system_matrices assembles dense n x n matrices with a few dozen numpy
operations on them; a run of ten thousand internal steps spent most of its time
there. Every matrix of the Hermite mesh couples only DOFs at most
matrices.BANDWIDTH apart, and each telescopic stage's blocks are fixed
matrices X times S = outer(d, d), d = L^k (k = 1 on the stage's slope DOFs,
matrices' module docstring). So S_ij = L^(k_i + k_j): per stage, the entries of M, C
and K at one time level are the product of a (3, 7) matrix of coefficients
(v_B, a_B, L and the formulation's factors) with the stage's seven blocks,
times L to the entry's exponent; the lumped m_e,k and the mass's point terms
then add at fixed entries.

The entries are those of system_matrices in another order of summation
(tests/reference/test_reference_banded.py); F is gravity_load plus base_load,
as there.
"""

from dataclasses import dataclass

import numpy as np

from harness.motion.base import AT_REST
from harness.reference.matrices import (BANDWIDTH, FACTORS, _lumped, base_load, cholesky_band_storage,
                                        gravity_load, point_basis, solve_band_storage)
from harness.reference.mesh import segment_lengths

# The order of a stage's blocks in the stacked parts (matrices.Segment).
BLOCKS = ("A_tele", "B_L", "B_LL", "B_x", "B_xL", "B_xx", "K_tele")


@dataclass(frozen=True)
class BandedOperators:
    """matrices.Operators as band entries: entry e is (rows[e], cols[e])."""
    n: int
    rows: np.ndarray        # (n_entries,)
    cols: np.ndarray        # (n_entries,)
    entry: np.ndarray       # (n, n): index of (i, j) among the entries, -1 off the band
    const: np.ndarray       # (3, n_entries): M_const, 0, K_const
    parts: np.ndarray       # (n_stages - 1, 7, n_entries): each stage's BLOCKS at L_ke = 1
    exponents: np.ndarray   # (n_stages - 1, n_entries): k_i + k_j, the power of L_ke in S
    materials: tuple        # per telescopic stage k: its material speed factor k - 1
    joint_entries: tuple    # entries (dof, dof) of the joints' value DOFs, stage 2 first
    band_row: np.ndarray    # (n_entries,): the entry's row in LAPACK gbsv's band storage


def banded_operators(ops):
    """The BandedOperators of matrices.Operators ops (kept on its mesh: one per run)."""
    memo = ops.mesh.point_memo
    if memo.get("banded_of") is ops:
        return memo["banded"]
    n = ops.mesh.n_dof
    i, j = np.nonzero(np.abs(np.subtract.outer(np.arange(n), np.arange(n))) <= BANDWIDTH)
    entry = np.full((n, n), -1, dtype=np.intp)
    entry[i, j] = np.arange(i.size)
    const = np.stack([ops.M_const[i, j], np.zeros(i.size), ops.K_const[i, j]])
    parts, exponents = [], []
    outside = np.abs(np.subtract.outer(np.arange(n), np.arange(n))) > BANDWIDTH
    for seg in ops.segments:
        if any(np.any(getattr(seg, name)[outside]) for name in BLOCKS):
            raise ValueError("a telescopic block has entries off the band")  # a mesh this module cannot take
        parts.append(np.stack([getattr(seg, name)[i, j] for name in BLOCKS]))
        exponents.append((seg.length_power[:, None] + seg.length_power[None, :])[i, j].astype(np.intp))
    banded = BandedOperators(n, i, j, entry, const, np.stack(parts), np.stack(exponents),
                             tuple(seg.material for seg in ops.segments),
                             tuple(int(entry[d, d]) for d in ops.mesh.joint_dofs),
                             2 * BANDWIDTH + i - j)
    memo["banded_of"], memo["banded"] = ops, banded
    return banded


def _stage_coefficients(f, L, m, v_B, a_B):
    """(3, 7): the factors of BLOCKS in M, C, K for one stage of length L and material factor m
    (the terms of matrices.system_matrices)."""
    w2 = v_B * v_B / L
    return np.array([
        [L, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 2.0 * v_B, 0.0, f["C_convective"] * m * v_B, 0.0, 0.0, 0.0],
        [0.0, a_B, w2, a_B * m, f["K_coriolis"] * m * w2, f["K_centripetal"] * m * m * w2, L ** -3],
    ])


def _point_terms(ops, band, L2e, x_P):
    """(entries, N, the basis at x_P as rows N, N', N'', N_L, N'_L, N_LL) of the mass's element
    (kept for the last point, as matrices.point_basis keeps its values)."""
    memo = ops.mesh.point_memo
    key = (L2e, x_P)
    if memo.get("band_point_key") != key:
        dofs, *basis = point_basis(ops.mesh, L2e, x_P)
        memo["band_point"] = (band.entry[dofs[:, None], dofs[None, :]].ravel(), basis[0], np.stack(basis))
        memo["band_point_key"] = key
    return memo["band_point"]


def step_matrices(ops, p, L2e, x_P, v_B, a_B, v, a, formulation=1, base=None):
    """(MCK, F): the entries of M, C, K of matrices.system_matrices (same arguments) as rows of
    a (3, n_entries) array, and F."""
    f = FACTORS[int(formulation)]
    band = banded_operators(ops)
    MCK = band.const.copy()
    for j, (L, m_e) in enumerate(zip(segment_lengths(ops.mesh, L2e), _lumped(p, L2e))):
        powers = np.array([1.0, L, L * L])
        MCK += (_stage_coefficients(f, L, band.materials[j], v_B, a_B) @ band.parts[j]) * powers[band.exponents[j]]
        MCK[0, band.joint_entries[j]] += m_e

    # m_P's rows of M, C, K at its point: outer(N, .) of
    # N, 2 (v_B N_L + w N'), v_B^2 N_LL + a_B N_L + 2 w v_B N'_L + w^2 N'' + a N'
    entries, N, basis = _point_terms(ops, band, L2e, x_P)
    m_P = p["m_P"]
    w = v + v_B if (x_P > ops.mesh.L1 and f["mass_speed_adds_vB"]) else v
    weights = np.array([[m_P, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 2.0 * m_P * w, 0.0, 2.0 * m_P * v_B, 0.0, 0.0],
                        [0.0, m_P * a, m_P * w * w, m_P * a_B, m_P * 2.0 * w * v_B, m_P * v_B * v_B]])
    MCK[:, entries] += (N[None, :, None] * (weights @ basis)[:, None, :]).reshape(3, -1)

    F = gravity_load(ops, p, L2e, x_P)
    if base is not None and base != AT_REST:     # a base at rest adds exact zeros
        F += base_load(ops, p, L2e, x_P, v_B, v, base)
    return MCK, F


def times(band, values, x):
    """The matrix of entries `values` times the vector x."""
    return np.bincount(band.rows, weights=values * x[band.cols], minlength=band.n)


class BandMatrix:
    """The matrix of entries `values` where a dense one is taken: M @ x, x @ M, M.shape."""
    __array_ufunc__ = None   # x @ M with an array x comes here (__rmatmul__), not to numpy

    def __init__(self, band, values):
        self.band, self.values = band, values
        self.shape = (band.n, band.n)

    def __matmul__(self, x):
        return times(self.band, self.values, x)

    def __rmatmul__(self, x):
        return np.bincount(self.band.cols, weights=self.values * x[self.band.rows], minlength=self.band.n)


def dense(band, values):
    """The n x n matrix of entries `values`."""
    out = np.zeros((band.n, band.n))
    out[band.rows, band.cols] = values
    return out


def cholesky(band, values):
    """The banded Cholesky factor (upper, LAPACK pbtrf) of the symmetric positive definite matrix of
    entries `values`, as matrices.cholesky_banded gives it (for matrices.cholesky_solve)."""
    upper = band.rows <= band.cols
    ab = np.zeros((BANDWIDTH + 1, band.n))
    ab[BANDWIDTH + band.rows[upper] - band.cols[upper], band.cols[upper]] = values[upper]
    return cholesky_band_storage(ab)


def solve(band, values, b):
    """A x = b for the matrix A of entries `values` (LAPACK gbsv, partial pivoting)."""
    ab = np.zeros((3 * BANDWIDTH + 1, band.n))      # gbsv wants BANDWIDTH extra rows for pivoting
    ab[band.band_row, band.cols] = values
    return solve_band_storage(ab, b)
