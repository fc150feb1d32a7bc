"""FMU state: get/set/free, serialize/deserialize (also into a fresh process),
rejection of damaged bytes, and fmi2Reset."""

import json
import random
import struct
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

OUTPUTS = ("u_tip", "v_tip", "a_tip", "u_static", "u_dyn", "u_P", "x_P", "L2e", "L_tip", "f1")
CHASSIS_OUTPUTS = ("a_base", "omega_base", "alpha_base", "phi", "z", "W_far", "W_boom", "W_min")
H = 0.01
# Parameters other than the start values, for each FMU: a restored state must carry them.
OTHER_PARAMETERS = {"TelescopicBeam": {"n_modes": 8, "m_P": 300.0},
                    "TruckChassis": {"spring": 1.0e6, "boom_inertia_on_chassis": True}}


def schedule(t, model="TelescopicBeam"):
    """Inputs set at communication point t that change while the run goes on: for the boom a
    Table 1 motion (ramps over the first internal step), for the chassis a boom's loads whose
    moment changes at 0.7 s."""
    if model == "TruckChassis":
        return {"F_root": 6.0e3, "M_root": 1.2e5 if t < 0.7 - 1e-9 else 0.6e5, "m_boom": 1600.0,
                "S_root": 1.0e4, "J_root": 1.6e5}
    v_B = 0.5 if t < 0.7 - 1e-9 else -0.5
    return {"v_P": 1.5, "v_B": v_B}


def outputs_of(slave):
    return CHASSIS_OUTPUTS if slave.model == "TruckChassis" else OUTPUTS


def start(slave, **parameters):
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.set(**parameters, **schedule(0.0, slave.model))
    slave.fmu.exitInitializationMode()


def advance(slave, k_from, k_to):
    """Steps k_from .. k_to - 1 (t = k * H); returns the outputs after each."""
    rows = []
    for k in range(k_from, k_to):
        slave.set(**schedule(k * H, slave.model))
        slave.fmu.doStep(k * H, H)
        rows.append(slave.real(*outputs_of(slave)))
    return np.array(rows)


def test_rollback_continues_bit_for_bit(any_slave):
    s = any_slave()
    start(s)
    advance(s, 0, 50)                    # to t1 = 0.5
    state = s.fmu.getFMUstate()
    first = advance(s, 50, 100)          # to t2 = 1.0, through the change of v_B at 0.7
    s.fmu.setFMUstate(state)
    assert s.fmu.getRealStatus(2) == pytest.approx(0.5, abs=1e-12)  # fmi2LastSuccessfulTime
    again = advance(s, 50, 100)
    assert np.array_equal(first, again)
    s.fmu.freeFMUstate(state)


def test_rollback_keeps_the_input_derivatives(new_slave):
    s = new_slave()
    start(s)
    s.fmu.setRealInputDerivatives([s.vr["v_B"]], [1], [0.25])
    advance(s, 0, 20)
    state = s.fmu.getFMUstate()
    first = advance(s, 20, 40)
    s.fmu.setRealInputDerivatives([s.vr["v_B"]], [1], [-3.0])  # changed after the state was taken
    s.fmu.setFMUstate(state)
    assert np.array_equal(first, advance(s, 20, 40))


def test_state_can_be_overwritten_in_place(any_slave):
    s = any_slave()
    start(s)
    advance(s, 0, 10)
    state = s.fmu.getFMUstate()
    advance(s, 10, 30)
    s.fmu.fmi2GetFMUstate(s.fmu.component, __import__("ctypes").byref(state))  # reuse: now at t = 0.3
    later = advance(s, 30, 40)
    s.fmu.setFMUstate(state)
    assert np.array_equal(later, advance(s, 30, 40))


CHILD = r"""
import json, os, sys
sys.path[:0] = [sys.argv[1], os.path.dirname(sys.argv[1])]  # this test's folder, and tests/ for conftest
from conftest import Slave
from fmpy import read_model_description
from test_fmu_state import advance
md = read_model_description(sys.argv[2])
s = Slave(sys.argv[3], md, name="child")
state = s.fmu.deSerializeFMUstate(open(sys.argv[4], "rb").read())
s.fmu.setFMUstate(state)
rows = advance(s, 50, 100)
print(json.dumps([[x.hex() for x in row] for row in rows.tolist()]))
"""


def test_serialized_state_continues_bit_for_bit_in_a_fresh_process(any_slave, tmp_path):
    s = any_slave()
    fmu_dir = s.fmu_dir
    start(s, **OTHER_PARAMETERS[s.model])  # not the start values: the child must take them from the state
    advance(s, 0, 50)
    bytes_file = tmp_path / "state.bin"
    bytes_file.write_bytes(s.fmu.serializeFMUstate(s.fmu.getFMUstate()))
    expected = advance(s, 50, 100)
    tests_dir = str(__import__("pathlib").Path(__file__).parent)
    done = subprocess.run([sys.executable, "-c", CHILD, tests_dir, str(Path(fmu_dir) / "modelDescription.xml"),
                           fmu_dir, str(bytes_file)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    got = np.array([[float.fromhex(x) for x in row] for row in json.loads(done.stdout)])
    assert np.array_equal(got, expected)


def serialized(s):
    start(s)
    advance(s, 0, 30)
    return s.fmu.serializeFMUstate(s.fmu.getFMUstate())


def test_serialized_layout_has_magic_version_length_guid_checksum(new_slave, model_description):
    data = serialized(new_slave())
    magic, version, length = struct.unpack_from("<4sIQ", data, 0)
    (guid_length,) = struct.unpack_from("<I", data, 16)
    assert magic == b"TBFS" and version == 5 and length == len(data)
    assert data[20:20 + guid_length].decode() == model_description.guid
    # CRC-32 (IEEE) of everything before it, as zlib computes it.
    assert struct.unpack_from("<I", data, len(data) - 4)[0] == zlib.crc32(data[:-4])


def with_checksum(body):
    return body + struct.pack("<I", zlib.crc32(body))


def damaged(data, how):
    body = data[:-4]
    if how == "truncated":
        return data[:-10]
    if how == "padded":
        return data + bytes(8)
    if how == "empty":
        return b""
    if how == "other version":
        return with_checksum(body[:4] + struct.pack("<I", 4) + body[8:])  # the layout before more stages
    if how == "other GUID":
        return with_checksum(body[:21] + (b"0" if body[21:22] != b"0" else b"1") + body[22:])
    if how == "flipped bit":
        i = len(body) // 2
        return body[:i] + bytes([body[i] ^ 0x10]) + body[i + 1:] + data[-4:]
    if how == "random":
        return random.Random(7).randbytes(len(data))
    if how == "another FMU's header":
        return with_checksum(b"XXXX" + body[4:])
    raise ValueError(how)


EXPECTED_WORD = {"truncated": "truncated", "padded": "padded", "empty": "truncated", "other version": "version 4, this FMU reads version 5",
                 "other GUID": "GUID", "flipped bit": "checksum", "random": "magic number",
                 "another FMU's header": "magic number"}


@pytest.mark.parametrize("how", sorted(EXPECTED_WORD))
def test_damaged_bytes_are_refused_and_the_instance_survives(any_slave, how):
    new_slave = any_slave
    reference = new_slave("reference")
    good_bytes = serialized(reference)
    expected = advance(reference, 30, 40)

    s = new_slave("target")
    good = s.fmu.deSerializeFMUstate(good_bytes)
    with pytest.raises(FMICallException) as e:
        s.fmu.deSerializeFMUstate(damaged(good_bytes, how))
    assert e.value.status == 3
    message = s.text().splitlines()[-1]
    assert message.startswith("fmi2DeSerializeFMUstate: the serialized state is rejected: ")
    assert EXPECTED_WORD[how] in message
    # Nothing was corrupted: the good state still restores and continues exactly.
    s.fmu.setFMUstate(good)
    assert np.array_equal(advance(s, 30, 40), expected)


def test_a_negative_interval_of_the_axial_means_is_refused(new_slave):
    # The payload ends with the axial impulses and their interval (format 4): the last
    # f64 before the checksum is the interval, which cannot be negative.
    data = serialized(new_slave("reference"))
    body = data[:-4]
    (span,) = struct.unpack_from("<d", body, len(body) - 8)
    assert span == pytest.approx(0.01)  # the step that ended where the state was taken
    bad = with_checksum(body[:-8] + struct.pack("<d", -span))
    s = new_slave("target")
    with pytest.raises(FMICallException):
        s.fmu.deSerializeFMUstate(bad)
    assert "the axial outputs' interval = -0.010000 s is negative (allowed >= 0)" in s.text()


def test_deserialized_state_from_instantiated_mode_is_usable(new_slave):
    # A state taken before initialization carries the parameters set so far.
    a = new_slave("a")
    a.set(m_P=250.0, n_modes=5)
    data = a.fmu.serializeFMUstate(a.fmu.getFMUstate())
    b = new_slave("b")
    b.fmu.setFMUstate(b.fmu.deSerializeFMUstate(data))
    b.fmu.setupExperiment(startTime=0.0)
    b.fmu.enterInitializationMode()
    assert b.real("m_P") == 250.0 and b.fmu.getInteger([b.vr["n_modes"]])[0] == 5
    b.fmu.exitInitializationMode()
    c = new_slave("c")
    c.initialize(m_P=250.0, n_modes=5)
    assert b.real(*OUTPUTS) == c.real(*OUTPUTS)


def test_state_of_another_instance_is_refused_in_memory(new_slave):
    a, b = new_slave("a"), new_slave("b")
    start(a)
    state = a.fmu.getFMUstate()
    with pytest.raises(FMICallException):
        b.fmu.setFMUstate(state)
    assert "not a live state of this instance" in b.text()


def test_reset_gives_exactly_the_fresh_instance(new_slave):
    s = new_slave()
    start(s, m_P=300.0, n_modes=5)
    first = advance(s, 0, 60)
    s.fmu.reset()
    # The start values are back.
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.real("m_P") == 400.0 and s.fmu.getInteger([s.vr["n_modes"]])[0] == 9
    s.fmu.reset()
    start(s, m_P=300.0, n_modes=5)
    assert np.array_equal(advance(s, 0, 60), first)
    fresh = new_slave("fresh")
    start(fresh, m_P=300.0, n_modes=5)
    assert np.array_equal(advance(fresh, 0, 60), first)
