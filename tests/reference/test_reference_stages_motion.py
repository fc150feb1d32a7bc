"""The three-stage reference in motion (docs/model.md#more-stages): the mass crossing both joints
out and back, the axial momentum balance with each joint's impulse once, the first limit stopping
the locked stages, and a base heave. Every expected number is worked out here by hand from the
drive histories and the geometry."""

import math

import numpy as np
import pytest

from harness.paper.cases import boom_preset
from harness.reference import solver as R
from harness.reference.matrices import bending_stiffness, cholesky_banded, cholesky_solve, gravity_load
from harness.reference.mesh import displacement_dof

THREE = boom_preset("three-stage")
STAGE_MASS = (85.0 * 7.5, 55.0 * 7.2, 35.0 * 6.9)     # m_1, m_2, m_3 [kg]
M_P = 400.0
G = 9.81


def ramp(t, t0, t1, a, b):
    """a before t0, b after t1, linear between."""
    return np.where(t <= t0, a, np.where(t >= t1, b, a + (b - a) * (t - t0) / np.maximum(t1 - t0, 1e-300)))


def drives_with_slopes(t, v):
    """The commanded values at each t_k and their slopes over [t_k, t_k+1] (exact for ramps whose
    corners are on the grid)."""
    return v, np.append(np.diff(v) / np.diff(t), 0.0)


def axial_momentum(v_B, v_P, stage_P):
    """Rigid axial momentum: stage k's material at (k - 1) v_B, the mass at v_P + (k_P - 1) v_B."""
    return sum(m * k * v_B for k, m in enumerate(STAGE_MASS)) + M_P * (v_P + (stage_P - 1) * v_B)


# ------------------------------------------------------------ out over both joints and back

# Path: the tip at 13 m (L2e = 3.0, L3e = 2.5), the mass at 6.5 m on stage 1 at v_P = 2 m/s.
# v_B ramps 0 -> 0.5 over [0, 0.4] s (L2e = 3.1 at 0.4 s); the mass reaches X_1 = 7.5 at 0.5 s.
# On stage 2 it approaches X_2 = 7.5 + L2e (10.65 m at 0.5 s, moving at v_B) at v_P = 2 relative:
# 3.15 / 2 = 1.575 s, so it crosses X_2 at 2.075 s. On stage 3 it recedes from X_2 at
# v_P + v_B = 2.5 m/s: 1.3125 m at 2.6 s. Over [2.6, 3.0] s v_P ramps 2 -> -2 and v_B 0.5 -> -0.5:
# both integrate to zero, so at 3.0 s it is still 1.3125 m out, and L2e = 4.2. It comes back at
# 2.5 m/s: X_2 at 3.525 s (L2e = 3.9375), then on stage 2 at 2.5 m/s relative to the fixed X_1:
# 3.9375 / 2.5 = 1.575 s, X_1 at 5.1 s, and 0.3 s later it is at 6.9 m, L2e back at 3.0.
CROSSINGS = ((0.5, 2), (2.075, 3), (3.525, 2), (5.1, 1))
T_END, STEP, DT = 5.4, 0.02, 5e-3


@pytest.fixture(scope="module")
def out_and_back():
    t = np.round(np.arange(0.0, T_END + 1e-9, STEP), 10)
    v_B, dv_B = drives_with_slopes(t, ramp(t, 0.0, 0.4, 0.0, 0.5) + ramp(t, 2.6, 3.0, 0.0, -1.0))
    v_P, dv_P = drives_with_slopes(t, ramp(t, 2.6, 3.0, 2.0, -2.0))
    params = dict(THREE, L2e0=3.0, L3e0=2.5, xP0=6.5, dt=DT)
    out = R.simulate_reference(params, t, v_P, v_B, n_elements=4, dv_P=dv_P, dv_B=dv_B)
    return t, v_P, v_B, out


def test_the_mass_crosses_both_joints_out_and_back_when_the_geometry_says(out_and_back):
    t, _, _, out = out_and_back
    stage = out["stage_P"]
    changes = np.nonzero(np.diff(stage))[0] + 1
    assert [int(stage[i]) for i in changes] == [k for _, k in CROSSINGS]
    for i, (t_cross, _) in zip(changes, CROSSINGS):
        # the first output on the new stage is the first grid point after the crossing
        assert t_cross - DT <= t[i] <= t_cross + STEP + DT, (t[i], t_cross)
    assert out["x_P"][-1] == pytest.approx(6.9, abs=1e-9)
    assert out["L2e"][-1] == pytest.approx(3.0, abs=1e-9)
    assert out["L3e"][-1] == pytest.approx(2.5, abs=1e-9)
    assert np.allclose(out["L_tip"], 7.5 + 2 * out["L2e"] - 0.5, rtol=0, atol=1e-12)
    assert not out["at_end_stop"].any()


def test_axial_load_is_the_rate_of_axial_momentum_without_the_joint_impulses(out_and_back):
    """N_root is the mean over each communication step, so its integral is exact:
    int N_root dt = P(T) - P(0) - the impulses m_P (v_after - v_before) of the four crossings,
    each + m_P |v_B| = 200 N s here (out at v_B = 0.5; back, the step -v_B, at v_B = -0.5)."""
    t, v_P, v_B, out = out_and_back
    P0 = axial_momentum(v_B[0], v_P[0], 1)
    PT = axial_momentum(v_B[-1], v_P[-1], 1)
    impulses = 4 * M_P * 0.5
    integral = np.sum(out["N_root"][1:] * np.diff(t))
    assert integral == pytest.approx(PT - P0 - impulses, abs=1e-6)
    assert PT - P0 == pytest.approx(-(STAGE_MASS[1] + 2 * STAGE_MASS[2]) * 0.5 - M_P * 4.0, abs=1e-9)
    # the mass's own drive: int F_drive_P dt = m_P (v(T) - v(0)) less the same impulses
    assert np.sum(out["F_drive_P"][1:] * np.diff(t)) == pytest.approx(M_P * (-2.0 - 2.0) - impulses, abs=1e-6)
    # while v_B is constant the stages do not accelerate: N_root is the mass's drive alone
    steady = (t > 0.45) & (t < 2.55)
    assert np.allclose(out["N_root"][steady], out["F_drive_P"][steady], rtol=0, atol=1e-9)


@pytest.mark.parametrize("joint", [1, 2])
def test_driven_out_while_carried_back_the_mass_is_held_at_the_joint(joint):
    """v_P = 0.3 outward on the inner stage, v_B = -0.5: beyond the joint X_j the outer stage
    would carry it back faster (relative to the joint at v_P + v_B = -0.2), on the inner stage it
    moves out (at v_P = 0.3). It reaches X_j 0.1 / 0.3 s after starting 0.1 m inside and then rides
    with the joint, X_1 at rest, X_2 at v_B; when v_P turns inward it leaves on the inner stage."""
    L2e0 = 4.5
    x_joint0 = 7.5 + (joint - 1) * L2e0
    t = np.round(np.arange(0.0, 1.5 + 1e-9, 0.05), 10)
    v_P = np.where(t < 1.0 - 1e-9, 0.3, -0.3)
    out = R.simulate_reference(dict(THREE, L2e0=L2e0, xP0=x_joint0 - 0.1, dt=2e-3), t, v_P, -0.5,
                               n_elements=3)
    X_j = 7.5 + (joint - 1) * (L2e0 - 0.5 * t)
    held = (t > 0.1 / 0.3 + 0.01) & (t < 1.0)
    assert np.allclose(out["x_P"][held], X_j[held], rtol=0, atol=1e-9)
    assert set(out["stage_P"][t < 1.0]) == {joint}
    late = t > 1.05
    assert np.all(out["x_P"][late] < X_j[late] - 1e-3) and set(out["stage_P"][late]) == {joint}


# ------------------------------------------------------------ the first limit stops all stages

# (overrides, v_B, L2e where the first limit is reached, the rule)
STOPS = [
    # path L3e = L2e - 0.5: the tip 7.5 + 2 L2e - 0.5 reaches 20 m at L2e = 6.5 (before L2 = 7.2)
    (dict(L2e0=6.0, L3e0=5.5), 0.5, 6.5, "tip at L_max"),
    # with L_max out of the way stage 2 reaches L2 = 7.2 first (L3e = 6.7 < L3 = 6.9)
    (dict(L2e0=6.8, L3e0=6.3, L_max=25.0), 0.5, 7.2, "L2e at L2"),
    # L3e = L2e + 0.5: stage 3 reaches L3 = 6.9 at L2e = 6.4
    (dict(L2e0=6.0, L3e0=6.5, L_max=25.0), 0.5, 6.4, "L3e at L3"),
    # retracting on L3e = L2e - 0.5: L3e reaches L3e_min = 0.5 at L2e = 1.0
    (dict(L2e0=1.4, L3e0=0.9), -0.5, 1.0, "L3e at L3e_min"),
    # retracting on L3e = L2e + 0.5: L2e reaches L2e_min = 0.5 first
    (dict(L2e0=0.9, L3e0=1.4), -0.5, 0.5, "L2e at L2e_min"),
    # a longer stage 3 (L3 = 8): a_3 = X_2 - L3 + L3e meets a_2 = X_1 - L2 + L2e when
    # L3e = L3 - L2 = 0.8, L2e = 1.3 (before L3e_min at L2e = 1.0)
    (dict(L3=8.0, L2e0=1.7, L3e0=1.2), -0.5, 1.3, "a_3 at a_2"),
    # a longer stage 2 (L2 = 8.5): a_2 = L1 - L2 + L2e meets a_1 = 0 at L2e = 1.0
    (dict(L2=8.5, L2e0=1.4, L3e0=1.9), -0.5, 1.0, "a_2 at the root"),
]


@pytest.mark.parametrize("overrides, v_B, L2e_stop, rule", STOPS, ids=[s[3] for s in STOPS])
def test_the_first_limit_stops_the_locked_stages(overrides, v_B, L2e_stop, rule):
    t = np.round(np.arange(0.0, 1.2 + 1e-9, 0.05), 10)
    params = dict(THREE, xP0=2.0, **overrides)
    out = R.simulate_reference(params, t, 0.0, v_B, n_elements=3, dt=2e-3)
    offset = overrides["L3e0"] - overrides["L2e0"]
    t_stop = abs(L2e_stop - overrides["L2e0"]) / abs(v_B)
    before = t < t_stop - 1e-9
    assert np.allclose(out["L2e"][before], overrides["L2e0"] + v_B * t[before], rtol=0, atol=1e-12)
    after = t >= t_stop
    assert np.allclose(out["L2e"][after], L2e_stop, rtol=0, atol=1e-12), rule
    assert np.allclose(out["L3e"], out["L2e"] + offset, rtol=0, atol=1e-12)
    assert out["at_end_stop"][after].all() and not out["at_end_stop"][before].any()
    # the stop is an impulse of the drives: int N_root dt = P(T) - P(0) = -(m_2 + 2 m_3) v_B
    m_2, m_3 = params.get("rhoA2", 55.0) * params.get("L2", 7.2), 35.0 * params.get("L3", 6.9)
    assert np.sum(out["N_root"][1:] * np.diff(t)) == pytest.approx(-(m_2 + 2 * m_3) * v_B, abs=1e-6)


def test_after_the_stop_the_free_vibration_keeps_its_energy():
    """Nothing moves after the stop (the mass at rest on stage 1, zeta = 0): the vibration the
    sudden stop leaves about the static shape keeps 1/2 q'Mq' + 1/2 (q - q_s)'K(q - q_s)."""
    p = R.resolve_parameters(dict(THREE, L2e0=6.3, L3e0=5.8, xP0=2.0, dt=2e-3))
    n = 4
    run = R.start_run(None, 0.0, 0.5, n, p=p)
    for _ in range(10):
        R.advance(run, 0.05, 0.0, 0.5)        # the tip reaches 20 m at 0.4 s
    assert run.drive.extension_held and run.drive.L2e == pytest.approx(6.5, abs=1e-12)
    ops, L2e = run.ops, run.drive.L2e
    K = bending_stiffness(ops, L2e)
    q_s = cholesky_solve(cholesky_banded(K), gravity_load(ops, p, L2e, run.drive.x_P))

    def vibration_energy():
        dq = run.q - q_s
        return 0.5 * run.qd @ R.mass_matrix(ops, p, L2e, run.drive.x_P) @ run.qd + 0.5 * dq @ K @ dq

    E0 = vibration_energy()
    tip = displacement_dof(ops.mesh.tip_node)
    assert abs(run.q[tip] - q_s[tip]) > 1e-4 or E0 > 1.0     # the stop set it vibrating
    worst = 0.0
    for _ in range(20):
        R.advance(run, 0.05, 0.0, 0.5)
        worst = max(worst, abs(vibration_energy() / E0 - 1))
    assert worst < 1e-9, worst


# ------------------------------------------------------------ base heave

# The preset at rest (tip at 16 m, mass at 2 m): the table's sag 150.414 mm. Rigid inertia by hand:
# m_boom = 637.5 + 396 + 241.5 + 400 = 1675 kg; stage 2 spans [a_2, X_2] = [4.8, 12], stage 3
# [a_3, X_3] = [9.1, 16]: S_root = 85 * 7.5^2 / 2 + 55 (12^2 - 4.8^2) / 2 + 35 (16^2 - 9.1^2) / 2 + 400 * 2
# = 2390.625 + 3326.4 + 3030.825 + 800 = 9547.85 kg m.
SAG_16M = 0.150414
M_BOOM, S_ROOT = 1675.0, 9547.85


def test_a_steady_heave_acts_like_more_gravity():
    """A constant a_base from the start: the boom stays in the static state of g + a_base, and
    the root carries (g + a_base) times the rigid mass and its moment."""
    c = 2.0
    t = np.round(np.arange(0.0, 1.0 + 1e-9, 0.05), 10)
    out = R.simulate_reference(dict(THREE, dt=5e-3), t, 0.0, 0.0, n_elements=4, a_base=c)
    assert np.allclose(-out["u_tip"], SAG_16M * (G + c) / G, rtol=4e-6, atol=0)
    assert np.allclose(out["F_root"], (G + c) * M_BOOM, rtol=1e-10)
    assert np.allclose(out["M_root"], (G + c) * S_ROOT, rtol=1e-10)
    assert out["m_boom"][0] == pytest.approx(M_BOOM, rel=1e-12)
    assert out["S_root"][0] == pytest.approx(S_ROOT, rel=1e-12)


def test_a_heave_step_rings_down_onto_the_new_static_shape():
    """At rest in the static state of g, the base starts heaving at c from t_1 on: the boom
    overshoots (at most twice the static increment: a step response) and, damped, settles on
    the static shape of g + c."""
    c = 2.0
    t = np.round(np.arange(0.0, 6.0 + 1e-9, 0.02), 10)
    a_base = np.where(t > 0, c, 0.0)
    params = dict(THREE, zeta=0.2, n_modes=12, dt=5e-3)
    out = R.simulate_reference(params, t, 0.0, 0.0, n_elements=4, a_base=a_base)
    increment = SAG_16M * c / G
    sag = -out["u_tip"]
    assert sag[0] == pytest.approx(SAG_16M, rel=4e-6) and sag[1] == pytest.approx(SAG_16M, rel=4e-6)
    assert SAG_16M + increment < sag.max() <= SAG_16M + 2 * increment * (1 + 1e-3)
    assert sag[-1] == pytest.approx(SAG_16M + increment, rel=2e-4)


# ------------------------------------------------------------ loads and rates with moving joints

def _transverse_momentum(run):
    """int rho (u_t + w u_x) dx + m_P (u_t + v u_x)|xP relative to the base, from the state: on each
    element the velocity at fixed x is u_t = N q' + v_B N_s q, with N_s the shape functions' rate
    at fixed x (zero on the constant beam; on the segment of stage k the nodes at X_(k-1) + L_ke s
    move at (k - 2 + s) v_B, so N_s = -(k - 2 + s) N' plus the growth of the slope shape functions),
    and every stage's material present there counts at its own speed (k - 1) v_B: the element's own
    stage and the hidden parts [a_k, X_(k-1)] of the stages beyond it. Cubics of x times x-linear
    weights: 4 Gauss points per piece are exact."""
    from harness.motion import stages
    from harness.reference.hermite import hermite_element
    from harness.reference.matrices import point_basis
    from harness.reference.mesh import node_positions
    p, d, mesh = run.p, run.drive, run.ops.mesh
    X = stages.joints(p, d.L2e)
    a = (0.0,) + stages.hidden_starts(p, d.L2e)
    xi, wg = np.polynomial.legendre.leggauss(4)
    xi, wg = (xi + 1) / 2, wg / 2
    nodes = node_positions(mesh, d.L2e)
    N_stages = len(X)
    P = 0.0
    for e in range(mesh.n_elements):
        x0, x1 = nodes[e], nodes[e + 1]
        own = 1 + sum(1 for j in range(N_stages - 1) if x0 >= X[j] - 1e-12)      # stage of the element
        dofs = mesh.dofs[e]
        keep = dofs >= 0
        q, qd = np.zeros(4), np.zeros(4)
        q[keep], qd[keep] = run.q[dofs[keep]], run.qd[dofs[keep]]
        pieces = [(x0, x1, own)] + [(max(x0, a[k - 1]), x1, k) for k in range(own + 1, N_stages + 1)
                                    if a[k - 1] < x1]
        h = x1 - x0
        for lo, hi, k in pieces:
            x = lo + (hi - lo) * xi
            s_local = (x - x0) / h
            N = hermite_element(s_local, h)
            u_t = qd @ N[0]
            if own >= 2:
                length = X[own - 1] - X[own - 2]
                sigma = (x - X[own - 2]) / length
                growth = np.array([0.0, 1.0, 0.0, 1.0])[:, None] * N[0] / length
                u_t = u_t + d.v_B * (q @ (growth - (own - 2 + sigma) * N[1]))
            rho = p["rhoA1"] if k == 1 else p[f"rhoA{k}"]
            P += rho * ((hi - lo) * wg) @ (u_t + (k - 1) * d.v_B * (q @ N[1]))
    dofs, N, N1, _, N_L = point_basis(mesh, d.L2e, d.x_P)[:5]
    return P + p["m_P"] * (N @ run.qd[dofs] + (d.v_B * N_L + d.v * N1) @ run.q[dofs])


def test_the_force_on_the_base_is_the_weight_plus_the_momentum_rate():
    """F_root - (g + a_base) m_boom = dP/dt with the stages extending, the mass on stage 3 and the
    base heaving (3 Hz, 1 m/s2); stage 3's hidden part [6.1, 10.5] lies across the constant beam
    and the moving segment of stage 2. Newmark's trapezoid in q' makes the central difference of P
    over a step meet the mean of the two loads up to the moving basis's O(h^2)."""
    from harness.motion.base import BaseState
    h, steps = 1e-3, 150
    run = R.start_run(dict(THREE, L2e0=3.0, L3e0=2.5, xP0=11.5), 1.5, 0.5, 4)
    assert R.outputs(run)["stage_P"] == 3
    momenta, flexible = [_transverse_momentum(run)], [R.outputs(run)["F_root"] - G * M_BOOM]
    for k in range(steps):
        a_base = math.sin(2 * math.pi * 3 * k * h)
        R.advance(run, h, 1.5, 0.5, base_in=BaseState(a=a_base))
        o = R.outputs(run)
        momenta.append(_transverse_momentum(run))
        flexible.append(o["F_root"] - o["m_boom"] * (G + a_base))
    assert R.outputs(run)["stage_P"] == 3
    rate = np.diff(momenta) / h
    mean = 0.5 * (np.array(flexible[1:]) + np.array(flexible[:-1]))
    assert np.max(np.abs(mean)) > 500.0
    assert np.max(np.abs(rate - mean)) < 1e-4 * np.max(np.abs(mean))


def test_the_moving_static_start_is_the_rate_of_the_static_shape():
    """q'0 = d/dt K_bend^-1 F along the drives (L2e' = v_B, x_P' = v) with a held base load, three
    stages, the mass on stage 3: against central differences of the static solution."""
    from harness.motion.base import BaseState
    from harness.reference.matrices import static_deflection_rate
    p = R.resolve_parameters(dict(THREE, L2e0=3.0, L3e0=2.5, xP0=11.5))
    ops = R.make_operators(p, 4)
    base = BaseState(a=0.7, omega=0.2, alpha=0.3)
    L2e, x, v_B, v, d = 3.3, 12.0, 0.5, 1.5 + 2 * 0.5, 1e-5
    qs, rate = static_deflection_rate(ops, p, L2e, x, v_B, v, base)
    fd = (static_deflection_rate(ops, p, L2e + d * v_B, x + d * v, v_B, v, base)[0]
          - static_deflection_rate(ops, p, L2e - d * v_B, x - d * v, v_B, v, base)[0]) / (2 * d)
    assert np.abs(rate).max() > 1e-3
    assert np.allclose(rate, fd, rtol=0, atol=1e-6 * np.abs(rate).max())
