"""Grid parsing and the Pareto front of harness.sweep.driver and harness.sweep.pareto, on
data whose answer is known by construction (no FMU needed)."""

import math
import random

import pytest

from harness.errors import HarnessError
from harness.sweep.pareto import front_mask, front_rows
from harness.sweep.driver import grid_points, parse_axis, read_list


def test_range_includes_both_ends_and_count():
    assert parse_axis("--vP", "-2:-0.5:7") == pytest.approx([-2, -1.75, -1.5, -1.25, -1, -0.75, -0.5], abs=1e-15)
    assert parse_axis("--vB", "0.5") == [0.5]
    assert parse_axis("--vB", "-0.5,0,0.5") == [-0.5, 0.0, 0.5]
    assert parse_axis("m_P", "300:300:1") == [300.0]


@pytest.mark.parametrize("text", ["0:1:0", "0:1:-3", ""])
def test_empty_grid_is_an_error(text):
    with pytest.raises(HarnessError, match="empty grid"):
        parse_axis("--vP", text)


@pytest.mark.parametrize("text", ["a:b:3", "0:1", "0:1:2.5", "1:2:3:4", "nan", "0:inf:3"])
def test_malformed_axis_is_an_error(text):
    with pytest.raises(HarnessError):
        parse_axis("--vP", text)


def test_grid_is_the_product_of_axes_times_the_list(tmp_path):
    names, points = grid_points({"v_P": [1.0, 2.0], "v_B": [0.0], "m_P": [300.0, 400.0]})
    assert names == ["v_P", "v_B", "m_P"]
    assert points == [(1, 0, 300), (1, 0, 400), (2, 0, 300), (2, 0, 400)]
    path = tmp_path / "runs.csv"
    path.write_text("m_P,v_P\n300,1.5\n500,-1\n")
    names, points = grid_points({"v_P": [9.0], "v_B": [0.1, 0.2]}, read_list(path))
    # The list gives v_P and m_P; v_B comes from its axis for each listed run.
    assert names == ["v_P", "v_B", "m_P"]
    assert points == [(1.5, 0.1, 300), (1.5, 0.2, 300), (-1, 0.1, 500), (-1, 0.2, 500)]


def test_list_without_runs_is_an_empty_grid(tmp_path):
    path = tmp_path / "runs.csv"
    path.write_text("v_P,v_B\n")
    with pytest.raises(HarnessError, match="empty grid"):
        read_list(path)


def dominated_by_definition(points, k):
    t, v = points[k]
    return any(t2 <= t and v2 <= v and (t2 < t or v2 < v) for t2, v2 in points)


def test_front_on_a_hand_made_set():
    #            0        1        2        3 (=0)   4        5 (NaN)  6
    times = [1.0, 2.0, 2.0, 1.0, 3.0, float("nan"), 0.5]
    vibs = [5.0, 3.0, 4.0, 5.0, 3.0, 0.0, 9.0]
    # 6 is fastest; 0 and 3 tie and both stay; 1 beats 2 (same time, less)
    # and 4 (same vibration, faster); the NaN run is never on the front.
    assert front_mask(times, vibs) == [True, True, False, True, False, False, True]


def test_front_matches_the_definition_on_random_points():
    rng = random.Random(6)
    for _ in range(50):
        n = rng.randint(1, 40)
        # Coarse values, so that ties in time, vibration or both occur.
        points = [(rng.randint(0, 8) / 2, rng.randint(0, 8) / 4) for _ in range(n)]
        mask = front_mask([p[0] for p in points], [p[1] for p in points])
        assert mask == [not dominated_by_definition(points, k) for k in range(n)]


def test_front_rows_only_of_the_status_and_fastest_first():
    rows = [{"status": "ok", "t": 2.0, "v": 1.0}, {"status": "unreachable", "t": math.nan, "v": math.nan},
            {"status": "error", "t": 0.1, "v": 0.1}, {"status": "ok", "t": 1.0, "v": 2.0}, None]
    assert front_rows(rows, "t", "v", "ok") == [rows[3], rows[0]]
