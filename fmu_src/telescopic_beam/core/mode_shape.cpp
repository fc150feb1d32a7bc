#include "hidden_symbols.h"
#include "mode_shape.h"

#include "quadrature.h"

namespace tb TB_HIDDEN {

int quadrature_panels(double beta_max, double length) {
    // 12-point Gauss per panel; a product of two modes oscillates at up to
    // 2 beta_max. The rule is exact to degree 23, so a phase advance of 6 rad
    // per panel leaves ~(3^24 / 24!) ~ 1e-12 of the integral.
    const int p = static_cast<int>(std::ceil(2.0 * beta_max * length / 6.0));
    return p < 1 ? 1 : p;
}

namespace {

// int_segment rhoA U^2 by the composite 12-point rule.
double segment_mass(const BeamSegments& b, const Mode& md, int segment, double L2e) {
    const double rhoA = segment_rhoA(b, segment), EI = segment_EI(b, segment);
    const double len = segment_length(b, segment, L2e);
    const double beta = std::sqrt(md.omega * std::sqrt(rhoA / EI));
    const int o = 4 * segment;
    const double c1 = md.coef[o], c2 = md.coef[o + 1], c3 = md.coef[o + 2], c4 = md.coef[o + 3];
    double mass = 0.0;
    for_each_rule_node(beta, len, quadrature_panels(beta, len),
                       [&](int, double, double w, double c, double s, double e3, double e4) {
                           const double u = c1 * c + c2 * s + c3 * e3 + c4 * e4;
                           mass += w * u * u;
                       });
    return rhoA * mass;
}

}  // namespace

double modal_mass_of_shape(const BeamSegments& b, double L2e, const Mode& md) {
    double mass = segment_mass(b, md, 0, L2e);
    for (int s = 1; s < b.stages; ++s) mass += segment_mass(b, md, s, L2e);
    return mass;
}

}  // namespace tb
