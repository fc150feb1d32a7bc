"""The FMI 3.0 FMU (build/TelescopicBeam-fmi3.fmu) against the FMI 2.0 one.

Both wrap the same core, so with the same inputs at the same communication
points the FMI 3.0 FMU must give the FMI 2.0 FMU's numbers to round-off, the
same messages for the same bad input, and its deflection line must match the
finite-element reference along the whole boom as u_tip does at the tip."""

import re
from pathlib import Path
import struct

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import BUILD, Slave, _build_fmu
from harness.master.session import FmuSession

FMU3 = BUILD / "TelescopicBeam-fmi3.fmu"
ERROR = 3
SAME_HISTORY = 1e-12   # m: same core, same inputs
U_TIP_TOLERANCE = 0.5e-3  # m: the FMU against the FE reference (harness validate)

TYPE_OF = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


@pytest.fixture(scope="session")
def fmu3_path():
    _build_fmu()  # the target fmus builds both FMUs
    return str(FMU3)


@pytest.fixture(scope="session")
def md3(fmu3_path):
    from fmpy import read_model_description
    return read_model_description(fmu3_path)


@pytest.fixture(scope="session")
def fmu3_dir(fmu3_path, tmp_path_factory):
    from fmpy import extract
    return extract(fmu3_path, unzipdir=str(tmp_path_factory.mktemp("fmu3")))


class Slave3(FmuSession):
    """An FMI 3.0 instance (harness.master.session.FmuSession) with value
    references by name and every log message kept in `messages` as
    (status, category, text)."""

    def __init__(self, fmu_dir, md, name="test3", intermediate_update=None, required=(), logging_on=False):
        super().__init__(fmu_dir, md, name=name, logging_on=logging_on, intermediate_update=intermediate_update,
                         required=required)
        self.var = self.variables

    def real(self, *names):
        """The Float64 values of the named variables, as a list."""
        return self.fmu.getFloat64([self.vr[n] for n in names])

    def line(self, name, n):
        return np.array(self.fmu.getFloat64([self.vr[name]], nValues=n))

    def errors(self):
        return [m for _, c, m in self.messages if c == "logStatusError"]


@pytest.fixture
def new_slave3(fmu3_dir, md3):
    made = []

    def make(**kwargs):
        s = Slave3(fmu3_dir, md3, **kwargs)
        made.append(s)
        return s

    yield make
    for s in made:
        s.free()


def normalized(message):
    """A message with the call and state names of its standard replaced, so
    that the FMI 2.0 and FMI 3.0 texts of the same problem compare equal."""
    text = re.sub(r"^fmi[23][A-Za-z0-9]+: ", "", message)
    text = re.sub(r"\bfmi[23][A-Za-z0-9]+", "<call>", text)
    return text.replace("stepComplete", "<step>").replace("stepMode", "<step>")


# ---------------------------------------------------------------- the model description

def test_fmpy_validate_finds_no_problems(fmu3_path):
    from fmpy.validation import validate_fmu
    assert validate_fmu(fmu3_path) == []


def _fmi3_xml(fmu3_path):
    import xml.etree.ElementTree as ET
    import zipfile
    with zipfile.ZipFile(fmu3_path) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def test_variables_agree_with_the_fmi2_model_description(model_description, md3, fmu3_path):
    """Names, value references, causalities, variabilities, units, starts,
    ranges and descriptions come from the FMI 2.0 XML and cannot drift."""
    by_name = {v.name: v for v in md3.modelVariables}
    for v2 in model_description.modelVariables:
        v3 = by_name.pop(v2.name)
        assert v3.type == TYPE_OF[v2.type], v2.name
        for attribute in ("valueReference", "causality", "variability", "initial", "description", "unit", "min",
                          "max"):
            assert getattr(v3, attribute) == getattr(v2, attribute), (v2.name, attribute)
        assert str(v3.start) == str(v2.start), v2.name
    # fmpy does not read intermediateUpdate: the XML itself. By rule, every
    # continuous input (the FMU asks for them before each internal step) and
    # every output (all are brought up to the end of each internal step).
    updatable = {e.get("name") for e in _fmi3_xml(fmu3_path).find("ModelVariables")
                 if e.get("intermediateUpdate") == "true"}
    assert updatable == {v.name for v in model_description.modelVariables
                         if (v.causality == "input" and v.variability == "continuous") or v.causality == "output"
                         } | {"x_line", "u_line"}
    # What only FMI 3.0 can say
    assert sorted(by_name) == ["n_stations", "time", "u_line", "x_line"]
    assert by_name["n_stations"].causality == "structuralParameter" and by_name["n_stations"].start == "21"
    for name in ("u_line", "x_line"):
        assert by_name[name].dimensions[0].valueReference == by_name["n_stations"].valueReference
        assert by_name[name].unit == "m"


def test_model_structure_agrees_with_the_fmi2_model_description(model_description, md3):
    """Outputs and initial unknowns with their dependencies, by name: FMI 2.0
    counts by index, FMI 3.0 by value reference."""
    def by_name(unknowns):
        return [(u.variable.name, None if u.dependencies is None else [d.name for d in u.dependencies])
                for u in unknowns]
    arrays = [("x_line", []), ("u_line", [])]
    assert by_name(md3.outputs) == by_name(model_description.outputs) + arrays
    initial = by_name(md3.initialUnknowns)
    assert initial[:-2] == by_name(model_description.initialUnknowns)
    assert [name for name, _ in initial[-2:]] == ["x_line", "u_line"]


def test_model_description_states_the_input_ramp(model_description, md3):
    assert md3.description.startswith(model_description.description)
    assert "linear ramp over the first internal step" in md3.description
    assert md3.coSimulation.providesIntermediateUpdate
    assert md3.guid != model_description.guid  # states of the two FMUs differ in payload


def test_log_categories_as_in_fmi2(model_description, md3):
    assert [c.name for c in md3.logCategories] == [c.name for c in model_description.logCategories]


# ---------------------------------------------------------------- the same numbers

def test_every_table1_case_gives_the_fmi2_u_tip_history(fmu_path, fmu3_path):
    """Table 1 through both FMUs with the harness's drive tables (motion, ramp,
    3 s settle), both fed the exact profile: the FMI 2.0 FMU through input
    derivatives, the FMI 3.0 FMU through the intermediate update. Fed sample
    and hold, the FMI 3.0 FMU (fmpy's simulate_fmu) gets the same history as
    the FMI 2.0 FMU fed so; the exact profile moves it by more than that."""
    from harness.master.simulate import load_fmu, simulate_motion
    from harness.paper.table import plan_table
    fmu2, fmu3 = load_fmu(fmu_path), load_fmu(fmu3_path)
    assert (fmu2.fmi_version, fmu3.fmi_version) == (2, 3)
    motions = plan_table(fmu2)
    assert len(motions) == 14
    for motion in motions:
        a, b = simulate_motion(fmu2, motion), simulate_motion(fmu3, motion)
        assert np.array_equal(a["time"], b["time"]), motion.name
        assert np.max(np.abs(a["u_tip"] - b["u_tip"])) <= SAME_HISTORY, motion.name
        assert np.max(np.abs(a["u_tip"])) > 0.05, motion.name  # a real history, not two empty ones
    motion = motions[0]
    held2, held3 = (simulate_motion(f, motion, sample_and_hold=True) for f in (fmu2, fmu3))
    assert np.max(np.abs(held2["u_tip"] - held3["u_tip"])) <= SAME_HISTORY
    exact = simulate_motion(fmu3, motion)
    assert np.max(np.abs(held3["u_tip"] - exact["u_tip"])) > 1e3 * SAME_HISTORY


def test_validate_reports_the_largest_difference_between_the_standards(fmu_path, fmu3_path):
    from harness.paper.cases import case_by_name
    from harness.paper.table import plan_case
    from harness.paper.validate import STANDARDS_TOLERANCE, Validation, compare_standards
    from harness.master.simulate import load_fmu, run_parameters
    from harness.report import _standards_section
    motion = plan_case(case_by_name("MOTB-PBM-3"), run_parameters(load_fmu(fmu_path), {}), settle=0.2)
    c = compare_standards(fmu_path, fmu3_path, motion)
    assert c.passed and c.max_du_tip <= STANDARDS_TOLERANCE and c.samples == round(motion.t_end / 1e-3) + 1
    v = Validation(fmu_path, 6, 0.2, 0.2, fmu3_path=fmu3_path, standards=[c])
    text = "\n".join(_standards_section(v))
    assert "## FMI 2.0 and FMI 3.0 FMUs" in text and "MOTB-PBM-3" in text and f"{c.max_du_tip:.3e}" in text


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


# ---------------------------------------------------------------- the same refusals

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
    data[offset] ^= 0xFF
    return bytes(data)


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


def test_states_cannot_be_taken_in_configuration_mode(new_slave3):
    s = new_slave3()
    s.fmu.enterConfigurationMode()
    with pytest.raises(FMICallException):
        s.fmu.getFMUState()
    assert s.errors() == ["fmi3GetFMUState: not allowed in state configurationMode (allowed in: instantiated, "
                          "initializationMode, stepMode, terminated, error)"]


def test_event_mode_is_refused_at_instantiation(fmu3_dir, md3):
    from fmpy.fmi3 import FMU3Slave
    messages = []
    fmu = FMU3Slave(guid=md3.guid, unzipDirectory=fmu3_dir, modelIdentifier="TelescopicBeam")
    with pytest.raises(Exception):
        fmu.instantiate(eventModeUsed=True, logMessage=lambda e, s, c, m: messages.append(m.decode()))
    assert messages == ["fmi3InstantiateCoSimulation: eventModeUsed = true is not supported (hasEventMode = "
                        "false: the FMU has no events)"]


# ---------------------------------------------------------------- the deflection line

def test_n_stations_is_a_structural_parameter(new_slave3):
    s = new_slave3()
    s.fmu.enterConfigurationMode()
    s.set(n_stations=5)
    s.fmu.exitConfigurationMode()
    s.initialize(v_P=0.5, v_B=0.2)
    s.step(0.0, 0.1)
    x, u = s.line("x_line", 5), s.line("u_line", 5)
    u_tip, L_tip = s.real("u_tip", "L_tip")
    assert x[-1] == L_tip and u[-1] == u_tip  # exactly: the tip is evaluated as u_tip is
    assert np.allclose(x, np.linspace(0.0, L_tip, 5), rtol=0, atol=1e-12)
    assert abs(u[0]) < 1e-12  # clamped root
    with pytest.raises(FMICallException):
        s.set(n_stations=7)
    assert s.errors()[-1] == ("fmi3SetUInt64: n_stations is a structural parameter: it can be set only before "
                              "fmi3EnterInitializationMode")


def test_n_stations_out_of_range_is_refused(new_slave3):
    s = new_slave3()
    with pytest.raises(FMICallException):
        s.set(n_stations=1)
    assert s.errors() == ["fmi3SetUInt64: n_stations = 1 is out of range [2, 1001]"]


def test_wrong_number_of_values_is_refused(new_slave3):
    s = new_slave3()
    s.initialize()
    with pytest.raises(FMICallException):
        s.line("u_line", 20)
    assert s.errors() == ["fmi3GetFloat64: nValues = 20 does not match the 21 values of the variables given"]


def test_u_line_matches_the_reference_along_the_boom(fmu3_path):
    """MOTB-PBM-3 (mass and telescopic beam both moving; the mass on the
    telescopic beam) through the FMI 3.0 FMU and the FE reference with the same
    drive values at the same communication points; u along the boom at the
    FMU's stations at four times, against the tolerance the harness holds
    u_tip to."""
    from fmpy import simulate_fmu
    from harness.master.simulate import COMMUNICATION_STEP, load_fmu, run_parameters
    from harness.motion.profiles import communication_times, drive_table, sample_drives
    from harness.paper.cases import case_by_name
    from harness.paper.table import plan_case
    from harness.reference.matrices import point_basis
    from harness.reference.solver import advance, resolve_parameters, start_run

    fmu = load_fmu(fmu3_path)
    motion = plan_case(case_by_name("MOTB-PBM-3"), run_parameters(fmu, {}), settle=0.2)
    table = drive_table(motion)
    times = communication_times(motion, COMMUNICATION_STEP)
    result = simulate_fmu(fmu.unzipdir, model_description=fmu.model_description, start_time=0.0,
                          stop_time=float(times[-1]), output_interval=COMMUNICATION_STEP, input=table,
                          start_values=dict(motion.parameters), output=["u_tip", "x_line", "u_line", "L2e"])
    assert np.allclose(result["time"], times, rtol=0, atol=1e-9)
    checks = sorted({int(f * (len(times) - 1)) for f in (0.2, 0.45, 0.7, 1.0)})
    v_P, v_B = sample_drives(table, times)
    p = resolve_parameters({**run_parameters(fmu, {}), **motion.parameters})
    run = start_run(None, v_P[0], v_B[0], p=p)
    worst = 0.0
    for k in range(len(times)):
        if k > 0:
            advance(run, times[k] - times[k - 1], v_P[k - 1], v_B[k - 1])
            run.time = times[k]
        if k not in checks:
            continue
        assert run.drive.L2e == pytest.approx(result["L2e"][k], abs=1e-12)
        u_ref = []
        for x in result["x_line"][k]:
            dofs, N = point_basis(run.ops.mesh, run.drive.L2e, min(x, p["L1"] + run.drive.L2e))[:2]
            u_ref.append(float(N @ run.q[dofs]))
        du = np.abs(result["u_line"][k] - np.array(u_ref))
        assert du.max() <= U_TIP_TOLERANCE, (times[k], du.max())
        assert result["u_line"][k][-1] == result["u_tip"][k]
        worst = max(worst, du.max())
    assert worst > 0.0  # two different discretisations: some difference is expected


# ---------------------------------------------------------------- intermediate updates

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
            recorded.append((t, [rec.real(n)[0] if rec.var[n].type == "Float64" else
                                 rec.fmu.getBoolean([rec.vr[n]])[0] for n in scalars],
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
        expected = [ref.real(n)[0] if ref.var[n].type == "Float64" else ref.fmu.getBoolean([ref.vr[n]])[0]
                    for n in scalars]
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


def test_only_fmi3_symbols_leave_the_library(fmu3_path):
    import subprocess
    library = BUILD / "telescopic_beam" / "fmi3" / "TelescopicBeam.so"
    symbols = subprocess.run(["nm", "-D", "--defined-only", str(library)], capture_output=True, text=True,
                             check=True).stdout.split()
    exported = {s for s in symbols if s.startswith("fmi")}
    assert exported and all(s.startswith("fmi3") for s in exported)
    needed = subprocess.run(["readelf", "-d", str(library)], capture_output=True, text=True, check=True).stdout
    assert "libstdc++" not in needed  # the C++ runtime is linked in, as in the FMI 2.0 FMU


def test_harness_runs_either_fmu(fmu_path, fmu3_path, capsys):
    """`harness run` through the FMI 3.0 FMU (exact profile through the
    intermediate update) prints the figures of merit of the FMI 2.0 FMU fed
    the exact profile through input derivatives."""
    from harness.cli import main
    from harness.master.simulate import load_fmu, run_parameters, simulate_motion
    from harness.motion.metrics import figures_of_merit, format_metrics
    from harness.paper.cases import case_by_name
    from harness.paper.table import plan_case
    assert main(["run", "MOTB-PBM-3", "--fmu", fmu3_path, "--settle", "0.3"]) == 0
    printed = capsys.readouterr().out
    assert "intermediate update" in printed.splitlines()[0]
    fmu2 = load_fmu(fmu_path)
    motion = plan_case(case_by_name("MOTB-PBM-3"), run_parameters(fmu2, {}), 0.2, 0.3)
    exact = simulate_motion(fmu2, motion)
    expected = format_metrics(figures_of_merit(exact, motion))
    assert printed.splitlines()[1:] == expected.splitlines() and "peak |u_dyn|" in expected


def test_archive_holds_both_binaries_the_sources_and_the_documentation(fmu3_path):
    import zipfile
    with zipfile.ZipFile(fmu3_path) as z:
        names = set(z.namelist())
        build = z.read("sources/buildDescription.xml").decode()
    assert {"modelDescription.xml", "binaries/x86_64-linux/TelescopicBeam.so",
            "binaries/x86_64-windows/TelescopicBeam.dll", "documentation/index.html",
            "documentation/licenses/LICENSE.txt", "sources/value_refs.h"} <= names
    listed = set(re.findall(r'SourceFile name="([^"]+)"', build))
    assert {n[len("sources/"):] for n in names if n.startswith("sources/") and n.endswith(".cpp")} == listed
    assert "fmi3_functions.cpp" in listed and "fmi2_functions.cpp" not in listed


def test_win64_dll_exports_the_fmi3_functions_of_the_linux_library(fmu3_dir):
    import subprocess
    from test_fmu_win64 import SYSTEM_DLLS, exported_names, imported_dlls, objdump
    dump = objdump(Path(fmu3_dir) / "binaries" / "x86_64-windows" / "TelescopicBeam.dll")
    linux = subprocess.run(["nm", "-D", "--defined-only", str(Path(fmu3_dir) / "binaries" / "x86_64-linux" /
                                                                "TelescopicBeam.so")],
                           capture_output=True, text=True, check=True).stdout.split()
    assert set(exported_names(dump)) == {s for s in linux if s.startswith("fmi3")}
    assert {d.lower() for d in imported_dlls(dump)} <= SYSTEM_DLLS
