"""Bad input through fmpy's low-level API: a clear fmi2Error whose log names
the variable, its value and the allowed range; never a crash or a NaN."""

import math

import pytest
from fmpy.fmi1 import FMICallException

FMI2_ERROR = 3

# Out-of-range parameters that only fmi2ExitInitializationMode can judge
# (some depend on each other), with the variable the message must name.
OUT_OF_RANGE = [
    ({"L1": 0.0}, "L1"),
    ({"L1": -10.7}, "L1"),
    ({"L2": 0.0}, "L2"),
    ({"rhoA1": 0.0}, "rhoA1"),
    ({"rhoA2": -46.0}, "rhoA2"),
    ({"EI1": 0.0}, "EI1"),
    ({"EI2": -3.5e7}, "EI2"),
    ({"dt": 0.0}, "dt"),
    ({"dt": -1e-3}, "dt"),
    ({"m_P": -400.0}, "m_P"),
    ({"zeta": -0.1}, "zeta"),
    ({"L_max": 10.0}, "L_max"),            # below L1: no extension possible
    ({"L2e0": 9.5}, "L2e0"),               # beyond L2e_max = min(L2, L_max - L1) = 9.3
    ({"L2e0": 0.2}, "L2e0"),               # below L2e_min = 0.5
    ({"xP0": -0.5}, "xP0"),                # behind the root
    ({"xP0": 19.5}, "xP0"),                # beyond the tip L1 + L2e0 = 19
    ({"L2e_min": 0.0}, "L2e_min"),
    # a = L1 - L2 + L2e < 0: a telescopic beam of 12 m cannot retract to
    # L2e_min = 0.5 m inside a 10.7 m constant beam.
    ({"L2": 12.0}, "L2e_min"),
]


@pytest.mark.parametrize("values, variable", OUT_OF_RANGE, ids=[str(v) for v, _ in OUT_OF_RANGE])
def test_out_of_range_parameter_fails_exit_initialization(new_slave, values, variable):
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(**values)
    with pytest.raises(FMICallException) as e:
        s.fmu.exitInitializationMode()
    assert e.value.status == FMI2_ERROR
    errors = [m for status, cat, m in s.messages if cat == "logStatusError"]
    assert errors, "the error was not logged"
    message = next(m for m in errors if m.startswith("fmi2ExitInitializationMode: "))
    assert f"{variable} = " in message
    assert "range" in message or "must" in message
    if variable in values:
        shown = message.split(f"{variable} = ", 1)[1].split()[0]
        assert float(shown) == pytest.approx(values[variable], rel=1e-9), message


def test_all_offending_parameters_are_reported(new_slave):
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(L1=-1.0, EI2=0.0, dt=0.0)
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    text = s.text()
    for name in ("L1 = ", "EI2 = ", "dt = "):
        assert name in text


def test_instance_recovers_by_reset_after_a_rejected_parameter(new_slave):
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(L1=-1.0)
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    s.fmu.reset()
    s.initialize()
    assert s.real("u_tip") == pytest.approx(-0.273354, rel=1e-3)


@pytest.mark.parametrize("name", ["n_modes", "formulation", "initial_state"])
@pytest.mark.parametrize("value", ["below", "above"])
def test_integer_parameter_outside_its_range_is_refused_by_the_setter(new_slave, model_description, name, value):
    var = next(v for v in model_description.modelVariables if v.name == name)
    bad = int(var.min) - 1 if value == "below" else int(var.max) + 1
    s = new_slave()
    with pytest.raises(FMICallException) as e:
        s.fmu.setInteger([var.valueReference], [bad])
    assert e.value.status == FMI2_ERROR
    assert f"fmi2SetInteger: {name} = {bad} is out of range [{var.min}, {var.max}]" in s.text()


def test_n_modes_range_is_1_to_16(model_description):
    var = next(v for v in model_description.modelVariables if v.name == "n_modes")
    assert (int(var.min), int(var.max)) == (1, 16)


@pytest.mark.parametrize("name", ["v_P", "v_B", "L1", "EI1", "dt", "zeta"])
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_value_is_refused_by_the_setter(new_slave, name, value):
    s = new_slave()
    with pytest.raises(FMICallException) as e:
        s.fmu.setReal([s.vr[name]], [value])
    assert e.value.status == FMI2_ERROR
    assert f"fmi2SetReal: {name} = {value} is not finite" in s.text()


def test_non_finite_input_during_the_run_is_refused_and_outputs_stay_finite(new_slave):
    s = new_slave()
    s.initialize(v_P=1.5)
    s.fmu.doStep(0.0, 0.1)
    before = s.real("u_tip", "x_P")
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr["v_B"]], [math.nan])
    assert "v_B = nan is not finite" in s.text()
    after = s.real("u_tip", "x_P")
    assert after == before and all(math.isfinite(x) for x in after)


def test_boolean_other_than_0_or_1_is_refused(new_slave):
    s = new_slave()
    with pytest.raises(FMICallException):
        s.fmu.setBoolean([s.vr["tabulate"]], [7])
    assert "tabulate = 1" not in s.text()
    assert "is not a Boolean" in s.text()


def test_unknown_value_reference_is_named(new_slave):
    s = new_slave()
    with pytest.raises(FMICallException):
        s.fmu.setReal([99999], [1.0])
    assert "no variable has value reference 99999" in s.text()


def test_value_reference_of_another_type_is_named(new_slave):
    s = new_slave()
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr["n_modes"]], [6.0])
    assert "is the Integer n_modes, not a Real" in s.text()


def test_output_cannot_be_set(new_slave):
    s = new_slave()
    s.initialize()
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr["u_tip"]], [0.0])
    assert "u_tip is output and cannot be set" in s.text()


def test_fixed_parameter_cannot_be_set_after_initialization(new_slave):
    s = new_slave()
    s.initialize()
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr["m_P"]], [300.0])
    assert "m_P is a fixed parameter: it can be set only before fmi2ExitInitializationMode" in s.text()


def test_rejected_set_changes_nothing(new_slave):
    # Two values in one call, the second bad: the first is not applied either.
    s = new_slave()
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr["m_P"], s.vr["g"]], [300.0, math.nan])
    # The getters still work in the error state.
    assert s.real("m_P", "g") == [400.0, 9.81]


def test_parameters_the_model_cannot_compute_give_an_error_not_nan(new_slave):
    # Densities and stiffnesses near the bottom of the double range (found by
    # fuzzing: they once gave NaN outputs): refused by name, with the range,
    # before anything is computed, and no NaN reaches the master.
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(rhoA1=2.8e-302, rhoA2=2e-314, EI1=6e-308, tabulate=False)
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    assert "rhoA1 = 2.8e-302 is out of range" in s.text() and "EI1 = " in s.text()
    assert all(math.isfinite(x) for x in s.real("u_tip", "v_tip", "f1"))


HANG_PROBE = r"""
import sys
sys.path.insert(0, sys.argv[1])
from conftest import Slave
from fmpy import read_model_description
s = Slave(sys.argv[3], read_model_description(sys.argv[2]))
s.fmu.setupExperiment(startTime=0.0)
s.fmu.enterInitializationMode()
s.set(EI2=float(sys.argv[4]), tabulate=False)
try:
    s.fmu.exitInitializationMode()
    print("accepted")
except Exception:
    print("refused")
"""


def test_extreme_stiffness_ratio_is_refused_promptly(fmu_path, fmu_dir):
    import subprocess
    import sys
    from pathlib import Path
    try:
        done = subprocess.run([sys.executable, "-c", HANG_PROBE, str(Path(__file__).parents[1]), fmu_path, fmu_dir,
                               "1e-30"], capture_output=True, text=True, timeout=20)
    except subprocess.TimeoutExpired:
        pytest.fail("fmi2ExitInitializationMode with EI2 = 1e-30 did not return within 20 s")
    assert done.stdout.strip() == "refused"


def test_subnormal_density_is_refused(new_slave):
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(rhoA2=2e-314)
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
