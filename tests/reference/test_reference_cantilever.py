"""Uniform clamped-free limit of the reference solver (docs/model.md#reference-figures).

An honest uniform cantilever inside the stepped model: rhoA1 = rhoA2 and EI1 =
EI2, and the telescopic beam fully extended (L2e = L2, so the overlap starts at
a = L1 and m_e = rhoA2 [3 L1^4 - 4 L1 a^3 + a^4] / (8 L1^3) = 0, paper Eq. 4).
"""

import math

import numpy as np
import pytest

from harness.motion.kinematics import overlap_mass
from harness.reference.solver import natural_frequencies, resolve_parameters, static_tip_sag

RHO_A, EI, L1, L2 = 60.0, 2.0e7, 10.7, 10.7
UNIFORM = {"rhoA1": RHO_A, "rhoA2": RHO_A, "EI1": EI, "EI2": EI, "L1": L1, "L2": L2,
           "L_max": L1 + L2, "L2e0": L2, "xP0": 1.0}
LENGTH = L1 + L2
BETA_L = np.array([1.875104, 4.694091, 7.854757, 10.995541])   # docs/model.md#reference-figures


def test_overlap_mass_vanishes_when_fully_extended():
    assert abs(overlap_mass(resolve_parameters(UNIFORM), L2)) < 1e-10


def beta_L(n_elements):
    f = natural_frequencies(UNIFORM, L2, n=4, n_elements=n_elements)
    omega = 2 * math.pi * f
    return np.sqrt(omega * math.sqrt(RHO_A / EI)) * LENGTH


def test_frequencies_converge_to_the_cantilever_roots():
    errors = [np.abs(beta_L(n) / BETA_L - 1) for n in (4, 8, 32)]
    # Hermite cubics: eigenvalue error ~ h^4, so every halving of h cuts it by ~16
    assert np.all(errors[1] < errors[0] / 8)
    # at 32 + 32 elements every root agrees to the 7 digits docs/model.md#reference-figures gives
    assert np.all(errors[2] < 1e-6), errors[2]


def test_self_weight_tip_sag_is_nodally_exact():
    expected = RHO_A * 9.81 * LENGTH ** 4 / (8 * EI)
    for n in (1, 3, 10):
        assert static_tip_sag(UNIFORM, L2, n_elements=n) == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("a", [4.0, L1, 13.37, LENGTH])
def test_point_load_tip_sag_is_nodally_exact(a):
    """P a^2 (3L - a) / (6 EI) for P = m_P g at x = a, by superposition on the
    self-weight (the mass may sit inside an element: still exact at the nodes)."""
    P = 400.0 * 9.81
    expected = P * a ** 2 * (3 * LENGTH - a) / (6 * EI)
    for n in (1, 3, 10):
        sag = static_tip_sag(UNIFORM, L2, x_P=a, n_elements=n) - static_tip_sag(UNIFORM, L2, n_elements=n)
        assert sag == pytest.approx(expected, rel=1e-9)
