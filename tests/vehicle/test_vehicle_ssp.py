"""The inspection vehicle as a system: build/InspectionVehicle.ssp and its container FMU
(docs/vehicle.md#the-system-as-ssp).

The references are independent of the SSP and the container: the SSP 1.0 schemas that fmpy
ships, the three FMUs' own model descriptions, and the harness's truck (harness/vehicle,
numpy's exact zero-order hold, not the chassis FMU) coupled to the boom FMU in each master's
exchange order. Equal order gives equal numbers, so those comparisons hold to rounding.
"""

import zipfile

import numpy as np
import pytest

from conftest import BUILD

SSP = BUILD / "InspectionVehicle.ssp"
CONTAINER = BUILD / "InspectionVehicle.fmu"
CASES = ("MOCB-PFM-2", "MOTB-PFM-4", "MOTB-PBM-3")   # extending, beam only, retracting
STEP = 1e-3       # s, the container's fixed step; well inside the stable range of both orders
T_END = 0.25      # s: the start and the first swings of the coupled modes
# Rounding: the chassis FMU's transition (C++) against numpy's, on loads of 1e5 N.
RTOL = 1e-9


@pytest.fixture(scope="module")
def system(fmu_path):
    """build/InspectionVehicle.ssp: fmu_path builds the target fmus, which makes the vehicle system too
    (the SSP, the per-case packages, the container), as `make fmu` does."""
    return str(SSP)


@pytest.fixture(scope="module")
def package(system):
    with zipfile.ZipFile(system) as z:
        return {n: z.read(n) for n in z.namelist()}


@pytest.fixture(scope="module")
def models(package, tmp_path_factory):
    """component source -> {variable name: fmpy ModelVariable}, from the FMUs in the package."""
    from fmpy import read_model_description
    folder = tmp_path_factory.mktemp("ssp_fmus")
    out = {}
    for name, data in package.items():
        if name.endswith(".fmu"):
            path = folder / name.split("/")[-1]
            path.write_bytes(data)
            out[name] = {v.name: v for v in read_model_description(str(path)).modelVariables}
    return out


def _components(ssd_text):
    """element name -> (source, [(connector, kind, type)]) of an ssd."""
    from lxml import etree
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    root = etree.fromstring(ssd_text)
    out = {}
    for c in root.iterfind(".//ssd:Component", ns):
        connectors = [(k.get("name"), k.get("kind"), etree.QName(k[0]).localname)
                      for k in c.iterfind("ssd:Connectors/ssd:Connector", ns)]
        out[c.get("name")] = (c.get("source"), connectors)
    return out, [(k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
                 for k in root.iterfind(".//ssd:Connection", ns)]


def _bindings(ssd_text):
    """element -> the ssv its component-level binding names (None without one)."""
    from lxml import etree
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    root = etree.fromstring(ssd_text)
    return {c.get("name"): next((b.get("source") for b in c.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", ns)),
                                None) for c in root.iterfind(".//ssd:Component", ns)}


def test_every_ssd_and_ssv_validates_against_the_ssp_schemas(package):
    from harness.vehicle.ssp_schema import SSD_SCHEMA, SSV_SCHEMA, schema_errors
    ssds = [n for n in package if n.endswith(".ssd")]
    ssvs = [n for n in package if n.endswith(".ssv")]
    assert "SystemStructure.ssd" in ssds
    assert {f"{c}.ssd" for c in CASES} <= set(ssds)
    assert len(ssds) == 15   # the default and the 14 Table 1 cases
    # each: a system-level set for fmpy and one set per component, which its ssd binds
    assert len(ssvs) == 15 * 4
    for name in ssds:
        assert schema_errors(package[name].decode(), SSD_SCHEMA) == [], name
        assert set(_bindings(package[name])) == {"chassis", "boom", "drive"}
        assert all(source in package for source in _bindings(package[name]).values()), name
    for name in ssvs:
        assert schema_errors(package[name].decode(), SSV_SCHEMA) == [], name


def test_the_system_carries_the_annotations_omsimulator_and_libcosim_read(package):
    """OMSimulator creates no system without its fixed-step master annotation on ssd:System (and
    warns without it under ssd:DefaultExperiment); libcosim takes its algorithm from the default
    experiment's OSP annotation. Both by the names and namespaces their sources read."""
    from lxml import etree
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
          "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
          "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations"}
    root = etree.fromstring(package["MOTB-PBM-3.ssd"])
    for where in ("ssd:System", "ssd:DefaultExperiment"):
        master = root.find(f"{where}/ssd:Annotations/ssc:Annotation[@type='org.openmodelica']/oms:Annotations/"
                           "oms:SimulationInformation/oms:FixedStepMaster", ns)
        assert master is not None, where
        assert master.get("description") == "oms-ma" and float(master.get("stepSize")) == STEP
    algorithm = root.find("ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation[@type='com.opensimulationplatform']/"
                          "osp:Algorithm/osp:FixedStepAlgorithm", ns)
    assert float(algorithm.get("baseStepSize")) == STEP
    # libcosim reads the ssd with boost's property tree, which takes an attribute for a child
    # element: the namespaces are declared on the root only, and osp:Algorithm has no attribute
    assert not root.find(".//osp:Algorithm", ns).attrib


def test_the_schemas_refuse_what_ssp_1_0_does_not_allow(package):
    """The check can fail: a connector kind SSP 1.0 lacks, a parameter without a value type."""
    from harness.vehicle.ssp_schema import SSD_SCHEMA, SSV_SCHEMA, schema_errors
    ssd = package["SystemStructure.ssd"].decode().replace('kind="input"', 'kind="inlet"', 1)
    assert schema_errors(ssd, SSD_SCHEMA)
    ssv = package["resources/default.ssv"].decode().replace('<ssv:Real value="26000.0"/>', "", 1)
    assert schema_errors(ssv, SSV_SCHEMA)


def _set_values(ssv_bytes):
    """name -> (type, value text) of an ssv."""
    from lxml import etree
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    return {p.get("name"): (etree.QName(p[0]).localname, p[0].get("value"))
            for p in etree.fromstring(ssv_bytes).iterfind(".//ssv:Parameter", ns)}


# The names of fmpy's system-level set that are no parameters: the boom's drives' start values
# (fmpy's simulate_ssp sets them before initialization; the connection starts them at 0).
INPUT_STARTS = {"boom.v_P", "boom.v_B"}


def test_every_name_in_every_parameter_set_exists_in_its_fmu_with_its_type_and_every_set_is_complete(package,
                                                                                                     models):
    """Each component's set: names relative to the component, each a parameter of its FMU with its
    type. fmpy's system-level set: the same values by <component>.<variable>, and the boom's drives'
    start values (inputs). Complete: every case binds every name the default binds, so a master that
    applies only the chosen set runs the whole case."""
    components, _ = _components(package["SystemStructure.ssd"])
    default = None
    for ssd in ["SystemStructure.ssd"] + sorted(n for n in package if n.endswith(".ssd") and n[0] != "S"):
        case = "default" if ssd == "SystemStructure.ssd" else ssd[:-4]
        bound = {}
        for element, source in _bindings(package[ssd]).items():
            assert source == f"resources/{case}/{element}.ssv"
            variables = models[components[element][0]]
            for name, (kind, value) in _set_values(package[source]).items():
                v = variables.get(name)
                assert v is not None and v.causality == "parameter", (source, name)
                assert kind == v.type, (source, name)
                bound[f"{element}.{name}"] = (kind, value)
        system = _set_values(package[f"resources/{case}.ssv"])
        assert {n: system[n] for n in bound} == bound
        assert set(system) - set(bound) == INPUT_STARTS
        for name in INPUT_STARTS:
            element, _, variable = name.partition(".")
            v = models[components[element][0]][variable]
            assert (v.causality, v.type) == ("input", system[name][0])
        assert bound["chassis.start_loads"] == ("Integer", "1")
        default = default or set(bound)
        assert default <= set(bound), ssd
        points = int(bound["drive.n_points"][1])
        assert {n for n in bound if n.startswith("drive.")} == \
            {"drive.n_points"} | {f"drive.{c}_{i}" for c in ("time", "v_P", "v_B") for i in range(1, points + 1)}


def test_the_connections_join_outputs_to_inputs_of_the_agreed_interface(package, models):
    components, connections = _components(package["SystemStructure.ssd"])
    for element, (source, connectors) in components.items():
        for connector, kind, kind_type in connectors:
            v = models[source][connector]
            assert (v.causality, v.type) == (kind, kind_type), (element, connector)
    ends = [(b, bc) for _, _, b, bc in connections]
    assert len(ends) == len(set(ends))   # every input fed once
    expected = {("chassis", n, "boom", n) for n in ("a_base", "omega_base", "alpha_base", "ax_base", "theta_base")} | \
        {("boom", n, "chassis", n) for n in ("F_root", "M_root", "m_boom", "S_root", "J_root", "N_root")} | \
        {("drive", n, "boom", n) for n in ("v_P", "v_B")}
    assert set(connections) == expected
    inputs = {(e, c) for e, (_, cs) in components.items() for c, k, _ in cs if k == "input"}
    assert inputs == set(ends)


@pytest.fixture(scope="module")
def boom_fmu(fmu_path):
    from harness.master.simulate import load_fmu
    return load_fmu(fmu_path)


@pytest.fixture(scope="module")
def motions(boom_fmu):
    from harness.vehicle.ssp import case_motions
    return {m.name: m for m in case_motions(dict(boom_fmu.defaults))}


def _close(a, b):
    return np.max(np.abs(a - b)) <= RTOL * max(1.0, np.max(np.abs(b)))


@pytest.mark.parametrize("case", CASES)
def test_fmpy_runs_the_ssp_as_the_harness_does_in_fmpys_exchange_order(system, boom_fmu, motions, case):
    """fmpy's SSP master (Jacobi, every connection 0 at the start) against the harness's truck
    exchanged in that order (harness.vehicle.jacobi)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv
    from harness.vehicle.chassis import Chassis
    from harness.vehicle.jacobi import cosimulate_jacobi
    r = simulate_ssp(system, stop_time=T_END, step_size=STEP,
                     parameter_set=read_ssv(system, resource=f"resources/{case}.ssv"))
    h = cosimulate_jacobi(boom_fmu, motions[case], Chassis(), STEP, T_END)
    assert len(r) == len(h["time"]) == round(T_END / STEP)
    assert np.array_equal(r["time"], h["time"])
    for ssp_name, name in (("boom.u_tip", "u_tip"), ("chassis.W_far", "W_far"), ("chassis.W_boom", "W_boom"),
                           ("chassis.phi", "phi")):
        assert _close(r[ssp_name], h[name]), name
    # fmpy's zero start undone: after its first step (row 0, at t = H) the truck still rests in its
    # equilibrium under the boom's start loads, the rigid truck's statics with the roll softened once
    set_ = _case_start_values(system, case)
    W_far = _static_far_wheel_load(set_["chassis.start_F_root"], set_["chassis.start_M_root"],
                                   set_["chassis.start_m_boom"])
    assert r["chassis.W_far"][0] == pytest.approx(W_far, rel=1e-12)


def _static_far_wheel_load(F, M, m_boom):
    """docs/vehicle.md's truck at rest under F and M at the turret: 2 k z = -F and
    (2 k b^2 - h m_boom g) phi = -(M + e F); the far side carries m_c g / 2 - k (z - b phi)."""
    m_c, k, b, e, h, g = 26000.0, 1.2e6, 1.25, 0.5, 1.2, 9.81
    z, phi = -F / (2 * k), -(M + e * F) / (2 * k * b * b - h * m_boom * g)
    return m_c * g / 2 - k * (z - b * phi)


def _case_start_values(system, case):
    from harness.vehicle.masters import case_start_values
    return case_start_values(system, case, str(CONTAINER))


@pytest.mark.parametrize("case", CASES)
def test_the_container_fmu_runs_as_the_harness_does_in_its_own_exchange_order(system, boom_fmu, motions, case):
    """The container copies the connections in the SSP's order (drives, loads, turret motion)
    at its initialization and before each step: the harness's own exchange
    (harness.vehicle.cosim), from the chassis's equilibrium under the boom's static loads."""
    from fmpy import simulate_fmu
    from harness.vehicle.chassis import Chassis
    from harness.vehicle.cosim import cosimulate
    c = simulate_fmu(str(CONTAINER), start_values=_case_start_values(system, case), stop_time=T_END,
                     step_size=STEP, output_interval=STEP)
    h = cosimulate(boom_fmu, motions[case], Chassis(), step=STEP, t_end=T_END).series
    assert len(c) == len(h["time"])
    for name, harness_name in (("boom.u_tip", "u_tip"), ("chassis.W_far", "wheel_far"),
                               ("chassis.W_boom", "wheel_boom"), ("chassis.phi", "phi")):
        assert _close(c[name], h[harness_name]), name
    # both start the truck in its equilibrium under the boom's start loads
    start = _case_start_values(system, case)
    assert c["chassis.W_far"][0] == pytest.approx(_static_far_wheel_load(
        start["chassis.start_F_root"], start["chassis.start_M_root"], start["chassis.start_m_boom"]), rel=1e-12)


# The run in a process of its own, as a user's: fmpy 0.3.32 crashed (SIGSEGV in its logger
# callback) when this error was logged in a pytest process that had freed other instances before.
BAD_SET_RUN = """
import sys
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssv
ssp = sys.argv[1]
ps = read_ssv(ssp, resource="resources/MOTB-PBM-3.ssv")
next(p for p in ps.parameters if p.name == "chassis.spring").value = "-5"
simulate_ssp(ssp, stop_time=0.01, step_size=1e-3, parameter_set=ps)
"""


def test_an_out_of_range_value_in_a_parameter_set_ends_the_ssp_run_with_the_fmus_message(system):
    import subprocess
    import sys
    done = subprocess.run([sys.executable, "-c", BAD_SET_RUN, system], capture_output=True, text=True, timeout=120)
    assert done.returncode == 1
    assert "fmi2SetReal: spring = -5 is out of range [1000, 1000000000]" in done.stdout + done.stderr
    assert "fmi2SetReal failed with status 3 (error)" in done.stderr


@pytest.mark.parametrize("step, diverges", [(5e-3, False), (1e-2, True)])
def test_fmpys_ssp_run_is_stable_at_5_ms_and_not_at_10_ms(system, step, diverges):
    """docs/vehicle.md#communication-step-limits-of-the-masters: the measured limit of fmpy's Jacobi
    exchange, one step either side of it: the step study's case over 8 s (the drives at rest after
    its end), whose roll stays within 0.05 rad at 5 ms; at 10 ms it runs away until a roll beyond
    harness.vehicle.cosim's DIVERGED_ROLL, or the boom's N_root beyond the chassis's input range,
    which ends the run with fmi2Error."""
    from fmpy.fmi1 import FMICallException
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv
    from harness.vehicle.cosim import DIVERGED_ROLL
    try:
        r = simulate_ssp(system, stop_time=8.0, step_size=step,
                         parameter_set=read_ssv(system, resource="resources/MOCB-PFM-2.ssv"))
        roll = np.max(np.abs(r["chassis.phi"]))
    except FMICallException:
        roll = np.inf
    assert (roll > DIVERGED_ROLL) == diverges
    if not diverges:
        assert roll < 0.05
