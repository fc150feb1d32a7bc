"""The reference solver's basis: Hermite shape functions, the stretching grid's
L2e-derivatives and the scaled telescopic matrices, each against finite
differences or a direct quadrature at the actual L2e."""

import numpy as np
import pytest

from harness.reference import solver as R
from harness.reference.hermite import hermite_element, hermite_reference
from harness.reference.matrices import point_basis, system_matrices
from harness.reference.mesh import locate, node_positions, uniform_mesh


def test_hermite_nodal_interpolation_properties():
    H = hermite_reference(np.array([0.0, 1.0]))
    # values and slopes at the two nodes pick out exactly one DOF each
    assert np.array_equal(H[0][:, 0], [1, 0, 0, 0]) and np.array_equal(H[0][:, 1], [0, 0, 1, 0])
    assert np.array_equal(H[1][:, 0], [0, 1, 0, 0]) and np.array_equal(H[1][:, 1], [0, 0, 0, 1])
    # a cubic is reproduced exactly from its nodal values and slopes on an element of length h
    h, xa = 0.7, 1.3
    f = lambda x: 2 - x + 0.5 * x ** 2 - 0.3 * x ** 3
    df = lambda x: -1 + x - 0.9 * x ** 2
    xi = np.linspace(0, 1, 7)
    N = hermite_element(xi, h)
    dofs = np.array([f(xa), df(xa), f(xa + h), df(xa + h)])
    assert np.allclose(dofs @ N[0], f(xa + h * xi), atol=1e-14)
    assert np.allclose(dofs @ N[1], df(xa + h * xi), atol=1e-13)
    assert np.allclose(dofs @ N[2], 1 - 1.8 * (xa + h * xi), atol=1e-13)
    assert np.allclose(dofs @ N[3], -1.8, atol=1e-12)


def test_x_derivatives_match_finite_differences():
    h, xi, d = 0.9, np.array([0.13, 0.5, 0.77]), 1e-6
    N = hermite_element(xi, h)
    for m in range(3):
        fd = (hermite_element(xi + d / h, h)[m] - hermite_element(xi - d / h, h)[m]) / (2 * d)
        assert np.allclose(fd, N[m + 1], rtol=1e-7, atol=1e-7)


PARAMS = R.resolve_parameters({})


@pytest.mark.parametrize("x", [3.3, 10.7, 11.2, 14.05, 15.0])
def test_stretch_derivatives_match_finite_differences_in_L2e(x):
    """U_L, U'_L, U_LL at FIXED x from moving the telescopic nodes, by finite
    differences of the basis itself (an error in the analytic formulas of
    fe_matrices would show here)."""
    mesh = uniform_mesh(PARAMS["L1"], 4, 5)
    L, d = 5.0, 1e-4
    dofs, N, N1, N2, N_L, N1_L, N_LL = point_basis(mesh, L, x)
    if locate(mesh, x, L + d)[0] != locate(mesh, x, L - d)[0]:
        pytest.skip("point too close to a moving node")
    full = lambda LL: {k: v for k, v in zip(point_basis(mesh, LL, x)[0], np.array(point_basis(mesh, LL, x)[1:]).T)}
    plus, minus, mid = full(L + d), full(L - d), full(L)
    fd_L = np.array([(plus[k][0] - minus[k][0]) / (2 * d) for k in dofs])
    fd_xL = np.array([(plus[k][1] - minus[k][1]) / (2 * d) for k in dofs])
    fd_LL = np.array([(plus[k][0] - 2 * mid[k][0] + minus[k][0]) / d ** 2 for k in dofs])
    # central differences: error ~ d^2 (first) and ~ d^2 + eps/d^2 (second)
    assert np.allclose(N_L, fd_L, rtol=0, atol=1e-7)
    assert np.allclose(N1_L, fd_xL, rtol=0, atol=1e-7)
    assert np.allclose(N_LL, fd_LL, rtol=0, atol=2e-5)
    if x <= PARAMS["L1"]:
        assert not np.any(N_L) and not np.any(N_LL)   # the constant beam's nodes do not move


@pytest.mark.parametrize("x_P", [3.0, 13.9], ids=["mass_on_constant_beam", "mass_on_telescopic_beam"])
def test_matrices_equal_brute_force_assembly(x_P):
    """M, C, K, F (docs/model.md#galerkin, formulation 1) from the per-step scaling of
    precomputed integrals, against a brute-force quadrature at the actual L2e with
    every L2e-derivative of the basis taken by finite differences."""
    p = R.resolve_parameters({})
    ops = R.make_operators(p, 3)
    mesh = ops.mesh
    L2e, v_B, a_B, v, a = 6.4, 0.7, -1.3, 1.1, 0.4
    M, C, K, F = system_matrices(ops, p, L2e, x_P, v_B, a_B, v, a, formulation=1)
    n, d = mesh.n_dof, 1e-4

    def basis(x, L):
        dofs, N, N1, N2 = point_basis(mesh, L, x)[:4]
        out = np.zeros((3, n))
        out[0, dofs], out[1, dofs], out[2, dofs] = N, N1, N2
        return out

    def time_derivatives(x):
        U, Up, Um = basis(x, L2e), basis(x, L2e + d), basis(x, L2e - d)
        U_L = (Up - Um) / (2 * d)
        U_LL = (Up[0] - 2 * U[0] + Um[0]) / d ** 2
        return U, U_L[0] * v_B, U_L[1] * v_B, U_LL * v_B ** 2 + U_L[0] * a_B   # U, U_t, U'_t, U_tt

    Md, Cd, Kd, Fd = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n)), np.zeros(n)
    xg, wg = np.polynomial.legendre.leggauss(6)
    xs = node_positions(mesh, L2e)
    for e in range(mesh.n_elements):
        tele = e >= mesh.n_const
        rhoA, EI = (p["rhoA2"], p["EI2"]) if tele else (p["rhoA1"], p["EI1"])
        lo, hi = xs[e], xs[e + 1]
        for xq, wq in zip(0.5 * (lo + hi) + 0.5 * (hi - lo) * xg, 0.5 * (hi - lo) * wg):
            U, U_t, U1_t, U_tt = time_derivatives(xq)
            Md += rhoA * wq * np.outer(U[0], U[0])
            Cd += 2 * rhoA * wq * np.outer(U[0], U_t)
            Kd += EI * wq * np.outer(U[2], U[2]) + rhoA * wq * np.outer(U[0], U_tt)
            Fd += rhoA * wq * U[0]
            if tele:
                Cd += 2 * v_B * rhoA * wq * np.outer(U[0], U[1])
                Kd += rhoA * wq * np.outer(U[0], 2 * v_B * U1_t + v_B ** 2 * U[2] + a_B * U[1])
    from harness.motion.kinematics import overlap_mass
    m_e = overlap_mass(p, L2e)
    U, U_t, U1_t, U_tt = time_derivatives(p["L1"])
    Md += m_e * np.outer(U[0], U[0])
    Cd += 2 * m_e * np.outer(U[0], U_t)
    Kd += m_e * np.outer(U[0], U_tt)
    Fd += m_e * U[0]
    U, U_t, U1_t, U_tt = time_derivatives(x_P)
    m = p["m_P"]
    Md += m * np.outer(U[0], U[0])
    Cd += 2 * m * np.outer(U[0], U_t + v * U[1])
    Kd += m * np.outer(U[0], U_tt + 2 * v * U1_t + v ** 2 * U[2] + a * U[1])
    Fd += m * U[0]
    Fd *= -p["g"]
    scale = lambda X: np.abs(X).max()
    assert np.allclose(M, Md, rtol=0, atol=1e-12 * scale(Md))
    assert np.allclose(F, Fd, rtol=0, atol=1e-12 * scale(Fd))
    assert np.allclose(C, Cd, rtol=0, atol=1e-7 * scale(Cd))
    # K holds EI/h^3 ~ 1e8 beside the kinematic terms ~ 1e2: compare them apart
    _, _, K_bend_only, _ = system_matrices(ops, p, L2e, x_P, 0.0, 0.0, 0.0, 0.0, formulation=1)
    Kd_kin = Kd - K_bend_only
    assert np.allclose(K - K_bend_only, Kd_kin, rtol=0, atol=1e-5 * scale(Kd_kin))
    assert scale(Kd_kin) > 1.0   # the kinematic part is really there
