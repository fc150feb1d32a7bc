#include "mode_shape.h"

#include "quadrature.h"

namespace tb {

int quadrature_panels(double beta_max, double length) {
    // 12-point Gauss per panel; a product of two modes oscillates at up to
    // 2 beta_max. The rule is exact to degree 23, so a phase advance of 6 rad
    // per panel leaves ~(3^24 / 24!) ~ 1e-12 of the integral.
    const int p = static_cast<int>(std::ceil(2.0 * beta_max * length / 6.0));
    return p < 1 ? 1 : p;
}

double modal_mass_of_shape(const BeamSegments& b, double L2e, const Mode& md) {
    const QuadratureRule& g = gauss_legendre_12();
    const double b1 = std::pow(md.omega * md.omega * b.rhoA1 / b.EI1, 0.25);
    const double b2 = std::pow(md.omega * md.omega * b.rhoA2 / b.EI2, 0.25);
    double mass = 0.0;
    const QuadratureRule r1 = composite_rule(g, quadrature_panels(b1, b.L1), 0.0, b.L1);
    for (std::size_t k = 0; k < r1.x.size(); ++k) {
        const double u = shape_derivative<double>(b, md.omega, md.coef, L2e, r1.x[k], false, 0);
        mass += r1.w[k] * b.rhoA1 * u * u;
    }
    const QuadratureRule r2 = composite_rule(g, quadrature_panels(b2, L2e), b.L1, b.L1 + L2e);
    for (std::size_t k = 0; k < r2.x.size(); ++k) {
        const double u = shape_derivative<double>(b, md.omega, md.coef, L2e, r2.x[k], true, 0);
        mass += r2.w[k] * b.rhoA2 * u * u;
    }
    return mass;
}

}  // namespace tb
