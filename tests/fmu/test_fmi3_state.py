"""The FMI 3.0 FMU's state: a round trip continues bit for bit; no state in configuration mode."""

import re
from pathlib import Path
import struct

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import BUILD, FMU3, Slave, Slave3, _build_fmu


def test_state_round_trip_continues_bit_for_bit(new_slave3):
    h = 1e-3
    a = new_slave3()
    a.initialize(v_P=0.8, v_B=0.3)
    t = 0.0
    for _ in range(150):
        a.step(t, h)
        t += h
    state = a.fmu.getFMUState()
    blob = a.fmu.serializeFMUState(state)
    a.fmu.freeFMUState(state)
    reference = []
    for k in range(100):
        a.set(v_P=0.8 - 0.004 * k)
        a.step(t + k * h, h)
        reference.append(a.real("u_tip", "u_P")[0:2] + list(a.line("u_line", 21)))
    b = new_slave3(name="restored")
    restored = b.fmu.deserializeFMUState(blob)
    b.fmu.setFMUState(restored)
    b.fmu.freeFMUState(restored)
    for k in range(100):
        b.set(v_P=0.8 - 0.004 * k)
        b.step(t + k * h, h)
        assert b.real("u_tip", "u_P")[0:2] + list(b.line("u_line", 21)) == reference[k]


def test_states_cannot_be_taken_in_configuration_mode(new_slave3):
    s = new_slave3()
    s.fmu.enterConfigurationMode()
    with pytest.raises(FMICallException):
        s.fmu.getFMUState()
    assert s.errors() == ["fmi3GetFMUState: not allowed in state configurationMode (allowed in: instantiated, "
                          "initializationMode, stepMode, terminated, error)"]
