"""The loads the boom puts on its base, from the reference's state (docs/model.md#base-coupling).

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

from harness.motion import stages
from harness.reference.hermite import LENGTH_POWER, hermite_reference
from harness.reference.matrices import N_GAUSS, point_basis, stretch_derivatives, unit_gauss
from harness.reference.mesh import mesh_joints, node_positions, segment_lengths

LOAD_KEYS = ("F_root", "M_root", "m_boom", "S_root", "J_root")
AXIAL_KEYS = ("N_root", "F_drive_P", "F_drive_B")


def _stages(p, L2e):
    """(k, rhoA_k, L_k, a_k, X_k) of every telescopic stage: it spans [a_k, X_k]."""
    geo = stages.geometry(p)
    X, a = geo.joints(L2e), geo.hidden_starts(L2e)
    return [(k, geo.rhoA[k - 2], geo.lengths[k - 1], a[k - 2], X[k - 1]) for k in range(2, geo.n + 1)]


def rigid_inertia(p, L2e, x_P):
    """m_boom [kg], S_root [kg m], J_root [kg m2] of docs/model.md#base-coupling: mass, first
    and second moment about the root of the real distribution (overlaps where they are;
    every stage k over [a_k, X_k], docs/model.md#more-stages)."""
    L1, r1, m = p["L1"], p["rhoA1"], p["m_P"]
    m_boom, S, J = r1 * L1, r1 * L1 ** 2 / 2, r1 * L1 ** 3 / 3
    for _, rho, L, a, tip in _stages(p, L2e):
        m_boom = m_boom + rho * L
        S = S + rho * (tip ** 2 - a ** 2) / 2
        J = J + rho * (tip ** 3 - a ** 3) / 3
    return m_boom + m, S + m * x_P, J + m * x_P ** 2


@dataclass(frozen=True)
class LoadRows:
    """At one L2e, rows [0] for the force and [1] for the moment (times x):
    acc . q'' is int rho u_tt's N q'' part; the telescopic material's convective
    rows are int rhoA2 (N_L + N') and int rhoA2 (N_LL + 2 N'_L + N'')."""
    acc: np.ndarray     # (2, n_dof)
    conv1: np.ndarray   # (2, n_dof): times 2 v_B on q', times a_B on q
    conv2: np.ndarray   # (2, n_dof): times v_B^2 on q


def _hermite_on(mesh_x0, h, x):
    """Shape functions and x-derivatives 0..2 at points x (n_el, n_q) of elements starting at
    mesh_x0 with lengths h (n_el,): array (3, 4, n_el, n_q)."""
    ref = hermite_reference((x - mesh_x0[:, None]) / h[:, None])[:3]          # (3, 4, ne, nq)
    power = LENGTH_POWER[None, :, None] - np.arange(3)[:, None, None]          # (3, 4, 1)
    return ref * h[None, None, :, None] ** power[..., None]


# on [0, 1], once: the rows of a moving L2e are integrated again at every output
_GAUSS_XI, _GAUSS_W = unit_gauss(N_GAUSS)


def _gauss(lo, hi):
    """Gauss points and weights on the intervals [lo_e, hi_e]: (n_el, N_GAUSS) each."""
    length = (hi - lo)[:, None]
    return lo[:, None] + length * _GAUSS_XI[None, :], length * _GAUSS_W[None, :]


def _integrate(target, dofs, values, weights):
    """target[dofs] += sum over points of values (4, ne, nq) * weights (ne, nq)."""
    local = np.einsum("fen,en->ef", values, weights)          # (ne, 4)
    keep = dofs >= 0
    np.add.at(target, dofs[keep], local[keep])


def _kinds(N, N1, N2, N_L, N1_L, N_LL, m):
    """The rows' integrands for material moving at w = m v_B over shape functions with
    stretch derivatives N_L, ...: N, N_L + m N', N_LL + 2 m N'_L + m^2 N'' (module docstring)."""
    return N, N_L + m * N1, N_LL + (2.0 * m) * N1_L + (m * m) * N2


@dataclass(frozen=True)
class _FixedRows:
    """The parts of the rows that do not move with L2e: the constant beam's own material and
    each stage's own exposed part at L_ke = 1 (in s), scaled per L2e as the operators are."""
    const: np.ndarray       # (2, n): int rhoA1 N (1, x) over [0, L1]
    tele: tuple             # per stage 2..N, (3 kinds, 2 moments s^0, s^1, n) at L = 1:
                            # N, N_L + m N', N_LL + 2 m N'_L + m^2 N'' (m = k - 1)


def _fixed_rows(ops, p):
    memo = ops.mesh.point_memo
    mesh = ops.mesh
    rhos = tuple(stages.stage_value(p, "rhoA", k) for k in range(2, mesh.n_stages + 1))
    key = ("load_rows", p["rhoA1"]) + rhos
    if memo.get("fixed_rows_key") == key:
        return memo["fixed_rows"]
    n = mesh.n_dof
    x0, x1 = mesh.x_const[:-1], mesh.x_const[1:]
    x, w = _gauss(x0, x1)
    N = _hermite_on(x0, x1 - x0, x)
    const = np.zeros((2, n))
    dofs = mesh.dofs[:mesh.n_const]
    for j, moment in enumerate((w, w * x)):
        _integrate(const[j], dofs, p["rhoA1"] * N[0], moment)
    k = LENGTH_POWER[:, None, None]
    tele_rows = []
    for seg, (s_ref, rho) in enumerate(zip(mesh.segments, rhos)):
        s0, s1 = s_ref[:-1], s_ref[1:]
        s, ws = _gauss(s0, s1)
        H = _hermite_on(s0, s1 - s0, s)
        N_L, N1_L, N_LL = stretch_derivatives(H[0], H[1], H[2], k, s + seg, 1.0)
        kinds = _kinds(H[0], H[1], H[2], N_L, N1_L, N_LL, stages.material_speed_factor(seg + 2))
        tele = np.zeros((3, 2, n))
        dofs = mesh.dofs[mesh.segment_start[seg]:mesh.segment_start[seg + 1]]
        for i, values in enumerate(kinds):
            for j, moment in enumerate((ws, ws * s)):
                _integrate(tele[i, j], dofs, rho * values, moment)
        tele_rows.append(tele)
    rows = _FixedRows(const, tuple(tele_rows))
    memo["fixed_rows_key"], memo["fixed_rows"] = key, rows
    return rows


def load_rows(ops, p, L2e):
    """The LoadRows of the real mass distribution at L2e.

    Each stage's exposed part is the L = 1 integral scaled: at fixed s = (x - X_(k-1)) / L_ke
    the slope DOFs' shape functions carry L_ke^k, and the kinds scale as L_ke^k,
    L_ke^(k-1), L_ke^(k-2) (matrices.stretch_derivatives), times dx = L_ke ds; x = X_(k-1) + L_ke s.
    The hidden part [a_k, X_(k-1)] of stage k cuts the elements behind its joint where a_k falls
    and is integrated there, with stage k's material speed over those elements' own basis."""
    mesh = ops.mesh
    fixed = _fixed_rows(ops, p)
    X = mesh_joints(mesh, L2e)
    acc, conv1, conv2 = fixed.const.copy(), np.zeros_like(fixed.const), np.zeros_like(fixed.const)
    for seg, L in zip(ops.segments, segment_lengths(mesh, L2e)):
        d = L ** seg.length_power
        for row, kind, power in ((acc, 0, 1), (conv1, 1, 0), (conv2, 2, -1)):
            scale = d * L ** power
            base, first = fixed.tele[seg.j][kind]
            row[0] += scale * base
            row[1] += scale * (X[seg.j] * base + L * first)
    starts = stages.hidden_starts(p, L2e)
    for k in range(2, mesh.n_stages + 1):
        _hidden_rows((acc, conv1, conv2), ops, p, L2e, k, starts[k - 2])
    return LoadRows(acc, conv1, conv2)


def _constant_beam_rows(rows, ops, rho, m, elements, a):
    """Add material rho moving at m v_B over [max(x0_e, a), x1_e] of the constant beam's elements
    to the rows (fixed nodes: _kinds without the stretch terms), all kinds and moments at once."""
    mesh = ops.mesh
    x0, x1 = mesh.x_const[:-1][elements], mesh.x_const[1:][elements]
    x, w = _gauss(np.maximum(x0, a), x1)
    N = _hermite_on(x0, x1 - x0, x)                                   # (3 orders, 4, ne, nq)
    kinds = N * (rho * np.array([1.0, m, m * m]))[:, None, None, None]   # N, m N', m^2 N''
    local = np.einsum("kfen,jen->kjef", kinds, np.stack([w, w * x]))  # (3 kinds, 2 moments, ne, 4)
    dofs = mesh.dofs[:mesh.n_const][elements]
    keep = dofs >= 0
    stacked = np.zeros((3, 2, mesh.n_dof))
    np.add.at(stacked, (slice(None), slice(None), dofs[keep]), local[:, :, keep])
    for row, part in zip(rows, stacked):
        row += part


def _whole_elements_behind(ops, rho, m):
    """[e]: the rows (3 kinds, 2 moments, n) of material rho moving at m v_B over the constant
    beam's elements e, e + 1, ... to the joint, for e = 0 .. n_const (kept per mesh)."""
    memo = ops.mesh.point_memo.setdefault("whole_elements_behind", {})
    if (rho, m) not in memo:
        n_const, n = ops.mesh.n_const, ops.mesh.n_dof
        behind = np.zeros((n_const + 1, 3, 2, n))
        for e in reversed(range(n_const)):
            rows = np.zeros((3, 2, n))
            _constant_beam_rows(rows, ops, rho, m, [e], -np.inf)
            behind[e] = behind[e + 1] + rows
        memo[(rho, m)] = behind
    return memo[(rho, m)]


def _hidden_rows(rows, ops, p, L2e, k, a):
    """Add stage k's hidden part [a, X_(k-1)] (material at (k - 1) v_B) to the rows, element by
    element of the boom behind the joint X_(k-1): the constant beam's (fixed nodes: no stretch
    terms) and the exposed parts of stages 2..k-1 (their own stretch derivatives)."""
    mesh = ops.mesh
    rho, m = stages.stage_value(p, "rhoA", k), stages.material_speed_factor(k)
    x1 = mesh.x_const[1:]
    cut = x1 > a
    if np.any(cut):
        # the element a falls in from a on, and the whole elements after it (fixed: summed once)
        first = int(np.argmax(cut))
        _constant_beam_rows(rows, ops, rho, m, [first], a)
        for row, whole in zip(rows, _whole_elements_behind(ops, rho, m)[first + 1]):
            row += whole
    if k <= 2:
        return
    nodes = node_positions(mesh, L2e)
    X, lengths = mesh_joints(mesh, L2e), segment_lengths(mesh, L2e)
    kp = LENGTH_POWER[:, None, None]
    for seg in range(k - 2):        # the exposed parts of stages 2..k-1
        first, last = mesh.segment_start[seg], mesh.segment_start[seg + 1]
        x0, x1 = nodes[first:last], nodes[first + 1:last + 1]
        cut = x1 > a
        if not np.any(cut):
            continue
        x, w = _gauss(np.maximum(x0[cut], a), x1[cut])
        N = _hermite_on(x0[cut], (x1 - x0)[cut], x)
        r = (x - X[seg]) + seg * lengths[seg]
        N_L, N1_L, N_LL = stretch_derivatives(N[0], N[1], N[2], kp, r, lengths[seg])
        dofs = mesh.dofs[first:last][cut]
        for j, moment in enumerate((w, w * x)):
            for row, values in zip(rows, _kinds(N[0], N[1], N[2], N_L, N1_L, N_LL, m)):
                _integrate(row[j], dofs, rho * values, moment)


def axial_loads(p, drive, a_B, a_P, base):
    """(N_root, F_drive_P, F_drive_B) of docs/model.md#axial-load at one time level.

    Body by body, the way the contract says they agree: the mass's balance gives
    its drive's force, the telescopic beam's (with the mass's drive reacting on
    it while the mass rides there) the extension drive's, and the constant
    beam's plus both reactions on it the root's. Each body feels
    ax_base + g sin(theta_base) and the centripetal -omega_base^2 x at its centre
    of mass. a_P: the slope of the mass's drive velocity v_P; the step of its
    ground speed at the joint is an impulse and not part of it."""
    L1, m_P = p["L1"], p["m_P"]
    along = base.ax + p["g"] * np.sin(base.theta)
    w2 = base.omega ** 2
    geo = stages.geometry(p)
    X = geo.joints(drive.L2e)
    stage_P = stages.stage_at(X, drive.x_P)
    riding = stage_P > 1
    # the mass accelerates at a_P + (k_P - 1) a_B on its stage k_P (docs/model.md#more-stages)
    F_P = m_P * (along - w2 * drive.x_P + a_P + (stages.material_speed_factor(stage_P) * a_B if riding else 0.0))
    F_B = 0.0
    for k in range(2, geo.n + 1):
        # stage k's mass at its centre X_k - L_k / 2, accelerating at (k - 1) a_B
        rho, L, tip = geo.rhoA[k - 2], geo.lengths[k - 1], X[k - 1]
        F_B = F_B + rho * L * (along - w2 * (tip - L / 2) + stages.material_speed_factor(k) * a_B)
    F_B = F_B + (F_P if riding else 0.0)
    m_1 = p["rhoA1"] * L1
    N = m_1 * (along - w2 * L1 / 2) + F_B + (0.0 if riding else F_P)
    return float(N), float(F_P), float(F_B)


def root_loads(ops, p, rows, drive, a_B, a, base, q, qd, qdd):
    """(F_root, M_root) of docs/model.md#base-coupling at one time level.

    drive: the DriveState (L2e, x_P, v_B, v); a_B, a: the drives' accelerations
    of the last step; base: BaseState; rows: load_rows at drive.L2e."""
    L2e, x_P, v_B, v = drive.L2e, drive.x_P, drive.v_B, drive.v
    m_boom, S, J = rigid_inertia(p, L2e, x_P)
    g_a = p["g"] + base.a
    # the Coriolis part: stage k's momentum along the boom, rhoA_k L_k (k - 1) v_B, and its moment
    momentum, moment = 0.0, 0.0
    for k, rho, L, a0, tip in _stages(p, L2e):
        w = stages.material_speed_factor(k) * v_B
        momentum = momentum + rho * L * w
        moment = moment + rho * w * (tip ** 2 - a0 ** 2) / 2
    F = g_a * m_boom + base.alpha * S + 2.0 * base.omega * (momentum + p["m_P"] * v)
    M = (g_a * S + base.alpha * J
         + 2.0 * base.omega * (moment + p["m_P"] * v * x_P))
    flexible = rows.acc @ qdd + 2.0 * v_B * (rows.conv1 @ qd) + (v_B * v_B * rows.conv2 + a_B * rows.conv1) @ q
    # the mass: D_v u = u_tt + 2 v u_xt + v^2 u_xx + a u_x at x_P
    dofs, N, N1, N2, N_L, N1_L, N_LL = point_basis(ops.mesh, L2e, x_P)
    D_v = (N @ qdd[dofs] + (2.0 * v_B * N_L + 2.0 * v * N1) @ qd[dofs]
           + (v_B * v_B * N_LL + a_B * N_L + 2.0 * v * v_B * N1_L + v * v * N2 + a * N1) @ q[dofs])
    m_P = p["m_P"]
    return F + flexible[0] + m_P * D_v, M + flexible[1] + m_P * x_P * D_v
