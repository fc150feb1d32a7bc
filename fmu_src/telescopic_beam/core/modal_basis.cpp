#include "hidden_symbols.h"
#include "modal_basis.h"

#include "quadrature.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tb TB_HIDDEN {

std::vector<double> ChebyshevPanel::nodes() const {
    const double pi = std::acos(-1.0);
    std::vector<double> x(points);
    for (int j = 0; j < points; ++j) x[j] = 0.5 * (lo + hi) - 0.5 * (hi - lo) * std::cos(pi * j / (points - 1));
    if (points % 2) x[points / 2] = 0.5 * (lo + hi);  // exactly the centre
    return x;
}

void ChebyshevPanel::differentiation(Eigen::MatrixXd& D1, Eigen::MatrixXd& D2) const {
    const std::vector<double> x = nodes();
    const int m = points;
    // Barycentric weights of Chebyshev points of the second kind.
    Eigen::VectorXd w(m);
    for (int j = 0; j < m; ++j) w[j] = ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == m - 1) ? 0.5 : 1.0);
    D1.setZero(m, m);
    for (int i = 0; i < m; ++i) {
        for (int j = 0; j < m; ++j)
            if (i != j) D1(i, j) = (w[j] / w[i]) / (x[i] - x[j]);
        D1(i, i) = -D1.row(i).sum();  // derivative of a constant is zero
    }
    D2 = D1 * D1;
}

void ChebyshevPanel::last_polynomials(Eigen::MatrixXd& T, Eigen::MatrixXd& W) const {
    const double pi = std::acos(-1.0);
    const int N = points - 1;
    T.resize(points, 2);
    W.resize(points, 2);
    for (int j = 0; j < points; ++j)  // nodes at -cos(pi j / N) across the panel
        for (int c = 0; c < 2; ++c) {
            T(j, c) = std::cos((N - 1 + c) * pi * (N - j) / N);
            // Discrete Chebyshev transform on Lobatto points: end nodes and the
            // last coefficient carry half weight.
            W(j, c) = (2.0 / N) * ((j == 0 || j == N) ? 0.5 : 1.0) * (c == 1 ? 0.5 : 1.0) * T(j, c);
        }
}

std::vector<BasisAtLength> basis_on_panel(const BeamSegments& b, const ChebyshevPanel& panel, int n) {
    const std::vector<double> L = panel.nodes();
    const int m = panel.points;
    // Raw values: one row per node, 1 + 4 NS columns per mode (omega, the
    // coefficients of the NS segments).
    const int nc = 4 * b.stages, w = 1 + nc;
    Eigen::MatrixXd R(m, w * n);
    // The roots move smoothly along the panel: each node starts from the
    // previous nodes' roots, extrapolated linearly, inside brackets sized by
    // how far the last extrapolation missed (tight brackets: few refinements).
    std::vector<double> prev, prev2, guess;
    double missed = 1e-6;  // relative
    for (int j = 0; j < m; ++j) {
        std::vector<double> roots;
        if (j == 0) {
            roots = eigen_roots(b, L[j], n);
        } else {
            const double width = std::max(4.0 * missed, 1e-12);
            guess = prev;
            if (j >= 2)
                for (int i = 0; i < n; ++i) guess[i] += (prev[i] - prev2[i]) * (L[j] - L[j - 1]) / (L[j - 1] - L[j - 2]);
            roots = eigen_roots_near(b, L[j], guess, width);
            missed = 0.0;
            for (int i = 0; i < n; ++i) missed = std::max(missed, std::abs(roots[i] - guess[i]) / roots[i]);
            if (j == 1) missed *= 0.25;  // the next guess is extrapolated, not held
        }
        prev2 = prev;
        prev = roots;
        const std::vector<Mode> modes = modes_at_roots(b, L[j], roots);
        for (int i = 0; i < n; ++i) {
            R(j, w * i) = modes[i].omega;
            for (int k = 0; k < nc; ++k) R(j, w * i + 1 + k) = modes[i].coef[k];
        }
    }
    Eigen::MatrixXd D1, D2;
    panel.differentiation(D1, D2);
    const Eigen::MatrixXd R1 = D1 * R, R2 = D2 * R;
    std::vector<BasisAtLength> out(m);
    for (int j = 0; j < m; ++j) {
        out[j].L2e = L[j];
        out[j].modes.resize(n);
        for (int i = 0; i < n; ++i) {
            const int c = w * i;
            out[j].modes[i].omega = Jet(R(j, c), R1(j, c), R2(j, c));
            for (int k = 0; k < nc; ++k)
                out[j].modes[i].coef[k] = Jet(R(j, c + 1 + k), R1(j, c + 1 + k), R2(j, c + 1 + k));
        }
    }
    return out;
}

namespace {

ChebyshevPanel centred_panel_at(double L2e, double width) {
    return ChebyshevPanel{L2e - 0.5 * width, L2e + 0.5 * width, kDirectPanelPoints};
}

// The last two Chebyshev coefficients of each mode's omega and coefficients
// over the panel's nodes, relative to the mode's largest such value: the
// size of what the panel polynomial leaves out.
double chebyshev_tail(const BeamSegments& b, const ChebyshevPanel& geometry, const std::vector<BasisAtLength>& panel) {
    Eigen::MatrixXd T, W;
    geometry.last_polynomials(T, W);
    double tail = 0.0;
    for (std::size_t i = 0; i < panel[0].modes.size(); ++i) {
        double omega_scale = 0.0, coef_scale = 0.0;
        for (const BasisAtLength& node : panel) {
            omega_scale = std::max(omega_scale, std::abs(node.modes[i].omega.v));
            for (const Jet& c : node.modes[i].coef) coef_scale = std::max(coef_scale, std::abs(c.v));
        }
        for (int q = 0; q <= 4 * b.stages; ++q) {  // omega, then the coefficients
            Eigen::VectorXd v(panel.size());
            for (std::size_t j = 0; j < panel.size(); ++j)
                v[j] = q == 0 ? panel[j].modes[i].omega.v : panel[j].modes[i].coef[q - 1].v;
            const Eigen::RowVector2d a = v.transpose() * W;
            tail = std::max(tail, a.cwiseAbs().sum() / (q == 0 ? omega_scale : coef_scale));
        }
    }
    return tail;
}

// Largest difference of the L2e-derivatives of two bases at the same L2e:
// omega's relative to omega, the coefficients' relative to the mode's largest
// coefficient (per metre and per square metre).
double derivative_difference(const BeamSegments& b, const BasisAtLength& x, const BasisAtLength& y) {
    double d = 0.0;
    for (std::size_t i = 0; i < x.modes.size(); ++i) {
        const ModeJet &p = x.modes[i], &q = y.modes[i];
        d = std::max({d, std::abs(p.omega.d - q.omega.d) / p.omega.v, std::abs(p.omega.dd - q.omega.dd) / p.omega.v});
        double scale = 0.0;
        for (const Jet& c : p.coef) scale = std::max(scale, std::abs(c.v));
        for (int k = 0; k < 4 * b.stages; ++k)
            d = std::max({d, std::abs(p.coef[k].d - q.coef[k].d) / scale, std::abs(p.coef[k].dd - q.coef[k].dd) / scale});
    }
    return d;
}

}  // namespace

BasisAtLength basis_at_length(const BeamSegments& b, double L2e, int n) {
    // Keep the panel inside L2e > 0 for very short extensions. Where the
    // modes veer faster than the panel resolves (stiff constant beams, short
    // extension), the panel's Chebyshev tail stands out of round-off; there
    // the panel is halved until the derivatives stop changing (down to 1/8
    // of the width; narrower, round-off rules).
    double w = std::min(kDirectPanelWidth, L2e);
    const ChebyshevPanel first = centred_panel_at(L2e, w);
    const std::vector<BasisAtLength> panel = basis_on_panel(b, first, n);
    BasisAtLength wide = panel[kDirectPanelPoints / 2];
    if (chebyshev_tail(b, first, panel) < kDirectTail) return wide;
    for (int k = 0; k < 3; ++k) {
        BasisAtLength narrow = basis_on_panel(b, centred_panel_at(L2e, 0.5 * w), n)[kDirectPanelPoints / 2];
        if (derivative_difference(b, wide, narrow) < kDirectAgreement) return wide;
        wide = std::move(narrow);
        w *= 0.5;
    }
    return wide;
}

double overlap_mass(double L1, double L2, double rhoA2, double L2e) {
    return joint_mass(L1, L1 - L2 + L2e, rhoA2);
}

void set_joint_positions(const BeamSegments& b, double L2e, double* X) {
    for (int k = 3; k <= b.stages; ++k) X[k - 3] = segment_start(b, k - 1, L2e);
}

double joint_mass(double X, double a, double rhoA) {
    return rhoA * (3.0 * std::pow(X, 4) - 4.0 * X * a * a * a + std::pow(a, 4)) / (8.0 * std::pow(X, 3));
}

double stage_joint_mass(const BeamSegments& b, int k, double L2e) {
    if (k < 3 || k > b.stages) throw std::invalid_argument("stage_joint_mass: stage " + std::to_string(k));
    const double X = segment_start(b, k - 1, L2e);  // X_(k-1), where stage k comes out
    const double hidden = (k == 3 ? b.L_more[0] : b.L_more[1]) - segment_length(b, k - 1, L2e);
    return joint_mass(X, X - hidden, segment_rhoA(b, k - 1));
}

double hidden_start(const BeamSegments& b, double L2, int k, double L2e) {
    const double whole = k == 2 ? L2 : (k == 3 ? b.L_more[0] : b.L_more[1]);
    return segment_start(b, k - 1, L2e) - whole + segment_length(b, k - 1, L2e);
}

namespace {

// U^(m) at a fixed x (the jet carries U_L, U_LL there).
Jet field(const BeamSegments& b, const BasisAtLength& basis, int i, double x, int m) {
    const ModeJet& md = basis.modes[i];
    return shape_derivative<Jet>(b, md.omega, md.coef, Jet(basis.L2e, 1.0, 0.0), Jet(x), segment_of(b, x, basis.L2e), m);
}

double beta(const BeamSegments& b, double omega, int segment) {
    return std::pow(omega * omega * segment_rhoA(b, segment) / segment_EI(b, segment), 0.25);
}

// The fields of every mode at the nodes of a composite Gauss rule on one
// segment, one column per node: U, U_L, U_LL and U', U'_L, U''.
struct SegmentFields {
    Eigen::MatrixXd U, U_L, U_LL, Ux, Ux_L, Uxx;
    Eigen::VectorXd w;  // quadrature weights
    Eigen::VectorXd x;  // node positions along the boom
};

// On the stretch [lo, hi] of the segment's own coordinate (all of it by default).
SegmentFields segment_fields(const BeamSegments& b, const BasisAtLength& basis, int segment, int panels,
                             double lo = 0.0, double hi = -1.0) {
    const int n = static_cast<int>(basis.modes.size()), N = panels * 12;
    const double len = segment_length(b, segment, basis.L2e);
    if (hi < 0.0) hi = len;
    // d len / d L2e, and d xi / d L2e at fixed x: segment s >= 1 starts at
    // X_s, which moves by s - 1 per unit of L2e (docs/model.md#more-stages).
    const double len_d = segment == 0 ? 0.0 : 1.0;
    const double xi_d = segment <= 1 ? 0.0 : -(segment - 1.0);
    const double kappa = std::sqrt(std::sqrt(segment_rhoA(b, segment) / segment_EI(b, segment)));
    const int o = 4 * segment;
    SegmentFields f;
    for (Eigen::MatrixXd* m : {&f.U, &f.U_L, &f.U_LL, &f.Ux, &f.Ux_L, &f.Uxx}) m->resize(n, N);
    f.w.resize(N);
    f.x.resize(N);
    const double x0 = segment_start(b, segment, basis.L2e);
    for (int i = 0; i < n; ++i) {
        const ModeJet& md = basis.modes[i];
        const Jet beta = kappa * sqrt(md.omega);
        const double bv = beta.v, bd = beta.d, bdd = beta.dd;
        const Jet &c1 = md.coef[o], &c2 = md.coef[o + 1], &c3 = md.coef[o + 2], &c4 = md.coef[o + 3];
        for_each_rule_node_between(bv, lo, hi, len, panels, [&](int col, double xi, double w, double c, double s, double e3, double e4) {
            f.w[col] = w;
            f.x[col] = x0 + xi;
            // Jets in L2e at fixed x: theta = beta xi moves with beta (and
            // with xi beyond X_2), the far-end exponent with beta and l - xi.
            double r1 = bd * xi, r2 = bdd * xi;
            if (xi_d != 0.0) r1 += bv * xi_d, r2 += 2.0 * bd * xi_d;
            const Jet C{c, -s * r1, -c * r1 * r1 - s * r2};
            const Jet S{s, c * r1, -s * r1 * r1 + c * r2};
            const Jet E3{e3, -e3 * r1, e3 * (r1 * r1 - r2)};
            const double l = len - xi;
            const double l_d = len_d - xi_d;
            const double ad = -(bd * l + bv * l_d), add = -(bdd * l + 2.0 * bd * l_d);
            const Jet E4{e4, e4 * ad, e4 * (add + ad * ad)};
            const Jet u = c1 * C + c2 * S + c3 * E3 + c4 * E4;
            const Jet ux = beta * (c2 * C - c1 * S + c4 * E4 - c3 * E3);
            f.U(i, col) = u.v;
            f.U_L(i, col) = u.d;
            f.U_LL(i, col) = u.dd;
            f.Ux(i, col) = ux.v;
            f.Ux_L(i, col) = ux.d;
            f.Uxx(i, col) = bv * bv * (-(c1.v * c) - c2.v * s + c3.v * e3 + c4.v * e4);
        });
    }
    return f;
}

}  // namespace

namespace {

// Adds one stretch of material of density rhoA whose material moves at
// speed v_B (speed = k - 1 for stage k, 0 for the constant beam): its local
// acceleration terms and its convective ones, those of u_xt weighted by the
// speed and of u_xx by its square (docs/model.md#more-stages-loads), as
// G1, G2 and G3 are in the equation of motion.
void add_load_material(const SegmentFields& f, double rhoA, double speed, LoadTerms& t) {
    const Eigen::VectorXd w0 = rhoA * f.w;
    const Eigen::VectorXd w1 = w0.cwiseProduct(f.x);
    t.P0 += f.U * w0;
    t.P0_L += f.U_L * w0;
    t.P0_LL += f.U_LL * w0;
    t.P1 += f.U * w1;
    t.P1_L += f.U_L * w1;
    t.P1_LL += f.U_LL * w1;
    if (speed == 0.0) return;
    const double s2 = speed * speed;
    t.T0x += speed * (f.Ux * w0);
    t.T0x_L += speed * (f.Ux_L * w0);
    t.T0xx += s2 * (f.Uxx * w0);
    t.T1x += speed * (f.Ux * w1);
    t.T1x_L += speed * (f.Ux_L * w1);
    t.T1xx += s2 * (f.Uxx * w1);
}

void zero_loads(int n, double L2e, LoadTerms& t) {
    t.L2e = L2e;
    for (Vec* v : {&t.P0, &t.P0_L, &t.P0_LL, &t.P1, &t.P1_L, &t.P1_LL, &t.T0x, &t.T0x_L, &t.T0xx, &t.T1x, &t.T1x_L,
                   &t.T1xx})
        v->setZero(n);
}

// The hidden parts' share of the loads (the exposed parts come with the
// segments' fields): stage k's hidden part [a_k, X_(k-1)] lies over the
// segments inside its joint and takes their deflection at fixed x, with
// stage k's density and speed (docs/model.md#more-stages-loads). For two
// stages this is the overlap [a, L1] on the constant beam.
void add_hidden_loads(const BeamSegments& b, double L2, const BasisAtLength& basis, LoadTerms& t) {
    const double L = basis.L2e, wmax = basis.modes.back().omega.v;
    for (int k = 2; k <= b.stages; ++k) {
        const double a = hidden_start(b, L2, k, L);
        for (int seg = 0; seg + 1 < k; ++seg) {
            const double x0 = segment_start(b, seg, L), x1 = segment_start(b, seg + 1, L);
            const double lo = std::max(a, x0);
            if (!(lo < x1)) continue;
            const int panels = quadrature_panels(beta(b, wmax, seg), x1 - lo);
            add_load_material(segment_fields(b, basis, seg, panels, lo - x0, x1 - x0), segment_rhoA(b, k - 1), k - 1.0,
                              t);
        }
    }
}

}  // namespace

LengthTerms length_terms(const BeamSegments& b, double L2, const BasisAtLength& basis) {
    return length_terms(b, L2, basis, nullptr);
}

LengthTerms length_terms(const BeamSegments& b, double L2, const BasisAtLength& basis, LoadTerms* loads) {
    const int n = static_cast<int>(basis.modes.size());
    const double L = basis.L2e;
    LengthTerms t;
    t.L2e = L;
    t.stages = b.stages;
    set_joint_positions(b, L, t.X_more.data());
    t.m_e = overlap_mass(b.L1, L2, b.rhoA2, L);
    t.omega.resize(n);
    for (int i = 0; i < n; ++i) t.omega[i] = basis.modes[i].omega.v;
    for (Mat* m : {&t.Mb, &t.Kb, &t.S1, &t.S2, &t.G1, &t.G2, &t.G3}) m->setZero(n, n);
    t.fb.setZero(n);
    t.fx.setZero(n);
    t.f2.setZero(n);
    if (loads) zero_loads(n, L, *loads);

    const double wmax = t.omega[n - 1];
    for (int seg = 0; seg < b.stages; ++seg) {
        const double len = segment_length(b, seg, L);
        const double rhoA = segment_rhoA(b, seg), EI = segment_EI(b, seg);
        const SegmentFields f = segment_fields(b, basis, seg, quadrature_panels(beta(b, wmax, seg), len));
        const Eigen::MatrixXd UW = f.U * (rhoA * f.w).asDiagonal();
        t.Mb += UW * f.U.transpose();
        t.Kb += f.Uxx * (EI * f.w).asDiagonal() * f.Uxx.transpose();
        t.S1 += UW * f.U_L.transpose();
        t.S2 += UW * f.U_LL.transpose();
        t.fb += UW.rowwise().sum();
        t.fx += UW * f.x;
        if (loads) add_load_material(f, rhoA, seg, *loads);
        if (seg > 0) {
            // Segment s's material moves at s v_B and accelerates at s a_B
            // (docs/model.md#more-stages-equation): G1, G2 and f2 carry s, G3 s^2.
            const double w = seg, w2 = w * w;
            t.f2 += w * UW.rowwise().sum();
            t.G1 += w * (UW * f.Ux.transpose());
            t.G2 += w * (UW * f.Ux_L.transpose());
            t.G3 += w2 * (UW * f.Uxx.transpose());
        }
    }
    if (loads) add_hidden_loads(b, L2, basis, *loads);
    t.UJ.resize(n); t.UJ_L.resize(n); t.UJ_LL.resize(n);
    t.Ut.resize(n); t.Ut_L.resize(n); t.Ut_LL.resize(n);
    const Jet L_jet(L, 1.0, 0.0);
    // Along the tip, which moves by stages - 1 per unit of L2e, the jet's
    // d/dL is the total derivative (stages - 1) U' + U_L.
    const Jet tip = segment_start(b, b.stages, L_jet);
    for (int i = 0; i < n; ++i) {
        const Jet uj = field(b, basis, i, b.L1, 0);
        t.UJ[i] = uj.v; t.UJ_L[i] = uj.d; t.UJ_LL[i] = uj.dd;
        const ModeJet& md = basis.modes[i];
        const Jet ut = shape_derivative<Jet>(b, md.omega, md.coef, L_jet, tip, b.stages - 1, 0);
        t.Ut[i] = ut.v; t.Ut_L[i] = ut.d; t.Ut_LL[i] = ut.dd;
    }
    // The joints X_2, X_3 of stages 3 and 4, with their lumped hidden parts;
    // the modes there on the inner segment, their jets along the moving joint.
    for (int k = 3; k <= b.stages; ++k) {
        const int j = k - 3;
        t.m_e_more[j] = stage_joint_mass(b, k, L);
        const Jet X = segment_start(b, k - 1, L_jet);
        for (Vec* v : {&t.UK[j], &t.UK_L[j], &t.UK_LL[j]}) v->resize(n);
        for (int i = 0; i < n; ++i) {
            const ModeJet& md = basis.modes[i];
            const Jet u = shape_derivative<Jet>(b, md.omega, md.coef, L_jet, X, k - 2, 0);
            t.UK[j][i] = u.v; t.UK_L[j][i] = u.d; t.UK_LL[j][i] = u.dd;
        }
    }
    return t;
}

std::vector<double> hidden_start_crossings(const BeamSegments& b, double L2, double lo, double hi) {
    // a_k and X_j are linear in L2e (synchronous telescoping), with slopes
    // k - 1 and j - 1: each pair meets once.
    std::vector<double> out;
    for (int k = 3; k <= b.stages; ++k)
        for (int j = 1; j + 1 < k; ++j) {
            const double a0 = hidden_start(b, L2, k, 0.0), X0 = segment_start(b, j, 0.0);
            const double slope = (hidden_start(b, L2, k, 1.0) - a0) - (segment_start(b, j, 1.0) - X0);
            const double L = (X0 - a0) / slope;
            if (L > lo && L < hi) out.push_back(L);
        }
    std::sort(out.begin(), out.end());
    return out;
}

LoadTerms load_terms(const BeamSegments& b, double L2, const BasisAtLength& basis) {
    LoadTerms t;
    length_terms(b, L2, basis, &t);
    return t;
}

PointTerms point_terms(const BeamSegments& b, const BasisAtLength& basis, double x) {
    const int n = static_cast<int>(basis.modes.size());
    PointTerms p;
    const int segment = segment_of(b, x, basis.L2e);
    p.telescopic = segment > 0;
    p.x = x;
    for (Vec* v : {&p.U, &p.U_L, &p.U_LL, &p.Ux, &p.Ux_L, &p.Uxx}) v->resize(n);
    for (int i = 0; i < n; ++i) {
        const ModeJet& md = basis.modes[i];
        Jet f[3];
        shape_derivatives<Jet>(b, md.omega, md.coef, Jet(basis.L2e, 1.0, 0.0), Jet(x), segment, 3, f);
        p.U[i] = f[0].v; p.U_L[i] = f[0].d; p.U_LL[i] = f[0].dd;
        p.Ux[i] = f[1].v; p.Ux_L[i] = f[1].d;
        p.Uxx[i] = f[2].v;
    }
    return p;
}

}  // namespace tb
