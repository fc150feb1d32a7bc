"""Pareto front of two figures of merit, both to be minimised (time to
destination against vibration): the runs that no other run beats on one
without losing on the other.

Run a dominates run b when a is no worse on both and better on one. Sorting
by (time, vibration) and walking forward, a run is on the front exactly when
its vibration is below that of every run before it; equal runs (same time and
vibration) dominate nobody among themselves, so each of them is kept.
"""

import math


def front_mask(times, vibrations):
    """[bool] per run: on the front. Runs with a NaN in either are never on it."""
    points = [(t, v, k) for k, (t, v) in enumerate(zip(times, vibrations))
              if math.isfinite(t) and math.isfinite(v)]
    points.sort()
    mask = [False] * len(times)
    best = math.inf        # lowest vibration among runs strictly faster
    group_best = math.inf  # lowest vibration at the current time
    current_time = None
    for t, v, k in points:
        if t != current_time:
            best = min(best, group_best)
            group_best = math.inf
            current_time = t
        # Beaten by a faster run with no more vibration, or by a run of the
        # same time with less vibration (sorted: the first of the group).
        if v < best and v <= group_best:
            mask[k] = True
        group_best = min(group_best, v)
    return mask


def front_rows(rows, time_key, vibration_key, status):
    """The rows of the front among those with the given status, fastest first."""
    candidates = [r for r in rows if r is not None and r["status"] == status]
    mask = front_mask([r[time_key] for r in candidates], [r[vibration_key] for r in candidates])
    front = [r for r, on in zip(candidates, mask) if on]
    return sorted(front, key=lambda r: (r[time_key], r[vibration_key]))
