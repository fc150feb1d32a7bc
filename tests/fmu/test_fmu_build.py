"""The FMU as a file: archive layout, fmpy validation, exported symbols, the
C++ runtime linked in, and modelDescription.xml as the one source of the
interface (the value-reference generator, the start values)."""

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GENERATOR = ROOT / "fmu_src" / "gen_value_refs.py"

# The paper's values (docs/model.md#geometry and the shared kinematics), typed in
# here independently of modelDescription.xml and parameters.h.
PAPER_DEFAULTS = {
    "L1": 10.7, "L2": 10.7, "rhoA1": 85.0, "rhoA2": 46.0, "EI1": 3.5e7, "EI2": 3.5e7, "m_P": 400.0,
    "g": 9.81, "L_max": 20.0, "L2e_min": 0.5, "L2e0": 8.3, "xP0": 2.0, "n_modes": 9, "dt": 5e-4,
    "zeta": 0.0, "formulation": 1, "initial_state": 1, "tabulate": True, "v_P": 0.0, "v_B": 0.0,
    # The base at rest (docs/model.md#base-coupling): the paper's clamped root.
    "a_base": 0.0, "omega_base": 0.0, "alpha_base": 0.0,
    # ... and level, still along its axis (docs/model.md#axial-load).
    "ax_base": 0.0, "theta_base": 0.0,
    # Two stages, as the paper; stage 3 of the illustrative boom of docs/model.md#more-stages-figures and a
    # lighter stage 4, each 0.5 m out (used only with n_stages = 3 or 4).
    "n_stages": 2,
    "L3": 6.9, "rhoA3": 35.0, "EI3": 1.3e7, "L3e0": 0.5, "L3e_min": 0.5,
    "L4": 6.0, "rhoA4": 25.0, "EI4": 8e6, "L4e0": 0.5, "L4e_min": 0.5,
}


# FMI 2.0 section 2.1 (common) and 4.2 (co-simulation): 25 + 9 functions.
FMI2_CO_SIMULATION_FUNCTIONS = {
    "fmi2" + name for name in (
        "GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment "
        "EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean GetString "
        "SetReal SetInteger SetBoolean SetString GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize "
        "SerializeFMUstate DeSerializeFMUstate GetDirectionalDerivative SetRealInputDerivatives "
        "GetRealOutputDerivatives DoStep CancelStep GetStatus GetRealStatus GetIntegerStatus GetBooleanStatus "
        "GetStringStatus").split()
}


def test_archive_holds_model_description_and_linux64_binary(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
    assert "modelDescription.xml" in names
    assert "binaries/linux64/TelescopicBeam.so" in names
    with zipfile.ZipFile(fmu_path) as z:
        assert z.read("modelDescription.xml") == (ROOT / "modelDescription.xml").read_bytes()


def test_fmpy_validate_finds_no_problems(fmu_path):
    from fmpy.validation import validate_fmu
    assert validate_fmu(fmu_path) == []


def test_fmpy_validate_command_line_is_clean(fmu_path):
    # `fmpy validate`, as a user of fmpy would run it.
    done = subprocess.run([sys.executable, "-m", "fmpy", "validate", fmu_path], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "No problems found" in done.stdout


def test_only_fmi2_functions_are_exported(so_path):
    out = subprocess.run(["nm", "-D", "--defined-only", so_path], capture_output=True, text=True, check=True).stdout
    symbols = [line.split()[-1] for line in out.splitlines() if line.strip()]
    assert symbols, "nm found no exported symbols"
    assert [s for s in symbols if not s.startswith("fmi2")] == []
    assert set(symbols) == FMI2_CO_SIMULATION_FUNCTIONS


def test_cpp_runtime_is_linked_statically(so_path):
    out = subprocess.run(["ldd", so_path], capture_output=True, text=True, check=True).stdout
    assert "libstdc++" not in out
    assert "libgcc_s" not in out


def test_xml_start_values_are_the_paper_values(model_description):
    starts = {}
    for v in model_description.modelVariables:
        if v.causality in ("parameter", "input"):
            starts[v.name] = {"Real": float, "Integer": int, "Boolean": lambda s: s in ("true", "1", True)}[v.type](
                v.start)
    assert starts == PAPER_DEFAULTS


def test_instance_starts_with_the_xml_start_values(new_slave, model_description):
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    for v in model_description.modelVariables:
        if v.causality not in ("parameter", "input"):
            continue
        if v.type == "Real":
            got = s.fmu.getReal([v.valueReference])[0]
            assert got == float(v.start), v.name
        elif v.type == "Integer":
            assert s.fmu.getInteger([v.valueReference])[0] == int(v.start), v.name
        else:
            assert bool(s.fmu.getBoolean([v.valueReference])[0]) == (v.start in ("true", "1", True)), v.name


def test_generated_header_matches_the_xml(fmu_path, model_description):
    header = (ROOT / "build" / "telescopic_beam" / "generated" / "value_refs.h").read_text()
    constants = dict(re.findall(r"constexpr ValueRef (\w+) = (\d+);", header))
    assert {k: int(v) for k, v in constants.items()} == {
        v.name: v.valueReference for v in model_description.modelVariables}
    assert f'kGuid = "{model_description.guid}"' in header


def test_every_variable_can_be_read_in_initialization_mode(new_slave, model_description):
    # The adapter handles every value reference of the XML (an unhandled one
    # would make the getter fail).
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    for v in model_description.modelVariables:
        getter = {"Real": s.fmu.getReal, "Integer": s.fmu.getInteger, "Boolean": s.fmu.getBoolean}[v.type]
        getter([v.valueReference])


def _run_generator(tmp_path, xml_text):
    xml = tmp_path / "md.xml"
    xml.write_text(xml_text)
    out = tmp_path / "value_refs.h"
    done = subprocess.run([sys.executable, str(GENERATOR), str(xml), str(out)], capture_output=True, text=True)
    return done, out


def test_generator_refuses_a_duplicate_value_reference(tmp_path):
    text = (ROOT / "modelDescription.xml").read_text().replace('valueReference="2"', 'valueReference="1"', 1)
    done, out = _run_generator(tmp_path, text)
    assert done.returncode != 0
    assert "valueReference 1" in done.stderr and "used twice" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_generator_refuses_a_name_that_is_not_an_identifier(tmp_path):
    text = (ROOT / "modelDescription.xml").read_text().replace('name="u_tip"', 'name="u tip"', 1)
    done, out = _run_generator(tmp_path, text)
    assert done.returncode != 0 and "not a C++ identifier" in done.stderr
    assert not out.exists()


def test_generator_output_is_deterministic(tmp_path):
    done1, out = _run_generator(tmp_path, (ROOT / "modelDescription.xml").read_text())
    first = out.read_text()
    done2, out = _run_generator(tmp_path, (ROOT / "modelDescription.xml").read_text())
    assert done1.returncode == done2.returncode == 0
    assert out.read_text() == first


@pytest.mark.parametrize("flag, value", [
    ("canHandleVariableCommunicationStepSize", True),
    ("canGetAndSetFMUstate", True),
    ("canSerializeFMUstate", True),
    ("canInterpolateInputs", True),
    ("canNotUseMemoryManagementFunctions", True),
    ("canBeInstantiatedOnlyOncePerProcess", False),
    ("providesDirectionalDerivative", False),
])
def test_declared_capabilities(model_description, flag, value):
    assert getattr(model_description.coSimulation, flag) is value


def test_version_and_platform(new_slave):
    s = new_slave()
    assert s.fmu.getVersion() == "2.0"
    assert s.fmu.getTypesPlatform() == "default"
