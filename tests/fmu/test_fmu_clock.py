"""The FMU's clock follows the master's (fmu_src/fmi/stepping.cpp): from a
large start time (2^20 s, and 1.7e9 s, an epoch time) with the points
t0 + k h, both real FMUs accept every step, end each step at exactly the
master's point plus the step, give the run from t = 0 bit for bit (the model
is autonomous: docs/model.md#equation-of-motion, its inputs' ramps measured
from the communication point, docs/model.md#kinematics), and still refuse a
step from one step ahead or behind, saying where they are.

The tens of millions of steps it took the FMU that summed h to refuse one
are in tests/clock (the wrapper with a null model); the hours-long runs of
the real FMU in make bench (bench/long_runs.py)."""

import pytest
from fmpy.fmi1 import FMICallException

from conftest import Slave3

EPOCH = 1.7e9     # s: a start time from the wall clock
LARGE = 2.0 ** 20  # s
H = 1e-4          # s: a HIL rig's step; 420 ulps of t at the epoch time
STEPS = 50
MOVING = dict(L2e0=19.0 - 10.7, xP0=2.0, v_P=1.5, v_B=0.5, tabulate=False, n_modes=4)
OUTPUTS = ("u_tip", "v_tip", "a_tip", "u_P", "x_P", "L2e", "F_root", "M_root")


def g17(x):
    """As the FMU prints a number (%.17g)."""
    return "%.17g" % x


def _run2(slave, t0):
    slave.initialize(start=t0, **MOVING)
    rows = []
    for k in range(STEPS):
        t = t0 + k * H
        slave.fmu.doStep(t, H)
        rows.append(tuple(slave.real(*OUTPUTS)))
    return rows


def _run3(slave, t0):
    slave.initialize(start=t0, **MOVING)
    rows, ends = [], []
    for k in range(STEPS):
        t = t0 + k * H
        ends.append((slave.step(t, H)[3], t + H))
        rows.append(tuple(slave.real(*OUTPUTS)))
    slave.fmu.freeInstance()
    return rows, ends


@pytest.mark.parametrize("t0", [LARGE, EPOCH])
def test_fmi2_run_from_a_large_start_time_is_the_run_from_zero(new_slave, t0):
    assert _run2(new_slave(), t0) == _run2(new_slave(), 0.0)


@pytest.mark.parametrize("t0", [LARGE, EPOCH])
def test_fmi3_run_from_a_large_start_time_is_the_run_from_zero(fmu3_dir, md3, t0):  # noqa: F811
    rows, ends = _run3(Slave3(fmu3_dir, md3), t0)
    from_zero, _ = _run3(Slave3(fmu3_dir, md3), 0.0)
    assert rows == from_zero
    # lastSuccessfulTime: the master's point plus the step, to the bit.
    assert all(last == expected for last, expected in ends)


def _wrong_point_message(step, text, t0, offset):
    for k in range(10):
        step(t0 + k * H, H)
    with pytest.raises(FMICallException):
        step(t0 + (10 + offset) * H, H)
    return text()


@pytest.mark.parametrize("t0", [0.0, EPOCH])
@pytest.mark.parametrize("offset, where", [(1, "ahead of"), (-1, "behind")])
def test_fmi2_step_from_a_wrong_point_is_refused(new_slave, t0, offset, where):
    s = new_slave()
    s.initialize(start=t0, tabulate=False, n_modes=2)
    text = _wrong_point_message(s.fmu.doStep, s.text, t0, offset)
    assert f"fmi2DoStep: currentCommunicationPoint = {g17(t0 + (10 + offset) * H)}" in text
    assert f"is not the time the FMU has reached, {g17(t0 + 9 * H + H)}" in text
    assert f"s {where} it; allowed: within " in text and "use fmi2SetFMUstate to go back in time" in text


@pytest.mark.parametrize("t0", [0.0, EPOCH])
@pytest.mark.parametrize("offset, where", [(1, "ahead of"), (-1, "behind")])
def test_fmi3_step_from_a_wrong_point_is_refused(fmu3_dir, md3, t0, offset, where):  # noqa: F811
    s = Slave3(fmu3_dir, md3)
    s.initialize(start=t0, tabulate=False, n_modes=2)
    text = _wrong_point_message(s.step, lambda: "\n".join(s.errors()), t0, offset)
    assert "fmi3DoStep: currentCommunicationPoint = " in text and "is not the time the FMU has reached" in text
    assert f"s {where} it; allowed: within " in text and "use fmi3SetFMUState to go back in time" in text
    s.fmu.freeInstance()


def test_step_below_the_resolution_of_the_time_is_refused(new_slave):
    # At 1.7e9 s an ulp is 2^-22 s = 2.4e-7 s: 1e-6 s is 4 ulps, which no
    # clock there can tell from rounding.
    s = new_slave()
    s.initialize(start=EPOCH, tabulate=False, n_modes=2)
    with pytest.raises(FMICallException):
        s.fmu.doStep(EPOCH, 1e-6)
    assert "communicationStepSize = 9.9999999999999995e-07 is below what the time resolves at t = 1700000000" in s.text()
