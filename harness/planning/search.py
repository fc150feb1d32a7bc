"""The planner's search: a coarse grid, then a compass (pattern) search from
its best point, for a merit that costs one simulation per point.

Both stages hand whole sets of points to `merit_of` at once, so a cluster runs
them side by side: the grid in one set, then each compass iteration's 2 n
neighbours (every variable one step up and down) in one set. The compass
search moves to the best neighbour that improves on the incumbent and halves
the steps when none does; it stops when the steps fall below `step_min` or the
budget of evaluations is spent. It needs no derivative, which the merit does
not have: the time to destination is smooth, but a limit that is exceeded adds
a penalty with a kink (harness.planning.plan), and the vibration of a ramp
against its duration has kinks of its own (|sin x / x|).
"""

from dataclasses import dataclass, field
import itertools
import math


@dataclass
class SearchResult:
    best: tuple
    merit: float
    evaluations: int
    history: list = field(default_factory=list)   # [(point, merit)] in the order evaluated


def _clip(x, lower, upper):
    return tuple(min(max(v, lo), hi) for v, lo, hi in zip(x, lower, upper))


def _key(x):
    return tuple(round(v, 9) for v in x)


def grid(axes):
    """Cartesian product of the per-variable value lists."""
    return [tuple(p) for p in itertools.product(*axes)]


def minimise(merit_of, start_points, lower, upper, step, step_min, budget):
    """Minimise merit over the box [lower, upper].

    merit_of(list of points) -> list of merits (floats; inf for a point that
    cannot be run). start_points: the coarse grid. step: initial compass step
    per variable; step_min: the smallest (per variable)."""
    if not start_points:
        raise ValueError("the search needs at least one start point")
    seen = {}
    history = []

    def evaluate(points):
        fresh = []
        for p in points:
            p = _clip(p, lower, upper)
            if _key(p) not in seen and _key(p) not in {_key(q) for q in fresh}:
                fresh.append(p)
        room = budget - len(seen)
        fresh = fresh[:max(0, room)]
        if fresh:
            for p, m in zip(fresh, merit_of(fresh)):
                m = float(m) if m is not None and not math.isnan(m) else math.inf
                seen[_key(p)] = (p, m)
                history.append((p, m))
        return fresh

    evaluate(start_points)
    best_p, best_m = min(seen.values(), key=lambda pm: pm[1])
    h = list(step)
    while any(hi >= lo for hi, lo in zip(h, step_min)) and len(seen) < budget:
        neighbours = []
        for i in range(len(best_p)):
            if h[i] < step_min[i]:
                continue
            for sign in (1, -1):
                x = list(best_p)
                x[i] += sign * h[i]
                neighbours.append(tuple(x))
        evaluate(neighbours)
        candidates = [seen[_key(_clip(x, lower, upper))] for x in neighbours
                      if _key(_clip(x, lower, upper)) in seen]
        improved = [pm for pm in candidates if pm[1] < best_m - 1e-12]
        if improved:
            best_p, best_m = min(improved, key=lambda pm: pm[1])
        else:
            h = [v / 2 for v in h]
    return SearchResult(best_p, best_m, len(seen), history)
