"""The planner's search on synthetic merits whose optimum is known in closed form."""

import math

import pytest
from scipy.optimize import brentq

from harness.planning.search import grid, minimise


def sinc(x):
    return math.sin(math.pi * x) / (math.pi * x)


def test_finds_the_minimum_of_a_bowl():
    calls = []

    def merit_of(points):
        calls.append(len(points))
        return [(x - 0.73) ** 2 + 2 * (y - 1.31) ** 2 for x, y in points]

    result = minimise(merit_of, grid([(0.5, 2.0), (0.5, 2.0)]), (0.0, 0.0), (4.0, 4.0), (0.25, 0.25),
                      (1e-3, 1e-3), 200)
    assert result.best == pytest.approx((0.73, 1.31), abs=2e-3)
    assert calls[0] == 4 and max(calls[1:]) <= 4   # grid in one set, then 2 n neighbours per set


def test_finds_the_fastest_ramp_that_meets_a_sinc_limit():
    # Time = start + stop ramp (in periods); the residual of the stop ramp is
    # |sinc(stop)| and must stay below 0.1; the start ramp is free, down to its
    # acceleration bound 0.5. The fastest feasible point: start 0.5, stop at
    # the smaller root of |sinc| = 0.1 near one period (found here by brentq).
    limit = 0.1
    stop_best = brentq(lambda x: abs(sinc(x)) - limit, 0.8, 1.0)

    def merit_of(points):
        return [a + b + 10 * max(0.0, abs(sinc(b)) / limit - 1) for a, b in points]

    result = minimise(merit_of, grid([(0.5, 1.0), (0.5, 1.0)]), (0.5, 0.3), (4.0, 4.0), (0.25, 0.25),
                      (1e-3, 1e-3), 200)
    assert result.best[0] == pytest.approx(0.5, abs=1e-12)
    assert result.best[1] == pytest.approx(stop_best, abs=2e-3)
    assert abs(sinc(result.best[1])) <= limit


def test_the_budget_bounds_the_evaluations():
    seen = []

    def merit_of(points):
        seen.extend(points)
        return [x * x for (x,) in points]

    result = minimise(merit_of, [(3.0,), (2.0,)], (-5.0,), (5.0,), (0.5,), (1e-6,), 7)
    assert result.evaluations == len(seen) == 7
