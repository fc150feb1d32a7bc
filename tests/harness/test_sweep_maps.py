"""The sweep's maps set the end-stop runs apart from the colour scale of the
vibration, and switch to a logarithmic scale when the values span decades."""

import math

from matplotlib.colors import LogNorm

from harness.sweep import maps


def _row(v_P, v_B, u, end_stop, status="ok"):
    return {"v_P": v_P, "v_B": v_B, "status": status, "u_dyn_p2p_motion": u, "time_to_destination": 2.0,
            "end_stop": end_stop}


ROWS = [_row(-2.0, -0.5, 1.7e-3, 0.0), _row(-2.0, 0.5, 0.26e-3, 0.0), _row(-0.5, -0.5, 0.4e-3, 0.0),
        _row(-0.5, 0.5, 20e-3, 1.0), _row(0.0, 0.5, math.nan, 0.0, "unreachable"),
        _row(0.0, -0.5, 0.01e-3, 0.0)]


def test_end_stop_cells_are_known_and_left_off_the_scale():
    vP, vB, grid, stopped = maps._grid(ROWS, "u_dyn_p2p_motion", 1e3)
    assert vP == [-2.0, -0.5, 0.0] and vB == [-0.5, 0.5]
    assert stopped.tolist() == [[False, False, False], [False, True, False]]
    norm = maps._norm(grid[~stopped])
    # 0.01 .. 1.7 mm: the strategies' range, logarithmic (more than LOG_SPAN); 20 mm is not on it
    assert isinstance(norm, LogNorm)
    assert abs(norm.vmin - 0.01) < 1e-12 and abs(norm.vmax - 1.7) < 1e-12


def test_a_narrow_positive_range_stays_linear():
    assert not isinstance(maps._norm(maps._grid(ROWS[:3], "u_dyn_p2p_motion", 1e3)[2]), LogNorm)


def test_every_map_draws(tmp_path):
    front = [ROWS[0], ROWS[5]]
    for key, label, unit, factor in (("u_dyn_p2p_motion", "u_dyn", "mm", 1e3),
                                     ("time_to_destination", "time", "s", 1.0), ("end_stop", "stop", "", 1.0)):
        path = maps.draw_map(ROWS, ["v_P", "v_B"], key, label, unit, factor, front, "u_dyn_p2p_motion",
                             str(tmp_path / f"{key}.png"))
        assert (tmp_path / f"{key}.png").stat().st_size > 1000 and path.endswith(".png")
