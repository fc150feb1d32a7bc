"""What a plan must achieve: the travel of the two drives, the limits on the
drives and on the vibration, and the check of both before any simulation.

Limits are SI inside the harness; the command line takes the vibration limits
in millimetres. A bad limit (not a positive finite number) and an impossible
motion (off the boom, beyond an end stop, across the joint while the beam
moves, nothing to do) are HarnessErrors with one line naming the culprit.
"""

from dataclasses import dataclass
import math

from harness.errors import HarnessError
from harness.motion.geometry import (POSITION_SLACK, check_geometry, extension_limits, extension_of_tip, joints_at,
                                     stage_offsets, start_position, tip_position)
from harness.motion.rest_to_rest import STOP_MARGIN, Travel, crossing_check, drive_distances
from harness.motion.stages import stage_at


@dataclass(frozen=True)
class Limits:
    """Drive limits [m/s, m/s^2] and vibration limits [m, m/s^2]; None: not limited."""
    v_P: float = 1.5            # cruise speed of the mass drive
    v_B: float = 0.5            # cruise speed of the extension
    a_P: float = 2.0            # acceleration of the mass drive
    a_B: float = 1.0            # acceleration of the extension
    residual: float = 2e-3      # peak-to-peak u_dyn after the stop
    motion_vibration: float = None   # peak-to-peak u_dyn during the motion
    a_tip: float = None         # peak |a_tip|, during the motion and after
    F_P: float = None           # peak |F_drive_P|, the mass drive's force [N]
    F_B: float = None           # peak |F_drive_B|, the extension drive's force [N]


# limit field -> (figure of merit it bounds, what it is, unit shown, factor SI -> shown)
VIBRATION_LIMITS = {
    "residual": ("u_dyn_p2p_settle", "peak-to-peak u_dyn after the stop", "mm", 1e3),
    "motion_vibration": ("u_dyn_p2p_motion", "peak-to-peak u_dyn during the motion", "mm", 1e3),
    "a_tip": ("a_tip_peak", "peak |a_tip|", "m/s^2", 1.0),
}
DRIVE_LIMITS = {
    "a_P": ("accel_P", "acceleration of the mass drive", "m/s^2", 1.0),
    "a_B": ("accel_B", "acceleration of the extension", "m/s^2", 1.0),
    # Simulated (docs/model.md#axial-load), worst over the m_P range like the vibration.
    "F_P": ("F_drive_P_peak", "peak force of the mass drive", "N", 1.0),
    "F_B": ("F_drive_B_peak", "peak force of the extension drive", "N", 1.0),
}
LIMIT_OPTIONS = {"v_P": "--vP-max", "v_B": "--vB-max", "a_P": "--aP-max", "a_B": "--aB-max",
                 "residual": "--residual", "motion_vibration": "--motion-vibration", "a_tip": "--a-tip",
                 "F_P": "--max-force-P", "F_B": "--max-force-B"}
OPTIONAL_LIMITS = ("motion_vibration", "a_tip", "F_P", "F_B")


def check_limits(limits):
    for name, option in LIMIT_OPTIONS.items():
        value = getattr(limits, name)
        if value is None and name in OPTIONAL_LIMITS:
            continue
        if value is None or not math.isfinite(value) or value <= 0:
            raise HarnessError(f"{option} must be a positive finite number, got {value}")


def case_travel(case, geometry, limits):
    """The Travel of a Table 1 case with the cruise speeds at the limits."""
    travel = drive_distances(case.v_P, case.v_B, case.z_P0, case.z_a, case.tip0, geometry)
    return _with_speeds(travel, limits)


def custom_travel(start, dest, tip0, tip1, geometry, limits):
    """The Travel from (start, tip0) to (dest, tip1), speeds at the limits."""
    for label, value in (("start", start), ("destination", dest), ("tip0", tip0), ("tip1", tip1)):
        if not math.isfinite(value):
            raise HarnessError(f"{label} must be a finite number, got {value}")
    check_geometry(start, dest, tip0, geometry)
    L1, d = geometry["L1"], stage_offsets(geometry)
    lo, hi = extension_limits(geometry)
    tip_lo, tip_hi = tip_position(geometry, lo), tip_position(geometry, hi)
    if not (tip_lo - POSITION_SLACK <= tip1 <= tip_hi + POSITION_SLACK):
        raise HarnessError(f"final tip {tip1:g} m is outside the extension range [{tip_lo:g}, {tip_hi:g}] m")
    if dest > tip1 + POSITION_SLACK:
        raise HarnessError(f"destination {dest:g} m is beyond the final tip {tip1:g} m")
    L2e0 = extension_of_tip(geometry, tip0)
    X0 = joints_at(L1, d, L2e0)
    x0 = min(start_position(start, dest, L1, X0), tip0)
    L2e1 = (min(max(extension_of_tip(geometry, tip1), lo + STOP_MARGIN), hi - STOP_MARGIN) if tip1 != tip0
            else L2e0)
    D_B = L2e1 - L2e0
    stage = stage_at(X0, x0)
    crossing_check(x0, dest, stage, X0, joints_at(L1, d, L2e1), D_B,
                   "plan a move on one beam, or keep the tip still")
    D_P = dest - x0 - (stage - 1) * D_B
    if abs(D_P) < 1e-9:
        D_P = 0.0
    if D_P == 0 and D_B == 0:
        raise HarnessError("nothing to plan: the mass is at its destination and the tip does not move")
    travel = Travel(x0, dest, tip0, D_P, D_B, 0.0, 0.0, stage, L2e0)
    return _with_speeds(travel, limits)


def _with_speeds(travel, limits):
    return Travel(travel.start, travel.dest, travel.tip0, travel.D_P, travel.D_B,
                  limits.v_P if travel.D_P else 0.0, limits.v_B if travel.D_B else 0.0, travel.stage,
                  travel.L2e0)


def parse_range(text, label):
    """(lo, hi) from 'LO:HI'."""
    try:
        lo, hi = (float(v) for v in str(text).split(":"))
    except ValueError:
        raise HarnessError(f"{label} expects LO:HI, got '{text}'") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo <= hi):
        raise HarnessError(f"{label} needs 0 < LO <= HI, got '{text}'")
    return lo, hi
