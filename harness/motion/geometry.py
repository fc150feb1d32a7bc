"""Where a motion may start and end, and how long it lasts: the ground-speed rule.

The mass's ground speed is v_P on the constant beam (x_P <= L1) and v_P + v_B
on the telescopic beam (docs/model.md#kinematics), so the duration is
|z_a - z_P0| / |v| when the mass stays on one beam; `motion_duration` also
handles a crossing of x = L1 and the end stops, for custom motions.

With more stages (docs/model.md#more-stages-kinematics) the mass on stage k moves at
v_P + (k - 1) v_B, the joint X_j at (j - 1) v_B and the tip at (N - 1) v_B; the same
rules hold at every joint. The geometry dict is the run's parameters; without n_stages
it is the two-stage boom and needs only L1, L2, L_max and L2e_min.
"""

from harness.errors import HarnessError
from harness.motion import stages

# A mass that starts exactly at the joint x = L1 counts as being on the
# constant beam (x_P <= L1), where its ground speed is v_P alone. In MOTB-PFM
# the paper puts it at the root of the telescopic beam: with v_P = 0 (case 4)
# it must ride out with the extension. Starting it this far past the joint puts
# it on the telescopic beam from t = 0; 1 micrometre changes no static sag or
# duration visibly (at most 2 microseconds of motion).
JOINT_OFFSET = 1e-6  # m

# Floating-point slack for positions compared with the geometry (m).
POSITION_SLACK = 1e-9


def extension_limits(geometry):
    """(L2e_min, L2e_max) with L2e_max = min(L2, L_max - L1) (docs/model.md#kinematics);
    with more stages the first limit of any stage (harness.motion.stages.extension_limits)."""
    if stages.n_stages(geometry) > 2:
        return stages.extension_limits(geometry)
    return geometry["L2e_min"], min(geometry["L2"], geometry["L_max"] - geometry["L1"])


def stage_offsets(geometry):
    """L_ke - L2e for k = 2..N ((0.0,) for two stages, whatever keys the dict holds)."""
    return stages.offsets(geometry) if stages.n_stages(geometry) > 2 else (0.0,)


def joints_at(L1, offsets, L2e):
    """(X_1, ..., X_N) of the configuration L2e: X_1 = L1, X_k = X_(k-1) + L2e + d_k."""
    X = [L1]
    for d in offsets:
        X.append(X[-1] + (L2e + d))
    return tuple(X)


def tip_position(geometry, L2e):
    """X_N, the tip, at the configuration L2e (L1 + L2e for two stages)."""
    return joints_at(geometry["L1"], stage_offsets(geometry), L2e)[-1]


def extension_of_tip(geometry, tip):
    """The configuration L2e whose tip is at `tip`: (tip - L1 - sum d_k) / (N - 1)
    (tip - L1 for two stages)."""
    d = stage_offsets(geometry)
    if len(d) == 1:
        return tip - geometry["L1"]
    return (tip - geometry["L1"] - sum(d)) / len(d)


def configuration_parameters(geometry, L2e):
    """The FMU start values of the configuration L2e: L2e0 and, with more stages, every
    L_ke0 = L2e + d_k (synchronous telescoping keeps L_ke - L2e at the boom's start value)."""
    values = {"L2e0": L2e}
    for k, d in enumerate(stage_offsets(geometry)[1:], start=3):
        values[f"L{k}e0"] = L2e + d
    return values


def start_position(z_P0, z_a, L1, joints=None):
    """Initial x_P given to the model: z_P0, moved just past the joint when the
    mass starts at x = L1 (or at any joint X_j of `joints`) and its destination
    is beyond it."""
    for X in (joints[:-1] if joints else (L1,)):
        if abs(z_P0 - X) <= POSITION_SLACK and z_a > X:
            return X + JOINT_OFFSET
    return z_P0


def check_geometry(start, dest, tip0, geometry):
    """Raise HarnessError when the tip, the start or the destination is off the boom."""
    lo, hi = extension_limits(geometry)
    L2e0 = extension_of_tip(geometry, tip0)
    tip_lo, tip_hi = tip_position(geometry, lo), tip_position(geometry, hi)
    if not (lo - POSITION_SLACK <= L2e0 <= hi + POSITION_SLACK):
        raise HarnessError(f"initial tip {tip0:g} m is outside the extension range "
                           f"[{tip_lo:g}, {tip_hi:g}] m")
    if not (-POSITION_SLACK <= start <= tip0 + POSITION_SLACK):
        raise HarnessError(f"start {start:g} m is off the boom [0, {tip0:g}] m")
    if not (-POSITION_SLACK <= dest <= tip_hi + POSITION_SLACK):
        raise HarnessError(f"destination {dest:g} m is off the boom [0, {tip_hi:g}] m")


def _stage_speed(k, v_P, vb):
    """Ground speed of the mass on stage k: v_P + (k - 1) v_B (v_P on the constant beam)."""
    return v_P + (k - 1) * vb if k > 1 else v_P


def _ground_speed(x, X, v_P, v_B, lo, hi, L2e, joint_is_telescopic=False):
    """Ground speed of the mass and the applied extension speed at x, joints X, configuration
    L2e: docs/model.md#kinematics (#more-stages-kinematics), with the end stops and the joint
    rule of the shared kinematics."""
    at_stop = (L2e >= hi - POSITION_SLACK and v_B > 0) or (L2e <= lo + POSITION_SLACK and v_B < 0)
    vb = 0.0 if at_stop else v_B
    for j, joint in enumerate(X[:-1], start=1):
        if abs(x - joint) <= POSITION_SLACK:
            # At the joint X_j: heading out, the mass is carried onto stage j + 1; if that
            # stage then pushes it back (v_P + v_B <= 0), it is held at the joint, riding
            # with it at (j - 1) v_B.
            if v_P > 0 or joint_is_telescopic:
                v = _stage_speed(j + 1, v_P, vb)
                return (v if v_P + vb > 0 else (j - 1) * vb), vb
            return _stage_speed(j, v_P, vb), vb
    n = len(X)
    v = _stage_speed(stages.stage_at(X, x), v_P, vb)
    tip = X[-1]
    if x >= tip - POSITION_SLACK and v > (n - 1) * vb:
        v = (n - 1) * vb  # at the tip the mass rides with the last stage
    if x <= POSITION_SLACK and v < 0:
        v = 0.0
    return v, vb


def motion_duration(v_P, v_B, start, dest, tip0, geometry):
    """Time for the mass to go from `start` to `dest` (ground positions, m) with
    the drives at constant v_P, v_B from t = 0, following the mass across the
    joints and the drives onto their end stops. A mass that starts at a joint
    with its destination beyond it starts on the outer stage (see JOINT_OFFSET).
    Raises HarnessError when the mass never gets there."""
    check_geometry(start, dest, tip0, geometry)
    L1, d = geometry["L1"], stage_offsets(geometry)
    n = len(d) + 1
    lo, hi = extension_limits(geometry)
    t, x, L2e = 0.0, start, extension_of_tip(geometry, tip0)
    X = joints_at(L1, d, L2e)
    joint_start = start_position(start, dest, L1, X) != start
    for _ in range(32):  # each pass crosses one event; a handful are possible
        if abs(x - dest) <= POSITION_SLACK:
            return t
        X = joints_at(L1, d, L2e)
        v, vb = _ground_speed(x, X, v_P, v_B, lo, hi, L2e, joint_start and t == 0.0)
        events = []  # (time from now, kind)
        if v != 0 and (dest - x) / v > 0:
            events.append(((dest - x) / v, "dest"))
        if vb > 0:
            events.append(((hi - L2e) / vb, "stop"))
        elif vb < 0:
            events.append(((lo - L2e) / vb, "stop"))
        for j, joint in enumerate(X[:-1], start=1):
            closing = v - (j - 1) * vb if j > 1 else v   # the mass's speed relative to the joint X_j
            if x < joint - POSITION_SLACK and closing > 0:
                events.append(((joint - x) / closing, f"joint{j}"))
            if x > joint + POSITION_SLACK and closing < 0:
                events.append(((joint - x) / closing, f"joint{j}"))
        tip_speed = (n - 1) * vb
        # on the last stage, or on its joint moving out onto it
        on_last = x > X[-2] + POSITION_SLACK or (abs(x - X[-2]) <= POSITION_SLACK and v > (n - 2) * vb)
        if on_last and v > tip_speed and x < X[-1] - POSITION_SLACK:
            events.append(((X[-1] - x) / (v - tip_speed), "tip"))
        if x > POSITION_SLACK and v < 0:
            events.append((-x / v, "root"))
        events = [e for e in events if e[0] > 0]
        if not events:
            break
        step, kind = min(events)
        if kind == "dest":
            return t + step
        t += step
        x += v * step
        L2e += vb * step
        if kind.startswith("joint"):
            x = joints_at(L1, d, L2e)[int(kind[5:]) - 1]
        elif kind == "stop":
            L2e = hi if vb > 0 else lo
        elif kind == "tip":
            x = joints_at(L1, d, L2e)[-1]
        elif kind == "root":
            x = 0.0
    raise HarnessError(f"destination {dest:g} m is never reached from {start:g} m "
                       f"with v_P = {v_P:g} m/s, v_B = {v_B:g} m/s (tip at {tip0:g} m)")
