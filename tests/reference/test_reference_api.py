"""simulate_reference as the validate command calls it: outputs, the
communication-step rules, the initial state and bad input."""

import numpy as np
import pytest

from harness.reference import solver as R
from harness.reference.matrices import static_deflection_rate


def test_outputs_at_t0_are_the_static_equilibrium():
    t = np.array([0.0, 0.01])
    out = R.simulate_reference({}, t, 1.5, 0.0, n_elements=4)
    assert set(out) == set(R.OUTPUT_KEYS)
    assert all(len(v) == 2 for v in out.values())
    # docs/model.md#reference-figures: tip at 19 m, mass at 2 m: 273.354 mm
    assert -1e3 * out["u_tip"][0] == pytest.approx(273.354, abs=5e-4)
    assert out["u_dyn"][0] == pytest.approx(0.0, abs=1e-15)
    assert out["L_tip"][0] == pytest.approx(19.0)
    assert out["f1"][0] == pytest.approx(R.natural_frequencies({}, 8.3, x_P=2.0, n=1, n_elements=4)[0], rel=1e-10)
    assert out["u_P"][0] < 0
    # Started on the static shape that follows the moving mass: v_tip = d u_static / dt
    # (static_tip_sag is positive downward).
    eps = 1e-4
    rate = -(R.static_tip_sag({}, 8.3, x_P=2.0 + 1.5 * eps, n_elements=4)
             - R.static_tip_sag({}, 8.3, x_P=2.0 - 1.5 * eps, n_elements=4)) / (2 * eps)
    assert out["v_tip"][0] == pytest.approx(rate, rel=1e-6)
    assert out["on_telescopic"].dtype == bool and out["at_end_stop"].dtype == bool


def test_undeformed_initial_state():
    out = R.simulate_reference({"initial_state": 2}, np.array([0.0, 0.01]), 0.0, 0.0, n_elements=4)
    assert out["u_tip"][0] == 0.0 and out["u_tip"][1] < 0.0


def test_inputs_hold_over_the_step_after_a_first_step_ramp_and_the_last_step_is_shortened():
    times = np.array([0.0, 0.0105, 0.0305])          # 11 internal steps, the last 0.5 ms; then 20
    out = R.simulate_reference({}, times, [0.0, 0.0, 0.0], [0.5, 0.2, 0.2], n_elements=3, dt=1e-3)
    L0 = 8.3
    assert out["L2e"][1] == pytest.approx(L0 + 0.5 * 0.0105, abs=1e-14)
    ramp = 1e-3 / 2 * (0.5 + 0.2)                     # first internal step: linear ramp
    assert out["L2e"][2] == pytest.approx(out["L2e"][1] + ramp + 0.019 * 0.2, abs=1e-14)


def test_communication_grid_does_not_change_the_solution():
    fine = np.round(np.arange(0, 0.3001, 0.001), 12)
    coarse = fine[::25]
    a = R.simulate_reference({"xP0": 9.0}, fine, 1.5, 0.5, n_elements=4)
    b = R.simulate_reference({"xP0": 9.0}, coarse, 1.5, 0.5, n_elements=4)
    assert np.allclose(a["u_tip"][::25], b["u_tip"], rtol=0, atol=1e-12)
    assert np.allclose(a["x_P"][::25], b["x_P"], rtol=0, atol=1e-12)


def test_kept_outputs_are_those_of_the_full_run():
    """keep: the outputs at the kept times only, those of a run that keeps all (f1's inverse
    iteration starts elsewhere, so it agrees to its tolerance); the beam and the mass moving."""
    times = np.arange(0.0, 0.0305, 1e-3)
    v_P, v_B = np.full(times.size, 1.5), np.full(times.size, 0.5)
    full = R.simulate_reference({}, times, v_P, v_B, n_elements=3, dt=5e-4)
    keep = np.arange(1, times.size, 3)
    part = R.simulate_reference({}, times, v_P, v_B, n_elements=3, dt=5e-4, keep=keep)
    for key in R.OUTPUT_KEYS:
        if key == "f1":
            np.testing.assert_allclose(part[key], full[key][keep], rtol=1e-12)
        else:
            assert np.array_equal(part[key], full[key][keep]), key
    with pytest.raises(ValueError, match="keep"):
        R.simulate_reference({}, times, v_P, v_B, n_elements=3, keep=[2, 1])


def test_tip_velocity_is_the_total_derivative_of_the_tip_deflection():
    """Newmark's trapezoid: u(t+h) - u(t) = h/2 (v(t) + v(t+h)) at the material tip."""
    t = np.round(np.arange(0, 0.5001, 0.001), 12)
    out = R.simulate_reference({"xP0": 12.0}, t, 1.5, 0.5, n_elements=4, dt=1e-3)
    du = np.diff(out["u_tip"])
    assert np.allclose(du, 0.5e-3 * (out["v_tip"][1:] + out["v_tip"][:-1]), rtol=0, atol=1e-15)
    dv = np.diff(out["v_tip"])
    assert np.allclose(dv, 0.5e-3 * (out["a_tip"][1:] + out["a_tip"][:-1]), rtol=0, atol=1e-12)


def test_end_stop_flag_and_telescopic_flag():
    t = np.round(np.arange(0, 1.0001, 0.01), 12)
    out = R.simulate_reference({"L2e0": 9.0, "xP0": 10.0}, t, 1.5, 0.5, n_elements=3)
    assert out["L2e"].max() == pytest.approx(9.3)
    assert out["at_end_stop"][-1] and not out["at_end_stop"][0]
    assert out["on_telescopic"][-1] and not out["on_telescopic"][0]


def test_quasi_static_start_follows_the_moving_configuration():
    """The alternative start: q'0 = d/dt (K_bend^-1 F), checked against finite
    differences, and a run that starts with almost no vibration."""
    p = R.resolve_parameters({})
    ops = R.make_operators(p, 5)
    L2e, x, v_B, v, d = 7.3, 12.0, 0.5, 2.0, 1e-5
    qs, rate = static_deflection_rate(ops, p, L2e, x, v_B, v)
    fd = (static_deflection_rate(ops, p, L2e + d * v_B, x + d * v, v_B, v)[0]
          - static_deflection_rate(ops, p, L2e - d * v_B, x - d * v, v_B, v)[0]) / (2 * d)
    assert np.allclose(rate, fd, rtol=0, atol=1e-5 * np.abs(rate).max())
    t = np.round(np.arange(0, 1.0001, 0.01), 12)
    zero = R.simulate_reference({}, t, 0.0, 0.5, n_elements=5, initial_velocity="zero")
    quasi = R.simulate_reference({}, t, 0.0, 0.5, n_elements=5, initial_velocity="quasi_static")
    assert np.abs(quasi["u_dyn"]).max() < 0.1 * np.abs(zero["u_dyn"]).max()


@pytest.mark.parametrize("params, message", [
    ({"L3": 1.0}, "unknown parameter 'L3'"),
    ({"EI1": -1.0}, "EI1"),
    ({"zeta": -0.02}, "zeta"),
    ({"zeta": 1.5}, "zeta"),
    ({"n_modes": 2.5}, "n_modes"),
    ({"formulation": 3}, "formulation"),
    ({"xP0": 25.0}, "xP0"),
    ({"L2e0": 9.9}, "L2e0"),
    ({"L2": 20.0}, "overlap start a"),
    ({"dt": "fast"}, "dt"),
])
def test_bad_parameters_name_the_culprit(params, message):
    with pytest.raises(ValueError, match=message):
        R.simulate_reference(params, np.array([0.0, 0.01]), 0.0, 0.0)


def test_fmu_only_parameters_are_accepted():
    out = R.simulate_reference({"n_modes": 6, "tabulate": True}, np.array([0.0, 0.01]), 0.0, 0.0, n_elements=2)
    assert len(out["u_tip"]) == 2


@pytest.mark.parametrize("times, v_P", [
    (np.array([0.0, 0.0]), 0.0),
    (np.array([0.0, 0.1]), np.nan),
    (np.array([]), 0.0),
])
def test_bad_time_grid_or_inputs(times, v_P):
    with pytest.raises(ValueError):
        R.simulate_reference({}, times, v_P, 0.0)
