"""The loads the boom puts on its base, from the reference's state (MODEL.md section 9).

Force summation over the real mass distribution, not EI u''(0): the constant
beam rhoA1 on [0, L1], the whole telescopic beam rhoA2 on [a, L1 + L2e] (its
overlap [a, L1] riding on the constant beam's deflection) and the mass m_P,

    F_root = int rho (g + A(x, w) + D_w u) dx + m_P (g + A(x_P, v) + D_v u|xP),  M_root: the same times x,

with D_w u = u_tt + 2 w u_xt + w^2 u_xx + (dw/dt) u_x the acceleration of the
material moving at w along the deflected boom. In the stretching-mesh basis
u = N(x; L2e) q, so at fixed x

    u_t  = N q' + v_B N_L q,                 u_xt = N' q' + v_B N'_L q,
    u_tt = N q'' + 2 v_B N_L q' + (v_B^2 N_LL + a_B N_L) q,

and on the constant beam (nodes fixed) N_L = N'_L = N_LL = 0. Every load is
then a row vector of L2e (cached per L2e) times q'', q' and q, plus the rigid
part g m_boom + a_base m_boom + alpha S_root + 2 omega (rhoA2 L2 v_B + m_P v).
Gauss quadrature with 4 points per element piece is exact: the integrands are
polynomials of degree at most 5 in x.
"""

from dataclasses import dataclass

import numpy as np

from harness.reference.hermite import LENGTH_POWER, hermite_element
from harness.reference.matrices import N_GAUSS, point_basis, stretch_derivatives
from harness.motion.kinematics import overlap_start

LOAD_KEYS = ("F_root", "M_root", "m_boom", "S_root", "J_root")


def rigid_inertia(p, L2e, x_P):
    """m_boom [kg], S_root [kg m], J_root [kg m2] of MODEL.md section 9: mass, first
    and second moment about the root of the real distribution (overlap where it is)."""
    L1, L2, tip, a = p["L1"], p["L2"], p["L1"] + L2e, overlap_start(p, L2e)
    r1, r2, m = p["rhoA1"], p["rhoA2"], p["m_P"]
    m_boom = r1 * L1 + r2 * L2 + m
    S = r1 * L1 ** 2 / 2 + r2 * (tip ** 2 - a ** 2) / 2 + m * x_P
    J = r1 * L1 ** 3 / 3 + r2 * (tip ** 3 - a ** 3) / 3 + m * x_P ** 2
    return m_boom, S, J


@dataclass(frozen=True)
class LoadRows:
    """At one L2e, rows [0] for the force and [1] for the moment (times x):
    acc . q'' is int rho u_tt's N q'' part; the telescopic material's convective
    rows are int rhoA2 (N_L + N') and int rhoA2 (N_LL + 2 N'_L + N'')."""
    acc: np.ndarray     # (2, n_dof)
    conv1: np.ndarray   # (2, n_dof): times 2 v_B on q', times a_B on q
    conv2: np.ndarray   # (2, n_dof): times v_B^2 on q


def _gauss(xa, xb):
    xi, w = np.polynomial.legendre.leggauss(N_GAUSS)
    return xa + (xb - xa) * 0.5 * (xi + 1.0), 0.5 * w * (xb - xa)


def _add(target, dofs, values):
    keep = dofs >= 0
    np.add.at(target, dofs[keep], values[keep])


def load_rows(ops, p, L2e):
    """The LoadRows of the real mass distribution at L2e."""
    mesh = ops.mesh
    n = mesh.n_dof
    acc, conv1, conv2 = np.zeros((2, n)), np.zeros((2, n)), np.zeros((2, n))
    r1, r2, L1 = p["rhoA1"], p["rhoA2"], mesh.L1
    a = overlap_start(p, L2e)
    for e in range(mesh.n_const):
        x0, x1 = mesh.x_const[e], mesh.x_const[e + 1]
        h = x1 - x0
        x, w = _gauss(x0, x1)
        N = hermite_element((x - x0) / h, h)
        for j, moment in enumerate((w, w * x)):
            _add(acc[j], mesh.dofs[e], r1 * N[0] @ moment)
        lo = max(x0, a)
        if lo < x1:   # the overlap of the telescopic beam inside this element
            x, w = _gauss(lo, x1)
            N = hermite_element((x - x0) / h, h)
            for j, moment in enumerate((w, w * x)):
                _add(acc[j], mesh.dofs[e], r2 * N[0] @ moment)
                _add(conv1[j], mesh.dofs[e], r2 * N[1] @ moment)
                _add(conv2[j], mesh.dofs[e], r2 * N[2] @ moment)
    kcol = LENGTH_POWER[:, None]
    for k in range(mesh.n_tele):
        e = mesh.n_const + k
        x0, x1 = L1 + L2e * mesh.s_tele[k], L1 + L2e * mesh.s_tele[k + 1]
        h = x1 - x0
        x, w = _gauss(x0, x1)
        N = hermite_element((x - x0) / h, h)
        N_L, N1_L, N_LL = stretch_derivatives(N[0], N[1], N[2], kcol, x - L1, L2e)
        for j, moment in enumerate((w, w * x)):
            _add(acc[j], mesh.dofs[e], r2 * N[0] @ moment)
            _add(conv1[j], mesh.dofs[e], r2 * (N_L + N[1]) @ moment)
            _add(conv2[j], mesh.dofs[e], r2 * (N_LL + 2.0 * N1_L + N[2]) @ moment)
    return LoadRows(acc, conv1, conv2)


def root_loads(ops, p, rows, drive, a_B, a, base, q, qd, qdd):
    """(F_root, M_root) of MODEL.md section 9 at one time level.

    drive: the DriveState (L2e, x_P, v_B, v); a_B, a: the drives' accelerations
    of the last step; base: BaseState; rows: load_rows at drive.L2e."""
    L2e, x_P, v_B, v = drive.L2e, drive.x_P, drive.v_B, drive.v
    m_boom, S, J = rigid_inertia(p, L2e, x_P)
    tip, a0 = p["L1"] + L2e, overlap_start(p, L2e)
    g_a = p["g"] + base.a
    F = g_a * m_boom + base.alpha * S + 2.0 * base.omega * (p["rhoA2"] * p["L2"] * v_B + p["m_P"] * v)
    M = (g_a * S + base.alpha * J
         + 2.0 * base.omega * (p["rhoA2"] * v_B * (tip ** 2 - a0 ** 2) / 2 + p["m_P"] * v * x_P))
    flexible = rows.acc @ qdd + 2.0 * v_B * (rows.conv1 @ qd) + (v_B * v_B * rows.conv2 + a_B * rows.conv1) @ q
    # the mass: D_v u = u_tt + 2 v u_xt + v^2 u_xx + a u_x at x_P
    dofs, N, N1, N2, N_L, N1_L, N_LL = point_basis(ops.mesh, L2e, x_P)
    D_v = (N @ qdd[dofs] + (2.0 * v_B * N_L + 2.0 * v * N1) @ qd[dofs]
           + (v_B * v_B * N_LL + a_B * N_L + 2.0 * v * v_B * N1_L + v * v * N2 + a * N1) @ q[dofs])
    m_P = p["m_P"]
    return F + flexible[0] + m_P * D_v, M + flexible[1] + m_P * x_P * D_v
