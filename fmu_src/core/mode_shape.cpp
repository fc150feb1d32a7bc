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

namespace {

// int_segment rhoA U^2 by the composite 12-point rule, the cos/sin/exp at its
// nodes from those at the panel centres and base offsets (angle addition;
// factors below exp(1.5)), as in length_terms.
double segment_mass(const BeamSegments& b, const Mode& md, bool tele, double L2e) {
    const QuadratureRule& g = gauss_legendre_12();
    const double rhoA = tele ? b.rhoA2 : b.rhoA1, EI = tele ? b.EI2 : b.EI1;
    const double len = tele ? L2e : b.L1;
    const double beta = std::sqrt(md.omega * std::sqrt(rhoA / EI));
    const int panels = quadrature_panels(beta, len), q = static_cast<int>(g.x.size());
    const double h = len / panels;
    const int o = tele ? 4 : 0;
    const double c1 = md.coef[o], c2 = md.coef[o + 1], c3 = md.coef[o + 2], c4 = md.coef[o + 3];
    double ck[32], sk[32], ek[32], ek_inv[32];
    for (int k = 0; k < q; ++k) {
        const double th = beta * 0.5 * h * g.x[k];
        ck[k] = std::cos(th);
        sk[k] = std::sin(th);
        ek[k] = std::exp(-th);
        ek_inv[k] = 1.0 / ek[k];
    }
    double mass = 0.0;
    for (int p = 0; p < panels; ++p) {
        const double mid = (p + 0.5) * h;
        const double cp = std::cos(beta * mid), sp = std::sin(beta * mid);
        const double ep = std::exp(-beta * mid), fp = std::exp(-beta * (len - mid));
        double sum = 0.0;
        for (int k = 0; k < q; ++k) {
            const double u = c1 * (cp * ck[k] - sp * sk[k]) + c2 * (sp * ck[k] + cp * sk[k]) + c3 * ep * ek[k] +
                             c4 * fp * ek_inv[k];
            sum += g.w[k] * u * u;
        }
        mass += 0.5 * h * rhoA * sum;
    }
    return mass;
}

}  // namespace

double modal_mass_of_shape(const BeamSegments& b, double L2e, const Mode& md) {
    return segment_mass(b, md, false, L2e) + segment_mass(b, md, true, L2e);
}

}  // namespace tb
