"""The reference solver's axial load on the base and drive forces
(docs/model.md#axial-load) against the contract's table, with the base's
inputs and the drives as a master sets them."""

import math

import numpy as np
import pytest

from harness.reference.solver import simulate_reference

TIMES = np.arange(11) * 0.01
AXIAL = ("N_root", "F_drive_P", "F_drive_B")


def _last(out):
    return tuple(float(out[k][-1]) for k in AXIAL)


@pytest.mark.parametrize("params, inputs, expected", [
    (dict(L2e0=9.3, xP0=15.5), dict(theta_base=0.05), (883.3657, 196.1183, 437.4418)),
    (dict(L2e0=8.3, xP0=2.0), dict(theta_base=0.05), (883.3657, 196.1183, 241.3235)),
    (dict(L2e0=8.3, xP0=2.0), dict(omega_base=0.2), (-495.3742, -32.0, -268.7412)),
], ids=["pitched-mass-on-telescopic", "pitched-mass-on-constant", "pitch-rate"])
def test_contract_table_at_rest(params, inputs, expected):
    # With the drives at rest a constant omega_base loads the boom only along
    # its axis (A = 2 omega_base w = 0 transversely): the centripetal terms.
    out = simulate_reference(params, TIMES, 0.0, 0.0, **inputs)
    assert _last(out) == pytest.approx(expected, abs=6e-5)


def test_contract_table_extension_accelerating():
    # a_B = 0.5 m/s2 as v_B's slope, the mass at rest on the telescopic beam.
    out = simulate_reference(dict(L2e0=6.3, xP0=15.0), TIMES, 0.0, 0.5 * TIMES, dv_B=0.5)
    assert out["on_telescopic"][-1]
    assert _last(out) == pytest.approx((446.1, 200.0, 446.1), rel=1e-9)


def test_constant_ax_base_acts_like_g_sin_theta():
    # MOTB-PFM-2's drives (the mass crosses the joint at 0.4 s), 0.5 s.
    times = np.arange(51) * 0.01
    c = 1.3
    pushed = simulate_reference(dict(L2e0=6.3, xP0=10.1), times, 1.5, 0.5, ax_base=c)
    pitched = simulate_reference(dict(L2e0=6.3, xP0=10.1), times, 1.5, 0.5, theta_base=math.asin(c / 9.81))
    for key in AXIAL + ("u_tip", "F_root"):
        assert np.allclose(pushed[key], pitched[key], rtol=1e-12, atol=1e-9), key
