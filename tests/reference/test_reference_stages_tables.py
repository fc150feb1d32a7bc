"""The reference solver with more stages (docs/model.md#more-stages): the three-stage figures of
docs/model.md#more-stages-figures, the uniform cantilever of docs/model.md#reference-figures, the
limit of a nearly retracted last stage, and the rules on bad input."""

import math

import numpy as np
import pytest

from harness.errors import HarnessError
from harness.motion import stages
from harness.paper.cases import boom_preset
from harness.reference import solver as R

THREE = boom_preset("three-stage")
# (L2e, L3e): tip [m], (m_e,2, m_e,3) [kg], f1..f4 [Hz] without m_P, with the printed decimals of each,
# and the tip sag [mm, downward] with no m_P, then m_P = 400 kg at x_P = 2, X_1, mid segment 2, X_2, tip
TABLE = {
    (3.0, 2.5): (13.0, (139.051, 107.017), (2.2947, 13.0315, 35.7288, 61.428), (4, 4, 4, 3),
                 (81.185, 83.950, 114.293, 126.964, 141.239, 167.607)),
    (4.5, 4.0): (16.0, (109.271, 83.282), (1.7361, 8.6009, 22.9279, 41.3144), (4, 4, 4, 4),
                 (146.976, 150.414, 189.545, 216.220, 248.538, 316.246)),
    (6.0, 5.5): (19.0, (58.114, 45.196), (1.3344, 6.3384, 16.1021, 32.6274), (4, 4, 4, 4),
                 (246.527, 250.637, 298.555, 345.452, 405.993, 543.291)),
    (6.7, 5.8): (20.0, (26.126, 36.265), (1.2166, 5.8726, 14.7827, 29.7900), (4, 4, 4, 4),
                 (292.572, 296.907, 347.753, 404.920, 480.403, 642.705)),
}
CONFIGURATIONS = sorted(TABLE)


def half_unit(decimals):
    """Half a unit of the last printed digit (plus rounding slack)."""
    return 0.5 * 10.0 ** -decimals * (1 + 1e-6)


def configuration(L2e, L3e, **extra):
    """The three-stage boom at one row of the table (the rows are not one synchronous path)."""
    return dict(THREE, L2e0=L2e, L3e0=L3e, **extra)


def sag_positions(L2e, L3e):
    L1 = THREE["L1"]
    return (None, 2.0, L1, L1 + L2e / 2, L1 + L2e, L1 + L2e + L3e)


@pytest.mark.parametrize("row", CONFIGURATIONS)
def test_geometry_and_lumped_masses(row):
    L2e, L3e = row
    p = R.resolve_parameters(configuration(*row))
    tip, masses = TABLE[row][:2]
    assert stages.joints(p, L2e) == pytest.approx((7.5, 7.5 + L2e, tip), abs=1e-12)
    assert stages.exposed_lengths(p, L2e) == pytest.approx((L2e, L3e), abs=1e-12)
    for value, printed in zip(stages.lumped_masses(p, L2e), masses):
        assert abs(value - printed) <= half_unit(3)


@pytest.mark.parametrize("row", CONFIGURATIONS)
def test_frequencies_to_the_printed_digits(row):
    """At 32 elements per stage; the error left (h^4: a sixteenth of the change from 16 to 32)
    is far below the printed digits."""
    f16 = R.natural_frequencies(configuration(*row), row[0], n=4, n_elements=16)
    f32 = R.natural_frequencies(configuration(*row), row[0], n=4, n_elements=32)
    printed, decimals = TABLE[row][2:4]
    for a, b, value, digits in zip(f16, f32, printed, decimals):
        assert abs(b - value) <= half_unit(digits) + abs(b - a) / 15, (row, f32)


@pytest.mark.parametrize("row", CONFIGURATIONS)
def test_frequency_error_falls_with_the_mesh_as_h4(row):
    """Against the table's own f3 and f4 (far enough above their printed digits on coarse
    meshes): every halving of the elements cuts the error by about 16 (Hermite cubics: h^4;
    10 on the coarsest pair, before the asymptotic range; an element of order h^2 would give 4)."""
    printed = np.array(TABLE[row][2][2:])
    errors = [np.abs(R.natural_frequencies(configuration(*row), row[0], n=4, n_elements=n)[2:] - printed)
              for n in (2, 4, 8)]
    for coarse, fine in zip(errors, errors[1:]):
        assert np.all(fine < coarse / 8), (row, errors)
    assert np.all(errors[0] > 1e-2)     # the coarsest mesh is visibly off: the test can fail


@pytest.mark.parametrize("row", CONFIGURATIONS)
@pytest.mark.parametrize("n_elements", [3, 10])
def test_static_sags_to_the_printed_digits(row, n_elements):
    """Static sags are nodally exact on any Hermite mesh (the tip is a node), so a coarse mesh
    meets the table too; the mass sits inside elements and on the joints."""
    for x_P, printed in zip(sag_positions(*row), TABLE[row][4]):
        sag = 1e3 * R.static_tip_sag(configuration(*row), row[0], x_P=x_P, n_elements=n_elements)
        assert abs(sag - printed) <= half_unit(3), (row, x_P, sag)


# ------------------------------------------------------------ three or four equal stages fully out

BETA_L = np.array([1.875104, 4.694091, 7.854757, 10.995541])    # docs/model.md#reference-figures
RHO_A, EI, STAGE = 40.0, 1.5e7, 5.0


def uniform(n):
    """n equal stages, every one fully extended: no overlap, m_e,k = 0, a uniform cantilever."""
    p = {"n_stages": n, "L_max": n * STAGE, "L2e0": STAGE, "xP0": 1.0}
    for k in range(1, n + 1):
        p.update({f"L{k}": STAGE, f"rhoA{k}": RHO_A, f"EI{k}": EI})
        if k >= 2:
            p.update({f"L{k}e0": STAGE, f"L{k}e_min": 0.5})
    return p


@pytest.mark.parametrize("n", [3, 4])
def test_equal_stages_fully_extended_are_a_uniform_cantilever(n):
    p, length = uniform(n), n * STAGE
    assert stages.lumped_masses(R.resolve_parameters(p), STAGE) == pytest.approx((0.0,) * (n - 1), abs=1e-12)
    f = R.natural_frequencies(p, STAGE, n=4, n_elements=16)
    expected = BETA_L ** 2 / (2 * math.pi) * math.sqrt(EI / (RHO_A * length ** 4))
    assert f == pytest.approx(expected, rel=2e-6)
    # f1 in the closed form of docs/model.md#more-stages-figures
    assert f[0] == pytest.approx(1.875104 ** 2 / (2 * math.pi) * math.sqrt(EI / (RHO_A * length ** 4)), rel=1e-6)
    g = 9.81
    assert R.static_tip_sag(p, STAGE, n_elements=2) == pytest.approx(RHO_A * g * length ** 4 / (8 * EI), rel=1e-9)
    P = 400.0 * g
    for a in (2.0, STAGE, 2 * STAGE + 1.3, length):     # on stage 1, a joint, inside stage 3, the tip
        sag = R.static_tip_sag(p, STAGE, x_P=a, n_elements=2) - R.static_tip_sag(p, STAGE, n_elements=2)
        assert sag == pytest.approx(P * a ** 2 * (3 * length - a) / (6 * EI), rel=1e-9)


# ------------------------------------------------------------ stage 3 nearly retracted

def test_nearly_retracted_last_stage_approaches_two_stages_with_a_tip_mass():
    """As L3e -> 0 the three-stage boom tends to the two-stage boom (L1, L2 at L2e) with stage 3
    lumped at its tip: a point mass rhoA3 (3 X^4 - 4 X a^3 + a^4) / (8 X^3), X = L1 + L2e,
    a = X - L3 (Eq. 4 at the joint), here put on the two-stage boom as its moving mass.
    The gap closes linearly in L3e, without a jump."""
    L2e = 4.5
    X, a = THREE["L1"] + L2e, THREE["L1"] + L2e - THREE["L3"]
    tip_mass = THREE["rhoA3"] * (3 * X ** 4 - 4 * X * a ** 3 + a ** 4) / (8 * X ** 3)
    two = {k: THREE[k] for k in ("L1", "L2", "rhoA1", "rhoA2", "EI1", "EI2", "L_max", "L2e_min")}
    two.update(n_stages=2, m_P=tip_mass, L2e0=L2e, xP0=X)
    f_two = R.natural_frequencies(two, L2e, x_P=X, n=3, n_elements=10)
    sag_two = R.static_tip_sag(two, L2e, x_P=X, n_elements=10)
    gaps = []
    for L3e in (0.4, 0.2, 0.1, 0.05, 0.025):
        p = configuration(L2e, L3e, L3e_min=0.01)
        f = R.natural_frequencies(p, L2e, n=3, n_elements=10)
        sag = R.static_tip_sag(p, L2e, n_elements=10)      # self-weight and the m_e,k only
        gaps.append(np.concatenate([np.abs(f / f_two - 1), [abs(sag / sag_two - 1)]]))
    gaps = np.array(gaps)
    ratios = gaps[:-1] / gaps[1:]
    # each halving of L3e halves every gap (f3 reaches the linear range last)
    assert np.all((ratios[1:] > 1.8) & (ratios[1:] < 2.4)), (gaps, ratios)
    assert np.all(gaps[-1] < 5e-3), gaps[-1]


# ------------------------------------------------------------ two stages stay as they are

def test_parameters_of_absent_stages_are_ignored_at_two_stages():
    t = np.round(np.arange(0, 0.5001, 0.01), 12)
    plain = R.simulate_reference({"xP0": 10.0}, t, 1.5, 0.5, n_elements=4)
    other = R.simulate_reference({"xP0": 10.0, "n_stages": 2, "L3": 3.0, "rhoA3": 500.0, "EI3": 1.0,
                                  "L3e0": 2.9, "L4e_min": 0.1}, t, 1.5, 0.5, n_elements=4)
    for key in R.OUTPUT_KEYS:
        assert np.array_equal(plain[key], other[key]), key
    assert np.all(plain["L3e"] == 0.0) and np.all(plain["L4e"] == 0.0)
    assert set(plain["stage_P"]) == {1, 2}


# ------------------------------------------------------------ bad input

@pytest.mark.parametrize("params, message", [
    ({"n_stages": 5}, r"n_stages = 5 must be a whole number from 2 to 4"),
    ({"n_stages": 1}, r"n_stages = 1 must be"),
    ({"n_stages": 2.5}, r"n_stages = 2\.5 must be"),
    ({"L3e0": 7.0}, r"L3e0 = 7 outside \[L3e_min, L3\] = \[0\.5, 6\.9\]"),
    ({"L3e0": 0.2}, r"L3e0 = 0\.2 outside \[L3e_min, L3\]"),
    ({"L3": 9.0, "L3e0": 0.5}, r"a_3 = X_2 - L3 \+ L3e = 3\.5 is below a_2 = 4\.8: stage 3 would leave stage 2"),
    ({"L2e0": 6.5, "L3e0": 6.5}, r"start tip L1 \+ L2e0 \+ L3e0 = 20\.5 m is beyond L_max = 20 m"),
    ({"formulation": 2}, r"formulation = 2 .* two stages only, not n_stages = 3"),
    ({"EI3": 0.0}, r"EI3 = 0 must be > 0"),
    ({"xP0": 16.5}, r"xP0 = 16\.5 is off the boom \[0, 16\]"),
])
def test_bad_three_stage_input_names_the_parameter_value_and_rule(params, message):
    with pytest.raises(HarnessError, match=message):
        R.simulate_reference(dict(THREE, **params), np.array([0.0, 0.01]), 0.0, 0.0, n_elements=2)


def test_stage_parameters_without_n_stages_are_refused():
    with pytest.raises(ValueError, match=r"unknown parameter 'L3' for the two-stage boom"):
        R.resolve_parameters({"L3": 5.0})


def test_unknown_preset():
    with pytest.raises(HarnessError, match="unknown boom 'five-stage'"):
        boom_preset("five-stage")


@pytest.mark.parametrize("n", [3, 4])
def test_f1_of_equal_stages_with_the_mass_at_the_tip_is_the_tip_mass_cantilever(n):
    """f1 with m_P: the uniform cantilever with a tip mass M, whose lowest root b = beta L of
    1 + cos b cosh b + (M / (rhoA L)) b (cos b sinh b - sin b cosh b) = 0 (the classical frequency
    equation), found here by bisection; f1 = b^2 / (2 pi) sqrt(EI / (rhoA L^4))."""
    p, length = uniform(n), n * STAGE
    ratio = 400.0 / (RHO_A * length)

    def equation(b):
        return (1 + math.cos(b) * math.cosh(b)
                + ratio * b * (math.cos(b) * math.sinh(b) - math.sin(b) * math.cosh(b)))

    lo, hi = 0.5, 1.875104    # the mass lowers the root below the bare cantilever's
    assert equation(lo) * equation(hi) < 0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if equation(lo) * equation(mid) > 0 else (lo, mid)
    expected = lo ** 2 / (2 * math.pi) * math.sqrt(EI / (RHO_A * length ** 4))
    f1 = R.natural_frequencies(p, STAGE, x_P=length, n=1, n_elements=16)[0]
    assert f1 == pytest.approx(expected, rel=1e-7)
