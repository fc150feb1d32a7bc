"""Formulation 2 (the paper's printed Eq. 15-16) against formulation 1.

On a mesh of one constant and one telescopic element the tip-displacement
entries have closed forms. With xi = (x - L1)/L2e the tip shape function is
N = 3 xi^2 - 2 xi^3 and, at fixed x, N_L = -(6 xi^2 - 6 xi^3)/L2e, N'_L =
-(12 xi - 18 xi^2)/L2e^2, N_LL = (18 xi^2 - 24 xi^3)/L2e^2, N' = (6 xi - 6 xi^2)/L2e,
N'' = (6 - 12 xi)/L2e^2. Integrated by hand over the element:
int N N' dx = 1/2, int N N_L dx = -11/35, int N N_LL dx = -12/(35 L2e),
int N N'_L dx = 3/(5 L2e), int N N'' dx = -6/(5 L2e), int N''^2 dx = 12/L2e^3.
"""

import numpy as np
import pytest

from harness.reference import solver as R
from harness.reference.matrices import system_matrices
from harness.reference.mesh import displacement_dof

L2E, V_B, A_B, V, A = 5.0, 0.5, 0.8, 1.7, -0.3


def tip_entries(formulation, x_P):
    p = R.resolve_parameters({})
    ops = R.make_operators(p, 1)
    M, C, K, F = system_matrices(ops, p, L2E, x_P, V_B, A_B, V, A, formulation)
    tip = displacement_dof(ops.mesh.tip_node)
    return p, C[tip, tip], K[tip, tip]


@pytest.mark.parametrize("formulation", [1, 2])
def test_distributed_terms_match_hand_integrals(formulation):
    p, C_tt, K_tt = tip_entries(formulation, x_P=2.0)     # mass off the element
    rho, L = p["rhoA2"], L2E
    conv, cor, cen = (2, 2, 1) if formulation == 1 else (4, 4, 4)
    # C = 2 int rhoA2 N N_t + conv v_B int rhoA2 N N',  N_t = N_L v_B
    C_hand = rho * (2 * V_B * (-11 / 35) + conv * V_B * 0.5)
    # K = EI2 int N''^2 + rhoA2 int N (N_LL v_B^2 + N_L a_B + cor v_B^2 N'_L + cen v_B^2 N'' + a_B N')
    K_hand = p["EI2"] * 12 / L ** 3 + rho * (V_B ** 2 * (-12 / (35 * L)) + A_B * (-11 / 35)
                                            + cor * V_B ** 2 * 3 / (5 * L)
                                            + cen * V_B ** 2 * (-6 / (5 * L)) + A_B * 0.5)
    assert C_tt == pytest.approx(C_hand, rel=1e-12)
    assert K_tt == pytest.approx(K_hand, rel=1e-12)


@pytest.mark.parametrize("formulation", [1, 2])
def test_mass_terms_match_hand_values(formulation):
    """Mass at mid-element (xi = 1/2): N = 1/2, N' = 1.5/L, N'' = 0, N_L = -0.75/L,
    N'_L = -1.5/L^2, N_LL = 1.5/L^2; formulation 2 uses v + v_B for v."""
    x_P = 10.7 + 0.5 * L2E
    p, C_tt, K_tt = tip_entries(formulation, x_P)
    _, C_off, K_off = tip_entries(formulation, 2.0)
    L, m = L2E, p["m_P"]
    w = V if formulation == 1 else V + V_B
    C_mass = 2 * m * 0.5 * (V_B * (-0.75 / L) + w * 1.5 / L)
    K_mass = m * 0.5 * (V_B ** 2 * 1.5 / L ** 2 + A_B * (-0.75 / L) + 2 * w * V_B * (-1.5 / L ** 2)
                        + w ** 2 * 0.0 + A * 1.5 / L)
    assert C_tt - C_off == pytest.approx(C_mass, rel=1e-10)
    assert K_tt - K_off == pytest.approx(K_mass, rel=1e-9)


def history(formulation, v_B):
    times = np.arange(0, 1.2001, 0.01)
    # the mass starts on the constant beam and crosses x = L1 onto the telescopic beam
    params = {"formulation": formulation, "xP0": 9.9, "L2e0": 7.0}
    return R.simulate_reference(params, times, 1.5, v_B, n_elements=6)


def test_formulations_agree_exactly_without_extension_speed():
    one, two = history(1, 0.0), history(2, 0.0)
    assert one["on_telescopic"][-1] and not one["on_telescopic"][0]
    for key in ("u_tip", "v_tip", "a_tip", "u_P"):
        assert np.array_equal(one[key], two[key]), key


def test_formulations_differ_with_extension_speed():
    one, two = history(1, 0.5), history(2, 0.5)
    assert np.max(np.abs(one["u_tip"] - two["u_tip"])) > 1e-5
    assert np.array_equal(one["x_P"], two["x_P"]) and np.array_equal(one["L2e"], two["L2e"])
