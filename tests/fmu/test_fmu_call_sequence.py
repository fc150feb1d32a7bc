"""The call sequence as a state machine (FMI 2.0 section 4.2.4), the checks of
fmi2DoStep's arguments, and fmi2Instantiate's arguments."""

from ctypes import byref, c_double

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2CoSimulation, fmi2ModelExchange, fmi2ValueReference


def in_state(slave, state):
    """Drives a fresh instance into one of the machine states."""
    if state == "instantiated":
        return
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    if state == "initializationMode":
        return
    slave.fmu.exitInitializationMode()
    if state == "stepComplete":
        return
    if state == "terminated":
        slave.fmu.terminate()
        return
    if state == "error":
        with pytest.raises(FMICallException):
            slave.fmu.doStep(1.0, 0.01)  # wrong communication point
        return
    raise ValueError(state)


def calls(slave):
    f = slave.fmu
    return {
        "fmi2SetupExperiment": lambda: f.setupExperiment(startTime=0.0),
        "fmi2EnterInitializationMode": f.enterInitializationMode,
        "fmi2ExitInitializationMode": f.exitInitializationMode,
        "fmi2Terminate": f.terminate,
        "fmi2DoStep": lambda: f.doStep(0.0, 0.01),
        "fmi2GetReal": lambda: f.getReal([slave.vr[slave.first("output")]]),
        "fmi2SetReal": lambda: f.setReal([slave.vr[slave.first("input")]], [1.0]),
        "fmi2SetRealInputDerivatives": lambda: f.setRealInputDerivatives([slave.vr[slave.first("input")]], [1], [1.0]),
        "fmi2GetRealStatus": lambda: f.getRealStatus(2),
    }


# Calls the standard does not allow in each state.
NOT_ALLOWED = [
    ("instantiated", "fmi2ExitInitializationMode"),
    ("instantiated", "fmi2Terminate"),
    ("instantiated", "fmi2DoStep"),
    ("instantiated", "fmi2GetReal"),
    ("instantiated", "fmi2GetRealStatus"),
    ("initializationMode", "fmi2SetupExperiment"),
    ("initializationMode", "fmi2EnterInitializationMode"),
    ("initializationMode", "fmi2Terminate"),
    ("initializationMode", "fmi2DoStep"),
    ("stepComplete", "fmi2SetupExperiment"),
    ("stepComplete", "fmi2EnterInitializationMode"),
    ("stepComplete", "fmi2ExitInitializationMode"),
    ("terminated", "fmi2DoStep"),
    ("terminated", "fmi2SetReal"),
    ("terminated", "fmi2Terminate"),
    ("terminated", "fmi2SetRealInputDerivatives"),
    ("error", "fmi2DoStep"),
    ("error", "fmi2SetReal"),
    ("error", "fmi2Terminate"),
    ("error", "fmi2EnterInitializationMode"),
]


@pytest.mark.parametrize("state, call", NOT_ALLOWED)
def test_call_not_allowed_in_state_is_refused_and_named(any_slave, state, call):
    s = any_slave()
    in_state(s, state)
    with pytest.raises(FMICallException) as e:
        calls(s)[call]()
    assert e.value.status == 3
    assert f"{call}: not allowed in state {state} (allowed in: " in s.text()
    # fmi2Error ends the simulation: the instance is now in the error state.
    with pytest.raises(FMICallException):
        s.fmu.doStep(0.0, 0.01)
    assert "fmi2DoStep: not allowed in state error" in s.text()


ALLOWED = [
    ("instantiated", "fmi2SetupExperiment"), ("instantiated", "fmi2EnterInitializationMode"),
    ("instantiated", "fmi2SetReal"), ("instantiated", "fmi2SetRealInputDerivatives"),
    ("initializationMode", "fmi2ExitInitializationMode"), ("initializationMode", "fmi2GetReal"),
    ("initializationMode", "fmi2SetReal"),
    ("stepComplete", "fmi2DoStep"), ("stepComplete", "fmi2GetReal"), ("stepComplete", "fmi2SetReal"),
    ("stepComplete", "fmi2Terminate"), ("stepComplete", "fmi2SetRealInputDerivatives"),
    ("stepComplete", "fmi2GetRealStatus"),
    ("terminated", "fmi2GetReal"), ("terminated", "fmi2GetRealStatus"), ("error", "fmi2GetReal"),
]


@pytest.mark.parametrize("state, call", ALLOWED)
def test_call_allowed_in_state_succeeds(any_slave, state, call):
    s = any_slave()
    if call == "fmi2SetRealInputDerivatives" and s.model == "TruckChassis":
        pytest.skip("the chassis holds its inputs over a step (canInterpolateInputs is false)")
    in_state(s, state)
    calls(s)[call]()
    assert not [m for st, cat, m in s.messages if st >= 3 and call in m]


def test_getters_setstate_and_reset_work_in_the_error_state(new_slave):
    s = new_slave()
    in_state(s, "stepComplete")
    s.fmu.doStep(0.0, 0.1)
    good = s.fmu.getFMUstate()
    u = s.real("u_tip")
    with pytest.raises(FMICallException):
        s.fmu.doStep(5.0, 0.1)
    assert s.real("u_tip") == u             # getters still answer, with the last values
    s.fmu.setFMUstate(good)                 # back to stepComplete at t = 0.1
    s.fmu.doStep(0.1, 0.1)
    s.fmu.reset()
    in_state(s, "stepComplete")


@pytest.mark.parametrize("t, accepted", [
    (0.1, True),
    (0.1 + 1e-12, True),    # a master's rounding of the sum of its steps
    (0.1 - 1e-12, True),
    (0.1 + 1e-6, False),    # a gap
    (0.0, False),           # the previous step again, without fmi2SetFMUstate
    (0.2, False),           # a step skipped
])
def test_current_communication_point_must_be_the_time_reached(any_slave, t, accepted):
    s = any_slave()
    in_state(s, "stepComplete")
    s.fmu.doStep(0.0, 0.1)
    if accepted:
        s.fmu.doStep(t, 0.1)
        return
    with pytest.raises(FMICallException):
        s.fmu.doStep(t, 0.1)
    assert "is not the time the FMU has reached, 0.10000000000000001" in s.text()


@pytest.mark.parametrize("h", [0.0, -0.01, float("nan"), float("inf")])
def test_non_positive_or_non_finite_step_is_refused(any_slave, h):
    s = any_slave()
    in_state(s, "stepComplete")
    with pytest.raises(FMICallException):
        s.fmu.doStep(0.0, h)
    assert "communicationStepSize = " in s.text() and "allowed: finite and > 0" in s.text()


def test_step_past_the_stop_time_is_refused(any_slave):
    s = any_slave()
    s.fmu.setupExperiment(startTime=0.0, stopTime=0.05)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    for k in range(5):
        s.fmu.doStep(k * 0.01, 0.01)  # lands on the stop time (to rounding): fine
    with pytest.raises(FMICallException):
        s.fmu.doStep(0.05, 0.01)
    assert "is past stopTime = 0.050000000000000003" in s.text()


def test_start_time_other_than_zero(new_slave):
    s = new_slave()
    s.fmu.setupExperiment(startTime=10.0)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    assert s.fmu.getRealStatus(2) == 10.0
    s.fmu.doStep(10.0, 0.5)
    assert s.fmu.getRealStatus(2) == 10.5


def test_stop_time_before_start_time_is_refused(new_slave):
    s = new_slave()
    with pytest.raises(FMICallException):
        s.fmu.setupExperiment(startTime=1.0, stopTime=0.5)
    assert "stopTime = 0.5 is out of range (allowed: finite and >= startTime = 1)" in s.text()


def test_unsupported_queries_are_refused_with_a_reason(new_slave):
    s = new_slave()
    in_state(s, "stepComplete")
    with pytest.raises(FMICallException) as e:
        s.fmu.getStatus(0)  # fmi2DoStepStatus: never pending
    assert e.value.status == 2  # fmi2Discard
    with pytest.raises(FMICallException):
        s.fmu.getRealOutputDerivatives([s.vr["u_tip"]], [1])
    assert "maxOutputDerivativeOrder = 0" in s.text()
    s.fmu.reset()
    in_state(s, "stepComplete")
    unknown = (fmi2ValueReference * 1)(s.vr["u_tip"])
    known = (fmi2ValueReference * 1)(s.vr["v_P"])
    seed, value = (c_double * 1)(1.0), (c_double * 1)()
    with pytest.raises(FMICallException):
        s.fmu.fmi2GetDirectionalDerivative(s.fmu.component, unknown, 1, known, 1, seed, value)
    assert "providesDirectionalDerivative = false" in s.text()


def test_cancel_step_is_never_allowed(new_slave):
    s = new_slave()
    in_state(s, "stepComplete")
    with pytest.raises(FMICallException):
        s.fmu.cancelStep()
    assert "fmi2CancelStep: not allowed in state stepComplete (allowed in: none" in s.text()


def instantiate_raw(slave, name=b"raw", kind=fmi2CoSimulation, guid=None, resources=b"file:///tmp/resources"):
    guid = slave.md.guid.encode() if guid is None else guid
    return slave.fmu.fmi2Instantiate(name, kind, guid, resources, byref(slave._callbacks), 0, 0)


def test_wrong_guid_is_refused_at_instantiate(new_slave):
    s = new_slave()
    assert instantiate_raw(s, guid=b"{00000000-0000-0000-0000-000000000000}") is None
    assert "fmi2Instantiate: fmuGUID = {00000000-0000-0000-0000-000000000000} does not match this FMU's " \
           f"{s.md.guid}" in s.text()


def test_model_exchange_is_refused_at_instantiate(new_slave):
    s = new_slave()
    assert instantiate_raw(s, kind=fmi2ModelExchange) is None
    assert "fmuType = 0 is not supported" in s.text()


@pytest.mark.parametrize("resources", [b"/tmp/resources", b"", b"3file:///x", b"resources"])
def test_resource_location_must_be_a_uri(new_slave, resources):
    s = new_slave()
    assert instantiate_raw(s, resources=resources) is None
    assert "fmuResourceLocation = " in s.text() and "is not a URI" in s.text()


def test_empty_instance_name_is_refused(new_slave):
    s = new_slave()
    assert instantiate_raw(s, name=b"") is None
    assert "instanceName is NULL or empty" in s.text()


def test_good_raw_instantiate_gives_a_working_instance(new_slave):
    s = new_slave()
    c = instantiate_raw(s, resources=b"file:///nonexistent/resources")  # no resources needed
    assert c is not None
    s.fmu.fmi2FreeInstance(c)
