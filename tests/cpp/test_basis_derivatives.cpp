// U_L, U_LL (derivatives of the eigenfunctions with respect to L2e at fixed x)
// against plain central differences of independent mode solutions, and
// against an identity of the moving domain.
#include <gtest/gtest.h>

#include <cmath>

#include "length_table.h"
#include "modal_basis.h"

namespace tb {
namespace {

const BeamSegments kPaper{10.7, 85.0, 3.5e7, 46.0, 3.5e7};

TEST(BasisDerivatives, DirectPanelNarrowsWhereTheModesVeer) {
    // A stiff constant beam under a very soft telescopic one (wavenumber
    // ratio 16.5): with 12 modes they veer within millimetres at L2e = 0.32 m,
    // where a fixed 1 cm derivative panel was off by 1.5e-7. The direct basis
    // must agree with an explicit 2.5 mm panel there, in the assembled
    // systems, and stay on its 1 cm panel on the paper's boom.
    const BeamSegments soft{7.6, 155.0, 5.3e7, 94.0, 4.4e2};
    auto explicit_panel = [](const BeamSegments& b, double L, int n, double w) {
        return basis_on_panel(b, ChebyshevPanel{L - 0.5 * w, L + 0.5 * w, kDirectPanelPoints}, n)[kDirectPanelPoints / 2];
    };
    auto deviation = [](const BeamSegments& b, const BasisAtLength& ref, const BasisAtLength& x) {
        return length_data_deviation(b, ref, length_terms(b, 4.5, ref), x, length_terms(b, 4.5, x));
    };
    const double L = 0.321;
    const BasisAtLength fine = explicit_panel(soft, L, 12, 0.0025);
    EXPECT_GT(deviation(soft, fine, explicit_panel(soft, L, 12, kDirectPanelWidth)), 1e-8);  // the case is real
    EXPECT_LT(deviation(soft, fine, basis_at_length(soft, L, 12)), 1e-9);
    const BasisAtLength paper = basis_at_length(kPaper, 2.0, 12);
    const BasisAtLength wide = explicit_panel(kPaper, 2.0, 12, kDirectPanelWidth);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(paper.modes[i].omega.dd, wide.modes[i].omega.dd) << "mode " << i;
}

TEST(BasisDerivatives, MatchCentralDifferences) {
    const int n = 8;
    const double L = 5.3, h = 1e-3;
    const BasisAtLength basis = basis_at_length(kPaper, L, n);
    const std::vector<Mode> lo = stepped_modes(kPaper, L - h, n), mid = stepped_modes(kPaper, L, n),
                            hi = stepped_modes(kPaper, L + h, n);
    for (double x : {1.3, 7.0, 10.7, 11.9, 14.4, 10.7 + L}) {
        const PointTerms p = point_terms(kPaper, basis, x);
        for (int i = 0; i < n; ++i) {
            // The telescopic formula continues analytically past the tip of the shorter beam.
            const double um = mode_value(kPaper, L - h, lo[i], x, 0), u0 = mode_value(kPaper, L, mid[i], x, 0),
                         up = mode_value(kPaper, L + h, hi[i], x, 0);
            const double scale = 1.0 / std::sqrt(85.0 * 20.0);  // size of a unit-mass mode
            // Central differences: error h^2/6 U_LLL ~ 1e-7 scale, round-off eps/h^2 ~ 1e-10.
            EXPECT_NEAR(p.U_L[i], (up - um) / (2 * h), 1e-5 * scale) << "x " << x << " mode " << i;
            EXPECT_NEAR(p.U_LL[i], (up - 2 * u0 + um) / (h * h), 1e-4 * scale) << "x " << x << " mode " << i;
            const double sm = mode_value(kPaper, L - h, lo[i], x, 1), sp = mode_value(kPaper, L + h, hi[i], x, 1);
            EXPECT_NEAR(p.Ux_L[i], (sp - sm) / (2 * h), 1e-4 * scale) << "x " << x << " mode " << i;
        }
    }
}

TEST(BasisDerivatives, UnitMassOnTheMovingDomain) {
    // d/dL2e of int_0^{L1+L2e} rhoA U U^T = I is zero:
    //   S1 + S1^T + rhoA2 U(tip) U(tip)^T = 0   (S1 = int rhoA U U_L^T).
    const int n = 10;
    for (double L : {0.7, 4.2, 9.1}) {
        const LengthTerms t = length_terms(kPaper, 10.7, basis_at_length(kPaper, L, n));
        const Mat lhs = t.S1 + t.S1.transpose() + 46.0 * t.Ut * t.Ut.transpose();
        EXPECT_LT(lhs.cwiseAbs().maxCoeff(), 1e-9) << "L2e " << L;
    }
}

TEST(BasisDerivatives, StiffnessFollowsTheFrequencies) {
    // Kb = diag(omega^2) at every L2e, so its change between lengths follows
    // d omega / d L2e from the jets.
    const int n = 6;
    const double L = 3.7, h = 1e-4;
    const BasisAtLength b = basis_at_length(kPaper, L, n);
    const std::vector<double> wm = eigen_roots(kPaper, L - h, n), wp = eigen_roots(kPaper, L + h, n);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(b.modes[i].omega.d, (wp[i] - wm[i]) / (2 * h), 1e-6 * b.modes[i].omega.v);
}

}  // namespace
}  // namespace tb
