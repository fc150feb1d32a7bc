// Evaluation of one stepped-beam eigenfunction and its x-derivatives, in plain
// numbers or in jets that carry the L2e-derivatives U_L, U_LL (MODEL.md
// section 4: U_t = U_L v_B, U_tt = U_LL v_B^2 + U_L a_B).
#pragma once

#include <array>
#include <cmath>

#include "jet.h"
#include "stepped_modes.h"

namespace tb {

inline void sincos(double a, double& s, double& c) {
    s = std::sin(a);
    c = std::cos(a);
}
inline Jet sqrt(const Jet& a) {
    const double s = std::sqrt(a.v);
    return {s, a.d / (2.0 * s), a.dd / (2.0 * s) - a.d * a.d / (4.0 * s * s * s)};
}

// A mode whose frequency and coefficients are functions of L2e, known to second order.
struct ModeJet {
    Jet omega;
    std::array<Jet, 8> coef;
};

// d^m U / dx^m of the eigenfunction at x (x <= L1: constant beam, else the
// exposed telescopic part). S is double or Jet; with Jet, l2 carries d/dL = 1
// and x may move with L2e too (the tip: x = L1 + L2e).
template <class S>
S shape_derivative(const BeamSegments& b, const S& omega, const std::array<S, 8>& coef, const S& l2, const S& x,
                   bool telescopic, int m) {
    using std::exp;
    using std::sqrt;
    const double kappa = telescopic ? std::pow(b.rhoA2 / b.EI2, 0.25) : std::pow(b.rhoA1 / b.EI1, 0.25);
    const S beta = kappa * sqrt(omega);
    const S xi = telescopic ? x - S(b.L1) : x;
    const S len = telescopic ? l2 : S(b.L1);
    const int o = telescopic ? 4 : 0;
    S s, c;
    sincos(beta * xi, s, c);
    // cos(th + m pi/2), sin(th + m pi/2), (-1)^m exp(-th), exp(-b (l - xi))
    S cosm, sinm;
    switch (m & 3) {
        case 0: cosm = c; sinm = s; break;
        case 1: cosm = -s; sinm = c; break;
        case 2: cosm = -c; sinm = -s; break;
        default: cosm = s; sinm = -c; break;
    }
    S e3 = exp(-(beta * xi));
    if (m % 2) e3 = -e3;
    const S e4 = exp(-(beta * (len - xi)));
    S sum = coef[o] * cosm + coef[o + 1] * sinm + coef[o + 2] * e3 + coef[o + 3] * e4;
    for (int k = 0; k < m; ++k) sum = sum * beta;
    return sum;
}

inline double mode_value(const BeamSegments& b, double L2e, const Mode& md, double x, int m) {
    return shape_derivative<double>(b, md.omega, md.coef, L2e, x, x > b.L1, m);
}

// int rhoA U^2 dx over the boom, by composite Gauss quadrature.
double modal_mass_of_shape(const BeamSegments& b, double L2e, const Mode& md);

// Panels of the composite rule on a segment so that products of modes up to
// this frequency are integrated to round-off.
int quadrature_panels(double beta_max, double length);

}  // namespace tb
