"""Bad input and damaged state bytes get from the FMI 3.0 FMU the FMI 2.0 FMU's messages."""

import re
from pathlib import Path
import struct

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import BUILD, FMU3, Slave, Slave3, _build_fmu


ERROR = 3
def normalized(message):
    """A message with the call and state names of its standard replaced, so
    that the FMI 2.0 and FMI 3.0 texts of the same problem compare equal."""
    text = re.sub(r"^fmi[23][A-Za-z0-9]+: ", "", message)
    text = re.sub(r"\bfmi[23][A-Za-z0-9]+", "<call>", text)
    return text.replace("stepComplete", "<step>").replace("stepMode", "<step>")


# ---------------------------------------------------------------- the model description


def _fmi2_messages(slave, action):
    with pytest.raises(FMICallException) as e:
        action(slave)
    assert e.value.status == ERROR
    return [normalized(m) for _, c, m in slave.messages if c == "logStatusError"]


def _fmi3_messages(slave, action):
    with pytest.raises(FMICallException) as e:
        action(slave)
    assert e.value.status == ERROR
    return [normalized(m) for m in slave.errors()]


# (what, FMI 2.0 action, FMI 3.0 action) on fresh instances
BAD_CALLS = [
    ("non-finite parameter", lambda s: s.fmu.setReal([100], [float("nan")]),
     lambda s: s.fmu.setFloat64([100], [float("nan")])),
    ("integer out of range", lambda s: s.fmu.setInteger([120], [99]), lambda s: s.fmu.setInt32([120], [99])),
    ("output set", lambda s: s.fmu.setReal([10], [1.0]), lambda s: s.fmu.setFloat64([10], [1.0])),
    ("unknown value reference", lambda s: s.fmu.setReal([4242], [1.0]), lambda s: s.fmu.setFloat64([4242], [1.0])),
    ("wrong type", lambda s: s.fmu.setInteger([100], [1]), lambda s: s.fmu.setInt32([100], [1])),
    ("step before initialization", lambda s: s.fmu.doStep(0.0, 0.01), lambda s: s.fmu.doStep(0.0, 0.01)),
    ("parameters out of range", lambda s: s.initialize(L1=-1.0, EI2=0.0, dt=0.0),
     lambda s: s.initialize(L1=-1.0, EI2=0.0, dt=0.0)),
    ("fixed parameter after initialization", lambda s: (s.initialize(), s.fmu.setReal([100], [5.0])),
     lambda s: (s.initialize(), s.fmu.setFloat64([100], [5.0]))),
    ("step from the wrong time", lambda s: (s.initialize(), s.fmu.doStep(0.5, 0.01)),
     lambda s: (s.initialize(), s.fmu.doStep(0.5, 0.01))),
    ("step past the stop time", lambda s: (s.initialize(stop=0.01), s.fmu.doStep(0.0, 0.02)),
     lambda s: (s.initialize(stop=0.01), s.fmu.doStep(0.0, 0.02))),
    ("negative step", lambda s: (s.initialize(), s.fmu.doStep(0.0, -0.01)),
     lambda s: (s.initialize(), s.fmu.doStep(0.0, -0.01))),
]


@pytest.mark.parametrize("what, fmi2_call, fmi3_call", BAD_CALLS, ids=[b[0] for b in BAD_CALLS])
def test_bad_input_gets_the_fmi2_messages(fmu_dir, model_description, new_slave3, what, fmi2_call, fmi3_call):
    s2 = Slave(fmu_dir, model_description)
    try:
        expected = _fmi2_messages(s2, fmi2_call)
    finally:
        s2.fmu.freeInstance()
    got = _fmi3_messages(new_slave3(), fmi3_call)
    assert expected and got == expected


def _corrupt(blob, offset):
    data = bytearray(blob)
    if offset == LENGTH_AT:
        # The declared length one byte longer than the blob: flipping its low byte instead would say
        # "truncated" or "padded" depending on that byte, which differs between the FMI 2.0 and the
        # FMI 3.0 state and with n_modes.
        struct.pack_into("<Q", data, LENGTH_AT, struct.unpack_from("<Q", data, LENGTH_AT)[0] + 1)
    else:
        data[offset] ^= 0xFF
    return bytes(data)


LENGTH_AT = 8  # the envelope's length field


def test_bad_state_bytes_get_the_fmi2_messages(fmu_dir, model_description, new_slave3):
    s2 = Slave(fmu_dir, model_description)
    s3 = new_slave3()
    try:
        s2.initialize()
        s3.initialize()
        blob2 = s2.fmu.serializeFMUState(s2.fmu.getFMUState())
        blob3 = s3.fmu.serializeFMUState(s3.fmu.getFMUState())
        # The envelope is the same: magic "TBFS", version, length, token, ..., CRC-32
        assert blob3[:8] == blob2[:8]
        assert struct.unpack_from("<Q", blob3, 8)[0] == len(blob3)
        for offset in (0, 4, 8, len(blob2) - 1):  # magic, version, length, checksum
            fresh2, fresh3 = Slave(fmu_dir, model_description), new_slave3()
            try:
                expected = _fmi2_messages(fresh2, lambda s: s.fmu.deserializeFMUState(_corrupt(blob2, offset)))
            finally:
                fresh2.fmu.freeInstance()
            got = _fmi3_messages(fresh3, lambda s: s.fmu.deserializeFMUState(_corrupt(blob3, offset)))
            hexes = re.compile(r"0x[0-9a-f]{8}|\d+ bytes|has \d+")
            assert [hexes.sub("#", m) for m in got] == [hexes.sub("#", m) for m in expected], offset
        # A state of the FMI 2.0 FMU is not one of the FMI 3.0 FMU (the token differs).
        got = _fmi3_messages(new_slave3(), lambda s: s.fmu.deserializeFMUState(blob2))
        assert got == [f"the serialized state is rejected: the state belongs to the FMU with GUID "
                       f"{model_description.guid}, this FMU is {s3.md.guid}"]
    finally:
        s2.fmu.freeInstance()


def test_event_mode_is_refused_at_instantiation(fmu3_dir, md3):
    from fmpy.fmi3 import FMU3Slave
    messages = []
    fmu = FMU3Slave(guid=md3.guid, unzipDirectory=fmu3_dir, modelIdentifier="TelescopicBeam")
    with pytest.raises(Exception):
        fmu.instantiate(eventModeUsed=True, logMessage=lambda e, s, c, m: messages.append(m.decode()))
    assert messages == ["fmi3InstantiateCoSimulation: eventModeUsed = true is not supported (hasEventMode = "
                        "false: the FMU has no events)"]
