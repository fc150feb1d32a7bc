"""The coupling to a vehicle through the FMI interface (docs/model.md#base-coupling):
the base's motion as inputs, the loads on the base as outputs.

The Table 1 numbers below were recorded from the FMU built at commit 6591249,
before the base's motion existed, at its defaults of then (6 modes, dt = 1 ms, set
explicitly here since the defaults changed for the loads): with the three new inputs
at 0 every output must stay what it was, to 1e-12."""

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

FMI2_ERROR = 3
BASE_INPUTS = ("a_base", "omega_base", "alpha_base")
# docs/model.md#axial-load: refused like the others when not finite.
AXIAL_INPUTS = ("ax_base", "theta_base")
LOADS = ("F_root", "M_root", "m_boom", "S_root", "J_root")

# docs/model.md#table-1 cases (tip0 = L1 + L2e0).
CASES = {
    "MOCB-PFM-2": dict(v_P=1.5, v_B=0.5, xP0=2.0, L2e0=8.3),
    "MOTB-PFM-2": dict(v_P=1.5, v_B=0.5, xP0=10.7, L2e0=6.3),
    "MOTB-PBM-3": dict(v_P=-1.5, v_B=-0.5, xP0=18.5, L2e0=7.8),
}
RECORDED_OUTPUTS = ("u_tip", "v_tip", "a_tip", "u_static", "u_P")
RECORDED_DISCRETISATION = dict(n_modes=6, dt=1e-3)
# (case, formulation, tabulate): outputs at t = 0, 0.5 and 1 s of 0.01 s steps,
# recorded from the FMU of commit 6591249.
RECORDED = {
    ("MOCB-PFM-2", 1, True): [(-0.27334596878908457, -0.026314546406901073, -0.0017460555336948661, -0.27334596878908457, -0.006236475344648522), (-0.2870456895308723, -0.029775580288493073, -0.008870209844287212, -0.28722469591928695, -0.011823695947210635), (-0.3024474655163156, -0.03129531325354556, -0.011636657031581798, -0.30254956902937374, -0.01919512019176098)],
    ("MOCB-PFM-2", 1, False): [(-0.2733459687890262, -0.02631454641240692, -0.0017460555378155695, -0.2733459687890262, -0.00623647534464881), (-0.2870456895314781, -0.02977558028136439, -0.00887021004979851, -0.28722469591925825, -0.011823695947236357), (-0.3024474655177586, -0.03129531326187134, -0.011636656847320542, -0.3025495690291964, -0.019195120191865072)],
    ("MOCB-PFM-2", 2, True): [(-0.27334596878908457, -0.026314546406901073, -0.0005403978644424759, -0.27334596878908457, -0.006236475344648522), (-0.2870048882931862, -0.02985847434235489, -0.009343710180553636, -0.28722469591928695, -0.011822323228946557), (-0.30241995007282735, -0.031156495368959345, -0.011505705460422525, -0.30254956902937374, -0.019193775612513935)],
    ("MOCB-PFM-2", 2, False): [(-0.2733459687890262, -0.02631454641240692, -0.0005403978684831838, -0.2733459687890262, -0.00623647534464881), (-0.2870048882937967, -0.02985847433541557, -0.00934371038139418, -0.28722469591925825, -0.01182232322897227), (-0.30241995007423755, -0.031156495376937748, -0.011505705278933223, -0.3025495690291964, -0.01919377561261606)],
    ("MOTB-PFM-2", 1, True): [(-0.28334468121757045, -0.040176178920250195, 0.0007854737130758686, -0.28334468121757045, -0.14884584132472087), (-0.3082973775618037, -0.06815362427289567, -0.23649390809483717, -0.30768630866911717, -0.18018647160557807), (-0.3319097803363482, -0.05172187185378036, 0.08776814284713848, -0.33355586506366774, -0.2133347880334388)],
    ("MOTB-PFM-2", 1, False): [(-0.28334468121754913, -0.04017617891741152, 0.0007854737105783899, -0.28334468121754913, -0.1488458413247142), (-0.3082973775628798, -0.06815362427760943, -0.2364939120410119, -0.3076863086690027, -0.18018647160605963), (-0.33190978033665103, -0.05172187187369739, 0.08776814537856091, -0.3335558650635072, -0.2133347880336164)],
    ("MOTB-PFM-2", 2, True): [(-0.28334468121757045, -0.040176178920250195, 0.0027176265018795673, -0.28334468121757045, -0.14884584132472087), (-0.30815415925733963, -0.06793701150630244, -0.22993578438954126, -0.30768630866911717, -0.1801038737589893), (-0.3319100212906758, -0.05146956763962009, 0.08359723072585935, -0.33355586506366774, -0.21333256933797137)],
    ("MOTB-PFM-2", 2, False): [(-0.28334468121754913, -0.04017617891741152, 0.0027176264985726, -0.28334468121754913, -0.1488458413247142), (-0.3081541592584055, -0.0679370115110775, -0.22993578824818306, -0.3076863086690027, -0.18010387375946624), (-0.3319100212909893, -0.05146956765892983, 0.08359723318501926, -0.3335558650635072, -0.21333256933815498)],
    ("MOTB-PBM-3", 1, True): [(-0.48620924076521227, 0.06689174854832973, 0.0130717504941995, -0.48620924076521227, -0.486209240765264), (-0.4524570559897109, 0.06538244254552986, -0.017337935964671144, -0.4534124139892865, -0.4268017757896389), (-0.4218674636654653, 0.05911575209931225, 0.005114349034499225, -0.4219152558803794, -0.3739158346047255)],
    ("MOTB-PBM-3", 1, False): [(-0.4862092407649847, 0.06689174852909487, 0.013071750488971585, -0.4862092407649847, -0.4862092407649847), (-0.4524570559955927, 0.0653824425553038, -0.017337935487885203, -0.45341241398925586, -0.4268017757951695), (-0.42186746366194156, 0.05911575209797602, 0.00511434838042972, -0.4219152558800829, -0.3739158346015857)],
    ("MOTB-PBM-3", 2, True): [(-0.48620924076521227, 0.06689174854832973, 0.0178430460944154, -0.48620924076521227, -0.486209240765264), (-0.4521134842990866, 0.06580967746769611, -0.022877336550109397, -0.4534124139892865, -0.4264784053811478), (-0.4218707410450003, 0.05814421480107424, 0.01133326404258854, -0.4219152558803794, -0.373918863105298)],
    ("MOTB-PBM-3", 2, False): [(-0.4862092407649847, 0.06689174852909487, 0.017843046087385156, -0.4862092407649847, -0.4862092407649847), (-0.4521134843050543, 0.06580967747761492, -0.022877336070372154, -0.45341241398925586, -0.4264784053867593), (-0.42187074104126554, 0.05814421479973412, 0.011333263384049781, -0.4219152558800829, -0.3739188631019724)],
}


def table1_run(slave, case, formulation, tabulate, t_end=1.0, h=0.01, **extra):
    c = CASES[case]
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.set(xP0=c["xP0"], L2e0=c["L2e0"], v_P=c["v_P"], v_B=c["v_B"], formulation=formulation,
              tabulate=tabulate, **extra)
    slave.fmu.exitInitializationMode()
    return slave


@pytest.mark.parametrize("case, formulation, tabulate", sorted(RECORDED))
def test_table1_cases_are_unchanged_with_the_base_at_rest(new_slave, case, formulation, tabulate):
    s = table1_run(new_slave(), case, formulation, tabulate, **RECORDED_DISCRETISATION)
    rows = [s.real(*RECORDED_OUTPUTS)]
    for k in range(100):
        s.fmu.doStep(k * 0.01, 0.01)
        if k + 1 in (50, 100):
            rows.append(s.real(*RECORDED_OUTPUTS))
    assert np.max(np.abs(np.array(rows) - np.array(RECORDED[(case, formulation, tabulate)]))) <= 1e-12


def rigid_inertia(L1=10.7, L2=10.7, rhoA1=85.0, rhoA2=46.0, m_P=400.0, L2e=8.3, x_P=2.0):
    """m_boom, S_root, J_root of docs/model.md#base-coupling: the overlap where it is."""
    a, Lt = L1 - L2 + L2e, L1 + L2e
    return (rhoA1 * L1 + rhoA2 * L2 + m_P,
            rhoA1 * L1 ** 2 / 2 + rhoA2 * (Lt ** 2 - a ** 2) / 2 + m_P * x_P,
            rhoA1 * L1 ** 3 / 3 + rhoA2 * (Lt ** 3 - a ** 3) / 3 + m_P * x_P ** 2)


# docs/model.md#base-coupling, "Figures for tests": tip, x_P, m_boom, S_root, J_root, F_root, M_root.
MODEL_TABLE = [
    (19.0, 2.0, 1801.7, 12384.355, 132713.484, 17674.677, 121490.523),
    (20.0, 15.5, 1801.7, 18276.555, 241142.744, 17674.677, 179293.005),
    (15.5, 5.0, 1801.7, 11861.655, 100113.224, 17674.677, 116362.836),
]


@pytest.mark.parametrize("formulation", [1, 2])
@pytest.mark.parametrize("tabulate", [True, False])
@pytest.mark.parametrize("row", MODEL_TABLE, ids=lambda r: f"tip{r[0]}-xP{r[1]}")
def test_loads_at_rest_are_the_weight_and_its_moment(new_slave, row, formulation, tabulate):
    tip, x_P, m_boom, S_root, J_root, F_root, M_root = row
    s = new_slave()
    s.initialize(L2e0=tip - 10.7, xP0=x_P, formulation=formulation, tabulate=tabulate, n_modes=8)
    for k in range(30):  # at rest: the static start stays put
        s.fmu.doStep(k * 0.01, 0.01)
    got = dict(zip(LOADS, s.real(*LOADS)))
    # The table's figures to the digits it prints ...
    for name, value in (("m_boom", m_boom), ("S_root", S_root), ("J_root", J_root), ("F_root", F_root),
                        ("M_root", M_root)):
        assert got[name] == pytest.approx(value, abs=6e-4), name
    # ... and the closed forms to 1e-9.
    m, S, J = rigid_inertia(L2e=tip - 10.7, x_P=x_P)
    assert got["m_boom"] == pytest.approx(m, rel=1e-12)
    assert got["S_root"] == pytest.approx(S, rel=1e-12)
    assert got["J_root"] == pytest.approx(J, rel=1e-12)
    assert got["F_root"] == pytest.approx(9.81 * m, rel=1e-9)
    assert got["M_root"] == pytest.approx(9.81 * S, rel=1e-9)


@pytest.mark.parametrize("parameters", [
    dict(L1=8.0, L2=9.0, rhoA1=120.0, rhoA2=30.0, m_P=250.0, g=9.81, L_max=16.0, L2e_min=1.5, L2e0=3.0, xP0=9.5,
         n_modes=5),
    dict(L1=12.0, L2=6.0, rhoA1=60.0, rhoA2=55.0, m_P=0.0, g=3.7, L_max=30.0, L2e0=6.0, xP0=0.0, n_modes=12),
    dict(L1=10.7, L2=10.7, rhoA1=85.0, rhoA2=46.0, m_P=400.0, g=9.81, L_max=20.0, L2e0=0.5, xP0=11.0, n_modes=3),
], ids=["mass-on-telescopic", "no-overlap-no-mass", "shortest-extension"])
def test_loads_at_rest_hold_for_other_booms(new_slave, parameters):
    s = new_slave()
    s.initialize(**parameters)
    s.fmu.doStep(0.0, 0.2)
    p = parameters
    m, S, J = rigid_inertia(p["L1"], p["L2"], p["rhoA1"], p["rhoA2"], p["m_P"], p["L2e0"], p["xP0"])
    F_root, M_root, m_boom, S_root, J_root = s.real(*LOADS)
    assert (m_boom, S_root, J_root) == pytest.approx((m, S, J), rel=1e-12)
    assert F_root == pytest.approx(p["g"] * m, rel=1e-9)
    assert M_root == pytest.approx(p["g"] * S, rel=1e-9)


@pytest.mark.parametrize("formulation", [1, 2])
@pytest.mark.parametrize("tabulate", [True, False])
def test_constant_heave_is_gravity_plus_a_base(new_slave, formulation, tabulate):
    # docs/model.md#base-coupling: a constant a_base acts exactly like g + a_base,
    # here on MOTB-PFM-2 (the mass crosses onto the telescopic beam).
    outputs = ("u_tip", "v_tip", "a_tip", "u_P", "F_root", "M_root")
    heave = table1_run(new_slave("heave"), "MOTB-PFM-2", formulation, tabulate, a_base=1.7)
    heavier = table1_run(new_slave("heavier"), "MOTB-PFM-2", formulation, tabulate, g=9.81 + 1.7)
    for k in range(60):
        heave.fmu.doStep(k * 0.01, 0.01)
        heavier.fmu.doStep(k * 0.01, 0.01)
    a, b = np.array(heave.real(*outputs)), np.array(heavier.real(*outputs))
    assert np.all(np.abs(a - b) <= 1e-12 * np.maximum(1.0, np.abs(b)))
    # u_static stays the sag under gravity alone.
    assert heave.real("u_static") == pytest.approx(heavier.real("u_static") * 9.81 / 11.51, rel=1e-12)


def test_base_inputs_start_at_zero_and_are_continuous_inputs_with_derivatives(model_description):
    md = model_description
    variables = {v.name: v for v in md.modelVariables}
    units = {"a_base": "m/s2", "omega_base": "rad/s", "alpha_base": "rad/s2", "F_root": "N", "M_root": "N.m",
             "m_boom": "kg", "S_root": "kg.m", "J_root": "kg.m2"}
    for name in BASE_INPUTS:
        v = variables[name]
        assert (v.causality, v.variability, float(v.start)) == ("input", "continuous", 0.0)
    for name in LOADS:
        assert variables[name].causality == "output"
    for name, unit in units.items():
        assert variables[name].unit == unit
    assert md.coSimulation.canInterpolateInputs
    assert {v.name: v.valueReference for v in md.modelVariables if v.name in units} == {
        "a_base": 3, "omega_base": 4, "alpha_base": 5, "F_root": 22, "M_root": 23, "m_boom": 24, "S_root": 25,
        "J_root": 26}


def test_outputs_declare_no_direct_feedthrough(model_description):
    # The outputs change only in fmi2DoStep (the inputs set at t_c drive the
    # step to t_c + h): setting a base input between steps leaves them alone.
    for unknown in model_description.outputs:
        assert unknown.dependencies == []


def test_setting_a_base_input_changes_the_loads_only_after_the_next_step(new_slave):
    s = new_slave()
    s.initialize()
    s.fmu.doStep(0.0, 0.01)
    before = s.real(*LOADS)
    s.set(a_base=3.0)
    assert s.real(*LOADS) == before
    s.fmu.doStep(0.01, 0.01)
    F_root, m_boom = s.real("F_root", "m_boom")
    # 10 ms after the step: the root pushes harder, but the flexible boom
    # lags behind the base, so less than its mass times the step.
    assert 0.0 < F_root - before[0] < m_boom * 3.0


@pytest.mark.parametrize("name", BASE_INPUTS + AXIAL_INPUTS)
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_base_input_is_refused(new_slave, name, value):
    s = new_slave()
    s.initialize()
    s.fmu.doStep(0.0, 0.01)
    before = s.real("u_tip", "F_root")
    with pytest.raises(FMICallException) as e:
        s.fmu.setReal([s.vr[name]], [value])
    assert e.value.status == FMI2_ERROR
    assert f"fmi2SetReal: {name} = {value} is not finite (allowed: a finite value in [-inf, inf])" in s.text()
    assert s.real("u_tip", "F_root") == before


@pytest.mark.parametrize("name", BASE_INPUTS + AXIAL_INPUTS)
def test_non_finite_base_input_derivative_is_refused(new_slave, name):
    s = new_slave()
    s.initialize()
    with pytest.raises(FMICallException):
        s.fmu.setRealInputDerivatives([s.vr[name]], [1], [math.nan])
    assert f"the derivative of {name} = nan is not finite" in s.text()


def heave_ramp(slave, with_derivatives, H=0.1):
    """a_base rising at 20 m/s3 over 0.5 s: as derivatives on coarse steps,
    or without them on steps of one internal step, set at their end time."""
    slave.initialize()
    rate = 20.0
    out = []
    if with_derivatives:
        for k in range(5):
            t = k * H
            slave.set(a_base=rate * t)
            slave.fmu.setRealInputDerivatives([slave.vr["a_base"]], [1], [rate])
            slave.fmu.doStep(t, H)
            out.append(slave.real("u_tip", "F_root", "M_root"))
    else:
        dt = slave.real("dt")
        per_output = round(H / dt)
        for k in range(5 * per_output):
            t = k * dt
            slave.set(a_base=rate * (t + dt))
            slave.fmu.doStep(t, dt)
            if (k + 1) % per_output == 0:
                out.append(slave.real("u_tip", "F_root", "M_root"))
    return np.array(out)


def test_base_input_derivative_matches_the_ramp_sampled_at_fine_steps(new_slave):
    coarse = heave_ramp(new_slave("coarse"), True)
    fine = heave_ramp(new_slave("fine"), False)
    # The same load at every internal time point: equal to rounding.
    assert np.max(np.abs(coarse[:, 0] - fine[:, 0])) < 1e-10
    assert np.max(np.abs(coarse[:, 1:] - fine[:, 1:]) / np.abs(fine[:, 1:])) < 1e-10
    plain = new_slave("plain")
    plain.initialize()
    for k in range(5):
        plain.set(a_base=20.0 * k * 0.1)
        plain.fmu.doStep(k * 0.1, 0.1)
    assert abs(plain.real("F_root") - coarse[-1, 1]) > 100.0  # without derivatives the load lags by a step


def test_fast_base_rotation_is_logged_once_as_an_event(new_slave):
    # 0.6 rad/s over 0.1 s steps turns the base by 0.06 rad a step, beyond
    # the small-angle limit of 0.05 rad: one logEvents message, status OK.
    s = new_slave(logging_on=True)
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.initialize()
    s.set(omega_base=0.6)
    for k in range(5):
        s.fmu.doStep(k * 0.1, 0.1)  # raises on anything but fmi2OK
    events = [m for _, cat, m in s.messages if cat == "logEvents" and "omega_base" in m]
    assert len(events) == 1
    assert "omega_base = 0.600000 rad/s turns the base by 0.060000 rad" in events[0]
    assert all(status == 0 for status, cat, _ in s.messages if cat == "logEvents")
    # Slow enough again, then fast again: a second message.
    s.set(omega_base=0.1)
    s.fmu.doStep(0.5, 0.1)
    s.set(omega_base=-0.6)
    s.fmu.doStep(0.6, 0.1)
    assert len([m for _, cat, m in s.messages if cat == "logEvents" and "omega_base" in m]) == 2


def test_slow_base_rotation_is_not_logged(new_slave):
    s = new_slave(logging_on=True)
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.initialize()
    s.set(omega_base=0.4)
    for k in range(5):
        s.fmu.doStep(k * 0.1, 0.1)
    assert not [m for _, _, m in s.messages if "omega_base" in m]


def test_static_start_includes_the_base_acceleration_at_t0(new_slave):
    # initial_state = 1: equilibrium under g + a_base at t0, so a steady
    # heave leaves nothing to vibrate, whatever its derivative says.
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(a_base=2.0)
    s.fmu.setRealInputDerivatives([s.vr["a_base"]], [1], [0.0])
    s.fmu.exitInitializationMode()
    u0 = s.real("u_tip")
    for k in range(50):
        s.fmu.doStep(k * 0.01, 0.01)
    assert s.real("u_tip") == pytest.approx(u0, abs=1e-9)
    assert u0 == pytest.approx(s.real("u_static") * (9.81 + 2.0) / 9.81, rel=1e-12)


def test_state_with_base_motion_continues_bit_for_bit(new_slave):
    s = new_slave()
    s.initialize(v_P=1.5, v_B=0.5)
    s.set(a_base=0.5, omega_base=0.1, alpha_base=-0.3)
    s.fmu.setRealInputDerivatives([s.vr["alpha_base"]], [1], [0.2])
    s.fmu.doStep(0.0, 0.05)
    state = s.fmu.getFMUstate()
    s.fmu.doStep(0.05, 0.05)
    first = s.real("u_tip", "F_root", "M_root")
    s.fmu.setFMUstate(state)
    s.fmu.doStep(0.05, 0.05)
    assert s.real("u_tip", "F_root", "M_root") == first
    s.fmu.freeFMUstate(state)
