"""M, C, K, F of docs/model.md#galerkin with Hermite finite elements as the basis U.

The exposed telescopic part is meshed on a grid that stretches with L2e, so
the basis depends on L2e at fixed x and the time-dependent terms follow from
the shape functions: U_t = U_L v_B, U_tt = U_LL v_B^2 + U_L a_B. For an
element shape function N = h^k H(xi) (k = 1 for a slope DOF, h = L2e ds) and
r = x - L1, differentiating at fixed x gives (for the m-th x-derivative,
k -> k - m)

    N_L  = (k N - r N') / L2e
    N'_L = ((k - 1) N' - r N'') / L2e
    N_LL = ((k - 1) k N - 2 (k - 1) r N' + r^2 N'') / L2e^2

On the constant beam the nodes do not move, so U_L = U_LL = 0 there, and the
m_e point terms in C and K (at x = L1, r = 0) vanish in this basis.

Every telescopic integral is a fixed matrix times a power of L2e once the
slope DOFs are scaled by L2e: they are computed once at L2e = 1 (in the
reference coordinate s) and scaled per step.
"""

from dataclasses import dataclass
import functools

import numpy as np
import scipy.linalg
import scipy.linalg.lapack

from harness.reference.hermite import LENGTH_POWER, hermite_element, hermite_reference
from harness.motion import stages
from harness.motion.base import AT_REST
from harness.reference.mesh import (displacement_dof, locate, mesh_joints, node_positions, segment_frame,
                                    segment_lengths, segment_of_element)

# 4 Gauss points integrate degree 7 exactly: every product of the basis and
# its stretch derivatives here is at most degree 6.
N_GAUSS = 4

# docs/model.md#galerkin: formulation 1 is the projection of Eq. 7; formulation 2
# carries the paper's printed factors (Eq. 15-16): 4 v_B instead of 2 v_B in
# C, 4 v_B^2 U'' and 4 v_B U'_t in K, and (v + v_B) for v in the mass terms on
# the telescopic beam.
FACTORS = {
    1: {"C_convective": 2.0, "K_coriolis": 2.0, "K_centripetal": 1.0, "mass_speed_adds_vB": False},
    2: {"C_convective": 4.0, "K_coriolis": 4.0, "K_centripetal": 4.0, "mass_speed_adds_vB": True},
}


def stretch_derivatives(N, N1, N2, k, r, L2e):
    """(N_L, N'_L, N_LL) at fixed x of shape functions h^k H(xi) on the stretching grid."""
    N_L = (k * N - r * N1) / L2e
    N1_L = ((k - 1) * N1 - r * N2) / L2e
    N_LL = ((k - 1) * k * N - 2 * (k - 1) * r * N1 + r * r * N2) / L2e ** 2
    return N_L, N1_L, N_LL


@dataclass(frozen=True)
class Segment:
    """The L2e-independent blocks of one telescopic stage's exposed part (stage k = j + 2),
    computed at L_ke = 1 with slope DOFs unscaled; multiply by outer(d, d),
    d = L_ke**length_power, and the power of L_ke noted. At L_ke = 1 the constant
    r of the stretch derivatives is s + c (mesh.segment_frame)."""
    j: int
    length_power: np.ndarray  # 1 for slope DOFs of the segment's nodes (its start joint included)
    A_tele: np.ndarray      # int rhoA U U^T            * L
    B_L: np.ndarray         # int rhoA U U_L^T          * 1
    B_LL: np.ndarray        # int rhoA U U_LL^T         / L
    B_x: np.ndarray         # int rhoA U U'^T           * 1
    B_xL: np.ndarray        # int rhoA U U'_L^T         / L
    B_xx: np.ndarray        # int rhoA U U''^T          / L
    K_tele: np.ndarray      # int EI U'' U''^T          / L^3
    F_tele: np.ndarray      # int rhoA U                * L (times d)
    F_tele_s: np.ndarray    # int rhoA s U              * L (times d); x = X_(k-1) + L s

    @property
    def material(self):
        """Stage k's material moves at (k - 1) v_B (docs/model.md#more-stages)."""
        return stages.material_speed_factor(self.j + 2)


@dataclass(frozen=True)
class Operators:
    """The L2e-independent building blocks of the matrices on one mesh."""
    mesh: object
    M_const: np.ndarray     # int_0^L1 rhoA1 U U^T
    K_const: np.ndarray     # int_0^L1 EI1 U'' U''^T
    F_const: np.ndarray     # int_0^L1 rhoA1 U
    F_const_x: np.ndarray   # int_0^L1 rhoA1 x U (the base's pitch acceleration, docs/model.md#base-coupling)
    segments: tuple         # one Segment per telescopic stage, 2..N


def _scatter(target, dofs, local):
    keep = dofs >= 0
    d = dofs[keep]
    if local.ndim == 1:
        np.add.at(target, d, local[keep])
    else:
        target[np.ix_(d, d)] += local[np.ix_(keep, keep)]


def unit_gauss(n):
    """Gauss-Legendre points and weights on [0, 1]."""
    xi, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (xi + 1.0), 0.5 * w


def build_operators(p, mesh):
    """Quadrature of every L2e-independent integral on the mesh (once per run)."""
    n = mesh.n_dof
    xi, w = unit_gauss(N_GAUSS)
    dofs = mesh.dofs
    zeros = lambda: np.zeros((n, n))
    M1, K1, F1, F1x = zeros(), zeros(), np.zeros(n), np.zeros(n)
    kcol = LENGTH_POWER[:, None]
    for e in range(mesh.n_const):
        h = mesh.x_const[e + 1] - mesh.x_const[e]
        N = hermite_element(xi, h)
        wq = w * h
        _scatter(M1, dofs[e], p["rhoA1"] * (N[0] * wq) @ N[0].T)
        _scatter(K1, dofs[e], p["EI1"] * (N[2] * wq) @ N[2].T)
        _scatter(F1, dofs[e], p["rhoA1"] * N[0] @ wq)
        _scatter(F1x, dofs[e], p["rhoA1"] * N[0] @ (wq * (mesh.x_const[e] + h * xi)))
    segments = []
    for j, s_ref in enumerate(mesh.segments):
        stage = j + 2
        rho, EI = stages.stage_value(p, "rhoA", stage), stages.stage_value(p, "EI", stage)
        A, BL, BLL, Bx, BxL, Bxx, K2, F2 = zeros(), zeros(), zeros(), zeros(), zeros(), zeros(), zeros(), np.zeros(n)
        F2s = np.zeros(n)
        for k in range(len(s_ref) - 1):
            e = mesh.segment_start[j] + k
            sa, ds = s_ref[k], s_ref[k + 1] - s_ref[k]
            N = hermite_element(xi, ds)     # derivatives with respect to s at L = 1
            s = sa + ds * xi                # r = s + c at L = 1 (mesh.segment_frame)
            N_L, N1_L, N_LL = stretch_derivatives(N[0], N[1], N[2], kcol, s + j, 1.0)
            wq = w * ds
            Nw = N[0] * wq
            _scatter(A, dofs[e], rho * Nw @ N[0].T)
            _scatter(BL, dofs[e], rho * Nw @ N_L.T)
            _scatter(BLL, dofs[e], rho * Nw @ N_LL.T)
            _scatter(Bx, dofs[e], rho * Nw @ N[1].T)
            _scatter(BxL, dofs[e], rho * Nw @ N1_L.T)
            _scatter(Bxx, dofs[e], rho * Nw @ N[2].T)
            _scatter(K2, dofs[e], EI * (N[2] * wq) @ N[2].T)
            _scatter(F2, dofs[e], rho * N[0] @ wq)
            _scatter(F2s, dofs[e], rho * N[0] @ (wq * s))
        power = np.zeros(n)
        for node in range(mesh.segment_start[j], mesh.segment_start[j + 1] + 1):
            power[displacement_dof(node) + 1] = 1.0
        segments.append(Segment(j, power, A, BL, BLL, Bx, BxL, Bxx, K2, F2, F2s))
    return Operators(mesh, M1, K1, F1, F1x, tuple(segments))


def point_basis(mesh, L2e, x):
    """Free DOFs and basis values at a point: (dofs, N, N', N'', N_L, N'_L, N_LL).

    On the constant beam (x <= L1) the stretch derivatives are zero. The last
    point is remembered: a step evaluates the same (L2e, x_P) several times."""
    key = (L2e, x)
    memo = mesh.point_memo
    if memo.get("key") == key:
        return memo["value"]
    value = _point_basis(mesh, L2e, x)
    for array in value:
        array.flags.writeable = False    # shared through the memo
    memo["key"], memo["value"] = key, value
    return value


def _point_basis(mesh, L2e, x):
    e, xi, h = locate(mesh, x, L2e)
    # the four cubics and their x-derivatives (fe_hermite, written out for a scalar)
    x2, x3 = xi * xi, xi * xi * xi
    N = np.array([1 - 3 * x2 + 2 * x3, h * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, h * (x3 - x2)])
    N1 = np.array([(6 * x2 - 6 * xi) / h, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / h, 3 * x2 - 2 * xi])
    N2 = np.array([(12 * xi - 6) / (h * h), (6 * xi - 4) / h, (6 - 12 * xi) / (h * h), (6 * xi - 2) / h])
    dofs = mesh.dofs[e]
    if e == 0:   # root element: w, w' of the clamped node are not DOFs
        dofs, N, N1, N2, k = dofs[2:], N[2:], N1[2:], N2[2:], LENGTH_POWER[2:]
    else:
        k = LENGTH_POWER
    if e >= mesh.n_const:
        start, length, c = segment_frame(mesh, segment_of_element(mesh, e), L2e)
        N_L, N1_L, N_LL = stretch_derivatives(N, N1, N2, k, (x - start) + c * length, length)
    else:
        N_L = N1_L = N_LL = np.zeros_like(N)
    return dofs, N, N1, N2, N_L, N1_L, N_LL


def _scale(seg, length):
    d = length ** seg.length_power
    return d, np.outer(d, d)


def _segment_scales(ops, L2e):
    """(segment, L_ke, d, outer(d, d)) for every telescopic stage (the last L2e's are kept:
    a step evaluates them in every matrix and load)."""
    memo = ops.mesh.point_memo
    if memo.get("scales_L2e") == L2e:
        return memo["scales"]
    out = []
    for seg, length in zip(ops.segments, segment_lengths(ops.mesh, L2e)):
        d, S = _scale(seg, length)
        d.flags.writeable = S.flags.writeable = False
        out.append((seg, length, d, S))
    memo["scales_L2e"], memo["scales"] = L2e, out
    return out


def _lumped(p, L2e, rates=False):
    """The lumped masses m_e,k (or their rates d/dL2e) at L2e. The last ones are kept for the
    same parameter set (the same dict: a resolved parameter set is not changed in place)."""
    memo = _LUMPED.setdefault(rates, {})
    if memo.get("p") is not p or memo.get("L2e") != L2e:
        memo.update(p=p, L2e=L2e, value=(stages.lumped_mass_rates if rates else stages.lumped_masses)(p, L2e))
    return memo["value"]


_LUMPED = {}


def _summed(terms):
    """The sum of the terms, the first one as it is (at N = 2 the one segment's term exactly)."""
    total = None
    for term in terms:
        total = term if total is None else total + term
    return total


def _add_lumped(target, ops, p, L2e, factors=None):
    """Each stage's hidden part m_e,k on the value DOF of its joint node, times factors[k-2]."""
    for i, (dof, m_e) in enumerate(zip(ops.mesh.joint_dofs, _lumped(p, L2e))):
        if target.ndim == 2:
            target[dof, dof] += m_e
        else:
            target[dof] += m_e if factors is None else m_e * factors[i]


def bending_stiffness(ops, L2e):
    """K_bend = int EI U'' U''^T (the part that sets statics and frequencies)."""
    return ops.K_const + _summed(S * seg.K_tele / L ** 3 for seg, L, _, S in _segment_scales(ops, L2e))


def mass_matrix(ops, p, L2e, x_P=None):
    """M with every m_e,k at its joint and, when x_P is given, m_P at x_P.

    Each m_e,k rides on its joint, a node of this mesh that moves with the joint: the
    point terms of a moving mass there (U_t + c U', ...) vanish, so it enters M and F only."""
    M = ops.M_const + _summed(S * seg.A_tele * L for seg, L, _, S in _segment_scales(ops, L2e))
    _add_lumped(M, ops, p, L2e)
    if x_P is not None:
        dofs, N = point_basis(ops.mesh, L2e, x_P)[:2]
        M[np.ix_(dofs, dofs)] += p["m_P"] * np.outer(N, N)
    return M


def gravity_load(ops, p, L2e, x_P=None):
    """F = -g (int rhoA U + sum_k m_e,k U(X_(k-1)) + m_P U(x_P)); m_P only when x_P is given."""
    # d = L^k as _scale has it, without the outer(d, d) the matrices need (every step calls this)
    F = ops.F_const + _summed(L * L ** seg.length_power * seg.F_tele
                              for seg, L in zip(ops.segments, segment_lengths(ops.mesh, L2e)))
    _add_lumped(F, ops, p, L2e)
    if x_P is not None:
        dofs, N = point_basis(ops.mesh, L2e, x_P)[:2]
        F[dofs] += p["m_P"] * N
    return -p["g"] * F


def _add_lumped_rates(target, ops, p, L2e, scale, factors):
    """target[joint] += scale * (d m_e,k / dL2e) * factors[k-2] on each stage's joint."""
    for node, rate, factor in zip(ops.mesh.joint_nodes, _lumped(p, L2e, rates=True), factors):
        target[displacement_dof(node)] += scale * rate * factor


def static_deflection_rate(ops, p, L2e, x_P, v_B, v, base=None):
    """q_s = K_bend^-1 F of the configuration (L2e, x_P) and its time derivative
    when L2e and x_P move at v_B and v: dq_s/dt = K_bend^-1 (dF/dt - dK_bend/dt q_s).

    u = U q_s with this rate is the static deflection field following the
    configuration, a physical velocity field independent of the basis (unlike
    q' = 0 when v_B != 0, see start_run). With a base motion (held) F includes its load.
    Every L_ke moves at v_B (synchronous telescoping, docs/model.md#more-stages)."""
    Kb = bending_stiffness(ops, L2e)
    factor = cholesky_banded(Kb)
    F = gravity_load(ops, p, L2e, x_P)
    if base is not None:
        F = F + base_load(ops, p, L2e, x_P, v_B, v, base)
    qs = cholesky_solve(factor, F)
    scales = _segment_scales(ops, L2e)
    # entries scale as L^(k_i + k_j - 3)
    dK_dL = _summed(S * seg.K_tele * ((seg.length_power[:, None] + seg.length_power[None, :] - 3.0) / L ** 4)
                    for seg, L, _, S in scales)
    dF_dL = _summed((1.0 + seg.length_power) * d * seg.F_tele for seg, L, d, _ in scales)   # d/dL of L * L^k
    for node, rate in zip(ops.mesh.joint_nodes, _lumped(p, L2e, rates=True)):
        dF_dL[displacement_dof(node)] += rate
    dofs, N, N1, N2, N_L = point_basis(ops.mesh, L2e, x_P)[:5]
    dF_dL[dofs] += p["m_P"] * N_L
    dF_dt = -p["g"] * v_B * dF_dL
    dF_dt[dofs] -= p["g"] * p["m_P"] * v * N1
    if base is not None:
        dF_dt += base_load_rate(ops, p, L2e, x_P, v_B, v, base)
    return qs, cholesky_solve(factor, dF_dt - v_B * (dK_dL @ qs))


def system_matrices(ops, p, L2e, x_P, v_B, a_B, v, a, formulation=1, base=None):
    """M, C, K, F of docs/model.md#galerkin at one time level.

    v, a: ground speed and acceleration of the mass; v_B, a_B: of the
    extension. formulation 1 = consistent, 2 = as printed in the paper (two stages only).
    base: the base's motion (a BaseState; None = at rest), which adds to F
    only (docs/model.md#base-coupling), with the mass's real speed v in either formulation.
    Segment k's material moves at w = m v_B, m = k - 1, and accelerates at m a_B
    (docs/model.md#more-stages); the stretch terms U_t = U_L v_B are the same for all."""
    f = FACTORS[int(formulation)]
    m_P, g = p["m_P"], p["g"]
    scales = _segment_scales(ops, L2e)

    M = ops.M_const + _summed(S * (L * seg.A_tele) for seg, L, _, S in scales)
    _add_lumped(M, ops, p, L2e)
    # 2 int rhoA U U_t^T + 2 w int_seg rhoA U U'^T
    C = _summed(S * (v_B * (2.0 * seg.B_L + (f["C_convective"] * seg.material) * seg.B_x))
                for seg, L, _, S in scales)
    # int EI U''U''^T + int rhoA U U_tt^T + int_seg rhoA U (2 w U'_t + w^2 U'' + m a_B U')^T
    K = ops.K_const + _summed(
        S * (seg.K_tele / L ** 3
             + (v_B * v_B / L) * (seg.B_LL + (f["K_coriolis"] * seg.material) * seg.B_xL
                                  + (f["K_centripetal"] * seg.material * seg.material) * seg.B_xx)
             + a_B * (seg.B_L + seg.material * seg.B_x))
        for seg, L, _, S in scales)
    F = ops.F_const + _summed(L * d * seg.F_tele for seg, L, d, _ in scales)
    _add_lumped(F, ops, p, L2e)

    dofs, N, N1, N2, N_L, N1_L, N_LL = point_basis(ops.mesh, L2e, x_P)
    tele = x_P > ops.mesh.L1
    w = v + v_B if (tele and f["mass_speed_adds_vB"]) else v
    ix = np.ix_(dofs, dofs)
    M[ix] += m_P * np.outer(N, N)
    C[ix] += 2.0 * m_P * np.outer(N, v_B * N_L + w * N1)
    K[ix] += m_P * np.outer(N, v_B * v_B * N_LL + a_B * N_L + 2.0 * w * v_B * N1_L + w * w * N2 + a * N1)
    F[dofs] += m_P * N
    F = -g * F
    if base is not None and base != AT_REST:     # a base at rest adds exact zeros
        F += base_load(ops, p, L2e, x_P, v_B, v, base)
    return M, C, K, F


def _telescopic_loads(ops, p, L2e):
    """Per telescopic stage: int_seg rhoA U and int_seg rhoA x U on its exposed part
    (x = X_(k-1) + L_ke s), with the segment's material factor and scales."""
    X = mesh_joints(ops.mesh, L2e)
    out = []
    for seg, L, d, _ in _segment_scales(ops, L2e):
        tele = L * d * seg.F_tele
        out.append((seg, L, d, tele, X[seg.j] * tele + L * L * d * seg.F_tele_s))
    return out


def _joint_accelerations(ops, L2e, base):
    """The base's transverse acceleration A(X, c v_B) at each joint needs v_B: factors per joint
    as (a_base + alpha X_(k-1), 2 omega c) with c = k - 2 the joint's speed factor."""
    X = mesh_joints(ops.mesh, L2e)
    return [(base.a + base.alpha * X[k - 2], 2.0 * base.omega * stages.joint_speed_factor(k))
            for k in range(2, ops.mesh.n_stages + 1)]


def base_load(ops, p, L2e, x_P, v_B, v, base):
    """The base's motion in F (docs/model.md#base-coupling), the extra transverse
    acceleration A(x, w) = a_base + alpha_base x + 2 omega_base w of each
    material point, w its speed along the boom relative to the base:

        -(int_seg1 rhoA1 U A(x,0) + sum_k int_segk rhoA_k U A(x,w_k) + sum_k m_e,k U|X_(k-1) A(X_(k-1),c_k v_B)
          + m_P U|xP A(x_P,v))

    with w_k = (k - 1) v_B and c_k = k - 2 (docs/model.md#more-stages)."""
    parts = _telescopic_loads(ops, p, L2e)
    tele = _summed(t for _, _, _, t, _ in parts)
    tele_x = _summed(tx for _, _, _, _, tx in parts)
    coriolis = _summed(2.0 * base.omega * (seg.material * v_B) * t for seg, _, _, t, _ in parts)
    F = base.a * (ops.F_const + tele) + base.alpha * (ops.F_const_x + tele_x) + coriolis
    _add_lumped(F, ops, p, L2e, [A + cor * v_B for A, cor in _joint_accelerations(ops, L2e, base)])
    dofs, N = point_basis(ops.mesh, L2e, x_P)[:2]
    F[dofs] += p["m_P"] * N * (base.a + base.alpha * x_P + 2.0 * base.omega * v)
    return -F


def base_load_rate(ops, p, L2e, x_P, v_B, v, base):
    """d/dt of base_load along the drives' motion (L2e' = v_B, x_P' = v) with the
    base inputs and the drive speeds held: the start follows the drives only
    (docs/model.md#base-coupling, Start). The joint X_(k-1) moves at c v_B."""
    m_P = p["m_P"]
    parts = _telescopic_loads(ops, p, L2e)
    X = mesh_joints(ops.mesh, L2e)
    terms = []
    for seg, L, d, tele, _ in parts:
        k = seg.length_power
        tele_L = (1.0 + k) * d * seg.F_tele                                          # d/dL int_seg rhoA U
        tele_x_L = X[seg.j] * tele_L + (2.0 + k) * L * d * seg.F_tele_s + seg.j * tele   # d/dL int_seg rhoA x U
        terms.append(v_B * (base.a * tele_L + base.alpha * tele_x_L
                            + 2.0 * base.omega * (seg.material * v_B) * tele_L))
    dF = _summed(terms)
    joints = _joint_accelerations(ops, L2e, base)
    _add_lumped_rates(dF, ops, p, L2e, v_B, [A + cor * v_B for A, cor in joints])
    # a moving joint carries its lumped mass through the pitch acceleration's lever arm
    _add_lumped(dF, ops, p, L2e, [base.alpha * stages.joint_speed_factor(k) * v_B
                               for k in range(2, ops.mesh.n_stages + 1)])
    dofs, N, N1, _, N_L = point_basis(ops.mesh, L2e, x_P)[:5]
    A_P = base.a + base.alpha * x_P + 2.0 * base.omega * v
    dF[dofs] += m_P * ((v_B * N_L + v * N1) * A_P + N * base.alpha * v)
    return -dF


def modal_damping(ops, p, L2e, zeta, n_modes):
    """The damping of docs/model.md#galerkin, 2 zeta omega_i on the n_modes lowest
    modes of the bare stepped beam (no m_e, no m_P), as a matrix on the FE DOFs:
    C_d = M_b Phi diag(2 zeta omega) Phi^T M_b with Phi mass-normalised (Phi^T M_b Phi = I),
    so that it damps exactly those modes and leaves the rest of the FE space undamped.

    This equals the FMU's modal damping while L2e is constant; with v_B != 0 the
    FMU damps q' of its moving eigenfunctions and this damps q' of the stretching
    mesh, which are not the same velocity field (see start_run)."""
    Mb = ops.M_const + _summed(S * seg.A_tele * L for seg, L, _, S in _segment_scales(ops, L2e))
    lam, phi = scipy.linalg.eigh(bending_stiffness(ops, L2e), Mb, subset_by_index=[0, int(n_modes) - 1])
    MP = Mb @ phi
    return (MP * (2.0 * zeta * np.sqrt(lam))) @ MP.T


def project_load(ops, L2e, distributed=None, point_loads=(), n_gauss=8):
    """Consistent load vector of an extra load: int U q(x) dx + sum U(x_i) P_i.

    For the manufactured-solution test; q is a vectorised function of x."""
    mesh = ops.mesh
    out = np.zeros(mesh.n_dof)
    if distributed is not None:
        xi, w = unit_gauss(n_gauss)
        H = hermite_reference(xi)[0]                       # (4, nq)
        xs = node_positions(mesh, L2e)
        h = np.diff(xs)                                    # (ne,)
        xq = xs[:-1, None] + h[:, None] * xi[None, :]      # (ne, nq)
        qv = distributed(xq)
        scale = h[:, None] ** LENGTH_POWER[None, :]        # (ne, 4)
        fe = scale * ((qv * w[None, :] * h[:, None]) @ H.T)  # (ne, 4)
        dofs = mesh.dofs
        keep = dofs >= 0
        np.add.at(out, dofs[keep], fe[keep])
    for x, P in point_loads:
        dofs, N = point_basis(mesh, L2e, x)[:2]
        out[dofs] += P * N
    return out


# Every element couples 4 consecutive free DOFs (2e-2 .. 2e+1), so all the
# matrices here have 3 diagonals on each side of the main one. Solving in band
# storage costs O(n) and keeps multi-threaded dense LAPACK (slow on a busy
# 2-core machine) out of the time loop.
BANDWIDTH = 3


@functools.lru_cache(maxsize=None)
def _band_index(n, upper_only):
    i, j = np.nonzero(np.abs(np.subtract.outer(np.arange(n), np.arange(n))) <= BANDWIDTH)
    if upper_only:
        keep = i <= j
        i, j = i[keep], j[keep]
    return i, j


_GBSV, _PBTRF, _PBTRS = scipy.linalg.lapack.get_lapack_funcs(("gbsv", "pbtrf", "pbtrs"),
                                                              (np.zeros(1),))


def solve_banded(A, b):
    """A x = b for a (possibly unsymmetric) matrix of the FE bandwidth (LAPACK gbsv)."""
    n = A.shape[0]
    i, j = _band_index(n, False)
    ab = np.zeros((3 * BANDWIDTH + 1, n))          # gbsv wants BANDWIDTH extra rows for pivoting
    ab[2 * BANDWIDTH + i - j, j] = A[i, j]
    return solve_band_storage(ab, b)


def solve_band_storage(ab, b):
    """A x = b with A in gbsv's band storage (3 BANDWIDTH + 1 rows, A_ij in row 2 BANDWIDTH + i - j)."""
    _, _, x, info = _GBSV(BANDWIDTH, BANDWIDTH, ab, b)
    if info != 0:
        raise np.linalg.LinAlgError(f"banded solve failed (LAPACK gbsv info = {info})")
    return x


def cholesky_banded(A):
    """Banded Cholesky factor (upper, LAPACK pbtrf) of a symmetric positive definite FE matrix."""
    n = A.shape[0]
    i, j = _band_index(n, True)
    ab = np.zeros((BANDWIDTH + 1, n))
    ab[BANDWIDTH + i - j, j] = A[i, j]
    return cholesky_band_storage(ab)


def cholesky_band_storage(ab):
    """The upper Cholesky factor (for cholesky_solve) of a matrix in pbtrf's band storage
    (BANDWIDTH + 1 rows, A_ij, i <= j, in row BANDWIDTH + i - j)."""
    factor, info = _PBTRF(ab)
    if info != 0:
        raise np.linalg.LinAlgError(f"matrix not positive definite (LAPACK pbtrf info = {info})")
    return factor


def cholesky_solve(factor, b):
    x, info = _PBTRS(factor, b)
    if info != 0:
        raise np.linalg.LinAlgError(f"banded Cholesky solve failed (LAPACK pbtrs info = {info})")
    return x


def lowest_eigenpair(K, M, guess=None, rel_tol=1e-14, max_iter=200, K_factor=None):
    """Lowest eigenvalue omega_1^2 of K x = omega^2 M x and its vector, by inverse
    iteration with the banded Cholesky factor of K (converges as (omega_1/omega_2)^4
    per step in the Rayleigh quotient; a previous vector makes it 2-3 steps). M: anything with
    M @ x, x @ M and M.shape (a dense array, banded.BandMatrix); K only when K_factor is None."""
    factor = cholesky_banded(K) if K_factor is None else K_factor
    x = np.ones(M.shape[0]) if guess is None else np.asarray(guess, float)
    lam_old = np.inf
    for _ in range(max_iter):
        Mx = M @ x
        y = cholesky_solve(factor, Mx)
        yMy = y @ M @ y
        lam = (y @ Mx) / yMy   # = y'Ky / y'My, without the cancellation inside y'Ky
        x = y / np.sqrt(yMy)
        if abs(lam - lam_old) <= rel_tol * lam:
            return lam, x
        lam_old = lam
    raise RuntimeError("inverse iteration for the lowest mode did not converge")
