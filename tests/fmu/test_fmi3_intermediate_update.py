"""The FMI 3.0 FMU's intermediate updates: the drives fed as input derivatives feed them."""

import re
from pathlib import Path
import struct

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import BUILD, FMU3, Slave, Slave3, _build_fmu


SAME_HISTORY = 1e-12   # m: same core, same inputs

DT = 1e-3  # s, the internal step these tests set (the default is 0.5 ms)
H = 10 * DT  # s, the communication step of the intermediate-update tests


def _calls():
    """An intermediateUpdate callback that keeps every call's (time, set
    requested, get allowed, step finished) and runs `action` on each."""
    calls, hooks = [], {}

    def callback(env, t, set_requested, get_allowed, step_finished, can_return_early, early, early_time):
        calls.append((t, bool(set_requested), bool(get_allowed), bool(step_finished)))
        hooks["action"](t, bool(set_requested), bool(get_allowed))
    return calls, hooks, callback


def test_intermediate_update_feeds_the_profile_as_input_derivatives_do(new_slave, new_slave3):
    """A piecewise-linear v_P, given to the FMI 3.0 FMU through the callback
    (the profile's value at the end of each internal step, which the FMU asks
    for before it) and to the FMI 2.0 FMU as value and slope at each
    communication point: the same u_tip to round-off. Sample and hold would
    lag one communication step and differ by far more."""
    nodes = [0.5 + 0.4 * np.sin(80.0 * k * H) for k in range(21)]
    slope = [(nodes[k + 1] - nodes[k]) / H for k in range(20)]
    calls, hooks, callback = _calls()
    state = {"k": 0}
    fmi3 = new_slave3(intermediate_update=callback, required=("v_P",))
    hooks["action"] = lambda t, set_requested, get_allowed: (
        fmi3.set(v_P=nodes[state["k"]] + slope[state["k"]] * (t - state["k"] * H)) if set_requested else None)
    fmi3.initialize(v_P=nodes[0], v_B=0.2, dt=DT)
    fmi2 = new_slave()
    fmi2.initialize(v_P=nodes[0], v_B=0.2, dt=DT)
    held = new_slave(name="held")
    held.initialize(v_P=nodes[0], v_B=0.2, dt=DT)
    worst_held = 0.0
    for k in range(20):
        state["k"] = k
        fmi3.set(v_P=nodes[k])
        fmi3.step(k * H, H)
        fmi2.set(v_P=nodes[k])
        fmi2.fmu.setRealInputDerivatives([fmi2.vr["v_P"]], [1], [slope[k]])
        fmi2.fmu.doStep(k * H, H)
        held.set(v_P=nodes[k])
        held.fmu.doStep(k * H, H)
        assert fmi3.real("u_tip")[0] == pytest.approx(fmi2.real("u_tip"), abs=SAME_HISTORY), k
        worst_held = max(worst_held, abs(held.real("u_tip") - fmi2.real("u_tip")))
    assert worst_held > 1e3 * SAME_HISTORY
    # One request before each internal step, for the time it ends at; no call lets the master read.
    assert [c[1:] for c in calls] == [(True, False, False)] * 200
    assert [c[0] for c in calls[:10]] == pytest.approx([(j + 1) * DT for j in range(10)], abs=1e-15)
    assert fmi3.errors() == []


def _scalar(slave, name):
    """A scalar output by its type (Float64, Int32 or Boolean)."""
    kind = slave.var[name].type
    if kind == "Float64":
        return slave.real(name)[0]
    if kind == "Int32":
        return slave.fmu.getInt32([slave.vr[name]])[0]
    return slave.fmu.getBoolean([slave.vr[name]])[0]


def test_outputs_are_readable_as_fmusim_records_intermediate_values(new_slave3, md3):
    """What fmusim's --record-intermediate-values does: every output as a
    requiredIntermediateVariable, each read whenever intermediateVariableGetAllowed.
    The values read after each internal step are those of the same run
    stepped to that time by fmi3DoStep."""
    outputs = [v.name for v in md3.modelVariables if v.causality == "output"]
    scalars = [n for n in outputs if n not in ("x_line", "u_line")]
    assert {"u_tip", "F_root", "x_line", "u_line"} <= set(outputs)
    calls, hooks, callback = _calls()
    recorded = []
    rec = new_slave3(intermediate_update=callback, required=outputs)

    def read(t, set_requested, get_allowed):
        if get_allowed:
            recorded.append((t, [_scalar(rec, n) for n in scalars],
                             rec.line("u_line", 21)))
    hooks["action"] = read
    rec.initialize(v_P=1.0, v_B=0.3, dt=DT)
    ref = new_slave3(name="reference")
    ref.initialize(v_P=1.0, v_B=0.3, dt=DT)
    for k in range(3):
        rec.step(k * H, H)
    # After each internal step but the last of a communication step, none to set (no input required).
    assert [c[1:] for c in calls] == [(False, True, True)] * 27
    times = [k * H + j * DT for k in range(3) for j in range(1, 10)]
    assert [t for t, _, _ in recorded] == pytest.approx(times, abs=1e-15)
    t = 0.0
    for (t_rec, values, line), t_next in zip(recorded, times):
        ref.step(t, t_next - t)
        t = t_next
        expected = [_scalar(ref, n) for n in scalars]
        assert values == pytest.approx(expected, abs=SAME_HISTORY, rel=1e-12), t_rec
        assert line[-1] == values[scalars.index("u_tip")]
    assert recorded[0][1] != recorded[1][1]  # the outputs follow the internal steps
    assert rec.errors() == [] and ref.errors() == []


def test_axial_means_follow_the_intermediate_reads(new_slave3):
    """docs/model.md#axial-load: N_root is the mean since the outputs were last brought up to date.
    Read after each internal step it is each step's value (the drive speed set at the communication
    point is reached in the first: m_2 dv_B / dt there); not read, the mean over the communication
    step. Both pass the same impulse m_2 dv_B over a step, the momentum the test commands."""
    calls, hooks, callback = _calls()
    recorded = []
    rec = new_slave3(intermediate_update=callback, required=("N_root",))
    hooks["action"] = lambda t, set_requested, get_allowed: (
        recorded.append(rec.real("N_root")[0]) if get_allowed else None)
    plain = new_slave3(name="plain")
    speeds = [0.0, 0.3, 0.1]
    m_2 = 46.0 * 10.7
    for s in (rec, plain):
        s.initialize(L2e0=6.3, xP0=2.0, dt=DT)
    for k, v_B in enumerate(speeds):
        before = len(recorded)
        for s in (rec, plain):
            s.set(v_B=v_B)
            s.step(k * H, H)
        steps = recorded[before:] + [rec.real("N_root")[0]]
        change = m_2 * (v_B - (speeds[k - 1] if k else 0.0))
        assert len(steps) == 10
        assert steps[0] == pytest.approx(change / DT, rel=1e-9, abs=1e-6)
        assert steps[1:] == pytest.approx([0.0] * 9, abs=1e-6)
        assert plain.real("N_root")[0] * H == pytest.approx(change, rel=1e-9, abs=1e-9)
    assert rec.errors() == [] and plain.errors() == []


@pytest.mark.parametrize("required, when, action, message", [
    (("v_P", "u_tip"), "finished", lambda s: s.real("u_P"),
     "fmi3GetFloat64: u_P (value reference 15) is not among the requiredIntermediateVariables given to "
     "fmi3InstantiateCoSimulation: only those can be read in intermediate update mode"),
    (("v_P", "u_tip"), "request", lambda s: s.real("u_tip"),
     "fmi3GetFloat64: u_tip (value reference 10) cannot be read at intermediateUpdateTime = 0.001: "
     "intermediateVariableGetAllowed = false (the FMU allows it after each finished internal step)"),
    (("v_P", "u_tip"), "finished", lambda s: s.set(v_P=0.3),
     "fmi3SetFloat64: v_P (value reference 1) cannot be set at intermediateUpdateTime = 0.001: "
     "intermediateVariableSetRequested = false (the FMU asks for the inputs before each internal step)"),
    (("v_P", "u_tip"), "request", lambda s: s.fmu.setFloat64([s.vr["u_tip"]], [0.0]),
     "fmi3SetFloat64: u_tip (value reference 10) is output: only inputs can be set in intermediate update mode"),
    (("v_P", "u_tip"), "request", lambda s: s.fmu.getFloat64([s.vr["time"]]),
     "fmi3GetFloat64: time (value reference 999) has intermediateUpdate = false: it cannot be read in "
     "intermediate update mode"),
])
def test_intermediate_access_outside_the_rules_fails_the_step(new_slave3, required, when, action, message):
    calls, hooks, callback = _calls()
    s = new_slave3(intermediate_update=callback, required=required)

    def act(t, set_requested, get_allowed):
        if not s.errors() and (set_requested if when == "request" else get_allowed):
            try:
                action(s)
            except FMICallException:
                pass
    hooks["action"] = act
    s.initialize(v_P=0.5, dt=DT)
    with pytest.raises(FMICallException):
        s.step(0.0, H)  # the refused call inside fails the step
    assert s.errors() == [message]


def test_required_intermediate_variable_without_intermediate_update_is_refused(fmu3_dir, md3):
    from fmpy.fmi3 import FMU3Slave
    messages = []
    fmu = FMU3Slave(guid=md3.guid, unzipDirectory=fmu3_dir, modelIdentifier="TelescopicBeam", instanceName="r")
    with pytest.raises(Exception):
        fmu.instantiate(logMessage=lambda env, status, category, text: messages.append(text.decode()),
                        intermediateUpdate=lambda *args: None, requiredIntermediateVariables=[1, 100])
    assert messages == ["fmi3InstantiateCoSimulation: requiredIntermediateVariables[1] = 100 is L1 (allowed: the "
                        "variables with intermediateUpdate = true in modelDescription.xml, the continuous inputs "
                        "and the outputs)"]
