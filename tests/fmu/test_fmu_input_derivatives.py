"""fmi2SetRealInputDerivatives (canInterpolateInputs, order 1): the
derivatives of v_P and v_B are the drive accelerations of docs/model.md#kinematics."""

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

DT = 1e-3
# Linear ramps of both drives over 1 s, the mass staying on the constant beam.
V_P0, A_P = 0.3, 1.2
V_B0, A_B = 0.1, 0.4


def v_P(t):
    return V_P0 + A_P * t


def v_B(t):
    return V_B0 + A_B * t


def coarse_with_derivatives(slave, H=0.1, use_derivatives=True):
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.set(v_P=v_P(0.0), v_B=v_B(0.0), dt=DT)
    if use_derivatives:
        slave.fmu.setRealInputDerivatives([slave.vr["v_P"], slave.vr["v_B"]], [1, 1], [A_P, A_B])
    slave.fmu.exitInitializationMode()
    out = []
    for k in range(10):
        t = k * H
        slave.set(v_P=v_P(t), v_B=v_B(t))
        if use_derivatives:
            slave.fmu.setRealInputDerivatives([slave.vr["v_P"], slave.vr["v_B"]], [1, 1], [A_P, A_B])
        slave.fmu.doStep(t, H)
        out.append(slave.real("u_tip", "x_P", "L2e"))
    return np.array(out)


def fine_sampled(slave):
    # One internal step per communication step. The FMU applies an input set
    # at t_c at the end of that step (docs/model.md#kinematics), so the ramp sampled
    # at t_c + dt is the ramp itself at every internal time point.
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.set(v_P=v_P(0.0), v_B=v_B(0.0), dt=DT)  # drives already at speed at t = 0
    slave.fmu.exitInitializationMode()
    out = []
    for k in range(1000):
        t = k * DT
        slave.set(v_P=v_P(t + DT), v_B=v_B(t + DT))
        slave.fmu.doStep(t, DT)
        if (k + 1) % 100 == 0:
            out.append(slave.real("u_tip", "x_P", "L2e"))
    return np.array(out)


def test_ramp_as_derivatives_matches_the_ramp_sampled_at_fine_steps(new_slave):
    coarse = coarse_with_derivatives(new_slave("coarse"))
    fine = fine_sampled(new_slave("fine"))
    assert np.max(np.abs(coarse[:, 0] - fine[:, 0])) < 1e-6
    # The positions integrate a linear velocity with the trapezoid rule: exact.
    t = np.arange(1, 11) * 0.1
    assert coarse[:, 1] == pytest.approx(2.0 + V_P0 * t + A_P * t**2 / 2, abs=1e-12)
    assert coarse[:, 2] == pytest.approx(8.3 + V_B0 * t + A_B * t**2 / 2, abs=1e-12)


def test_without_derivatives_the_coarse_run_does_not_follow_the_ramp(new_slave):
    # The same coarse steps holding each input constant: far off, so the
    # 1e-6 m agreement above is due to the derivatives.
    held = coarse_with_derivatives(new_slave("held"), use_derivatives=False)
    fine = fine_sampled(new_slave("fine"))
    assert np.max(np.abs(held[:, 1] - fine[:, 1])) > 1e-2
    assert np.max(np.abs(held[:, 0] - fine[:, 0])) > 1e-5


def test_derivative_of_a_parameter_or_output_is_refused(new_slave):
    s = new_slave()
    for name in ("m_P", "u_tip"):
        with pytest.raises(FMICallException):
            s.fmu.setRealInputDerivatives([s.vr[name]], [1], [1.0])
        assert f"{name} is " in s.text() and "only continuous Real inputs take derivatives" in s.text()
        s.fmu.reset()


def test_order_zero_is_refused_and_higher_orders_are_ignored_with_a_warning(new_slave):
    s = new_slave()
    with pytest.raises(FMICallException):
        s.fmu.setRealInputDerivatives([s.vr["v_P"]], [0], [1.0])
    assert "order = 0 for v_P is out of range (allowed: >= 1)" in s.text()
    s.fmu.reset()
    s.fmu.setRealInputDerivatives([s.vr["v_P"]], [2], [1.0])  # fmi2Warning: no exception
    assert "derivatives of order > 1 are ignored" in s.text()


def test_non_finite_derivative_is_refused(new_slave):
    s = new_slave()
    with pytest.raises(FMICallException):
        s.fmu.setRealInputDerivatives([s.vr["v_B"]], [1], [float("inf")])
    assert "the derivative of v_B = inf is not finite" in s.text()
