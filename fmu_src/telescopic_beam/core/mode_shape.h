// Evaluation of one stepped-beam eigenfunction and its x-derivatives, in plain
// numbers or in jets that carry the L2e-derivatives U_L, U_LL (docs/model.md#galerkin:
// U_t = U_L v_B, U_tt = U_LL v_B^2 + U_L a_B).
#pragma once

#include <array>
#include <cmath>

#include "hidden_symbols.h"
#include "jet.h"
#include "quadrature.h"
#include "stepped_modes.h"

namespace tb TB_HIDDEN {

inline void sincos(double a, double& s, double& c) {
    s = std::sin(a);
    c = std::cos(a);
}
inline Jet sqrt(const Jet& a) {
    const double s = std::sqrt(a.v);
    return {s, a.d / (2.0 * s), a.dd / (2.0 * s) - a.d * a.d / (4.0 * s * s * s)};
}

// A mode whose frequency and coefficients are functions of L2e, known to second
// order (the first 4 per segment of coef are used).
struct ModeJet {
    Jet omega;
    std::array<Jet, kMaxCoefficients> coef;
};

// d^m U / dx^m, m = 0 .. orders-1, of the eigenfunction at x on segment
// `segment` (stepped_modes.h: 0 the constant beam, 1 the exposed telescopic
// part, ...), from one evaluation of the transcendental functions. S is
// double or Jet; with Jet, l2 carries d/dL = 1 and x may move with L2e too
// (the tip: x = L1 + L2e; the joints beyond X_1 move with it as well).
template <class S>
void shape_derivatives(const BeamSegments& b, const S& omega, const std::array<S, kMaxCoefficients>& coef, const S& l2,
                       const S& x, int segment, int orders, S* out) {
    using std::exp;
    using std::sqrt;
    // beta = (omega^2 rhoA / EI)^(1/4); two square roots instead of pow (hot path).
    const double kappa = std::sqrt(std::sqrt(segment_rhoA(b, segment) / segment_EI(b, segment)));
    const S beta = kappa * sqrt(omega);
    const S xi = segment == 0 ? x : x - segment_start(b, segment, l2);
    const S len = segment_length(b, segment, l2);
    const int o = 4 * segment;
    S s, c;
    sincos(beta * xi, s, c);
    const S e3 = exp(-(beta * xi));
    const S e4 = exp(-(beta * (len - xi)));
    // Each x-derivative turns (cos, sin) into (-sin, cos) and multiplies by beta.
    const S a1 = coef[o] * c + coef[o + 1] * s;       // even orders: cos part
    const S a2 = coef[o + 1] * c - coef[o] * s;       // odd orders
    const S p3 = coef[o + 2] * e3, p4 = coef[o + 3] * e4;
    S scale = S(1.0);
    for (int m = 0; m < orders; ++m) {
        const S trig = (m % 4 == 0) ? a1 : (m % 4 == 1) ? a2 : (m % 4 == 2) ? -a1 : -a2;
        const S expo = (m % 2) ? p4 - p3 : p3 + p4;
        out[m] = scale * (trig + expo);
        scale = scale * beta;
    }
}

template <class S>
S shape_derivative(const BeamSegments& b, const S& omega, const std::array<S, kMaxCoefficients>& coef, const S& l2,
                   const S& x, int segment, int m) {
    S out[4];
    shape_derivatives(b, omega, coef, l2, x, segment, m + 1, out);
    return out[m];
}

inline double mode_value(const BeamSegments& b, double L2e, const Mode& md, double x, int m) {
    return shape_derivative<double>(b, md.omega, md.coef, L2e, x, segment_of(b, x, L2e), m);
}

// Every node of the composite 12-point rule on a segment [0, len] split into
// `panels` equal panels, with the four basis functions of a mode of
// wavenumber beta there: f(node, xi, weight, cos(beta xi), sin(beta xi),
// exp(-beta xi), exp(-beta (len - xi))). The nodes are panel centres plus
// the base rule's offsets, so angle addition and exp products give the values
// from those at the centres and the offsets: 12 + panels calls per function
// instead of 12 panels (the factors stay below exp(1.5): quadrature_panels
// keeps beta times the panel width under 3). for_each_rule_node_between
// does the same on a stretch [lo, hi] of the segment [0, len] (the overlap of
// the telescopic beam on the constant beam).
template <class F>
void for_each_rule_node_between(double beta, double lo, double hi, double len, int panels, F&& f) {
    const QuadratureRule& g = gauss_legendre_12();
    constexpr int q = 12;
    const double h = (hi - lo) / panels;
    double ck[q], sk[q], ek[q], ek_inv[q];
    for (int k = 0; k < q; ++k) {
        const double th = beta * 0.5 * h * g.x[k];
        ck[k] = std::cos(th);
        sk[k] = std::sin(th);
        ek[k] = std::exp(-th);
        ek_inv[k] = std::exp(th);
    }
    for (int p = 0; p < panels; ++p) {
        const double mid = lo + (p + 0.5) * h;
        const double cp = std::cos(beta * mid), sp = std::sin(beta * mid);
        const double ep = std::exp(-beta * mid), fp = std::exp(-beta * (len - mid));
        for (int k = 0; k < q; ++k)
            f(p * q + k, mid + 0.5 * h * g.x[k], 0.5 * h * g.w[k], cp * ck[k] - sp * sk[k], sp * ck[k] + cp * sk[k],
              ep * ek[k], fp * ek_inv[k]);
    }
}

template <class F>
void for_each_rule_node(double beta, double len, int panels, F&& f) {
    for_each_rule_node_between(beta, 0.0, len, len, panels, f);
}

// int rhoA U^2 dx over the boom, by composite Gauss quadrature.
double modal_mass_of_shape(const BeamSegments& b, double L2e, const Mode& md);

// Panels of the composite rule on a segment so that products of modes up to
// this frequency are integrated to round-off.
int quadrature_panels(double beta_max, double length);

}  // namespace tb
