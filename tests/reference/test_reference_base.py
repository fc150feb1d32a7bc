"""The reference solver on a moving base, and its loads on the base (docs/model.md#base-coupling).

Every expected number comes from outside the solver: the table and the closed
forms of docs/model.md#base-coupling, the uniform cantilever's triangular-load
deflection, the boom's momentum computed here by direct quadrature of the
velocity field, and the modal damping's logarithmic decrement.
"""

import math

import numpy as np
import pytest

from harness.motion.base import BaseState
from harness.motion.kinematics import overlap_start
from harness.reference.hermite import LENGTH_POWER, hermite_element
from harness.reference.matrices import point_basis, stretch_derivatives
from harness.reference.mesh import node_positions
from harness.reference.solver import (advance, natural_frequencies, outputs, simulate_reference, start_run)

G = 9.81
BOOM = {"L1": 10.7, "L2": 10.7, "rhoA1": 85.0, "rhoA2": 46.0, "m_P": 400.0}

# docs/model.md#base-coupling: (L1 + L2e, x_P, m_boom, S_root, J_root, F_root, M_root) at rest
AT_REST_TABLE = [
    (19.0, 2.0, 1801.7, 12384.355, 132713.484, 17674.677, 121490.523),
    (20.0, 15.5, 1801.7, 18276.555, 241142.744, 17674.677, 179293.005),
    (15.5, 5.0, 1801.7, 11861.655, 100113.224, 17674.677, 116362.836),
]


def _closed_form_weight(p, L2e, x_P):
    """g (rhoA1 L1 + rhoA2 L2 + m_P) and its moment, docs/model.md#base-coupling."""
    L1, tip, a = p["L1"], p["L1"] + L2e, p["L1"] - p["L2"] + L2e
    F = p["g"] * (p["rhoA1"] * L1 + p["rhoA2"] * p["L2"] + p["m_P"])
    M = p["g"] * (p["rhoA1"] * L1 ** 2 / 2 + p["rhoA2"] * (tip ** 2 - a ** 2) / 2 + p["m_P"] * x_P)
    return F, M


def _rest_run(params, steps=50):
    t = np.arange(steps + 1) * 1e-3
    return simulate_reference(params, t, 0.0, 0.0)


@pytest.mark.parametrize("row", AT_REST_TABLE, ids=lambda r: f"tip{r[0]:g}-xP{r[1]:g}")
def test_at_rest_the_loads_are_the_weight_and_its_moment(row):
    tip, x_P, m_boom, S, J, F, M = row
    out = _rest_run({"L2e0": tip - 10.7, "xP0": x_P})
    for key, expected in (("m_boom", m_boom), ("S_root", S), ("J_root", J), ("F_root", F), ("M_root", M)):
        # the table prints 3 decimals
        assert np.all(np.abs(out[key] - expected) <= 0.5e-3 + 1e-12 * expected), key
    F_exact, M_exact = _closed_form_weight({**BOOM, "g": G}, tip - 10.7, x_P)
    assert np.max(np.abs(out["F_root"] / F_exact - 1)) < 1e-9
    assert np.max(np.abs(out["M_root"] / M_exact - 1)) < 1e-9


@pytest.mark.parametrize("params", [
    {"L2e0": 5.0, "xP0": 0.0},                                   # mass at the root
    {"L2e0": 3.1, "xP0": 13.0, "g": 3.7, "m_P": 120.0},          # mass on the telescopic beam, other g
    {"L2e0": 9.3, "xP0": 20.0, "L2": 12.0, "rhoA2": 30.0},       # longer telescopic beam, mass at the tip
], ids=["mass-at-root", "other-g", "long-L2"])
def test_at_rest_the_loads_are_the_weight_elsewhere_too(params):
    """(Near L2e_min the telescopic elements are a few cm long and the round-off of
    F - K q0 in q''0, eps |K| |q|, reaches 2e-8 of the weight at L2e = 0.5 m:
    a floor of the reference's mesh, not of the loads' formula.)"""
    from harness.reference.solver import resolve_parameters
    p = resolve_parameters(params)
    out = _rest_run(params)
    F_exact, M_exact = _closed_form_weight(p, p["L2e0"], p["xP0"])
    assert np.max(np.abs(out["F_root"] / F_exact - 1)) < 1e-9
    assert np.max(np.abs(out["M_root"] / M_exact - 1)) < 1e-9


@pytest.mark.parametrize("formulation", [1, 2])
def test_a_constant_heave_acceleration_is_more_gravity(formulation):
    """A run with a_base = 1.5 m/s2 is the run with g + 1.5 (docs/model.md#base-coupling),
    drives at speed from t0 (so the static start and its rate carry a_base too).
    Equal up to round-off: the loads weigh q'' (from F - K q, forces of 1e4 N out of
    terms of 1e8 N/m times the sag), hence 1e-9 relative on them."""
    t = np.arange(0, 0.4001, 1e-3)
    common = {"L2e0": 8.3, "xP0": 2.0, "formulation": formulation}
    heave = simulate_reference(common, t, 1.5, 0.5, a_base=1.5)
    heavier = simulate_reference({**common, "g": G + 1.5}, t, 1.5, 0.5)
    assert np.max(np.abs(heave["u_tip"] - heavier["u_tip"])) < 1e-12
    for key in ("F_root", "M_root"):
        assert np.max(np.abs(heave[key] - heavier[key]) / np.abs(heavier[key])) < 1e-9


def test_a_slow_pitch_acceleration_bends_a_uniform_cantilever_by_the_triangular_load():
    """alpha_base ramped smoothly from 0 to alpha: the load rhoA alpha x gives the
    tip -11 rhoA alpha L^5 / (120 EI) and M_root = rhoA alpha L^3 / 3 on top of gravity's.

    The ramp (quintic smoothstep over T) leaves a residual vibration of relative
    size about 60 / (omega_1 T)^3 (its third derivative jumps by 60 / T^3): the bound
    asserted is twice that. The Hermite mesh itself is nodally exact in statics."""
    rho_A, EI, L1, L2 = 60.0, 2.0e7, 10.7, 10.7
    L = L1 + L2
    uniform = {"rhoA1": rho_A, "rhoA2": rho_A, "EI1": EI, "EI2": EI, "L1": L1, "L2": L2, "L_max": L,
               "L2e0": L2, "xP0": 1.0, "m_P": 0.0}
    alpha, T, dt = 0.05, 10.0, 5e-3
    t = np.arange(0, T + 1.0 + 1e-9, dt)
    s = np.clip(t / T, 0, 1)
    out = simulate_reference(uniform, t, 0.0, 0.0, alpha_base=alpha * (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5), dt=dt)
    omega1 = 2 * math.pi * natural_frequencies(uniform, L2, n=1)[0]
    bound = 2 * 60 / (omega1 * T) ** 3
    tip = -11 * rho_A * alpha * L ** 5 / (120 * EI)
    moment = rho_A * alpha * L ** 3 / 3
    late = t >= T
    assert np.max(np.abs((out["u_tip"][late] - out["u_tip"][0]) / tip - 1)) < bound
    assert np.max(np.abs((out["M_root"][late] - out["M_root"][0]) / moment - 1)) < bound
    F_weight, M_weight = _closed_form_weight({**uniform, "g": G}, L2, 1.0)
    assert out["M_root"][0] == pytest.approx(M_weight, rel=1e-9)
    assert out["F_root"][0] == pytest.approx(F_weight, rel=1e-9)


def _transverse_momentum(run):
    """int rho (u_t + w u_x) dx + m_P (u_t + v u_x)|xP relative to the base: the
    velocity field of each element (a cubic in x, so 3 Gauss points per element
    piece are exact) integrated piece by piece, the overlap [a, L1] cut out of
    the constant beam's elements."""
    p, d, mesh = run.p, run.drive, run.ops.mesh
    L1, a = p["L1"], overlap_start(p, d.L2e)
    xi, wg = np.polynomial.legendre.leggauss(3)
    xi, wg = (xi + 1) / 2, wg / 2
    nodes = node_positions(mesh, d.L2e)
    P = 0.0
    for e in range(mesh.n_elements):
        x0, x1 = nodes[e], nodes[e + 1]
        dofs = mesh.dofs[e]
        keep = dofs >= 0
        q, qd = np.zeros(4), np.zeros(4)
        q[keep], qd[keep] = run.q[dofs[keep]], run.qd[dofs[keep]]
        telescopic = e >= mesh.n_const
        pieces = [(x0, x1, p["rhoA2"] if telescopic else p["rhoA1"], d.v_B if telescopic else 0.0)]
        if not telescopic and x1 > a:
            pieces.append((max(x0, a), x1, p["rhoA2"], d.v_B))
        for lo, hi, rho, w in pieces:
            x = lo + (hi - lo) * xi
            N = hermite_element((x - x0) / (x1 - x0), x1 - x0)
            u_t = qd @ N[0]
            if telescopic:
                u_t = u_t + d.v_B * (q @ stretch_derivatives(N[0], N[1], N[2], LENGTH_POWER[:, None],
                                                              x - L1, d.L2e)[0])
            P += rho * ((hi - lo) * wg) @ (u_t + w * (q @ N[1]))
    dofs, N, N1, _, N_L = point_basis(mesh, d.L2e, d.x_P)[:5]
    return P + p["m_P"] * (N @ run.qd[dofs] + (d.v_B * N_L + d.v * N1) @ run.q[dofs])


@pytest.mark.parametrize("v_P, v_B, L2e0, x0", [(-1.5, -0.5, 7.8, 18.5), (1.5, 0.5, 8.3, 2.0)],
                         ids=["MOTB-PBM-3", "MOCB-PFM-2"])
def test_the_force_on_the_base_is_the_weight_plus_the_momentum_rate(v_P, v_B, L2e0, x0):
    """F_root - g m_boom - m_boom a_base = dP/dt, P the transverse momentum relative
    to the base, with the drives moving and the base heaving (3 Hz, 1 m/s2).
    Newmark advances q' by the trapezoid rule, so the central difference of P over
    a step meets the mean of the two loads up to the moving basis's O(h^2)."""
    h, steps = 1e-3, 200
    run = start_run({"L2e0": L2e0, "xP0": x0}, v_P, v_B)
    momenta, flexible = [_transverse_momentum(run)], [outputs(run)["F_root"] - run.p["g"] * 1801.7]
    for k in range(steps):
        a_base = math.sin(2 * math.pi * 3 * k * h)
        advance(run, h, v_P, v_B, base_in=BaseState(a=a_base))
        o = outputs(run)
        momenta.append(_transverse_momentum(run))
        flexible.append(o["F_root"] - o["m_boom"] * (run.p["g"] + a_base))
    rate = np.diff(momenta) / h
    mean = 0.5 * (np.array(flexible[1:]) + np.array(flexible[:-1]))
    assert np.max(np.abs(mean)) > 500.0                 # the dynamic part is there to be checked
    assert np.max(np.abs(rate - mean)) < 1e-4 * np.max(np.abs(mean))


def test_modal_damping_gives_the_logarithmic_decrement_of_the_first_mode():
    """A uniform cantilever released undeformed (initial_state 2) under gravity:
    the first mode's free vibration about the sag decays by exp(-2 pi zeta / sqrt(1 - zeta^2))
    per period; the higher modes (damped faster) are gone after the first periods."""
    rho_A, EI = 60.0, 2.0e7
    uniform = {"rhoA1": rho_A, "rhoA2": rho_A, "EI1": EI, "EI2": EI, "L1": 10.7, "L2": 10.7, "L_max": 21.4,
               "L2e0": 10.7, "xP0": 1.0, "m_P": 0.0, "initial_state": 2, "zeta": 0.05, "n_modes": 4}
    period = 1 / natural_frequencies(uniform, 10.7, n=1)[0]
    dt = 4e-3
    t = np.arange(0, 5 * period, dt)
    out = simulate_reference(uniform, t, 0.0, 0.0, dt=dt)
    swing = out["u_tip"] - out["u_static"]
    peaks = [np.max(np.abs(swing[(t >= k * period) & (t < (k + 1) * period)])) for k in range(2, 5)]
    expected = math.exp(-2 * math.pi * 0.05 / math.sqrt(1 - 0.05 ** 2))
    assert peaks[1] / peaks[0] == pytest.approx(expected, rel=2e-3)
    assert peaks[2] / peaks[1] == pytest.approx(expected, rel=2e-3)
    undamped = simulate_reference({**uniform, "zeta": 0.0}, t, 0.0, 0.0, dt=dt)
    assert np.max(np.abs((undamped["u_tip"] - undamped["u_static"])[t >= 4 * period])) > 0.9 * peaks[0]
