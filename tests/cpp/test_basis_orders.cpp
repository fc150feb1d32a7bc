// d/dL2e and d^2/dL2e^2 of U, U', U'', U''' at fixed x against central
// differences of independent mode solutions (all four orders).
#include <gtest/gtest.h>

#include <cmath>

#include "modal_basis.h"
#include "mode_shape.h"

namespace tb {
namespace {

TEST(BasisDerivatives, AllFourOrdersMatchCentralDifferences) {
    const BeamSegments seg{10.7, 85.0, 3.5e7, 46.0, 3.5e7};
    const int n = 6;
    const double L = 2.9, h = 1e-3;
    const BasisAtLength basis = basis_at_length(seg, L, n);
    const std::vector<Mode> lo = stepped_modes(seg, L - h, n), mid = stepped_modes(seg, L, n),
                            hi = stepped_modes(seg, L + h, n);
    for (double x : {3.0, 10.7, 12.1}) {
        for (int i = 0; i < n; ++i) {
            Jet f[4];
            const ModeJet& md = basis.modes[i];
            shape_derivatives<Jet>(seg, md.omega, md.coef, Jet(L, 1.0, 0.0), Jet(x), x > 10.7, 4, f);
            const double beta = std::sqrt(mid[i].omega) * std::pow(85.0 / 3.5e7, 0.25);
            for (int m = 0; m < 4; ++m) {
                const double um = mode_value(seg, L - h, lo[i], x, m);
                const double u0 = mode_value(seg, L, mid[i], x, m);
                const double up = mode_value(seg, L + h, hi[i], x, m);
                // Size of U^(m) of a unit-mass mode: beta^m / sqrt(rhoA L); the
                // differences carry ~h^2 of the next derivatives, ~1e-7 of it.
                const double scale = std::pow(beta, m) / std::sqrt(85.0 * 13.6);
                EXPECT_NEAR(f[m].v, u0, 1e-12 * scale) << "x " << x << " mode " << i << " order " << m;
                EXPECT_NEAR(f[m].d, (up - um) / (2.0 * h), 1e-5 * scale) << "x " << x << " mode " << i << " order " << m;
                EXPECT_NEAR(f[m].dd, (up - 2.0 * u0 + um) / (h * h), 1e-4 * scale)
                    << "x " << x << " mode " << i << " order " << m;
            }
        }
    }
}

}  // namespace
}  // namespace tb
