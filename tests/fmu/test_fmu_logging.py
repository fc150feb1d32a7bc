"""fmi2SetDebugLogging and the log categories of modelDescription.xml: what
is logged under which category, and nothing under a disabled one."""

import pytest
from fmpy.fmi1 import FMICallException

CATEGORIES = ["logStatusError", "logStatusWarning", "logEvents", "logAll"]


def categories_seen(slave):
    return {cat for _, cat, _ in slave.messages}


def test_declared_categories(model_description):
    assert [c.name for c in model_description.logCategories] == CATEGORIES


def crossing_run(slave):
    """The mass starts 0.3 m before the joint and crosses it at 0.2 s."""
    slave.initialize(xP0=10.4, v_P=1.5)
    for k in range(40):
        slave.fmu.doStep(k * 0.01, 0.01)


def test_without_logging_on_only_errors_and_warnings_are_reported(new_slave):
    s = new_slave(logging_on=False)
    crossing_run(s)
    assert s.messages == []
    with pytest.raises(FMICallException):
        s.fmu.doStep(0.0, 0.01)
    assert categories_seen(s) == {"logStatusError"}


def test_logging_on_traces_calls_and_events(new_slave):
    s = new_slave(logging_on=True)
    crossing_run(s)
    traces = [m for _, cat, m in s.messages if cat == "logAll"]
    assert "fmi2DoStep(currentCommunicationPoint = 0, communicationStepSize = 0.01)" in traces
    assert any(m.startswith("fmi2SetReal(vr = [1], nvr = 1, value = [1.5])") for m in traces)
    events = [m for _, cat, m in s.messages if cat == "logEvents"]
    assert len(events) == 1 and "the mass crossed the joint x = L1 onto the telescopic beam" in events[0]
    assert categories_seen(s) <= set(CATEGORIES)


def test_one_category_can_be_switched_on_alone(new_slave):
    s = new_slave(logging_on=False)
    s.fmu.setDebugLogging(True, ["logEvents"])
    crossing_run(s)
    assert categories_seen(s) == {"logEvents"}


def test_all_categories_on_and_off_with_an_empty_list(new_slave):
    s = new_slave(logging_on=False)
    s.fmu.setDebugLogging(True, [])
    crossing_run(s)
    assert {"logAll", "logEvents"} <= categories_seen(s)
    s.fmu.setDebugLogging(False, [])  # itself still traced: logAll was on when it was called
    s.messages.clear()
    s.fmu.doStep(0.4, 0.01)
    with pytest.raises(FMICallException):
        s.fmu.doStep(0.0, 0.01)
    assert s.messages == []  # not even the error: the master switched everything off


def test_disabled_error_category_logs_nothing_but_the_call_still_fails(new_slave):
    s = new_slave()
    s.fmu.setDebugLogging(False, ["logStatusError"])
    with pytest.raises(FMICallException) as e:
        s.fmu.setReal([s.vr["v_P"]], [float("nan")])
    assert e.value.status == 3
    assert s.messages == []


def test_unknown_category_is_refused_and_nothing_changes(new_slave):
    s = new_slave(logging_on=False)
    with pytest.raises(FMICallException):
        s.fmu.setDebugLogging(True, ["logAll", "logVerbose"])
    assert ('fmi2SetDebugLogging: unknown log category "logVerbose" (declared: logStatusError, '
            'logStatusWarning, logEvents, logAll)') in s.text()
    s.messages.clear()
    s.fmu.getReal([s.vr["v_P"]])  # allowed in the error state; logAll must still be off
    assert s.messages == []


def test_end_stop_is_an_event_not_a_warning(new_slave):
    s = new_slave()
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.initialize(v_B=0.5, dt=1e-3)  # L2e 8.3 -> 9.3 m in 2 s, on an internal step's end
    for k in range(250):
        s.fmu.doStep(k * 0.01, 0.01)
    assert [m for st, cat, m in s.messages if cat == "logStatusWarning" or st != 0] == []
    stops = [m for _, cat, m in s.messages if cat == "logEvents" and "end stop" in m]
    assert len(stops) == 1
    assert stops[0].startswith("extension reached its end stop at t = 2 s (L2e = 9.3 m")


def test_state_save_and_restore_are_events(new_slave):
    s = new_slave()
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.initialize()
    state = s.fmu.getFMUstate()
    s.fmu.setFMUstate(state)
    events = [m for _, cat, m in s.messages if cat == "logEvents"]
    assert events == ["fmi2GetFMUstate: state saved at t = 0 s in state stepComplete",
                      "fmi2SetFMUstate: restored t = 0 s in state stepComplete"]


def test_reset_restores_the_logging_of_instantiate(new_slave):
    s = new_slave(logging_on=False)
    s.fmu.setDebugLogging(True, ["logAll"])
    s.fmu.reset()
    s.messages.clear()
    s.initialize()
    assert "logAll" not in categories_seen(s)
