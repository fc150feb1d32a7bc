"""Numerical faults and end stops: a state that turns non-finite is an
fmi2Error with the outputs left at their last finite values; an end stop is
normal operation, fmi2OK with one logEvents message per hit, and sets
at_end_stop."""

import math
import struct
import zlib

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2OK, fmi2True

L1, L2, L_MAX = 10.7, 10.7, 20.0
L2E_MAX = min(L2, L_MAX - L1)  # docs/model.md#kinematics
END_STOP_EVENTS = ("extension reached its end stop", "the mass reached the end of the boom")


def step_counting_end_stops(slave, t0, n, h=0.01):
    """n steps from t0, each of which must return fmi2OK; returns the number
    of end-stop events logged under logEvents."""
    stops = 0
    for k in range(n):
        before = len(slave.messages)
        assert slave.fmu.fmi2DoStep(slave.fmu.component, t0 + k * h, h, fmi2True) == fmi2OK
        stops += sum(1 for _, cat, m in slave.messages[before:]
                     if cat == "logEvents" and m.startswith(END_STOP_EVENTS))
    return stops


def logging_events(new_slave):
    s = new_slave()
    s.fmu.setDebugLogging(True, ["logEvents"])
    return s


def test_extension_stop_is_one_event_and_holds_the_boom(new_slave):
    s = logging_events(new_slave)
    s.initialize(v_B=0.5)                      # 8.3 m -> 9.3 m in 2.0 s
    assert step_counting_end_stops(s, 0.0, 199) == 0 and not s.boolean("at_end_stop")
    assert step_counting_end_stops(s, 1.99, 301) == 1
    assert s.boolean("at_end_stop")
    assert s.real("L2e") == pytest.approx(L2E_MAX, abs=1e-12)
    assert s.real("L_tip") == pytest.approx(L1 + L2E_MAX, abs=1e-12)


def test_each_hit_of_the_root_stop_is_one_event(new_slave):
    s = logging_events(new_slave)
    s.initialize(v_P=-1.5)                     # x_P 2 m -> 0 in 1.33 s
    assert step_counting_end_stops(s, 0.0, 200) == 1
    assert s.real("x_P") == 0.0 and s.boolean("at_end_stop")
    s.set(v_P=1.5)                             # away from the stop ...
    assert step_counting_end_stops(s, 2.0, 50) == 0
    assert not s.boolean("at_end_stop") and s.real("x_P") > 0.5
    s.set(v_P=-1.5)                            # ... and into it again: a second event
    assert step_counting_end_stops(s, 2.5, 100) == 1
    assert s.real("x_P") == 0.0


def test_mass_at_the_tip_rides_with_the_telescopic_beam(new_slave):
    s = logging_events(new_slave)
    s.initialize(xP0=18.0, v_P=1.5, v_B=-0.2)  # reaches the retracting tip after ~0.77 s
    assert step_counting_end_stops(s, 0.0, 150) == 1
    x_P, L_tip = s.real("x_P", "L_tip")
    assert x_P == pytest.approx(L_tip, abs=1e-12)
    assert s.boolean("on_telescopic") and s.boolean("at_end_stop")


def test_end_stop_without_logging_is_silent_and_ok(new_slave):
    s = new_slave(logging_on=False)
    s.initialize(v_B=0.5)
    assert step_counting_end_stops(s, 0.0, 250) == 0  # nothing logged: logEvents is off
    assert s.boolean("at_end_stop") and s.messages == []


def modal_coordinate_offset(data):
    """Offset of q[0] in a serialized state taken after initialization
    (the layout documented in fmu_src/fmi/fmu_state.h and fmu_src/telescopic_beam/model.cpp)."""
    (guid_length,) = struct.unpack_from("<I", data, 16)
    envelope = 16 + 4 + guid_length + 4 + 8 + 1 + 8
    parameters = 14 * 8 + 3 * 4 + 1 + 4 + 10 * 8  # the two-stage boom's, then n_stages and stages 3 and 4
    inputs = 14 * 8 + 1  # v_P, v_B, their derivatives, the base's motion (5) and its derivatives, a flag
    integrator_head = 1 + 8 + 9 * 8 + 5 * 8 + 4  # stepping flag, start time, 9 scalars, the base's motion, n
    return envelope + parameters + inputs + integrator_head


def test_state_that_turns_non_finite_is_an_error_and_outputs_stay_finite(new_slave):
    s = new_slave()
    s.initialize(v_P=1.5)
    s.fmu.doStep(0.0, 0.1)
    data = s.fmu.serializeFMUstate(s.fmu.getFMUstate())
    # A modal coordinate of 3e306 is finite, and so are the outputs (M_root the largest, 3e306; from
    # 1e307 on the state is refused for it), but the modal state overflows on the next step: the
    # stand-in for a run that blows up.
    at = modal_coordinate_offset(data)
    # The offset really points at the modal coordinates: n (the default n_modes) before them,
    # then q, q', q'', the last inputs, two flags, the axial impulses and their interval, and the checksum.
    n = s.fmu.getInteger([s.vr["n_modes"]])[0]
    assert struct.unpack_from("<I", data, at - 4)[0] == n
    assert len(data) == at + 3 * n * 8 + (14 * 8 + 1) + 2 + 4 * 8 + 4
    body = data[:at] + struct.pack("<d", 3e306) + data[at + 8:-4]
    s.fmu.setFMUstate(s.fmu.deSerializeFMUstate(body + struct.pack("<I", zlib.crc32(body))))
    names = ("u_tip", "v_tip", "a_tip", "u_static", "u_dyn", "u_P", "x_P", "L2e", "L_tip", "f1", "F_root", "M_root")
    before = s.real(*names)
    assert all(math.isfinite(x) for x in before)
    with pytest.raises(FMICallException) as e:
        s.fmu.doStep(0.1, 0.1)
    assert e.value.status == 3
    assert "fmi2DoStep: the modal state became non-finite" in s.text()
    assert s.real(*names) == before  # the getters still answer in the error state
