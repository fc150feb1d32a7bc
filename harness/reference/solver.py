"""The independent reference solver: Hermite finite elements + Newmark.

Solves the same PDE and formulation options as the FMU (docs/model.md#kinematics to
#time-integration) with the shared discrete kinematics (harness.motion.kinematics), but in a basis
of C1 Hermite cubics on a mesh whose telescopic part stretches with L2e
instead of the stepped beam's eigenfunctions, so that an error in the FMU's
eigenfunctions or matrices cannot hide in both.

Public entry points: simulate_reference, natural_frequencies, static_tip_sag.

The base's motion (docs/model.md#base-coupling: a_base, omega_base, alpha_base) enters
F only, and the loads on the base (F_root, M_root by force summation, and the
rigid inertia m_boom, S_root, J_root) come from harness.reference.loads. The
modal damping zeta acts on the n_modes lowest modes of the bare stepped beam,
as in the FMU (matrices.modal_damping says where the two readings part).

The start with the drives at speed: q'0 = 0 (the start as first stated, before
docs/model.md#time-integration settled it) means a different initial velocity
field in every basis when v_B != 0 at t0 (start_run), which put the two
solvers 1-2 mm apart; so both start on
the static deflection that follows the moving configuration, q'0 = d/dt
(K_bend^-1 F) (initial_velocity="quasi_static", the default, as the FMU does).
"zero" keeps that first statement for comparison.
"""

from dataclasses import dataclass, field
import math

import numpy as np
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg

from harness.reference import banded
from harness.reference.loads import AXIAL_KEYS, LOAD_KEYS, axial_loads, load_rows, rigid_inertia, root_loads
from harness.reference.matrices import (base_load, bending_stiffness, build_operators, cholesky_banded,
                                 cholesky_solve, gravity_load, lowest_eigenpair, mass_matrix, modal_damping,
                                 point_basis, project_load, solve_banded, static_deflection_rate,
                                 system_matrices)
from harness.errors import ParameterError
from harness.motion import stages
from harness.motion.base import AT_REST, BaseState
from harness.reference.mesh import displacement_dof, uniform_mesh
from harness.motion.kinematics import (DriveState, extension_limits, initial_drive_state, kinematic_step,
                                on_telescopic)

# Elements on EACH beam (constant beam and exposed telescopic part). Static
# sags are nodally exact on any Hermite mesh; 10 + 10 puts f1 within 1e-6 of
# the converged value (f4 within 2e-4) and a Table 1 tip history within about
# 0.01 mm of a mesh four times finer (its cost per step: docs/performance.md#the-reference-solver).
DEFAULT_ELEMENTS = 10

# The FMU's parameter defaults of before dt and n_modes changed for the loads (now 0.5 ms, 8 modes):
# the harness always hands the reference the FMU's own (run_parameters), so these serve the
# reference's standalone use and its tests.
DEFAULTS = {
    "L1": 10.7, "L2": 10.7, "rhoA1": 85.0, "rhoA2": 46.0, "EI1": 3.5e7, "EI2": 3.5e7,
    "m_P": 400.0, "g": 9.81, "L_max": 20.0, "L2e_min": 0.5, "L2e0": 8.3, "xP0": 2.0,
    "dt": 1e-3, "zeta": 0.0, "formulation": 1, "initial_state": 1,
    # with zeta > 0: how many of the bare beam's lowest modes are damped (the FMU's basis size)
    "n_modes": 6,
    # docs/model.md#more-stages: the number of stages (2: the paper's boom) and the parameters of
    # stages 3 and 4, accepted and ignored when the stage does not exist
    "n_stages": 2,
    "L3": 6.9, "rhoA3": 35.0, "EI3": 1.3e7, "L3e0": 0.5, "L3e_min": 0.5,
    "L4": 6.0, "rhoA4": 25.0, "EI4": 0.8e7, "L4e0": 0.5, "L4e_min": 0.5,
}
UPPER_STAGE_PARAMETERS = frozenset(f"{name}{k}" for k in (3, 4) for name in ("L", "rhoA", "EI"))
UPPER_STAGE_PARAMETERS |= frozenset(f"L{k}{suffix}" for k in (3, 4) for suffix in ("e0", "e_min"))
# FMU parameters that only concern its own basis; the reference accepts and ignores them.
FMU_ONLY = {"tabulate"}

OUTPUT_KEYS = ("time", "u_tip", "v_tip", "a_tip", "u_static", "u_dyn", "u_P", "x_P", "L2e",
               "L_tip", "f1", "on_telescopic", "at_end_stop") + LOAD_KEYS + AXIAL_KEYS + ("L3e", "L4e", "stage_P")


def resolve_parameters(params=None):
    """Defaults overlaid with params; raises ParameterError (a ValueError) naming a bad entry,
    its value and the rule."""
    p = dict(DEFAULTS)
    params = params or {}
    for name, value in params.items():
        if name in FMU_ONLY:
            continue
        if name not in DEFAULTS:
            raise ParameterError(f"unknown parameter {name!r} (known: {', '.join(sorted(DEFAULTS))})")
        if name in UPPER_STAGE_PARAMETERS and "n_stages" not in params:
            # a stage 3 or 4 parameter of a boom that does not say how many stages it has would be
            # ignored without a word: with n_stages given (as the FMU's parameter set gives it),
            # the parameters of stages that do not exist are accepted and ignored
            raise ParameterError(f"unknown parameter {name!r} for the two-stage boom: stages 3 and 4 "
                                 f"need n_stages (2 to 4) set too")
        try:
            p[name] = float(value)
        except (TypeError, ValueError):
            raise ParameterError(f"parameter {name} = {value!r} is not a number") from None
        if not math.isfinite(p[name]):
            raise ParameterError(f"parameter {name} = {value!r} is not finite")
    N = p["n_stages"]
    if N != int(N) or not stages.MIN_STAGES <= N <= stages.MAX_STAGES:
        raise ParameterError(f"parameter n_stages = {N:g} must be a whole number from {stages.MIN_STAGES} "
                             f"to {stages.MAX_STAGES}")
    N = p["n_stages"] = int(N)
    stage_names = [name for k in range(3, N + 1) for name in (f"L{k}", f"rhoA{k}", f"EI{k}", f"L{k}e_min")]
    for name in ["L1", "L2", "rhoA1", "rhoA2", "EI1", "EI2", "L_max", "L2e_min", "dt"] + stage_names:
        if p[name] <= 0:
            raise ParameterError(f"parameter {name} = {p[name]:g} must be > 0")
    for name in ("m_P", "g"):
        if p[name] < 0:
            raise ParameterError(f"parameter {name} = {p[name]:g} must be >= 0")
    if not 0 <= p["zeta"] < 1:
        raise ParameterError(f"parameter zeta = {p['zeta']:g} must be in [0, 1)")
    if p["n_modes"] != int(p["n_modes"]) or p["n_modes"] < 1:
        raise ParameterError(f"parameter n_modes = {p['n_modes']:g} must be a whole number >= 1")
    p["n_modes"] = int(p["n_modes"])
    for name in ("formulation", "initial_state"):
        if p[name] not in (1.0, 2.0):
            raise ParameterError(f"parameter {name} = {p[name]:g} must be 1 or 2")
        p[name] = int(p[name])
    if p["formulation"] == 2 and N > 2:
        raise ParameterError(f"parameter formulation = 2 (the paper's printed coefficients) exists for two "
                             f"stages only, not n_stages = {N}")
    check_start(p)
    lo, hi = extension_limits(p)
    if not lo < hi:
        raise ParameterError(f"L2e_min = {lo:g} must be below L2e_max = min(L2, L_max - L1) = {hi:g}"
                             if N == 2 else
                             f"the stages leave no extension: L2e from {lo:g} m ({_binding_rules(p)[0]}) "
                             f"to {hi:g} m ({_binding_rules(p)[1]})")
    check_configuration(p, p["L2e0"], p["xP0"], "L2e0", "xP0")
    return p


def check_start(p):
    """The start configuration against the rules of docs/model.md#more-stages: L_ke0 in
    [L_ke_min, L_k] for k >= 3 (stage 2's L2e0 in check_configuration), a_k >= a_(k-1) for
    every stage (a_1 = 0), and the start tip within L_max."""
    N = p["n_stages"]
    X, a = stages.joints(p, p["L2e0"]), (0.0,) + stages.hidden_starts(p, p["L2e0"])
    for k in range(3, N + 1):
        value, lo, hi = p[f"L{k}e0"], p[f"L{k}e_min"], p[f"L{k}"]
        if not lo <= value <= hi:
            raise ParameterError(f"parameter L{k}e0 = {value:g} outside [L{k}e_min, L{k}] = [{lo:g}, {hi:g}]")
    for k in range(2, N + 1):
        if a[k - 1] < a[k - 2]:
            raise ParameterError(f"overlap start a_{k} = X_{k - 1} - L{k} + L{k}e = {a[k - 1]:g} is below "
                                 f"a_{k - 1} = {a[k - 2]:g}: stage {k} would leave stage {k - 1} "
                                 f"(rule a_{k} >= a_{k - 1})")
    if X[-1] > p["L_max"] * (1 + CONFIGURATION_SLACK):
        sum_names = " + ".join(["L1"] + [f"L{k}e0" for k in range(2, N + 1)])
        raise ParameterError(f"start tip {sum_names} = {X[-1]:g} m is beyond L_max = {p['L_max']:g} m")


def _binding_rules(p):
    """The rules that set the lower and the upper end of the extension (harness.motion.stages)."""
    lower, upper = stages.extension_bounds(p)
    return max(lower)[1], min(upper)[1]


# Relative slack of the configuration checks: a start the table writes as 6.7 + 5.8 = 12.5 m of
# exposed length may come out a few ulp past a limit computed from other sums.
CONFIGURATION_SLACK = 1e-12


def check_configuration(p, L2e, x_P, L2e_name="L2e", x_name="x_P"):
    lo, hi = extension_limits(p)
    slack = CONFIGURATION_SLACK * max(1.0, abs(hi))
    if not lo - slack <= L2e <= hi + slack:
        raise ParameterError(f"{L2e_name} = {L2e:g} outside [{lo:g}, {hi:g}] (L2e_min, min(L2, L_max - L1))"
                             if p["n_stages"] == 2 else
                             f"{L2e_name} = {L2e:g} outside [{lo:g}, {hi:g}], the range the stages allow "
                             f"(from {_binding_rules(p)[0]} to {_binding_rules(p)[1]})")
    a = stages.hidden_starts(p, L2e)[0]
    if not 0 <= a <= p["L1"]:
        raise ParameterError(f"overlap start a = L1 - L2 + {L2e_name} = {a:g} outside [0, L1 = {p['L1']:g}]")
    tip = stages.joints(p, L2e)[-1]
    if x_P is not None and not 0 <= x_P <= tip:
        raise ParameterError(f"{x_name} = {x_P:g} is off the boom [0, {tip:g}]")


def make_operators(p, n_elements=DEFAULT_ELEMENTS):
    """The operators on n_elements elements per beam (constant beam and each exposed part)."""
    return build_operators(p, uniform_mesh(p["L1"], n_elements, n_elements, stages.offsets(p)))


# ---------------------------------------------------------------- statics and modes

def lowest_frequencies(K, M, n):
    """The n lowest frequencies [Hz] of K x = omega^2 M x.

    Shift-invert Lanczos about 0 (sparse LU of K): dense LAPACK would both cost
    seconds on a busy 2-core machine (threaded BLAS) and lose omega_1 to the
    round-off of the highest element mode, eps * omega_max^2."""
    size = K.shape[0]
    if n >= size - 1:   # too small for Lanczos: dense, as M x = mu K x, mu = 1/omega^2
        mu = scipy.linalg.eigh(M, K, eigvals_only=True, subset_by_index=[size - n, size - 1])
        lam = 1.0 / mu[::-1]
    else:
        lam = np.sort(scipy.sparse.linalg.eigsh(scipy.sparse.csc_matrix(K), k=n,
                                                M=scipy.sparse.csc_matrix(M), sigma=0.0,
                                                which="LM", tol=0.0, return_eigenvectors=False))
    return np.sqrt(lam) / (2 * math.pi)


def natural_frequencies(params, L2e, x_P=None, n=4, n_elements=DEFAULT_ELEMENTS):
    """The n lowest natural frequencies [Hz] of (K_bend, M) with m_e, and m_P at x_P if given."""
    p = resolve_parameters(params)
    check_configuration(p, L2e, x_P)
    ops = make_operators(p, n_elements)
    return lowest_frequencies(bending_stiffness(ops, L2e), mass_matrix(ops, p, L2e, x_P), n)


def static_tip_sag(params, L2e, x_P=None, n_elements=DEFAULT_ELEMENTS):
    """Static tip SAG in metres, POSITIVE DOWNWARD (docs/model.md#reference-figures's tables):
    -u(L1 + L2e) of K_bend q = F under self-weight, m_e, and m_P at x_P if given."""
    p = resolve_parameters(params)
    check_configuration(p, L2e, x_P)
    ops = make_operators(p, n_elements)
    q = cholesky_solve(cholesky_banded(bending_stiffness(ops, L2e)), gravity_load(ops, p, L2e, x_P))
    return -q[displacement_dof(ops.mesh.tip_node)]


# ---------------------------------------------------------------- time integration

@dataclass
class Run:
    """A reference run between communication points."""
    p: dict
    ops: object
    time: float
    drive: DriveState
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    extra_load: object = None     # callable(t, L2e, x_P) -> (q(x) or None, [(x, P), ...])
    cache: dict = field(default_factory=dict)
    base: BaseState = AT_REST     # the base inputs applied at the current time
    a_B: float = 0.0              # the drives' accelerations of the last step (the loads' D u)
    a: float = 0.0
    a_P: float = 0.0              # the slope of v_P of the last step (the drive forces)
    # The axial loads' impulses [N s] over the last communication step and its length [s]:
    # N_root, F_drive_P, F_drive_B are their means (docs/model.md#axial-load); span 0: the start.
    axial_impulse: tuple = (0.0, 0.0, 0.0)
    axial_span: float = 0.0


def _total_load(run, F):
    """F plus the optional extra load of a verification test at the run's time and configuration."""
    if run.extra_load is None:
        return F
    dist, points = run.extra_load(run.time, run.drive.L2e, run.drive.x_P)
    return F + project_load(run.ops, run.drive.L2e, dist, points)


INITIAL_VELOCITIES = ("zero", "quasi_static")


def _damped(run, M, C):
    """C with the modal damping of docs/model.md#galerkin (cached per L2e)."""
    zeta = run.p["zeta"]
    if zeta == 0:
        return C
    L2e = run.drive.L2e
    if run.cache.get("damping_L2e") != L2e:
        run.cache.update(damping_L2e=L2e, damping=modal_damping(run.ops, run.p, L2e, zeta, run.p["n_modes"]))
    return C + run.cache["damping"]


def _solve(run, A, b):
    """The FE matrices are banded; the modal damping is not."""
    return solve_banded(A, b) if run.p["zeta"] == 0 else np.linalg.solve(A, b)


def start_run(params, v_P0, v_B0, n_elements=DEFAULT_ELEMENTS, t0=0.0, q0=None, qd0=None,
              a_B0=0.0, a0=0.0, extra_load=None, p=None, initial_velocity="quasi_static", base0=AT_REST):
    """The initial state of docs/model.md#time-integration, the drives at speed (rule 6 of #kinematics).

    q0 solves K_bend q0 = F (initial_state 1) or is 0 (initial_state 2);
    q''0 from the full equation at t0 with a_B = a = 0. A test may impose q0,
    qd0 and the drive accelerations at t0 instead.

    initial_velocity "zero" is the start as first stated: q'0 = 0. With v_B != 0 at t0
    that is NOT a physical statement independent of the basis: the field's
    velocity is u_t = U q' + U_L v_B q, so q' = 0 means u_t = U_L v_B q0, which
    here is the sag stretching with the mesh and in the FMU the sag following
    its eigenfunctions (and their normalisation). "quasi_static" instead starts
    on the static deflection that follows the moving configuration, q'0 =
    d/dt (K_bend^-1 F) (initial_state 1 only), the same physical field in any basis.

    base0: the base inputs at t0; the static equilibrium includes their load
    and the start velocity follows the drives only (docs/model.md#base-coupling)."""
    p = p if p is not None else resolve_parameters(params)
    ops = make_operators(p, n_elements)
    drive = initial_drive_state(p, v_P0, v_B0)
    run = Run(p, ops, float(t0), drive, None, None, None, extra_load, base=base0, a_B=a_B0, a=a0)
    L2e, x = drive.L2e, drive.x_P
    M, C, K, F = system_matrices(ops, p, L2e, x, drive.v_B, a_B0, drive.v, a0, p["formulation"], base0)
    F = _total_load(run, F)
    C = _damped(run, M, C)
    if q0 is None:
        static_load = gravity_load(ops, p, L2e, x) + base_load(ops, p, L2e, x, drive.v_B, drive.v, base0)
        q0 = (cholesky_solve(_at_rest(ops, p, L2e, x)[1], static_load)
              if p["initial_state"] == 1 else np.zeros(ops.mesh.n_dof))
    if initial_velocity not in INITIAL_VELOCITIES:
        raise ValueError(f"initial_velocity = {initial_velocity!r}: use one of {INITIAL_VELOCITIES}")
    if qd0 is None:
        qd0 = np.zeros(ops.mesh.n_dof)
        if initial_velocity == "quasi_static" and p["initial_state"] == 1:
            qd0 = static_deflection_rate(ops, p, L2e, x, drive.v_B, drive.v, base0)[1]
    qd0 = np.asarray(qd0, float)
    run.q, run.qd = np.asarray(q0, float).copy(), qd0.copy()
    run.qdd = _solve(run, M, F - C @ run.qd - K @ run.q)
    return run


def newmark_step(run, h, v_P_in, v_B_in, base_in=AT_REST):
    """One internal step: kinematics, then average-acceleration Newmark with the
    matrices at t_{n+1} (docs/model.md#time-integration). base_in: the base inputs, which
    like the drives' apply at t_{n+1}."""
    drive, a_B, a, _ = kinematic_step(run.p, run.drive, h, v_P_in, v_B_in)
    run.a_P = (drive.v_P - run.drive.v_P) / h
    run.drive = drive
    run.time += h
    run.base, run.a_B, run.a = base_in, a_B, a
    # the step's matrices as band entries (harness.reference.banded: the dense assembly of
    # system_matrices cost most of a run's time)
    MCK, F = banded.step_matrices(run.ops, run.p, drive.L2e, drive.x_P, drive.v_B, a_B, drive.v, a,
                                  run.p["formulation"], base_in)
    F = _total_load(run, F)
    q, qd, qdd = run.q, run.qd, run.qdd
    q_pred = q + h * qd + 0.25 * h * h * qdd
    qd_pred = qd + 0.5 * h * qdd
    band = banded.banded_operators(run.ops)
    if run.p["zeta"] == 0:
        A = MCK[0] + 0.5 * h * MCK[1] + 0.25 * h * h * MCK[2]
        qdd1 = banded.solve(band, A, F - banded.times(band, MCK[1], qd_pred) - banded.times(band, MCK[2], q_pred))
    else:   # the modal damping is not banded (matrices.modal_damping)
        M, C, K = (banded.dense(band, values) for values in MCK)
        C = _damped(run, M, C)
        qdd1 = np.linalg.solve(M + 0.5 * h * C + 0.25 * h * h * K, F - C @ qd_pred - K @ q_pred)
    run.q = q_pred + 0.25 * h * h * qdd1
    run.qd = qd_pred + 0.5 * h * qdd1
    run.qdd = qdd1
    loads = axial_loads(run.p, drive, a_B, run.a_P, base_in)
    run.axial_impulse = tuple(J + F * h for J, F in zip(run.axial_impulse, loads))
    run.axial_span += h


def advance(run, H, v_P_in, v_B_in, dv_P=0.0, dv_B=0.0, base_in=AT_REST, dbase=AT_REST):
    """Cover a communication step H with internal steps of dt, the last shortened.
    The drives at the end t of each internal step are v_in + dv (t - t_c), and
    the base inputs base_in + dbase (t - t_c): the inputs set at t_c with their
    slopes (0: held), as the FMU applies them (docs/model.md#kinematics and #base-coupling).
    The axial outputs become the means over H: each internal step's loads times its length."""
    run.axial_impulse, run.axial_span = (0.0, 0.0, 0.0), 0.0
    dt = run.p["dt"]
    n = max(1, math.ceil(H / dt - 1e-9))
    t_start = run.time
    for i in range(n):
        h = dt if i < n - 1 else (t_start + H) - run.time
        elapsed = (i + 1) * dt if i < n - 1 else H
        base = AT_REST if base_in is AT_REST and dbase is AT_REST else BaseState(
            base_in.a + dbase.a * elapsed, base_in.omega + dbase.omega * elapsed,
            base_in.alpha + dbase.alpha * elapsed, base_in.ax + dbase.ax * elapsed,
            base_in.theta + dbase.theta * elapsed)
        newmark_step(run, h, v_P_in + dv_P * elapsed, v_B_in + dv_B * elapsed, base)
    run.time = t_start + H


def _at_rest(ops, p, L2e, x_P):
    """(M, the Cholesky factor of K_bend, the gravity load F) of the configuration: the step's
    matrices at rest are M (with m_e,k and m_P), 0 and K_bend. The start's q0 and u_static both
    come from here, so that u_dyn = 0 at a start at rest holds to the bit."""
    band = banded.banded_operators(ops)
    (M, _, K_bend), F = banded.step_matrices(ops, p, L2e, x_P, 0.0, 0.0, 0.0, 0.0)
    return banded.BandMatrix(band, M), banded.cholesky(band, K_bend), F


def _static_and_f1(run):
    """u_static and f1 of the current configuration (cached: the settle window
    repeats it; the previous mode starts the inverse iteration)."""
    key = (run.drive.L2e, run.drive.x_P)
    if run.cache.get("key") != key:
        ops, p, L2e, x = run.ops, run.p, run.drive.L2e, run.drive.x_P
        M, factor, F = _at_rest(ops, p, L2e, x)
        qs = cholesky_solve(factor, F)
        lam, mode = lowest_eigenpair(None, M, run.cache.get("mode"), K_factor=factor)
        run.cache.update(key=key, mode=mode, u_static=qs[displacement_dof(ops.mesh.tip_node)],
                         f1=math.sqrt(lam) / (2 * math.pi))
    return run.cache["u_static"], run.cache["f1"]


def axial_means(run):
    """(N_root, F_drive_P, F_drive_B) of docs/model.md#axial-load: the means over the last
    communication step, which a master holding them over that step passes on as the impulses
    of the drives and end stops; at the start (no step yet) the values there."""
    if run.axial_span > 0.0:
        return tuple(float(J / run.axial_span) for J in run.axial_impulse)
    return axial_loads(run.p, run.drive, run.a_B, run.a_P, run.base)


def outputs(run):
    """docs/model.md#outputs. The tip node is the material tip point, so its DOF's
    first and second time derivatives are the total derivatives v_tip, a_tip."""
    tip = displacement_dof(run.ops.mesh.tip_node)
    d = run.drive
    dofs, N = point_basis(run.ops.mesh, d.L2e, d.x_P)[:2]
    u_static, f1 = _static_and_f1(run)
    u_tip = run.q[tip]
    if run.cache.get("rows_L2e") != d.L2e:
        run.cache.update(rows_L2e=d.L2e, rows=load_rows(run.ops, run.p, d.L2e))
    F_root, M_root = root_loads(run.ops, run.p, run.cache["rows"], d, run.a_B, run.a, run.base,
                               run.q, run.qd, run.qdd)
    m_boom, S_root, J_root = rigid_inertia(run.p, d.L2e, d.x_P)
    N_root, F_drive_P, F_drive_B = axial_means(run)
    exposed = stages.exposed_lengths(run.p, d.L2e) + (0.0, 0.0)
    return {"L3e": exposed[1], "L4e": exposed[2], "stage_P": stages.stage_of(run.p, d.x_P, d.L2e),
            "F_root": F_root, "M_root": M_root, "m_boom": m_boom, "S_root": S_root, "J_root": J_root,
            "N_root": N_root, "F_drive_P": F_drive_P, "F_drive_B": F_drive_B,
            "time": run.time, "u_tip": u_tip, "v_tip": run.qd[tip], "a_tip": run.qdd[tip],
            "u_static": u_static, "u_dyn": u_tip - u_static, "u_P": float(N @ run.q[dofs]),
            "x_P": d.x_P, "L2e": d.L2e, "L_tip": stages.joints(run.p, d.L2e)[-1], "f1": f1,
            "on_telescopic": on_telescopic(run.p, d.x_P),
            "at_end_stop": d.extension_held or d.mass_held}


def energy(run):
    """1/2 q'Mq' + 1/2 qKq with the current M and K_bend (conserved when nothing moves, g = 0)."""
    M = mass_matrix(run.ops, run.p, run.drive.L2e, run.drive.x_P)
    K = bending_stiffness(run.ops, run.drive.L2e)
    return 0.5 * run.qd @ M @ run.qd + 0.5 * run.q @ K @ run.q


def simulate_reference(params, times, v_P, v_B, n_elements=DEFAULT_ELEMENTS, dt=None, *,
                       initial_velocity="quasi_static", dv_P=0.0, dv_B=0.0, a_base=0.0, omega_base=0.0,
                       alpha_base=0.0, da_base=0.0, domega_base=0.0, dalpha_base=0.0, ax_base=0.0,
                       theta_base=0.0, dax_base=0.0, dtheta_base=0.0, keep=None):
    """Run the reference through the master's communication grid.

    params: FMU parameter names (missing ones take the defaults);
    times: t_0 < t_1 < ...; v_P[k], v_B[k]: the inputs set at t_k (v_*[0] are
    also the inputs before initialization ends: drives at speed at t_0);
    dv_P[k], dv_B[k]: their slopes on [t_k, t_k+1] (default 0: each input held
    over its step and reached after the first internal step, as an FMU without
    input derivatives does). dt overrides params['dt']. n_elements: elements on EACH beam.
    initial_velocity: "quasi_static" (default, as the FMU: q'0 = d/dt K_bend^-1 F)
    or "zero" (q'0 = 0, the start as first stated; see start_run). a_base, omega_base,
    alpha_base: the base inputs set at each t_k (docs/model.md#base-coupling), and
    da_base, domega_base, dalpha_base their slopes, like v_P and v_B; ax_base,
    theta_base and dax_base, dtheta_base the same for the axial inputs
    (docs/model.md#axial-load). keep: the indices of times whose outputs are wanted, increasing
    (default: all); the run still steps through every entry of times, and the outputs are the same
    as those at the same indices of a run that keeps all (but f1, whose inverse iteration starts
    from the last output's mode and agrees to its tolerance). Returns one array per output
    (OUTPUT_KEYS), one value per entry of times (of keep, when given)."""
    params = dict(params or {})
    if dt is not None:
        params["dt"] = dt
    p = resolve_parameters(params)
    times = np.asarray(times, dtype=float)
    drives = [np.broadcast_to(np.asarray(x, dtype=float), times.shape) for x in (v_P, v_B, dv_P, dv_B)]
    if times.ndim != 1 or times.size < 1:
        raise ValueError("times must be a non-empty 1-D array")
    base = [np.broadcast_to(np.asarray(b, dtype=float), times.shape)
            for b in (a_base, omega_base, alpha_base, ax_base, theta_base, da_base, domega_base, dalpha_base,
                      dax_base, dtheta_base)]
    if not (np.all(np.isfinite(times)) and all(np.all(np.isfinite(x)) for x in drives + base)):
        raise ValueError("times and inputs must be finite")
    if np.any(np.diff(times) <= 0):
        raise ValueError("times must be strictly increasing")
    v_P, v_B, dv_P, dv_B = drives
    states = [BaseState(*(float(x) for x in row)) for row in zip(*base[:5])]
    rates = [BaseState(*(float(x) for x in row)) for row in zip(*base[5:])]
    wanted = np.ones(times.size, dtype=bool)
    if keep is not None:
        keep = np.asarray(keep, dtype=int)
        if keep.ndim != 1 or np.any(np.diff(keep) <= 0) or keep[0] < 0 or keep[-1] >= times.size:
            raise ValueError("keep must be increasing indices of times")
        wanted[:] = False
        wanted[keep] = True
    run = start_run(None, v_P[0], v_B[0], n_elements, t0=times[0], p=p,
                    initial_velocity=initial_velocity, base0=states[0])
    # the outputs (loads, static deflection, f1) cost more than a step: only where they are wanted
    rows = [outputs(run)] if wanted[0] else []
    for k in range(times.size - 1):
        advance(run, times[k + 1] - times[k], v_P[k], v_B[k], dv_P[k], dv_B[k], states[k], rates[k])
        run.time = times[k + 1]
        if wanted[k + 1]:
            rows.append(outputs(run))
    out = {key: np.array([r[key] for r in rows]) for key in OUTPUT_KEYS}
    out["time"] = times[wanted].copy()
    return out
