#include "length_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tb {
namespace {

const double kPi = std::acos(-1.0);

// Chebyshev points of the second kind on [-1, 1], ascending, and their barycentric weights.
double cheb_node(int j, int m) { return -std::cos(kPi * j / (m - 1)); }
double cheb_weight(int j, int m) { return ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == m - 1) ? 0.5 : 1.0); }

void add_matrix(std::vector<double>& f, const Mat& m) { f.insert(f.end(), m.data(), m.data() + m.size()); }
void add_vector(std::vector<double>& f, const Vec& v) { f.insert(f.end(), v.data(), v.data() + v.size()); }

const double* read_matrix(const double* p, int n, Mat& m) {
    m = Eigen::Map<const Eigen::MatrixXd>(p, n, n);
    return p + n * n;
}
const double* read_vector(const double* p, int n, Vec& v) {
    v = Eigen::Map<const Eigen::VectorXd>(p, n);
    return p + n;
}

}  // namespace

double length_data_deviation(const BasisAtLength& b0, const LengthTerms& t0, const BasisAtLength& b1,
                             const LengthTerms& t1) {
    // Each block (a matrix, a vector, one order of one mode's jets) relative to its own largest entry.
    double err = 0.0;
    auto block = [&err](const auto& exact, const auto& approx) {
        const double scale = exact.cwiseAbs().maxCoeff();
        if (scale > 0.0) err = std::max(err, (approx - exact).cwiseAbs().maxCoeff() / scale);
    };
    for (const auto& pr : {std::make_pair(&t0.Mb, &t1.Mb), std::make_pair(&t0.Kb, &t1.Kb),
                           std::make_pair(&t0.S1, &t1.S1), std::make_pair(&t0.S2, &t1.S2),
                           std::make_pair(&t0.G1, &t1.G1), std::make_pair(&t0.G2, &t1.G2),
                           std::make_pair(&t0.G3, &t1.G3)})
        block(*pr.first, *pr.second);
    for (const auto& pr : {std::make_pair(&t0.omega, &t1.omega), std::make_pair(&t0.fb, &t1.fb),
                           std::make_pair(&t0.UJ, &t1.UJ), std::make_pair(&t0.UJ_L, &t1.UJ_L),
                           std::make_pair(&t0.UJ_LL, &t1.UJ_LL), std::make_pair(&t0.Ut, &t1.Ut),
                           std::make_pair(&t0.Ut_L, &t1.Ut_L), std::make_pair(&t0.Ut_LL, &t1.Ut_LL)})
        block(*pr.first, *pr.second);
    for (std::size_t i = 0; i < b0.modes.size(); ++i) {
        Eigen::Matrix<double, 9, 3> e, a;
        const ModeJet& m0 = b0.modes[i];
        const ModeJet& m1 = b1.modes[i];
        e.row(0) << m0.omega.v, m0.omega.d, m0.omega.dd;
        a.row(0) << m1.omega.v, m1.omega.d, m1.omega.dd;
        for (int k = 0; k < 8; ++k) {
            e.row(k + 1) << m0.coef[k].v, m0.coef[k].d, m0.coef[k].dd;
            a.row(k + 1) << m1.coef[k].v, m1.coef[k].d, m1.coef[k].dd;
        }
        for (int c = 0; c < 3; ++c) block(e.col(c), a.col(c));
    }
    const double me = std::abs(t1.m_e - t0.m_e) / std::abs(t0.m_e);
    return std::max(err, me);
}

std::vector<double> pack_length_data(const BasisAtLength& basis, const LengthTerms& t) {
    std::vector<double> f;
    for (const ModeJet& md : basis.modes) {
        f.insert(f.end(), {md.omega.v, md.omega.d, md.omega.dd});
        for (const Jet& c : md.coef) f.insert(f.end(), {c.v, c.d, c.dd});
    }
    f.push_back(t.m_e);
    for (const Mat* m : {&t.Mb, &t.Kb, &t.S1, &t.S2, &t.G1, &t.G2, &t.G3}) add_matrix(f, *m);
    for (const Vec* v : {&t.omega, &t.fb, &t.UJ, &t.UJ_L, &t.UJ_LL, &t.Ut, &t.Ut_L, &t.Ut_LL}) add_vector(f, *v);
    return f;
}

void unpack_length_data(const double* p, int n, double L2e, BasisAtLength& basis, LengthTerms& t) {
    basis.L2e = L2e;
    basis.modes.resize(n);
    for (ModeJet& md : basis.modes) {
        md.omega = Jet(p[0], p[1], p[2]);
        p += 3;
        for (Jet& c : md.coef) {
            c = Jet(p[0], p[1], p[2]);
            p += 3;
        }
    }
    t.L2e = L2e;
    t.m_e = *p++;
    for (Mat* m : {&t.Mb, &t.Kb, &t.S1, &t.S2, &t.G1, &t.G2, &t.G3}) p = read_matrix(p, n, *m);
    for (Vec* v : {&t.omega, &t.fb, &t.UJ, &t.UJ_L, &t.UJ_LL, &t.Ut, &t.Ut_L, &t.Ut_LL}) p = read_vector(p, n, *v);
}

LengthTable::LengthTable(const BeamSegments& b, double L2, int n_modes, double L2e_min, double L2e_max)
    : b_(b), L2_(L2), n_(n_modes), lo_(L2e_min), hi_(L2e_max) {
    // Start from panels about 2.5 m wide and halve them until the midpoints
    // agree, or until halving stops paying: the L2e-derivatives of the modes
    // come from the panel polynomial, whose round-off grows like 1/width^2, so
    // beyond some width the deviation is noise, not interpolation error.
    int panels = std::max(1, static_cast<int>(std::ceil((hi_ - lo_) / 2.5)));
    std::vector<double> previous;
    double previous_error = std::numeric_limits<double>::infinity();
    for (;;) {
        build(panels);
        midpoint_error_ = 0.0;
        const double w = (hi_ - lo_) / panels_;
        for (int p = 0; p < panels_; ++p)
            midpoint_error_ = std::max(midpoint_error_, relative_deviation(lo_ + (p + 0.5) * w));
        if (midpoint_error_ > 0.5 * previous_error) {
            samples_.swap(previous);
            panels_ /= 2;
            midpoint_error_ = previous_error;
            break;
        }
        if (midpoint_error_ < kMidpointTolerance || panels >= kMaxPanels) break;
        previous.swap(samples_);
        previous_error = midpoint_error_;
        panels *= 2;
    }
}

void LengthTable::build(int panels) {
    panels_ = panels;
    samples_.clear();
    const double w = (hi_ - lo_) / panels_;
    for (int p = 0; p < panels_; ++p) {
        // The panel's own nodes give the derivatives too (ChebyshevPanel), so
        // each node costs one mode solve and one set of integrals.
        const ChebyshevPanel panel{lo_ + p * w, lo_ + (p + 1) * w, kNodes};
        for (const BasisAtLength& basis : basis_on_panel(b_, panel, n_)) {
            const std::vector<double> f = pack_length_data(basis, length_terms(b_, L2_, basis));
            width_ = f.size();
            samples_.insert(samples_.end(), f.begin(), f.end());
        }
    }
}

double LengthTable::relative_deviation(double L2e) const {
    const BasisAtLength basis = basis_at_length(b_, L2e, n_);
    BasisAtLength bi;
    LengthTerms ti;
    evaluate(L2e, bi, ti);
    return length_data_deviation(basis, length_terms(b_, L2_, basis), bi, ti);
}

void LengthTable::evaluate(double L2e, BasisAtLength& basis, LengthTerms& terms) const {
    const double L = std::min(std::max(L2e, lo_), hi_);
    const double w = (hi_ - lo_) / panels_;
    const int p = std::min(panels_ - 1, std::max(0, static_cast<int>((L - lo_) / w)));
    const double s = 2.0 * (L - lo_ - p * w) / w - 1.0;  // position in the panel, [-1, 1]
    const double* base = samples_.data() + static_cast<std::size_t>(p) * kNodes * width_;
    double coeff[kNodes];
    double denom = 0.0;
    int exact = -1;
    for (int j = 0; j < kNodes; ++j) {
        const double dx = s - cheb_node(j, kNodes);
        if (dx == 0.0) {
            exact = j;
            break;
        }
        coeff[j] = cheb_weight(j, kNodes) / dx;
        denom += coeff[j];
    }
    // Interpolate into a stack buffer of the largest layout, then unpack.
    constexpr std::size_t kMaxWidth = kMaxModes * 27 + 1 + 7 * kMaxModes * kMaxModes + 8 * kMaxModes;
    double flat[kMaxWidth];
    if (exact >= 0) {
        std::copy(base + exact * width_, base + (exact + 1) * width_, flat);
    } else {
        std::fill(flat, flat + width_, 0.0);
        for (int j = 0; j < kNodes; ++j) {
            const double c = coeff[j] / denom;
            const double* row = base + j * width_;
            for (std::size_t k = 0; k < width_; ++k) flat[k] += c * row[k];
        }
    }
    unpack_length_data(flat, n_, L2e, basis, terms);
}

}  // namespace tb
