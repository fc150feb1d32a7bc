"""Through fmpy: the default experiment and the static reference figures of
docs/model.md#reference-figures (a fine finite-element model, independent of the FMU)."""

import numpy as np
import pytest

L1 = 10.7

# docs/model.md#reference-figures, static tip sag in mm under self-weight, m_e and
# m_P = 400 kg at x_P ("none": no moving mass).
SAG_MM = {
    (15.5, None): 153.211, (15.5, 2.0): 156.537, (15.5, 5.0): 172.598, (15.5, 10.7): 229.799,
    (15.5, 13.7): 268.245, (15.5, 15.5): 292.378,
    (19.0, None): 269.244, (19.0, 2.0): 273.354, (19.0, 5.0): 293.535, (19.0, 10.7): 368.294,
    (19.0, 13.7): 421.102, (19.0, 15.5): 455.547,
    (20.0, None): 311.849, (20.0, 2.0): 316.184, (20.0, 5.0): 337.542, (20.0, 10.7): 417.317,
    (20.0, 13.7): 474.228, (20.0, 15.5): 511.620,
}

# docs/model.md#reference-figures: f1 in Hz of the boom without m_P (m_e included).
F1_HZ = {15.5: 1.6623, 17.0: 1.4787, 19.0: 1.2619, 20.0: 1.1655}


def test_default_experiment_starts_at_the_static_sag(fmu_path):
    from fmpy import simulate_fmu
    result = simulate_fmu(fmu_path)  # DefaultExperiment: 0 .. 5 s, steps of 0.01 s
    assert result["time"][0] == 0.0 and result["time"][-1] == pytest.approx(5.0)
    assert len(result) == 501
    # x_P = 2 m, tip at 19 m: 273.354 mm downward, u positive upward.
    assert result["u_tip"][0] == pytest.approx(-0.273354, rel=1e-3)
    assert result["x_P"][0] == 2.0 and result["L_tip"][0] == pytest.approx(19.0)
    # No motion from static equilibrium (K_bend q0 = F, q'0 = 0): nothing moves.
    assert np.max(np.abs(result["u_tip"] - result["u_tip"][0])) < 1e-12
    assert np.max(np.abs(result["u_dyn"])) < 1e-12


@pytest.mark.parametrize("tip, x_P", sorted(SAG_MM, key=lambda k: (k[0], -1 if k[1] is None else k[1])))
def test_initial_sag_matches_the_finite_element_figures(new_slave, tip, x_P):
    s = new_slave()
    values = {"L2e0": tip - L1}
    if x_P is None:
        values["m_P"] = 0.0
    else:
        values["xP0"] = x_P
    s.initialize(**values)
    u_tip, u_static, u_dyn, L_tip = s.real("u_tip", "u_static", "u_dyn", "L_tip")
    assert -u_tip * 1000 == pytest.approx(SAG_MM[(tip, x_P)], rel=1e-3)
    assert u_static == pytest.approx(u_tip, abs=1e-12) and abs(u_dyn) < 1e-12
    assert L_tip == pytest.approx(tip, abs=1e-12)
    if x_P is not None:
        assert s.boolean("on_telescopic") == (x_P > L1)


@pytest.mark.parametrize("tip", sorted(F1_HZ))
def test_f1_matches_the_finite_element_frequency(new_slave, tip):
    s = new_slave()
    s.initialize(L2e0=tip - L1, m_P=0.0)
    assert s.real("f1") == pytest.approx(F1_HZ[tip], rel=1e-3)


def test_moving_mass_lowers_f1(new_slave):
    # The same boom with m_P = 400 kg near the tip must be slower than without.
    with_mass, without = new_slave("a"), new_slave("b")
    with_mass.initialize(L2e0=8.3, xP0=18.0)
    without.initialize(L2e0=8.3, m_P=0.0)
    assert with_mass.real("f1") < without.real("f1") == pytest.approx(F1_HZ[19.0], rel=1e-3)
