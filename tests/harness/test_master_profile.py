"""The harness's master feeds the drive table exactly: value and slope at every
communication point, the table's corners stepped to, so the positions of the
mass and the beam are the table's integral at any communication step."""

from types import SimpleNamespace

import numpy as np
import pytest

from harness.errors import HarnessError
from harness.master.profile_master import input_rows
from harness.master.simulate import load_fmu, run_parameters, simulate_motion
from harness.motion.profiles import drive_table, exact_profile, held_profile, plan_motion


def _motion(fmu_path, startup=0.0):
    # The mass on the constant beam (ground speed v_P), the beam retracting
    # freely: x_P and L2e are the plain integrals of v_P and v_B. The arrival
    # (2.0667 s) and so the ramp's corners fall between the communication points.
    return plan_motion("ramped", 1.5, -0.3, 1.0, 4.1, 19.0, run_parameters(load_fmu(fmu_path), {}),
                       ramp=0.2, settle=0.3, startup=startup)


def _integral(table, t, column):
    """Closed form: the integral of a piecewise-linear column from 0 to each t."""
    tt, v = table["time"], table[column]
    cumulative = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(tt))])
    k = np.clip(np.searchsorted(tt, t, side="right") - 1, 0, len(tt) - 2)
    v_t = np.interp(t, tt, v)
    return cumulative[k] + 0.5 * (v[k] + v_t) * (t - tt[k])


@pytest.mark.parametrize("step", [1e-3, 10e-3])
@pytest.mark.parametrize("startup", [0.0, 0.5])
def test_positions_are_the_integral_of_the_table(fmu_path, step, startup):
    motion = _motion(fmu_path, startup)
    assert abs(motion.t_arrival / step - round(motion.t_arrival / step)) > 0.1  # a corner between points
    s = simulate_motion(load_fmu(fmu_path), motion, step=step)
    table = drive_table(motion)
    t = np.asarray(s["time"])
    assert np.max(np.abs(s["x_P"] - (1.0 + _integral(table, t, "v_P")))) < 1e-9
    assert np.max(np.abs(s["L2e"] - (8.3 + _integral(table, t, "v_B")))) < 1e-9


def test_sample_and_hold_does_not_follow_the_ramp(fmu_path):
    # fmpy's way (each value held over its step): the ramp reaches the FMU up to
    # one step late, so the mass stops far from the table's integral; the
    # agreement above is due to the slopes and the corners.
    motion = _motion(fmu_path)
    step = 10e-3
    held = simulate_motion(load_fmu(fmu_path), motion, step=step, sample_and_hold=True)
    expected = 1.0 + _integral(drive_table(motion), np.asarray(held["time"]), "v_P")
    assert abs(held["x_P"][-1] - expected[-1]) > 0.2 * 1.5 * step


def test_output_step_does_not_change_the_motion(fmu_path):
    # Arrival at 2.003 s: the ramp's corners lie on the 1 ms grid of the
    # internal steps but between the 5 ms communication points. Stepping to
    # them, the 5 ms run makes the same internal steps with the same drive
    # values as the 1 ms run, so it samples the same history to round-off;
    # held, the 5 ms run would be up to 5 ms late on the ramp.
    fmu = load_fmu(fmu_path)
    motion = plan_motion("on-grid", 1.5, -0.3, 1.0, 1.0 + 1.5 * 2.003, 19.0, run_parameters(fmu, {}),
                         ramp=0.2, settle=0.3)
    assert motion.t_arrival == pytest.approx(2.003, abs=1e-9)
    fine = simulate_motion(fmu, motion, step=1e-3)
    coarse = simulate_motion(fmu, motion, step=5e-3)
    n = min(len(coarse), (len(fine) - 1) // 5 + 1)
    assert np.allclose(coarse["time"][:n], fine["time"][::5][:n], atol=1e-12, rtol=0)
    for name in ("u_tip", "x_P", "L2e"):
        assert np.max(np.abs(coarse[name][:n] - fine[name][::5][:n])) < 1e-9, name


def test_profile_steps_to_every_corner_and_keeps_slopes():
    table = np.array([(0.0, 1.0), (0.0125, 1.0), (0.0325, 0.0)], dtype=[("time", float), ("v_P", float)])
    p = exact_profile(table, np.arange(5) * 0.01)
    assert p.times.tolist() == pytest.approx([0.0, 0.01, 0.0125, 0.02, 0.03, 0.0325, 0.04])
    assert p.times[p.outputs].tolist() == pytest.approx([0.0, 0.01, 0.02, 0.03, 0.04])
    assert p.slopes["v_P"].tolist() == pytest.approx([0.0, 0.0, -50.0, -50.0, -50.0, 0.0, 0.0])
    # value + slope * step reaches the next point's value on every step
    v, dv = p.values["v_P"], p.slopes["v_P"]
    assert np.allclose(v[:-1] + dv[:-1] * np.diff(p.times), v[1:])
    h = held_profile(table, np.arange(5) * 0.01)
    assert h.times.size == 5 and not np.any(h.slopes["v_P"])


def test_a_jump_in_the_table_is_refused():
    table = np.array([(0.0, 1.0), (1.0, 1.0), (1.0, 0.0)], dtype=[("time", float), ("v_P", float)])
    with pytest.raises(HarnessError, match="strictly increasing"):
        exact_profile(table, [0.0, 0.5, 1.5])


def _description(*names):
    variables = [SimpleNamespace(name=n, causality="input", type="Real", variability="continuous",
                                 valueReference=i + 1, start="0.25" if n == "a_base" else "0")
                 for i, n in enumerate(names)]
    variables.append(SimpleNamespace(name="u_tip", causality="output", type="Real", variability="continuous",
                                     valueReference=99, start=None))
    return SimpleNamespace(modelVariables=variables)


def test_every_continuous_input_is_fed_and_those_not_in_the_table_keep_their_start():
    # An FMU with the base-motion inputs besides the drives.
    table = np.array([(0.0, 1.0, 0.5), (1.0, 0.0, 0.5)], dtype=[("time", float), ("v_P", float), ("v_B", float)])
    profile = exact_profile(table, [0.0, 0.5, 1.0])
    vrs, values, slopes = input_rows(_description("v_P", "v_B", "a_base", "omega_base", "alpha_base"), profile)
    assert vrs.tolist() == [1, 2, 3, 4, 5]
    assert values[:, 0].tolist() == [1.0, 0.5, 0.0] and slopes[:2, 0].tolist() == [-1.0, -1.0]
    assert values[:, 2].tolist() == [0.25] * 3 and not np.any(slopes[:, 2:])
    with pytest.raises(HarnessError, match="not continuous inputs of the FMU"):
        input_rows(_description("v_P"), profile)
