"""Figures of merit on a synthetic series whose values are known in closed form."""

import numpy as np
import pytest

from harness.motion.profiles import Motion
from harness.motion.metrics import METRIC_OUTPUTS, arrival_time_measured, figures_of_merit, format_metrics


def _series():
    # motion 0..2 s, ramp 2..2.2 s, settle 2.2..4.2 s, 1 ms samples
    t = np.arange(4201) * 1e-3
    motion = Motion("synthetic", 1.5, 0.0, 2.0, 5.0, 19.0, 2.0, 0.2, 2.0)
    u_static = np.where(t <= 2.0, -0.27 - 0.01 * t / 2.0, -0.28)
    u_dyn = np.where(t <= 2.0, 3e-3 * np.sin(2 * np.pi * t), 1e-3 * np.sin(2 * np.pi * t))
    v_tip = 0.05 * np.cos(2 * np.pi * t)            # RMS over whole periods: 0.05 / sqrt(2)
    a_tip = np.where(t <= 2.0, 0.4, 0.1) * np.sin(2 * np.pi * 2 * t)
    x_P = np.clip(2.0 + 1.5 * t, None, 5.3)
    end_stop = t > 3.0
    return motion, dict(time=t, u_tip=u_static + u_dyn, u_static=u_static, u_dyn=u_dyn,
                        v_tip=v_tip, a_tip=a_tip, x_P=x_P, at_end_stop=end_stop)


def test_known_values():
    motion, s = _series()
    m = figures_of_merit(s, motion)
    assert m["time_to_destination"] == pytest.approx(2.0, abs=1e-9)
    assert m["u_dyn_p2p_motion"] == pytest.approx(6e-3, rel=1e-9)      # peaks at 0.25 s and 0.75 s
    assert m["u_dyn_peak_motion"] == pytest.approx(3e-3, rel=1e-9)
    assert m["u_dyn_p2p_settle"] == pytest.approx(2e-3, rel=1e-9)
    assert m["u_dyn_peak_settle"] == pytest.approx(1e-3, rel=1e-9)
    # 2001 samples over two whole periods: the trapezoid-free mean differs by 1/2001 of a sample
    assert m["v_tip_rms_motion"] == pytest.approx(0.05 / np.sqrt(2), rel=1e-3)
    assert m["a_tip_peak_motion"] == pytest.approx(0.4, rel=1e-9)
    assert m["a_tip_peak_settle"] == pytest.approx(0.1, rel=1e-9)
    assert m["sag_start"] == pytest.approx(0.27)
    assert m["sag_end"] == pytest.approx(0.28)
    assert m["sag_change_motion"] == pytest.approx(0.01)
    assert m["end_stop"] == 1.0
    assert "u_dyn peak-to-peak, motion" in format_metrics(m) and "6 mm" in format_metrics(m)


def test_arrival_interpolates_between_samples():
    t = np.array([0.0, 1.0, 2.0])
    assert arrival_time_measured(t, np.array([8.0, 6.0, 4.0]), 8.0, 5.0) == pytest.approx(1.5)
    assert np.isnan(arrival_time_measured(t, np.array([8.0, 7.0, 6.0]), 8.0, 5.0))


def test_no_settle_window_gives_nan():
    motion, s = _series()
    import dataclasses
    m = figures_of_merit(s, dataclasses.replace(motion, settle=0.0))
    assert np.isnan(m["u_dyn_p2p_settle"]) and np.isnan(m["a_tip_peak_settle"])
    assert "n/a" in format_metrics(m)


def test_the_outputs_a_sweep_records_are_every_one_its_figures_read():
    # harness.sweep.cluster records METRIC_OUTPUTS only: with every other output gone the figures
    # are the same (a missing name would raise, or turn the drives' figures into NaN).
    motion, s = _series()
    t = s["time"]
    full = dict(s, v_P=np.full(t.size, 1.5), v_B=np.zeros(t.size), F_drive_P=400.0 * np.sin(t),
                F_drive_B=-900.0 * np.cos(t), F_root=np.ones(t.size), L2e=np.full(t.size, 8.3), f1=np.ones(t.size))
    kept = {name: values for name, values in full.items() if name in ("time", "v_P", "v_B") + METRIC_OUTPUTS}
    assert set(full) - set(kept) == {"F_root", "L2e", "f1"}
    every, recorded = figures_of_merit(full, motion), figures_of_merit(kept, motion)
    assert not np.isnan(every["F_drive_P_peak"]) and not np.isnan(every["power_B_peak"])
    assert recorded == every
