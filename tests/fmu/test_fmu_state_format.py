"""The serialized FMU state's format stays as it is: state bytes written by an
earlier build of each FMU (tests/fmu/data/state_blobs.json, made by running this
file as a script against that build's FMUs) are read by today's FMU and
written again byte for byte. The bytes hold the parameters, the inputs, the
machine state and the integrator's state in the saved layout, so a field
dropped, added, reordered or written with another width fails here; the
values in them need not be what today's step computes, only what today's
FMU reads back.

Format 5 added the boom's stages 3 and 4 to its parameters (docs/model.md#more-stages); the bytes of
format 4 (tests/fmu/data/state_blobs_v4.json, the builds before it) are refused with a message
naming both versions. The version is the shared wrapper's, so the chassis's format-4 bytes are
refused too, although its own fields did not change.

    python tests/fmu/test_fmu_state_format.py BUILD_DIR   # rewrites tests/fmu/data/state_blobs.json
"""

import json
import shutil
import sys
import tempfile
from pathlib import Path

import pytest

BLOBS = Path(__file__).resolve().parent / "data" / "state_blobs.json"
BLOBS_V4 = Path(__file__).resolve().parent / "data" / "state_blobs_v4.json"
H = 0.01


def _boom2(slave, vr):
    """The boom (FMI 2.0), taken stepping: other parameters, input derivatives, base motion."""
    slave.setupExperiment(startTime=0.25)
    slave.enterInitializationMode()
    slave.setInteger([vr["n_modes"], vr["formulation"]], [5, 2])
    slave.setBoolean([vr["tabulate"]], [False])
    slave.setReal([vr["m_P"], vr["zeta"], vr["xP0"], vr["v_P"], vr["v_B"]], [350.0, 0.02, 9.5, 1.5, -0.4])
    slave.exitInitializationMode()
    for k in range(23):
        slave.setReal([vr["a_base"], vr["omega_base"], vr["theta_base"]], [0.3 * k, 0.01, 0.02])
        slave.setRealInputDerivatives([vr["v_B"], vr["a_base"]], [1, 1], [0.2, -0.1])
        slave.doStep(0.25 + k * H, H)


def _boom2_defaults(slave, vr):
    """The boom (FMI 2.0) with its start values, taken stepping after a Table 1 motion."""
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setReal([vr["v_P"], vr["v_B"]], [-1.5, 0.5])
    slave.exitInitializationMode()
    for k in range(40):
        slave.doStep(k * H, H)


def _boom2_three_stages(slave, vr):
    """The boom (FMI 2.0) of three stages, taken stepping with the mass on stage 2."""
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setInteger([vr["n_stages"]], [3])
    slave.setReal([vr[n] for n in ("L1", "L2", "rhoA2", "EI2", "L2e0", "L3e0", "xP0", "v_P", "v_B")],
                  [7.5, 7.2, 55.0, 2.2e7, 4.5, 4.0, 7.0, 1.0, 0.3])
    slave.exitInitializationMode()
    for k in range(30):
        slave.doStep(k * H, H)


def _boom2_initialization(slave, vr):
    """The boom (FMI 2.0) taken in initialization mode: no integrator state."""
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setInteger([vr["initial_state"]], [2])
    slave.setReal([vr["L2e0"], vr["v_P"]], [6.0, 0.7])


def _chassis(slave, vr):
    """The chassis, taken stepping under changing boom loads."""
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setReal([vr["spring"], vr["F_root"], vr["M_root"], vr["m_boom"]], [1.0e6, 6.0e3, 1.2e5, 1600.0])
    slave.setBoolean([vr["boom_inertia_on_chassis"]], [True])
    slave.exitInitializationMode()
    for k in range(30):
        slave.setReal([vr["M_root"]], [1.2e5 - 1e3 * k])
        slave.doStep(k * H, H)


def _boom3(slave, vr):
    """The boom (FMI 3.0), taken stepping with another n_stations."""
    slave.enterConfigurationMode()
    slave.setUInt64([vr["n_stations"]], [11])
    slave.exitConfigurationMode()
    slave.enterInitializationMode(startTime=0.0)
    slave.setFloat64([vr["v_P"], vr["v_B"]], [1.5, 0.5])
    slave.exitInitializationMode()
    for k in range(17):
        slave.doStep(k * H, H)


# name: (FMU file in the build folder, FMI version, scenario)
SCENARIOS = {
    "boom2_stepping": ("TelescopicBeam.fmu", 2, _boom2),
    "boom2_defaults": ("TelescopicBeam.fmu", 2, _boom2_defaults),
    "boom2_initialization": ("TelescopicBeam.fmu", 2, _boom2_initialization),
    "boom2_three_stages": ("TelescopicBeam.fmu", 2, _boom2_three_stages),
    "chassis_stepping": ("TruckChassis.fmu", 2, _chassis),
    "boom3_stepping": ("TelescopicBeam-fmi3.fmu", 3, _boom3),
}


class Unzipped:
    """An FMU unzipped into a temporary folder, with an instance of it."""

    def __init__(self, fmu_path, version):
        from fmpy import extract, read_model_description
        self.md = read_model_description(str(fmu_path))
        self.folder = extract(str(fmu_path), unzipdir=tempfile.mkdtemp(prefix="state_format_"))
        self.version = version
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}

    def instance(self):
        if self.version == 2:
            from fmpy.fmi2 import FMU2Slave
            fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.folder,
                            modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="state_format")
            fmu.instantiate()
        else:
            from fmpy.fmi3 import FMU3Slave
            fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.folder,
                            modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="state_format")
            fmu.instantiate()
        return fmu

    def serialize(self, fmu):
        if self.version == 2:
            return bytes(fmu.serializeFMUstate(fmu.getFMUstate()))
        return bytes(fmu.serializeFMUState(fmu.getFMUState()))

    def deserialize_into(self, fmu, blob):
        if self.version == 2:
            fmu.setFMUstate(fmu.deSerializeFMUstate(blob))
        else:
            fmu.setFMUState(fmu.deserializeFMUState(blob))

    def close(self):
        shutil.rmtree(self.folder, ignore_errors=True)


def write_blobs(build):
    """The state bytes of every scenario, from the FMUs in build."""
    blobs = {}
    for name, (fmu_file, version, scenario) in SCENARIOS.items():
        unzipped = Unzipped(Path(build) / fmu_file, version)
        fmu = unzipped.instance()
        scenario(fmu, unzipped.vr)
        blobs[name] = unzipped.serialize(fmu).hex()
        fmu.freeInstance()
        unzipped.close()
    return blobs


@pytest.fixture(scope="module")
def unzipped(fmu_path, chassis_fmu_path):
    made = {}

    def get(fmu_file, version):
        if fmu_file not in made:
            made[fmu_file] = Unzipped(Path(fmu_path).parent / fmu_file, version)
        return made[fmu_file]

    yield get
    for u in made.values():
        u.close()


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_earlier_state_bytes_are_read_and_written_again_unchanged(name, unzipped):
    fmu_file, version, _ = SCENARIOS[name]
    blob = bytes.fromhex(json.loads(BLOBS.read_text())[name])
    u = unzipped(fmu_file, version)
    fmu = u.instance()
    try:
        u.deserialize_into(fmu, blob)
        again = u.serialize(fmu)
    finally:
        fmu.freeInstance()
    assert len(again) == len(blob)
    assert again == blob


@pytest.mark.parametrize("name", sorted(json.loads(BLOBS_V4.read_text())))
def test_format_4_bytes_are_refused_with_a_message(name, unzipped, capfd):
    from fmpy.fmi1 import FMICallException
    fmu_file, version, _ = SCENARIOS[name]
    blob = bytes.fromhex(json.loads(BLOBS_V4.read_text())[name])
    assert int.from_bytes(blob[4:8], "little") == 4
    u = unzipped(fmu_file, version)
    fmu = u.instance()
    try:
        with pytest.raises(FMICallException):
            u.deserialize_into(fmu, blob)
    finally:
        fmu.freeInstance()
    # fmpy's default logger prints the FMU's message
    assert "state format version 4, this FMU reads version 5" in capfd.readouterr().out


def test_every_scenario_has_its_bytes():
    assert sorted(json.loads(BLOBS.read_text())) == sorted(SCENARIOS)


if __name__ == "__main__":
    text = json.dumps(write_blobs(sys.argv[1]), indent=1, sort_keys=True) + "\n"
    BLOBS.parent.mkdir(exist_ok=True)
    BLOBS.write_text(text)
    print(f"wrote {BLOBS}")
