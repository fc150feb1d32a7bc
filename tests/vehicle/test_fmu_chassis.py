"""The chassis FMU (build/TruckChassis.fmu) as a file and against bad input: the archive,
fmpy validate, the exports, each parameter's range, non-finite inputs, a boom too heavy for
the turret height, and a wheel lifting off (lift_off and one logEvents message, fmi2OK).
The shared wrapper's call-sequence and state tests run on it too (any_slave)."""

import math
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy.fmi1 import FMICallException

# The boom's archive checks in tests/fmu serve the chassis too: that folder on the path
# whether or not pytest collected it first.
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "fmu"))
from test_fmu_build import FMI2_CO_SIMULATION_FUNCTIONS
from test_fmu_sources import exported_symbols, rebuild_from_sources
from test_fmu_win64 import SYSTEM_DLLS, exported_names, imported_dlls, objdump

ROOT = Path(__file__).resolve().parents[2]

# FMPy's build of sources/ below: collected first (tests/conftest.py)
pytestmark = pytest.mark.source_build

# docs/vehicle.md's truck, typed in here independently of the model description.
TRUCK = {"chassis_mass": 26000.0, "roll_inertia": 33000.0, "half_track": 1.25, "spring": 1.2e6,
         "damper": 4.0e4, "turret_height": 1.2, "turret_offset": 0.5, "g": 9.81}
PARAMETERS = tuple(TRUCK)
INPUTS = ("F_root", "M_root", "m_boom", "S_root", "J_root", "N_root")


def test_archive_holds_binary_sources_documentation_and_licence(chassis_fmu_path):
    with zipfile.ZipFile(chassis_fmu_path) as z:
        names = set(z.namelist())
        assert z.read("modelDescription.xml") == (ROOT / "fmu_src/truck_chassis/modelDescription.xml").read_bytes()
    assert {"binaries/linux64/TruckChassis.so", "documentation/index.html", "documentation/licenses/LICENSE.txt",
            "sources/model.cpp", "sources/chassis_model.cpp", "sources/value_refs.h"} <= names
    assert not [n for n in names if "beam" in n.lower()], "the boom's files travel in the chassis FMU"


def test_fmpy_validate_command_line_is_clean(chassis_fmu_path):
    done = subprocess.run([sys.executable, "-m", "fmpy", "validate", chassis_fmu_path], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "No problems found" in done.stdout


def test_only_fmi2_functions_are_exported(chassis_dir):
    so = str(Path(chassis_dir) / "binaries" / "linux64" / "TruckChassis.so")
    out = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True).stdout
    assert {line.split()[-1] for line in out.splitlines() if line.strip()} == FMI2_CO_SIMULATION_FUNCTIONS


def test_win64_dll_imports_only_system_dlls_and_exports_the_fmi2_functions(chassis_dir):
    dll = Path(chassis_dir) / "binaries" / "win64" / "TruckChassis.dll"
    assert dll.is_file(), "the chassis FMU has no binaries/win64/TruckChassis.dll"
    dump = objdump(dll)
    assert {d.lower() for d in imported_dlls(dump)} <= SYSTEM_DLLS
    assert set(exported_names(dump)) == FMI2_CO_SIMULATION_FUNCTIONS


def test_start_values_are_the_truck_of_the_docs(new_chassis):
    s = new_chassis()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert dict(zip(PARAMETERS, s.real(*PARAMETERS))) == TRUCK
    assert not s.boolean("boom_inertia_on_chassis")


def test_initial_state_is_the_static_equilibrium_under_the_boom(new_chassis):
    # A rigid truck's statics (docs/vehicle.md, what the report shows): the wheels carry
    # m_c g + F and the moment M + e F over the track; the turret height's softening
    # changes the roll, not the loads (m_boom = 0 here).
    F, M = 6.0e3, 2.4e5
    s = new_chassis()
    s.initialize(F_root=F, M_root=M)
    far, near = s.real("W_far", "W_boom")
    weight, moment = TRUCK["chassis_mass"] * TRUCK["g"] + F, M + TRUCK["turret_offset"] * F
    assert far == pytest.approx(weight / 2 - moment / (2 * TRUCK["half_track"]), rel=1e-12)
    assert near == pytest.approx(weight / 2 + moment / (2 * TRUCK["half_track"]), rel=1e-12)
    assert s.real("W_min") == far and s.real("a_base", "omega_base", "alpha_base") == pytest.approx([0, 0, 0],
                                                                                                    abs=1e-9)


def test_axial_force_rolls_the_truck_at_the_turret_height_and_the_boom_gets_its_axial_motion(new_chassis):
    """N_root pushes the turret along the boom's -x (the chassis's -y) at height h. At the start it adds
    nothing: a boom at rest pushes only its rigid part, which the stiffness holds (docs/vehicle.md#the-start).
    Held over the run, it settles the roll at h N / (2 k b^2) (no m_boom), and theta_base is that roll.
    Then a moment step M: at once phi'' = -M / I_c, and the root, h above the centre of mass, moves along
    the boom at -h phi''."""
    N, M = 3.0e3, 5.0e4
    s = new_chassis()
    s.initialize(N_root=N)
    assert s.real("phi", "theta_base") == [0.0, 0.0]
    for k in range(400):
        s.fmu.doStep(currentCommunicationPoint=0.05 * k, communicationStepSize=0.05)
    phi = TRUCK["turret_height"] * N / (2 * TRUCK["spring"] * TRUCK["half_track"] ** 2)
    assert s.real("phi", "theta_base") == pytest.approx([phi, phi], rel=1e-9)
    s.fmu.setReal([s.vr["M_root"]], [M])
    alpha, ax = s.real("alpha_base", "ax_base")
    # at the settled roll the springs and the held N_root balance: only M accelerates
    assert alpha == pytest.approx(-M / TRUCK["roll_inertia"], rel=1e-9)
    assert ax == pytest.approx(TRUCK["turret_height"] * M / TRUCK["roll_inertia"], rel=1e-9)


def xml_range(md, name):
    v = next(v for v in md.modelVariables if v.name == name)
    return float(v.min), float(v.max)


@pytest.mark.parametrize("name", PARAMETERS + ("m_boom", "S_root", "J_root", "N_root"))
@pytest.mark.parametrize("side", ["below", "above"])
def test_value_outside_its_range_is_refused_by_the_setter(new_chassis, chassis_model_description, name, side):
    lo, hi = xml_range(chassis_model_description, name)
    value = lo - max(1.0, abs(lo)) if side == "below" else hi * 2 + 1
    s = new_chassis()
    with pytest.raises(FMICallException) as e:
        s.set(**{name: value})
    assert e.value.status == 3
    assert f"{name} = " in s.text() and f"is out of range [" in s.text()


@pytest.mark.parametrize("name", INPUTS + PARAMETERS)
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_value_is_refused_and_named(new_chassis, name, value):
    s = new_chassis()
    if name in INPUTS:
        s.initialize()  # during the run; a parameter before it
    with pytest.raises(FMICallException):
        s.set(**{name: value})
    assert f"{name} = " in s.text() and "is not finite" in s.text()


def test_boom_too_heavy_for_the_turret_height_is_refused_at_initialization(new_chassis):
    # 2 k b^2 / (h g) = 3.75e6 / 11.772 = 3.19e5 kg; within the input's range with a higher turret.
    s = new_chassis()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(turret_height=10.0, m_boom=9.0e4)
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    assert "fmi2ExitInitializationMode: " in s.text() and "m_boom = 90000 is out of range" in s.text()


def test_a_wheel_lifting_off_sets_lift_off_logs_once_and_the_run_goes_on(new_chassis):
    # The far wheels carry m_c g / 2 = 1.28e5 N at rest; a moment of 6e5 N m (e F = 0) takes
    # M / (2 b) = 2.4e5 N off them statically: they lift once and stay lifted (the overshoot back,
    # 2.4e5 N times e^(-2 pi zeta) at zeta = 0.17, is smaller than the 1.1e5 N below zero).
    s = new_chassis(logging_on=True)
    s.initialize()
    h = 1e-3
    lifted = []
    for k in range(2000):
        s.set(M_root=6.0e5)
        assert s.fmu.fmi2DoStep(s.fmu.component, k * h, h, 1) == 0  # fmi2OK, not a warning
        lifted.append((s.boolean("lift_off"), s.real("W_far")))
    assert all(flag == (w < 0) for flag, w in lifted)
    assert lifted[-1][0] and not lifted[0][0]
    events = [m for st, cat, m in s.messages if cat == "logEvents" and "lift off" in m]
    assert len(events) == 1, events
    assert "far-side wheel load is -" in events[0]


def _lift_run(fmu_dir):
    """W_far and phi of 1 s under a held root moment, every 10 ms."""
    from fmpy import simulate_fmu
    import numpy as np
    table = np.array([(0.0, 6.0e3, 3.0e5, 1800.0), (1.0, 6.0e3, 3.0e5, 1800.0)],
                     dtype=[("time", float), ("F_root", float), ("M_root", float), ("m_boom", float)])
    r = simulate_fmu(fmu_dir, fmi_type="CoSimulation", input=table, stop_time=1.0, output_interval=0.01,
                     start_values={"S_root": 0.0, "J_root": 0.0}, output=["W_far", "phi"])
    return np.column_stack([r["W_far"], r["phi"]])


def test_build_from_sources_has_no_warnings_and_gives_the_shipped_results(chassis_fmu_path, chassis_dir,
                                                                          tmp_path_factory):
    unzipdir, _, output = rebuild_from_sources(chassis_fmu_path, tmp_path_factory)
    assert [line for line in output.splitlines() if "warning:" in line] == []
    library = unzipdir / "binaries" / "linux64" / "TruckChassis.so"
    # only the fmi2* functions and instantiations of the standard library's templates leave it
    # (hidden_symbols.h; libstdc++'s own visibility, docs/platforms.md)
    exports = exported_symbols(library)
    assert {name for name in exports if name.startswith("fmi")} == FMI2_CO_SIMULATION_FUNCTIONS
    assert [text for name, text in exports.items() if not name.startswith("fmi")
            and (any(part in text for part in ("truck::", "tb_fmi::")) or "std::" not in text)] == []
    shipped, rebuilt = _lift_run(chassis_dir), _lift_run(str(unzipdir))
    assert shipped.shape == (101, 2)
    # the same compiler and flags (-O3 both): the same numbers to rounding
    assert abs(shipped - rebuilt).max() <= 1e-12 * abs(shipped).max()


# The boom's start loads of MOTB-PBM-3 (rounded): what the build writes as the sets' start_* values.
START = {"F_root": 17665.6, "M_root": 183705.2, "m_boom": 1801.7}


def _started_from_parameters(new_chassis, **inputs):
    s = new_chassis()
    s.initialize(start_loads=1, start_F_root=START["F_root"], start_M_root=START["M_root"],
                 start_m_boom=START["m_boom"], **inputs)
    return s


def test_the_start_from_parameters_is_the_static_roll_softened_once_whatever_the_inputs(new_chassis):
    """docs/vehicle.md#the-start: start_loads = 1 rests the truck under the start_* values with the
    inputs left at 0 (fmpy's SSP master) or set to anything: 2 k b^2 phi = -(M + e F) + h m_boom g phi,
    2 k z = -F. While initialization lasts the turret is at rest in that roll."""
    k, b, e, h, g = (TRUCK[n] for n in ("spring", "half_track", "turret_offset", "turret_height", "g"))
    F, M, m = START["F_root"], START["M_root"], START["m_boom"]
    phi = -(M + e * F) / (2 * k * b * b - h * m * g)
    for inputs in ({}, {"F_root": 1.0e5, "M_root": -3.0e5, "m_boom": 10.0, "N_root": m * g * phi}):
        s = _started_from_parameters(new_chassis, **inputs)
        assert s.real("phi", "z") == pytest.approx([phi, -F / (2 * k)], rel=1e-12)
        assert s.real("theta_base") == pytest.approx(phi, rel=1e-12)
    s = new_chassis()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(start_loads=1, start_F_root=F, start_M_root=M, start_m_boom=m)
    assert s.real("a_base", "alpha_base", "ax_base", "omega_base") == [0.0, 0.0, 0.0, 0.0]
    s.set(F_root=0.0, M_root=0.0, N_root=-5.0e3)   # a master's zeros or anything else in between
    assert s.real("a_base", "alpha_base", "ax_base") == [0.0, 0.0, 0.0]


def test_over_the_first_step_the_start_loads_act_whatever_the_inputs_are(new_chassis):
    """fmpy's SSP master sets every input to 0 for the first step: a chassis started from its
    parameters steps exactly as one whose inputs are those loads (the harness's, the container's)."""
    given = _started_from_parameters(new_chassis, **START)
    zeros = _started_from_parameters(new_chassis)
    H = 1e-3
    for s, inputs in ((given, dict(START, N_root=0.0)), (zeros, {n: 0.0 for n in INPUTS})):
        s.set(**inputs)
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    names = ("phi", "z", "omega_base", "W_far", "W_boom")
    assert given.real(*names) == zeros.real(*names)
    # from the second step on the inputs act: 0 now unloads the truck
    for s, inputs in ((given, START), (zeros, {n: 0.0 for n in INPUTS})):
        s.set(**inputs)
        s.fmu.doStep(currentCommunicationPoint=H, communicationStepSize=H)
    assert zeros.real("omega_base") != given.real("omega_base")


def test_the_state_before_the_first_step_keeps_the_start_loads_acting(new_chassis):
    s = _started_from_parameters(new_chassis)
    state = s.fmu.serializeFMUstate(s.fmu.getFMUstate())
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    after = s.real("phi", "omega_base", "W_far")
    s.fmu.setFMUstate(s.fmu.deSerializeFMUstate(state))
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    assert s.real("phi", "omega_base", "W_far") == after


def test_a_start_loads_other_than_0_or_1_is_refused_and_named(new_chassis):
    s = new_chassis()
    with pytest.raises(FMICallException):
        s.set(start_loads=2)
    assert "start_loads = 2" in s.text() and "out of range" in s.text()


def test_a_start_m_boom_too_heavy_for_the_turret_height_is_refused_and_named(new_chassis):
    """With start_loads = 1 the start's boom mass is start_m_boom: too heavy for the roll stiffness
    (2 k b^2 - h m g <= 0, 265 kg on the softest springs), fmi2ExitInitializationMode fails naming it."""
    s = new_chassis()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(spring=1.0e3, start_loads=1, start_m_boom=1000.0)
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    assert "m_boom = 1000 is out of range" in s.text() and "start_m_boom" in s.text()
