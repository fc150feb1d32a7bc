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
    // Mb = I and Kb = diag(omega^2) by orthonormality of the eigenfunctions
    // (tests hold the quadrature to that within 1e-12): only omega is stored.
    for (const Mat* m : {&t.S1, &t.S2, &t.G1, &t.G2, &t.G3}) add_matrix(f, *m);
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
    for (Mat* m : {&t.S1, &t.S2, &t.G1, &t.G2, &t.G3}) p = read_matrix(p, n, *m);
    for (Vec* v : {&t.omega, &t.fb, &t.UJ, &t.UJ_L, &t.UJ_LL, &t.Ut, &t.Ut_L, &t.Ut_LL}) p = read_vector(p, n, *v);
    t.Mb.setIdentity(n, n);
    t.Kb = t.omega.array().square().matrix().asDiagonal();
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
    // Node derivatives of each panel polynomial (its Chebyshev differentiation).
    derivatives_.assign(samples_.size(), 0.0);
    for (std::size_t p = 0; p < lo_.size(); ++p) {
        Eigen::MatrixXd D1, D2;
        ChebyshevPanel{lo_[p], hi_[p], kNodes}.differentiation(D1, D2);
        const Eigen::Map<const Eigen::MatrixXd> F(samples_.data() + p * kNodes * width_, width_, kNodes);
        Eigen::Map<Eigen::MatrixXd> dF(derivatives_.data() + p * kNodes * width_, width_, kNodes);
        dF = F * D1.transpose();
    }
    // The grid: halve the spacing until every cell midpoint agrees with the
    // panels; when that would not fit the memory cap, steps use the panels.
    // Cubic Hermite converges like h^4 (measured: 16x per halving), which
    // tells early when the finest affordable spacing cannot reach the tolerance.
    const double range = L2e_max - L2e_min;
    const double row_bytes = 2.0 * width_ * sizeof(double);
    const double h_finest = range / std::floor(kMaxGridBytes / row_bytes - 1.0);
    for (double h = range / std::ceil(range / 0.05);; h *= 0.5) {
        if (h < h_finest) {
            drop_grid();
            break;
        }
        build_grid(h);
        grid_error_ = 0.0;
        for (std::size_t k = 0; k < cells_; ++k) {
            const double L = grid_lo_ + (k + 0.5) * h_;
            BasisAtLength b0, b1;
            LengthTerms t0, t1;
            evaluate_panels(L, b0, t0);
            evaluate(L, b1, t1);
            grid_error_ = std::max(grid_error_, length_data_deviation(b_, b0, t0, b1, t1));
        }
        if (grid_error_ < kGridTolerance) break;
        const double best_reachable = grid_error_ * std::pow(h_finest / h_, 4);
        if (best_reachable > 0.5 * kGridTolerance) {
            drop_grid();
            break;
        }
        // Jump to the spacing the h^4 law predicts, rounded
        // to a power-of-two fraction of this one; the next pass verifies it.
        const double predicted = h_ * std::pow(kGridTolerance / grid_error_, 0.25);
        while (h * 0.5 > predicted && h * 0.5 >= h_finest) h *= 0.5;
    }
}

void LengthTable::drop_grid() {
    grid_.clear();
    grid_.shrink_to_fit();
    cells_ = 0;
    h_ = 0.0;
    grid_error_ = 0.0;
}

void LengthTable::build_grid(double h) {
    grid_lo_ = lo_.front();
    cells_ = static_cast<std::size_t>(std::lround((hi_.back() - grid_lo_) / h));
    h_ = (hi_.back() - grid_lo_) / cells_;
    grid_.assign((cells_ + 1) * 2 * width_, 0.0);
    for (std::size_t k = 0; k <= cells_; ++k) {
        const double L = std::min(grid_lo_ + k * h_, hi_.back());
        const std::size_t p = panel_of(L);
        double* row = grid_.data() + k * 2 * width_;
        interpolate_panel(samples_.data() + p * kNodes * width_, lo_[p], hi_[p], L, row);
        interpolate_panel(derivatives_.data() + p * kNodes * width_, lo_[p], hi_[p], L, row + width_);
    }
}

std::size_t LengthTable::panel_of(double L2e) const {
    const auto it = std::upper_bound(lo_.begin(), lo_.end(), L2e);
    return it == lo_.begin() ? 0 : static_cast<std::size_t>(it - lo_.begin()) - 1;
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
    if (cells_ == 0) return evaluate_panels(L2e, basis, terms);
    const double L = std::min(std::max(L2e, grid_lo_), grid_lo_ + cells_ * h_);
    const double u = (L - grid_lo_) / h_;
    const std::size_t k = std::min(cells_ - 1, static_cast<std::size_t>(u));
    const double t = u - k, t2 = t * t, t3 = t2 * t;
    // Cubic Hermite basis on the cell [L_k, L_k+1] (derivatives scaled by h).
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + t) * h_, h01 = -2 * t3 + 3 * t2,
                 h11 = (t3 - t2) * h_;
    const double* a = grid_.data() + k * 2 * width_;
    const double* b = a + 2 * width_;
    constexpr std::size_t kMaxWidth = kMaxModes * 27 + 1 + 5 * kMaxModes * kMaxModes + 8 * kMaxModes;
    double flat[kMaxWidth];
    for (std::size_t j = 0; j < width_; ++j)
        flat[j] = h00 * a[j] + h10 * a[width_ + j] + h01 * b[j] + h11 * b[width_ + j];
    unpack_length_data(flat, n_, L2e, basis, terms);
}

void LengthTable::evaluate_panels(double L2e, BasisAtLength& basis, LengthTerms& terms) const {
    const std::size_t p = panel_of(L2e);
    const double L = std::min(std::max(L2e, lo_[p]), hi_[p]);
    evaluate_panel(samples_.data() + p * kNodes * width_, lo_[p], hi_[p], L, basis, terms);
}

void LengthTable::evaluate_panel(const double* base, double lo, double hi, double L, BasisAtLength& basis,
                                 LengthTerms& terms) const {
    constexpr std::size_t kMaxWidth = kMaxModes * 27 + 1 + 5 * kMaxModes * kMaxModes + 8 * kMaxModes;
    double flat[kMaxWidth];
    interpolate_panel(base, lo, hi, L, flat);
    unpack_length_data(flat, n_, L, basis, terms);
}

void LengthTable::interpolate_panel(const double* base, double lo, double hi, double L, double* flat) const {
    const double s = 2.0 * (L - lo) / (hi - lo) - 1.0;  // position in the panel, [-1, 1]
    double coeff[kNodes];
    double denom = 0.0;
    for (int j = 0; j < kNodes; ++j) {
        const double dx = s - cheb_node(j, kNodes);
        if (dx == 0.0) {
            std::copy(base + j * width_, base + (j + 1) * width_, flat);
            return;
        }
        coeff[j] = cheb_weight(j, kNodes) / dx;
        denom += coeff[j];
    }
    std::fill(flat, flat + width_, 0.0);
    for (int j = 0; j < kNodes; ++j) {
        const double c = coeff[j] / denom;
        const double* row = base + j * width_;
        for (std::size_t k = 0; k < width_; ++k) flat[k] += c * row[k];
    }
}

}  // namespace tb
