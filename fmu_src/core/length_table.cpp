#include "length_table.h"

#include "modal_matrices.h"

#include <algorithm>
#include <cmath>
#include <algorithm>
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

double length_data_deviation(const BeamSegments& seg, const BasisAtLength& b0, const LengthTerms& t0,
                             const BasisAtLength& b1, const LengthTerms& t1) {
    auto rel = [](const auto& exact, const auto& approx) {
        const double scale = exact.cwiseAbs().maxCoeff();
        return scale > 0.0 ? (approx - exact).cwiseAbs().maxCoeff() / scale : 0.0;
    };
    double err = std::max({rel(t0.Ut, t1.Ut), rel(t0.Ut_L, t1.Ut_L), rel(t0.omega, t1.omega)});
    const LoadCase lc{400.0, 9.81, 0.0, Formulation::consistent};
    const Motion mo{0.5, 1.0, 2.0, 1.0};
    for (double x : {0.3 * seg.L1, seg.L1, seg.L1 + 0.6 * t0.L2e}) {
        ModalSystem s0, s1;
        assemble_system(t0, point_terms(seg, b0, x), mo, lc, s0);
        assemble_system(t1, point_terms(seg, b1, x), mo, lc, s1);
        err = std::max({err, rel(s0.M, s1.M), rel(s0.C, s1.C), rel(s0.K, s1.K), rel(s0.F, s1.F)});
    }
    return err;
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
    : b_(b), L2_(L2), n_(n_modes) {
    struct Candidate {
        double lo, hi;
        std::vector<double> samples;
        double error;
    };
    auto make = [this](double lo, double hi) {
        Candidate c{lo, hi, sample_panel(lo, hi), 0.0};
        c.error = deviation(c.samples, lo, hi, 0.5 * (lo + hi));
        return c;
    };
    // Start from panels about 2.5 m wide; halve a panel while its midpoint
    // misses the tolerance and halving still pays.
    const int start = std::max(1, static_cast<int>(std::ceil((L2e_max - L2e_min) / 2.5)));
    std::vector<Candidate> todo;
    for (int p = start - 1; p >= 0; --p) {
        const double w = (L2e_max - L2e_min) / start;
        todo.push_back(make(L2e_min + p * w, L2e_min + (p + 1) * w));
    }
    std::vector<Candidate> done;
    while (!todo.empty()) {
        Candidate c = std::move(todo.back());
        todo.pop_back();
        if (c.error > kTolerance && c.hi - c.lo > 2.0 * kMinWidth) {
            const double mid = 0.5 * (c.lo + c.hi);
            Candidate left = make(c.lo, mid), right = make(mid, c.hi);
            if (std::max(left.error, right.error) < 0.5 * c.error) {
                todo.push_back(std::move(right));
                todo.push_back(std::move(left));
                continue;
            }
        }
        done.push_back(std::move(c));
    }
    for (Candidate& c : done) {
        lo_.push_back(c.lo);
        hi_.push_back(c.hi);
        samples_.insert(samples_.end(), c.samples.begin(), c.samples.end());
        midpoint_error_ = std::max(midpoint_error_, c.error);
    }
}

std::vector<double> LengthTable::sample_panel(double lo, double hi) {
    // The panel's own nodes give the derivatives too (ChebyshevPanel), so
    // each node costs one mode solve and one set of integrals.
    std::vector<double> out;
    for (const BasisAtLength& basis : basis_on_panel(b_, ChebyshevPanel{lo, hi, kNodes}, n_)) {
        const std::vector<double> f = pack_length_data(basis, length_terms(b_, L2_, basis));
        out.insert(out.end(), f.begin(), f.end());
    }
    width_ = out.size() / kNodes;
    return out;
}

double LengthTable::deviation(const std::vector<double>& samples, double lo, double hi, double L2e) const {
    const BasisAtLength basis = basis_at_length(b_, L2e, n_);
    BasisAtLength bi;
    LengthTerms ti;
    evaluate_panel(samples.data(), lo, hi, L2e, bi, ti);
    return length_data_deviation(b_, basis, length_terms(b_, L2_, basis), bi, ti);
}

void LengthTable::evaluate(double L2e, BasisAtLength& basis, LengthTerms& terms) const {
    // The panel whose lower end is the last one <= L2e (clamped into the table).
    const auto it = std::upper_bound(lo_.begin(), lo_.end(), L2e);
    const std::size_t p = it == lo_.begin() ? 0 : static_cast<std::size_t>(it - lo_.begin()) - 1;
    const double L = std::min(std::max(L2e, lo_[p]), hi_[p]);
    evaluate_panel(samples_.data() + p * kNodes * width_, lo_[p], hi_[p], L, basis, terms);
}

void LengthTable::evaluate_panel(const double* base, double lo, double hi, double L, BasisAtLength& basis,
                                 LengthTerms& terms) const {
    const double s = 2.0 * (L - lo) / (hi - lo) - 1.0;  // position in the panel, [-1, 1]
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
    unpack_length_data(flat, n_, L, basis, terms);
}

}  // namespace tb
