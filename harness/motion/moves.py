"""Rest-to-rest moves of the two drives and the drive table they make together.

A drive move covers a signed distance (relative travel of the mass on its beam
for v_P, change of L2e for v_B) from rest to rest: a start transition up to
the cruise speed, the cruise, a stop transition down to rest (harness.motion.ramps).
When the distance is too short to reach the cruise speed with the two
transitions, the move keeps its transitions and lowers its peak speed (no
cruise). Both drives start at t = 0; each stops when its own distance is done.

The table is the union of the two drives' corners, so it is exact for both:
between corners each velocity is linear.
"""

from dataclasses import dataclass

import numpy as np

from harness.motion.ramps import peak_slope, transition_area

TABLE_DTYPE = [("time", np.float64), ("v_P", np.float64), ("v_B", np.float64)]


@dataclass(frozen=True)
class DriveMove:
    """One drive's rest-to-rest velocity history as corners (t, v)."""
    corners: tuple
    peak_speed: float      # |v| reached
    peak_acceleration: float

    @property
    def duration(self):
        return self.corners[-1][0] if self.corners else 0.0

    @property
    def distance(self):
        return float(sum(0.5 * (v0 + v1) * (t1 - t0)
                         for (t0, v0), (t1, v1) in zip(self.corners, self.corners[1:])))


def drive_move(distance, speed, start, stop):
    """A DriveMove over `distance` with cruise speed `speed` > 0, the start
    transition `start` (0 -> 1) and the stop transition `stop` (1 -> 0)."""
    if distance == 0:
        return DriveMove((), 0.0, 0.0)
    area = transition_area(start) + transition_area(stop)
    span = abs(distance)
    peak = min(speed, span / area)
    cruise = span / peak - area
    sign = 1.0 if distance > 0 else -1.0
    corners = [(tau, sign * peak * s) for tau, s in start]
    t_stop = start[-1][0] + max(cruise, 0.0)
    if cruise <= 1e-12:
        corners = corners[:-1]  # the last start corner is the first stop corner
    corners += [(t_stop + tau, sign * peak * s) for tau, s in stop]
    acceleration = peak * max(peak_slope(start), peak_slope(stop))
    return DriveMove(tuple(corners), peak, acceleration)


def _velocity(move, times):
    if not move.corners:
        return np.zeros_like(times)
    t = np.array([c[0] for c in move.corners])
    v = np.array([c[1] for c in move.corners])
    return np.interp(times, t, v, left=0.0, right=0.0)


def combined_table(move_P, move_B, t_end):
    """Structured array (time, v_P, v_B) with every corner of both moves,
    then rest until t_end."""
    times = sorted({0.0, t_end} | {c[0] for c in move_P.corners} | {c[0] for c in move_B.corners})
    times = np.array([t for t in times if t <= t_end])
    table = np.empty(len(times), dtype=TABLE_DTYPE)
    table["time"] = times
    table["v_P"] = _velocity(move_P, times)
    table["v_B"] = _velocity(move_B, times)
    return table


def travelled(move, t):
    """Distance the drive has covered by time t (exact for the corners)."""
    if not move.corners:
        return 0.0
    done = 0.0
    for (t0, v0), (t1, v1) in zip(move.corners, move.corners[1:]):
        if t <= t0:
            break
        te = min(t, t1)
        ve = v0 + (v1 - v0) * (te - t0) / (t1 - t0) if t1 > t0 else v1
        done += 0.5 * (v0 + ve) * (te - t0)
    return done
