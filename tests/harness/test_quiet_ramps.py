"""Ramps and shapers against a single mode integrated here (no FMU).

The mode: q'' + 2 zeta w q' + w^2 q = -a(t), the relative motion of an
oscillator whose base is driven with the acceleration a = dv/dt of a drive
table. A sudden change of speed V leaves it swinging with amplitude V / w (the
step response). Closed forms the tests hold the harness's ramps to: a linear
ramp of duration T leaves |sin(pi f T) / (pi f T)| of that; the ZV shaper
(impulses 1/2, 1/2 half a period apart) leaves |cos(pi f / (2 f_d))| times
what its base ramp leaves, the ZVD the square of that cosine, and both nothing
at the design frequency f_d.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from harness.errors import HarnessError
from harness.motion.moves import combined_table, drive_move, travelled
from harness.motion.ramps import (SCURVE_SEGMENTS, linear_transition, reversed_transition, scurve_transition, shaped_transition,
                                  shaper_impulses, transition)

F = 1.3          # Hz, a boom-like first mode
V = 1.5          # m/s, the speed change


def residual_amplitude(points, f=F, zeta=0.0, speed=V):
    """Amplitude of the free vibration after the velocity change speed * s(tau)
    given by the transition's corners, integrated segment by segment."""
    w = 2 * math.pi * f
    y = np.zeros(2)
    for (t0, s0), (t1, s1) in zip(points, points[1:]):
        if t1 <= t0:
            continue
        a = speed * (s1 - s0) / (t1 - t0)
        sol = solve_ivp(lambda t, z: [z[1], -a - 2 * zeta * w * z[1] - w * w * z[0]], (t0, t1), y,
                        method="DOP853", rtol=1e-12, atol=1e-14)
        y = sol.y[:, -1]
    wd = w * math.sqrt(1 - zeta ** 2)
    # free vibration q = A e^{-zeta w t} cos(wd t + phi): amplitude at the end of the transition
    return math.hypot(y[0], (y[1] + zeta * w * y[0]) / wd)


STEP = V / (2 * math.pi * F)


def test_a_sudden_change_leaves_the_step_response():
    tiny = 1e-6 / F
    assert residual_amplitude(linear_transition(tiny)) == pytest.approx(STEP, rel=1e-6)


@pytest.mark.parametrize("periods", [0.2, 0.5, 0.75, 1.0, 1.5, 2.0, 2.6])
def test_linear_ramp_residual_follows_sinc(periods):
    T = periods / F
    x = math.pi * F * T
    expected = abs(math.sin(x) / x) * STEP
    assert residual_amplitude(linear_transition(T)) == pytest.approx(expected, abs=1e-7 * STEP)


@pytest.mark.parametrize("kind", ["zv", "zvd"])
@pytest.mark.parametrize("base", [0.05, 0.3, 0.9])
def test_shapers_leave_no_residual_at_the_design_frequency(kind, base):
    points = transition(kind, base, frequency=F)
    assert residual_amplitude(points) < 1e-7 * STEP
    # and the stop is as quiet as the start
    assert residual_amplitude(reversed_transition(points)) < 1e-7 * STEP


@pytest.mark.parametrize("kind, power", [("zv", 1), ("zvd", 2)])
def test_shaper_sensitivity_off_the_design_frequency(kind, power):
    f_design, base = F / 1.2, 0.25
    points = transition(kind, base, frequency=f_design)
    x = math.pi * F * base
    expected = abs(math.cos(math.pi * F / (2 * f_design))) ** power * abs(math.sin(x) / x) * STEP
    assert residual_amplitude(points) == pytest.approx(expected, abs=1e-7 * STEP)


def test_damped_zv_cancels_a_damped_mode():
    zeta = 0.05
    points = transition("zv", 0.2, frequency=F, zeta=zeta)
    assert residual_amplitude(points, zeta=zeta) < 1e-7 * STEP
    # the undamped design on the damped mode does not
    assert residual_amplitude(transition("zv", 0.2, frequency=F), zeta=zeta) > 1e-2 * STEP


def test_one_period_linear_ramp_is_zv_of_a_half_period_base():
    zv = shaped_transition(0.5 / F, shaper_impulses("zv", F))
    tau = np.linspace(0, 1 / F, 101)
    line = linear_transition(1 / F)
    assert np.interp(tau, *zip(*zv)) == pytest.approx(np.interp(tau, *zip(*line)), abs=1e-12)


def _scurve_table_bound(D, segments=SCURVE_SEGMENTS):
    """The table interpolates the S-curve's velocity exactly at its corners and
    within max|s''| h^2 / 8 = V / (2 n^2) between them. Integrating the base
    acceleration error by parts, that velocity error moves q and q'/w by at
    most w D V / (2 n^2) each: sqrt(2) w D / (2 n^2) of the step response."""
    w = 2 * math.pi * F
    return math.sqrt(2) * w * D / (2 * segments ** 2) * STEP


def test_scurve_residual_follows_sinc_squared_and_vanishes_at_two_periods():
    # The triangular acceleration is two rectangles of D/2 convolved: residual
    # sinc(f D / 2)^2 of the step, zero at D = 2 / f.
    D = 1.4 / F
    x = math.pi * F * D / 2
    assert residual_amplitude(scurve_transition(D)) == pytest.approx((math.sin(x) / x) ** 2 * STEP,
                                                                     abs=_scurve_table_bound(D))
    assert residual_amplitude(scurve_transition(2 / F)) < _scurve_table_bound(2 / F)


def test_drive_move_covers_its_distance_and_respects_its_ramps():
    start, stop = transition("zv", 0.3, frequency=F), reversed_transition(linear_transition(0.8))
    move = drive_move(-3.0, 1.5, start, stop)
    assert move.distance == pytest.approx(-3.0, abs=1e-12)
    assert travelled(move, move.duration + 1) == pytest.approx(-3.0, abs=1e-12)
    assert move.peak_speed == 1.5
    # ZV base ramp of 0.3 s carries half the speed change: 0.75 / 0.3 m/s^2; the stop 1.5 / 0.8
    assert move.peak_acceleration == pytest.approx(max(0.75 / 0.3, 1.5 / 0.8))
    assert move.corners[0] == (0.0, 0.0) and move.corners[-1][1] == 0.0
    # too short to reach the cruise speed: same ramps, lower peak
    short = drive_move(0.3, 1.5, linear_transition(0.4), reversed_transition(linear_transition(0.4)))
    assert short.peak_speed == pytest.approx(0.3 / 0.4)
    assert short.distance == pytest.approx(0.3)


def test_combined_table_keeps_every_corner_of_both_drives():
    mP = drive_move(2.0, 1.5, linear_transition(0.3), reversed_transition(linear_transition(0.5)))
    mB = drive_move(-0.5, 0.5, linear_transition(0.7), reversed_transition(linear_transition(0.2)))
    table = combined_table(mP, mB, 5.0)
    for move, column in ((mP, "v_P"), (mB, "v_B")):
        for t, v in move.corners:
            k = int(np.nonzero(table["time"] == t)[0][0])
            assert table[column][k] == pytest.approx(v)
    assert table["time"][-1] == 5.0 and table["v_P"][-1] == 0.0 and table["v_B"][-1] == 0.0


def test_bad_ramps_are_refused():
    with pytest.raises(HarnessError, match="ramp duration must be positive"):
        linear_transition(0.0)
    with pytest.raises(HarnessError, match="shaper frequency"):
        shaper_impulses("zv", -1.0)
    with pytest.raises(HarnessError, match="needs the frequency"):
        transition("zvd", 0.2)
    with pytest.raises(HarnessError, match="unknown ramp shape"):
        transition("bang", 0.2)
