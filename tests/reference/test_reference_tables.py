"""The reference solver against the figures of docs/model.md#reference-figures (paper's boom)."""

import pytest

from harness.motion.kinematics import overlap_mass
from harness.reference.solver import DEFAULT_ELEMENTS, natural_frequencies, resolve_parameters, static_tip_sag

L1 = 10.7
# tip position: (m_e [kg], f1..f4 [Hz]) -- no m_P
FREQUENCIES = {
    15.5: (164.85, [1.6623, 10.2131, 26.0866, 53.6365]),
    17.0: (141.74, [1.4787, 8.3435, 22.6036, 47.5870]),
    19.0: (91.98, [1.2619, 6.7346, 19.5417, 38.0985]),
    20.0: (58.10, [1.1655, 6.2133, 18.1308, 34.3024]),
}
# tip position: sag [mm, downward] with no m_P, then m_P = 400 kg at x_P
SAG_POSITIONS = (None, 2.0, 5.0, 10.7, 13.7, 15.5)
SAGS = {
    15.5: (153.211, 156.537, 172.598, 229.799, 268.245, 292.378),
    19.0: (269.244, 273.354, 293.535, 368.294, 421.102, 455.547),
    20.0: (311.849, 316.184, 337.542, 417.317, 474.228, 511.620),
}


def within_printed_digits(value, printed, decimals):
    """|value - printed| within half a unit of the last printed digit (plus rounding slack)."""
    return abs(value - printed) <= 0.5 * 10.0 ** -decimals * (1 + 1e-6)


@pytest.mark.parametrize("tip", sorted(FREQUENCIES))
def test_overlap_mass_column(tip):
    assert within_printed_digits(overlap_mass(resolve_parameters({}), tip - L1), FREQUENCIES[tip][0], 2)


@pytest.mark.parametrize("tip", sorted(FREQUENCIES))
def test_frequencies_to_the_printed_digits(tip):
    f = natural_frequencies({}, tip - L1, n=4, n_elements=80)   # f4 needs h^4 small: 53.63656 at 40
    for value, printed in zip(f, FREQUENCIES[tip][1]):
        assert within_printed_digits(value, printed, 4), (tip, f)


@pytest.mark.parametrize("tip", sorted(FREQUENCIES))
def test_default_mesh_f1_within_1e4(tip):
    f1 = natural_frequencies({}, tip - L1, n=1, n_elements=DEFAULT_ELEMENTS)[0]
    assert f1 == pytest.approx(FREQUENCIES[tip][1][0], rel=1e-4)
    # and the default mesh is converged far beyond that
    assert f1 == pytest.approx(natural_frequencies({}, tip - L1, n=1, n_elements=40)[0], rel=1e-6)


@pytest.mark.parametrize("tip", sorted(SAGS))
def test_static_tip_sags_to_the_printed_digits(tip):
    for x_P, printed in zip(SAG_POSITIONS, SAGS[tip]):
        if x_P is not None and x_P > tip:
            continue
        sag_mm = 1e3 * static_tip_sag({}, tip - L1, x_P=x_P, n_elements=DEFAULT_ELEMENTS)
        assert within_printed_digits(sag_mm, printed, 3), (tip, x_P, sag_mm)
