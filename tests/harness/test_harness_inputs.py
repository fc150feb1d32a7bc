"""The drive table: at speed from t = 0, linear ramp at arrival, rest."""

import numpy as np
import pytest

from harness.motion.profiles import Motion, communication_times, drive_table, plan_motion, sample_drives
from harness.errors import HarnessError

GEOMETRY = dict(L1=10.7, L2=10.7, L_max=20.0, L2e_min=0.5)


def test_table_and_sampling():
    m = plan_motion("x", 1.5, -0.5, 2.0, 5.0, 19.0, GEOMETRY, ramp=0.2, settle=3.0)
    table = drive_table(m)
    assert table["time"].tolist() == pytest.approx([0.0, 2.0, 2.2, 5.2])
    times = communication_times(m, 1e-3)
    assert len(times) == 5201 and times[-1] == pytest.approx(5.2)
    v_P, v_B = sample_drives(table, times)
    assert v_P[0] == 1.5 and v_B[0] == -0.5           # at speed from t = 0
    assert v_P[2000] == pytest.approx(1.5)              # arrival: the ramp starts
    assert v_P[2100] == pytest.approx(0.75)             # half way down the ramp
    assert v_B[2100] == pytest.approx(-0.25)
    assert np.all(v_P[2200:] == 0) and np.all(v_B[2200:] == 0)


def test_mass_moves_on_during_the_ramp():
    # Documented in inputs.py: the ramp adds half the ground speed times the ramp.
    m = plan_motion("x", 1.5, 0.0, 2.0, 5.0, 19.0, GEOMETRY, ramp=0.2, settle=0.0)
    times = communication_times(m, 1e-4)
    v_P, _ = sample_drives(drive_table(m), times)
    travelled = np.trapezoid(v_P, times)
    assert travelled == pytest.approx(3.0 + 1.5 * 0.2 / 2, rel=1e-6)


@pytest.mark.parametrize("ramp, settle, fragment", [(0.0, 3.0, "ramp"), (0.2, -1.0, "settle"),
                                                     (float("nan"), 3.0, "finite")])
def test_bad_windows(ramp, settle, fragment):
    with pytest.raises(HarnessError, match=fragment):
        plan_motion("x", 1.5, 0.0, 2.0, 5.0, 19.0, GEOMETRY, ramp=ramp, settle=settle)


def test_stop_time_rounds_up_to_the_grid():
    m = Motion("x", 1.0, 0.0, 0.0, 1.0, 19.0, 1.00049, 0.2, 0.0)
    assert communication_times(m, 1e-3)[-1] == pytest.approx(1.201)


def _ground_path(table, t, x0, L1=10.7):
    """x_P(t) by fine explicit integration of the ground-speed rule (on one beam here)."""
    v_P, v_B = sample_drives(table, t)
    v = np.where(x0 > L1, v_P + v_B, v_P)
    return x0 + np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])


@pytest.mark.parametrize("startup", [0.0, 0.5, 1.0, 3.0, 6.0])
def test_startup_ramp_delays_arrival(startup):
    # MOTB-PBM-2: 3 m at 1 m/s on the telescopic beam; ramp up over `startup` seconds
    m = plan_motion("x", -1.5, 0.5, 18.5, 15.5, 18.5, GEOMETRY, settle=0.0, startup=startup)
    table = drive_table(m)
    assert table["v_P"][0] == (0.0 if startup else -1.5)
    t = np.linspace(0.0, m.t_arrival, 200001)
    x = _ground_path(table, t, 18.5)
    assert x[-1] == pytest.approx(15.5, abs=1e-6)   # the mass is at its destination at arrival
    assert np.all(x[:-1] > 15.5 - 1e-9)
