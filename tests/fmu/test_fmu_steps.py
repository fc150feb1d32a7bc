"""Communication steps of varying size, and instances that share a process."""

import numpy as np
import pytest

OUTPUTS = ("u_tip", "v_tip", "a_tip", "u_P", "x_P", "L2e")
# A Table 1 motion with everything non-zero: the mass moves forward on the
# constant beam while the telescopic beam extends (MOCB-PFM-2).
MOTION = {"v_P": 1.5, "v_B": 0.5}


def run(slave, steps, **parameters):
    """Outputs after each communication step; the steps are taken in order from t = 0."""
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.set(**parameters, **MOTION)
    slave.fmu.exitInitializationMode()
    t, times, rows = 0.0, [], []
    for h in steps:
        slave.fmu.doStep(t, h)
        t += h
        times.append(t)
        rows.append(slave.real(*OUTPUTS))
    return np.array(times), np.array(rows)


def at_common_points(times_a, rows_a, times_b, rows_b):
    """Rows of both runs at the communication points they share (to 1e-12 s)."""
    ia, ib = [], []
    for i, t in enumerate(times_a):
        j = np.argmin(np.abs(times_b - t))
        if abs(times_b[j] - t) < 1e-12:
            ia.append(i)
            ib.append(j)
    assert len(ia) >= 10
    return rows_a[ia], rows_b[ib]


def test_steps_made_of_whole_internal_steps_give_the_fixed_step_result(new_slave):
    # 0.003 + 0.007 covers the same 10 internal steps of dt = 1 ms as one step
    # of 0.01, so both runs integrate on the same grid: only the rounding of
    # the accumulated times differs, far below 1e-10 m.
    fixed_t, fixed = run(new_slave("fixed"), [0.01] * 150)
    var_t, var = run(new_slave("variable"), [0.003, 0.007, 0.001, 0.004, 0.005] * 75)
    a, b = at_common_points(fixed_t, fixed, var_t, var)
    assert np.max(np.abs(a[:, 0] - b[:, 0])) < 1e-10      # u_tip [m]
    assert np.max(np.abs(a[:, 1] - b[:, 1])) < 1e-8       # v_tip [m/s]
    assert np.max(np.abs(a[:, 3:] - b[:, 3:])) < 1e-10    # u_P, x_P, L2e [m]


def test_steps_off_the_internal_grid_stay_within_the_dt_error(new_slave):
    # Steps of 0.0035 s end with a half internal step, so the grid differs
    # from that of 0.01 s steps. Both are second order in dt with steps no
    # larger than dt, so each is within the error e(dt) of the exact answer;
    # e(dt) ~ 4/3 |u(dt) - u(dt/2)| (Richardson, error ~ dt^2). Their
    # difference must stay below 2 e(dt) and must not vanish.
    fixed_t, fixed = run(new_slave("fixed"), [0.01] * 140, dt=1e-3)
    half_t, half = run(new_slave("half"), [0.01] * 140, dt=5e-4)
    odd_t, odd = run(new_slave("odd"), [0.0035] * 400, dt=1e-3)
    a, b = at_common_points(fixed_t, fixed, odd_t, odd)
    a2, h2 = at_common_points(fixed_t, fixed, half_t, half)  # every 0.01 s: bounds all common points
    dt_error = 4.0 / 3.0 * np.max(np.abs(a2[:, 0] - h2[:, 0]))
    difference = np.max(np.abs(a[:, 0] - b[:, 0]))
    assert 0.0 < difference < 2.0 * dt_error
    assert dt_error < 1e-4  # the dt error itself is small: 1 ms is fine for this motion


def test_two_instances_stepped_in_turn_equal_separate_runs(new_slave):
    steps = [0.01] * 100
    alone_a = run(new_slave("alone-a"), steps)[1]
    alone_b = run(new_slave("alone-b"), steps, n_modes=4, xP0=15.0, L2e0=6.0)[1]

    a, b = new_slave("a"), new_slave("b")
    # Interleave every call: set-up, parameters, initialization and steps.
    for s, params in ((a, {}), (b, {"n_modes": 4, "xP0": 15.0, "L2e0": 6.0})):
        s.fmu.setupExperiment(startTime=0.0)
    for s in (a, b):
        s.fmu.enterInitializationMode()
    a.set(**MOTION)
    b.set(n_modes=4, xP0=15.0, L2e0=6.0, **MOTION)
    b.fmu.exitInitializationMode()
    a.fmu.exitInitializationMode()
    rows_a, rows_b, t = [], [], 0.0
    for h in steps:
        b.fmu.doStep(t, h)
        a.fmu.doStep(t, h)
        rows_a.append(a.real(*OUTPUTS))
        rows_b.append(b.real(*OUTPUTS))
        t += h
    # Bit for bit: nothing is shared between instances.
    assert np.array_equal(np.array(rows_a), alone_a)
    assert np.array_equal(np.array(rows_b), alone_b)
    assert not np.array_equal(alone_a, alone_b)
