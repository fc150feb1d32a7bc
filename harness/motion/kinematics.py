"""The shared discrete kinematics of the drives and the mass (docs/model.md#kinematics).

The FMU and the reference solver implement exactly these rules (numbered as
there) for one internal step n -> n+1 of length h, so that a difference
between the two is a difference of the structural model, not of the motion
it is driven by. The rules here are general in the number of stages
(docs/model.md#more-stages: synchronous telescoping, a mass crossing or held
at any joint, the first limit of any stage stopping the extension); at two
stages they are the FMU's to the last bit, and the FMU does not take more yet.
"""

from dataclasses import dataclass

from harness.motion import stages


# docs/model.md#end-stops: an extension within 1e-10 of L2e_max (relative) of a stop has
# reached it, so that a stop reached at a step's end does not hang on the trapezoid sums'
# last bits (fmu_src/telescopic_beam/core/kinematics.cpp, stop_tolerance).
STOP_TOLERANCE = 1e-10


def overlap_start(p, L2e):
    """a = L1 - L2 + L2e: where the hidden part of the telescopic beam (stage 2) begins."""
    return stages.hidden_starts(p, L2e)[0]


def overlap_mass(p, L2e):
    """Paper Eq. 4: stage 2's overlap lumped as a point mass at x = L1."""
    return stages.lumped_masses(p, L2e)[0]


def overlap_mass_rate(p, L2e):
    """d m_e / d L2e (da/dL2e = 1) of stage 2's overlap."""
    return stages.lumped_mass_rates(p, L2e)[0]


def extension_limits(p):
    """[lo, hi] of L2e, the first limit of any stage (harness.motion.stages.extension_limits);
    at N = 2 [L2e_min, min(L2, L_max - L1)] while stage 2 cannot leave the root (L2 - L1 <= L2e_min)."""
    return stages.extension_limits(p)


@dataclass(frozen=True)
class DriveState:
    """Positions and applied velocities at one time level."""
    L2e: float
    v_B: float            # applied extension velocity
    x_P: float            # ground position of the mass
    v: float              # ground speed of the mass
    extension_held: bool = False   # the extension drive is blocked by a stop
    mass_held: bool = False        # the mass is blocked at an end of the boom
    v_P: float = 0.0               # applied velocity of the mass relative to its beam (its drive's)


def on_telescopic(p, x_P):
    return x_P > p["L1"]


def stage_speed(k, v_P, v_B):
    """The ground speed of the mass on stage k: v_P + (k - 1) v_B (paper Eq. 2-3:
    v_P on the constant beam, v_P + v_B on stage 2; docs/model.md#more-stages)."""
    return v_P + stages.material_speed_factor(k) * v_B if k > 1 else v_P


def ground_speed(p, x_P, v_P, v_B, L2e=None):
    """The mass's ground speed at x_P (configuration L2e, default the start's)."""
    return stage_speed(stages.stage_of(p, x_P, p["L2e0"] if L2e is None else L2e), v_P, v_B)


def _blocked_extension_velocity(p, L2e, v_B):
    """A v_B pushing further into a stop the beam sits at is applied as 0."""
    lo, hi = extension_limits(p)
    if (L2e >= hi and v_B > 0) or (L2e <= lo and v_B < 0):
        return 0.0, True
    return v_B, False


def initial_drive_state(p, v_P0, v_B0):
    """The drives at t0: already at the speed of the inputs set before
    initialization ends (no ramp from zero), with the stop rules applied to
    them as to any later step."""
    L2e, x = p["L2e0"], p["xP0"]
    v_B, ext_held = _blocked_extension_velocity(p, L2e, v_B0)
    v = ground_speed(p, x, v_P0, v_B, L2e)
    mass_held = False
    if x <= 0.0 and v_P0 < 0:
        v, mass_held = 0.0, True
    elif x >= stages.joints(p, L2e)[-1] and v_P0 > 0:
        v, mass_held = stage_speed(stages.n_stages(p), 0.0, v_B), True
    return DriveState(L2e, v_B, x, v, ext_held, mass_held, 0.0 if mass_held else v_P0)


def kinematic_step(p, s, h, v_P_in, v_B_in):
    """One internal step of the drives and the mass.

    Returns (new DriveState, a_B, a, stop_hit) where a_B and a are the slopes
    of the piecewise linear velocities over the step (rule 4) and stop_hit says
    a drive newly came up against a stop in this step (the FMU warns then).

    Landing exactly on a stop with the drive still pushing counts as reaching
    it, and the mass is held at an end of the boom only while its own drive
    v_P pushes outwards (a mass riding at the tip with v_P = 0 is merely kept
    on the boom): the same reading of docs/model.md#kinematics as
    fmu_src/telescopic_beam/core/kinematics.cpp."""
    lo, hi = extension_limits(p)
    # Rules 1-2: the input applies at t_{n+1}; trapezoidal extension; clamps.
    v_B1, ext_held = _blocked_extension_velocity(p, s.L2e, v_B_in)
    L2e1 = s.L2e + 0.5 * h * (s.v_B + v_B1)
    tol = STOP_TOLERANCE * hi   # within rounding of a stop is at it, as in the FMU
    if L2e1 > hi + tol or (L2e1 >= hi - tol and v_B1 > 0):
        L2e1, v_B1, ext_held = hi, 0.0, True
    elif L2e1 < lo - tol or (L2e1 <= lo + tol and v_B1 < 0):
        L2e1, v_B1, ext_held = lo, 0.0, True

    # Rule 3: predict on the current stage; on a crossing redo with the new stage's speed
    # (docs/model.md#more-stages: any joint, either direction; the joints at t_{n+1}).
    X1 = stages.joints(p, L2e1)
    old = stages.stage_of(p, s.x_P, s.L2e)
    v1 = stage_speed(old, v_P_in, v_B1)
    x1 = s.x_P + 0.5 * h * (s.v + v1)
    new = stages.stage_at(X1, x1)
    if new != old:
        v1 = stage_speed(new, v_P_in, v_B1)
        x1 = s.x_P + 0.5 * h * (s.v + v1)
        if stages.stage_at(X1, x1) == old:
            # The drives push the mass against the joint from both sides: it is held
            # there, on the inner stage, riding with the joint X_j at (j - 1) v_B.
            j = min(old, new)
            x1, v1 = X1[j - 1], stage_speed(j, 0.0, v_B1)
    mass_held = False
    tip1 = X1[-1]
    if x1 <= 0.0 and v_P_in < 0:
        v1, mass_held = 0.0, True
    elif x1 >= tip1 and v_P_in > 0:
        v1, mass_held = stage_speed(len(X1), 0.0, v_B1), True   # it rides with the last stage
    x1 = min(max(x1, 0.0), tip1)
    stop_hit = (ext_held and not s.extension_held) or (mass_held and not s.mass_held)

    # Rule 4: accelerations of the step.
    a_B = (v_B1 - s.v_B) / h
    a = (v1 - s.v) / h
    return DriveState(L2e1, v_B1, x1, v1, ext_held, mass_held, 0.0 if mass_held else v_P_in), a_B, a, stop_hit

