#include "hidden_symbols.h"
#include "length_table.h"

#include "fixed_size.h"
#include "modal_matrices.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tb TB_HIDDEN {
namespace {

const double kPi = std::acos(-1.0);

// Chebyshev points of the second kind on [-1, 1], ascending, and their barycentric weights.
double cheb_node(int j, int m) { return -std::cos(kPi * j / (m - 1)); }
double cheb_weight(int j, int m) { return ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == m - 1) ? 0.5 : 1.0); }

void add_matrix(std::vector<double>& f, const Mat& m) { f.insert(f.end(), m.data(), m.data() + m.size()); }
void add_vector(std::vector<double>& f, const Vec& v) { f.insert(f.end(), v.data(), v.data() + v.size()); }

}  // namespace

double length_data_deviation(const BeamSegments& seg, const BasisAtLength& b0, const LengthTerms& t0,
                             const BasisAtLength& b1, const LengthTerms& t1) {
    auto rel = [](const auto& exact, const auto& approx) {
        const double scale = exact.cwiseAbs().maxCoeff();
        return scale > 0.0 ? (approx - exact).cwiseAbs().maxCoeff() / scale : 0.0;
    };
    double err = std::max({rel(t0.Ut, t1.Ut), rel(t0.Ut_L, t1.Ut_L), rel(t0.omega, t1.omega)});
    const LoadCase lc{400.0, 9.81, 0.0, Formulation::consistent, seg.L1};
    // The base at rest: the measure that chooses the panels and grids is the
    // beam's own, independent of the base's motion, so the steps interpolate
    // the same values whatever the base does (the base's terms fx, f2 are
    // checked by the tests).
    const Motion mo{0.5, 1.0, 2.0, 1.0, BaseMotion{}};
    // The mass on every segment: 0.3 L1, L1, 0.6 of the way along each exposed part.
    double xs[2 + kMaxStages - 1] = {0.3 * seg.L1, seg.L1};
    int count = 2;
    for (int s = 1; s < seg.stages; ++s)
        xs[count++] = segment_start(seg, s, t0.L2e) + 0.6 * segment_length(seg, s, t0.L2e);
    for (int k = 0; k < count; ++k) {
        ModalSystem s0, s1;
        assemble_system(t0, point_terms(seg, b0, xs[k]), mo, lc, s0);
        assemble_system(t1, point_terms(seg, b1, xs[k]), mo, lc, s1);
        err = std::max({err, rel(s0.M, s1.M), rel(s0.C, s1.C), rel(s0.K, s1.K), rel(s0.F, s1.F)});
    }
    return err;
}

std::vector<double> pack_length_data(const BasisAtLength& basis, const LengthTerms& t) {
    std::vector<double> f;
    for (const ModeJet& md : basis.modes) {
        f.insert(f.end(), {md.omega.v, md.omega.d, md.omega.dd});
        for (int k = 0; k < 4 * t.stages; ++k) f.insert(f.end(), {md.coef[k].v, md.coef[k].d, md.coef[k].dd});
    }
    f.push_back(t.m_e);
    // Mb = I and Kb = diag(omega^2) by orthonormality of the eigenfunctions
    // (tests hold the quadrature to that within 1e-12): only omega is stored.
    for (const Mat* m : {&t.S1, &t.S2, &t.G1, &t.G2, &t.G3}) add_matrix(f, *m);
    for (const Vec* v : {&t.omega, &t.fb, &t.UJ, &t.UJ_L, &t.UJ_LL, &t.Ut, &t.Ut_L, &t.Ut_LL, &t.fx, &t.f2})
        add_vector(f, *v);
    for (int j = 0; j + 2 < t.stages; ++j) {
        f.push_back(t.m_e_more[j]);
        for (const Vec* v : {&t.UK[j], &t.UK_L[j], &t.UK_LL[j]}) add_vector(f, *v);
    }
    return f;
}

namespace {
template <class Loads, class F>
void for_each_load_vector(Loads& t, F&& f) {
    for (auto* v : {&t.P0, &t.P0_L, &t.P0_LL, &t.P1, &t.P1_L, &t.P1_LL, &t.T0x, &t.T0x_L, &t.T0xx, &t.T1x, &t.T1x_L,
                    &t.T1xx})
        f(*v);
}
}  // namespace

std::vector<double> pack_load_data(const LoadTerms& loads) {
    std::vector<double> f;
    for_each_load_vector(loads, [&](const Vec& v) { add_vector(f, v); });
    return f;
}

void unpack_load_data(const double* p, int n, double L2e, LoadTerms& loads) {
    loads.L2e = L2e;
    for_each_load_vector(loads, [&](Vec& v) {
        v.resize(n);
        std::copy(p, p + n, v.data());
        p += n;
    });
}

namespace {

// The flat layout after the mode jets and m_e: where each matrix and vector
// of LengthTerms lies, sized for n modes, so that values are written straight
// into them (no second copy on the step's path); returns how many.
struct Span {
    double* dst;
    std::size_t size;
};
constexpr int kTermSpans = 15 + 4 * (kMaxStages - 2);

int term_spans(int n, int stages, LengthTerms& t, Span (&spans)[kTermSpans]) {
    int k = 0;
    t.stages = stages;
    for (Mat* m : {&t.S1, &t.S2, &t.G1, &t.G2, &t.G3}) {
        m->resize(n, n);
        spans[k++] = {m->data(), static_cast<std::size_t>(n) * n};
    }
    for (Vec* v : {&t.omega, &t.fb, &t.UJ, &t.UJ_L, &t.UJ_LL, &t.Ut, &t.Ut_L, &t.Ut_LL, &t.fx, &t.f2}) {
        v->resize(n);
        spans[k++] = {v->data(), static_cast<std::size_t>(n)};
    }
    for (int j = 0; j + 2 < stages; ++j) {
        spans[k++] = {&t.m_e_more[j], 1};
        for (Vec* v : {&t.UK[j], &t.UK_L[j], &t.UK_LL[j]}) {
            v->resize(n);
            spans[k++] = {v->data(), static_cast<std::size_t>(n)};
        }
    }
    return k;
}

// Mode jets from their flat values; the parts of LengthTerms not stored.
void set_modes(const double* p, int n, int stages, double L2e, BasisAtLength& basis) {
    basis.L2e = L2e;
    basis.modes.resize(n);
    for (ModeJet& md : basis.modes) {
        md.omega = Jet(p[0], p[1], p[2]);
        p += 3;
        for (int k = 0; k < 4 * stages; ++k) {  // the rest stay zero
            Jet& c = md.coef[k];
            c = Jet(p[0], p[1], p[2]);
            p += 3;
        }
    }
}

void finish_terms(int n, double L2e, LengthTerms& t) {
    t.L2e = L2e;
    t.Mb.setIdentity(n, n);
    t.Kb = t.omega.array().square().matrix().asDiagonal();
}

}  // namespace

void unpack_length_data(const double* p, int n, double L2e, BasisAtLength& basis, LengthTerms& t, int stages) {
    set_modes(p, n, stages, L2e, basis);
    p += mode_jet_width(stages) * n;
    t.m_e = *p++;
    Span spans[kTermSpans];
    const int count = term_spans(n, stages, t, spans);
    for (int k = 0; k < count; ++k) {
        std::copy(p, p + spans[k].size, spans[k].dst);
        p += spans[k].size;
    }
    finish_terms(n, L2e, t);
}

LengthTable::LengthTable(const BeamSegments& b, double L2, int n_modes, double L2e_min, double L2e_max,
                         Formulation formulation)
    : b_(b), L2_(L2), n_(n_modes), width_(packed_width(n_modes, b.stages)),
      step_layout_{n_modes, formulation == Formulation::printed, b.stages} {
    // March the panels up the range. Each panel is judged by the estimate of
    // its interpolation error (estimate_error: no extra mode solves) and the
    // next width is predicted from it: measured, the error of a 16-node panel
    // falls like width^10 or faster, so a width scaled by (tol / error)^(1/10)
    // lands near the tolerance and few panels are sampled in vain.
    // Panels end where a hidden part's start passes a joint: the loads'
    // integrals are smooth only on either side (modal_basis.h,
    // hidden_start_crossings); two stages have no such point.
    const std::vector<double> breaks = hidden_start_crossings(b, L2, L2e_min, L2e_max);
    const double range = L2e_max - L2e_min;
    double lo = L2e_min, width = std::min(range, kStartWidth);
    while (lo < L2e_max) {
        double stop = L2e_max;
        for (double x : breaks)
            if (x > lo) {
                stop = x;
                break;
            }
        double hi = std::min(lo + width, stop);
        if (stop - hi < 0.25 * width) hi = stop;  // no sliver before a break or at the top
        std::vector<double> loads;
        std::vector<double> samples = sample_panel(lo, hi, &loads);
        const double error = estimate_error(samples, lo, hi);
        if (!std::isfinite(error))
            throw std::runtime_error("L2e table: the modes are not finite between L2e = " + std::to_string(lo) +
                                     " and " + std::to_string(hi) + " m");
        const double factor = 0.9 * std::pow(kTolerance / std::max(error, 1e-300), 0.1);
        // At the narrowest width the panel is kept whatever its estimate
        // (round-off, not truncation, limits it there).
        if (error <= kTolerance || width <= kMinWidth || hi - lo <= kMinWidth) {
            lo_.push_back(lo);
            hi_.push_back(hi);
            samples_.insert(samples_.end(), samples.begin(), samples.end());
            load_samples_.insert(load_samples_.end(), loads.begin(), loads.end());
            estimated_error_ = std::max(estimated_error_, error);
            width = std::max(kMinWidth, (hi - lo) * std::min(2.0, factor));
            lo = hi;
        } else {
            width = std::max(kMinWidth, (hi - lo) * std::min(0.7, factor));
        }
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
    // The grids, one per panel: the shortest extensions need the finest
    // spacing (measured: 4x finer at 0.5 m than at 9 m with 8 modes), so a
    // spacing per panel halves the rows of one uniform grid. Cubic Hermite
    // converges like h^4 (measured: 16x per halving), so a coarse grid
    // measured at every cell midpoint against the panel predicts the spacing;
    // the grid at that spacing is checked at a sample of its cell midpoints
    // and refined in the rare case it misses. When the rows would not fit the
    // memory cap, steps use the panels.
    std::vector<double> h(lo_.size());
    for (std::size_t p = 0; p < lo_.size(); ++p) h[p] = (hi_[p] - lo_[p]) / std::ceil((hi_[p] - lo_[p]) / kCoarseSpacing);
    build_grid(h);
    std::vector<double> error = grid_deviation(0);
    for (std::size_t p = 0; p < h.size(); ++p)
        h[p] *= std::min(1.0, 0.8 * std::pow(kGridTolerance / std::max(error[p], 1e-300), 0.25));
    const std::size_t max_rows = kMaxGridBytes / (2 * width_ * sizeof(double));
    for (int attempt = 0; attempt < 4; ++attempt) {
        std::size_t rows = 0;
        for (std::size_t p = 0; p < h.size(); ++p) rows += static_cast<std::size_t>(std::ceil((hi_[p] - lo_[p]) / h[p])) + 1;
        if (rows > max_rows) break;
        build_grid(h);
        error = grid_deviation(kGridChecks);
        grid_error_ = *std::max_element(error.begin(), error.end());
        if (grid_error_ < kGridTolerance) {
            build_load_grid();
            build_step_grid();
            return;
        }
        for (std::size_t p = 0; p < h.size(); ++p)
            if (error[p] >= kGridTolerance) h[p] *= 0.5;
    }
    drop_grid();
}

std::vector<double> LengthTable::grid_deviation(std::size_t checks) const {
    std::vector<double> err(grid_panels_.size(), 0.0);
    std::size_t total = 0;
    for (const GridPanel& g : grid_panels_) total += g.cells;
    const std::size_t stride = checks == 0 ? 1 : std::max<std::size_t>(1, total / checks);
    for (std::size_t p = 0; p < grid_panels_.size(); ++p) {
        const GridPanel& g = grid_panels_[p];
        for (std::size_t k = std::min(stride / 2, g.cells - 1); k < g.cells; k += stride) {
            const double L = g.lo + (k + 0.5) * g.h;
            BasisAtLength b0, b1;
            LengthTerms t0, t1;
            evaluate_panels(L, b0, t0);
            evaluate(L, b1, t1);
            err[p] = std::max(err[p], length_data_deviation(b_, b0, t0, b1, t1));
        }
    }
    return err;
}

double LengthTable::estimate_error(const std::vector<double>& samples, double lo, double hi) const {
    // The interpolation error of a smooth function on Chebyshev points is of
    // the size of its last Chebyshev coefficients: the tail
    // R = a_14 T_14 + a_15 T_15 of every value column. The L2e-derivatives of
    // the mode jets are derivatives of the panel polynomial, so their error is
    // R', R''. The estimate is the deviation of the assembled systems when the
    // interpolant is perturbed by that tail, at points across the panel
    // (measured: 1.3 to 10 times the true error where truncation dominates).
    const ChebyshevPanel panel{lo, hi, kNodes};
    Eigen::MatrixXd T, W;
    panel.last_polynomials(T, W);
    const Eigen::Map<const Eigen::MatrixXd> F(samples.data(), width_, kNodes);
    const Eigen::MatrixXd a = F * W;  // width x 2: the last two coefficients of every column
    std::vector<double> tail(samples.size());
    Eigen::Map<Eigen::MatrixXd> R(tail.data(), width_, kNodes);
    R = a * T.transpose();
    Eigen::MatrixXd D1, D2;
    panel.differentiation(D1, D2);
    for (int i = 0; i < n_; ++i)
        for (int q = 0; q <= 4 * b_.stages; ++q) {  // omega and the coefficients, each (value, d, dd)
            const Eigen::Index c = static_cast<Eigen::Index>(mode_jet_width(b_.stages)) * i + 3 * q;
            const Eigen::RowVectorXd v = R.row(c);
            R.row(c + 1) = v * D1.transpose();
            R.row(c + 2) = v * D2.transpose();
        }
    double err = 0.0;
    for (double s : {-0.97, -0.8, -0.5, -0.2, 0.1, 0.4, 0.7, 0.9}) {
        const double L = 0.5 * (lo + hi) + 0.5 * (hi - lo) * s;
        double f[kMaxWidth], g[kMaxWidth];
        interpolate_panel(samples.data(), lo, hi, L, f);
        interpolate_panel(tail.data(), lo, hi, L, g);
        for (std::size_t k = 0; k < width_; ++k) g[k] += f[k];
        BasisAtLength b0, b1;
        LengthTerms t0, t1;
        unpack_length_data(f, n_, L, b0, t0, b_.stages);
        unpack_length_data(g, n_, L, b1, t1, b_.stages);
        err = std::max(err, length_data_deviation(b_, b0, t0, b1, t1));
    }
    return err;
}

void LengthTable::drop_grid() {
    grid_.clear();
    grid_.shrink_to_fit();
    load_grid_.clear();
    load_grid_.shrink_to_fit();
    step_grid_.clear();
    step_grid_.shrink_to_fit();
    grid_panels_.clear();
    grid_error_ = 0.0;
}

double LengthTable::finest_spacing() const {
    double h = 0.0;
    for (const GridPanel& g : grid_panels_) h = h == 0.0 ? g.h : std::min(h, g.h);
    return h;
}

double LengthTable::coarsest_spacing() const {
    double h = 0.0;
    for (const GridPanel& g : grid_panels_) h = std::max(h, g.h);
    return h;
}

void LengthTable::build_grid(const std::vector<double>& h) {
    grid_panels_.clear();
    std::size_t offset = 0;
    for (std::size_t p = 0; p < lo_.size(); ++p) {
        GridPanel g;
        g.lo = lo_[p];
        g.cells = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((hi_[p] - lo_[p]) / h[p] - 1e-9)));
        g.h = (hi_[p] - lo_[p]) / g.cells;
        g.offset = offset;
        offset += (g.cells + 1) * 2 * width_;
        grid_panels_.push_back(g);
    }
    grid_.resize(offset);
    // Column k of a panel's grid holds (values, L2e-derivatives) at its k-th
    // point: the panel polynomial there, one matrix product of the panel's
    // node rows with the barycentric weights of the points.
    for (std::size_t p = 0; p < lo_.size(); ++p) {
        const GridPanel& g = grid_panels_[p];
        const Eigen::MatrixXd W = grid_weights(p);
        const Eigen::Map<const Eigen::MatrixXd> F(samples_.data() + p * kNodes * width_, width_, kNodes);
        const Eigen::Map<const Eigen::MatrixXd> dF(derivatives_.data() + p * kNodes * width_, width_, kNodes);
        Eigen::Map<Eigen::MatrixXd> G(grid_.data() + g.offset, 2 * width_, g.cells + 1);
        G.topRows(width_).noalias() = F * W;
        G.bottomRows(width_).noalias() = dF * W;
    }
}

Eigen::MatrixXd LengthTable::grid_weights(std::size_t p) const {
    const GridPanel& g = grid_panels_[p];
    Eigen::MatrixXd W(kNodes, g.cells + 1);
    for (std::size_t c = 0; c <= g.cells; ++c)
        barycentric_weights(lo_[p], hi_[p], std::min(g.lo + c * g.h, hi_[p]), W.col(c).data());
    return W;
}

void LengthTable::build_load_grid() {
    // The loads ride on the grid the steps' terms chose (their agreement with
    // direct evaluation is held by the tests), where the memory cap leaves
    // room for them; elsewhere the outputs keep interpolating the panels.
    const std::size_t lw = packed_load_width(n_), rows = grid_.size() / (2 * width_);
    if ((grid_.size() + rows * 2 * lw) * sizeof(double) > kMaxGridBytes) return;
    load_grid_.resize(rows * 2 * lw);
    for (std::size_t p = 0; p < lo_.size(); ++p) {
        const GridPanel& g = grid_panels_[p];
        const Eigen::MatrixXd W = grid_weights(p);
        Eigen::MatrixXd D1, D2;
        ChebyshevPanel{lo_[p], hi_[p], kNodes}.differentiation(D1, D2);
        const Eigen::Map<const Eigen::MatrixXd> F(load_samples_.data() + p * kNodes * lw, lw, kNodes);
        Eigen::Map<Eigen::MatrixXd> G(load_grid_.data() + g.offset / width_ * lw, 2 * lw, g.cells + 1);
        G.topRows(lw).noalias() = F * W;
        G.bottomRows(lw).noalias() = (F * D1.transpose()) * W;
    }
}

void LengthTable::build_step_grid() {
    // Row by row the step rows of the grid's values and of its derivatives:
    // the map is linear, so their Hermite interpolant is the step rows of the
    // grid's interpolant, to rounding. The cap above is the grid's; these
    // rows (0.7 of the grid's at 8 modes) come on top of it.
    const std::size_t w = step_layout_.width(), rows = grid_.size() / width_;
    step_grid_.resize(rows * w);
    for (std::size_t r = 0; r < rows; ++r) step_rows(grid_.data() + r * width_, step_layout_, step_grid_.data() + r * w);
}

LengthTable::HermiteCell LengthTable::hermite_cell(const GridPanel& g, double L2e) {
    const double L = std::min(std::max(L2e, g.lo), g.lo + g.cells * g.h);
    const double u = (L - g.lo) / g.h;
    HermiteCell c;
    c.k = std::min(g.cells - 1, static_cast<std::size_t>(u));
    const double t = u - c.k, t2 = t * t, t3 = t2 * t;
    // Cubic Hermite basis on the cell [L_k, L_k+1] (derivatives scaled by h).
    c.h00 = 2 * t3 - 3 * t2 + 1, c.h10 = (t3 - 2 * t2 + t) * g.h, c.h01 = -2 * t3 + 3 * t2, c.h11 = (t3 - t2) * g.h;
    return c;
}

void LengthTable::barycentric_weights(double lo, double hi, double L, double* weights) {
    const double s = 2.0 * (L - lo) / (hi - lo) - 1.0;  // position in the panel, [-1, 1]
    double denom = 0.0;
    for (int j = 0; j < kNodes; ++j) {
        const double dx = s - cheb_node(j, kNodes);
        if (dx == 0.0) {
            std::fill(weights, weights + kNodes, 0.0);
            weights[j] = 1.0;
            return;
        }
        weights[j] = cheb_weight(j, kNodes) / dx;
        denom += weights[j];
    }
    for (int j = 0; j < kNodes; ++j) weights[j] /= denom;
}

std::size_t LengthTable::panel_of(double L2e) const {
    const auto it = std::upper_bound(lo_.begin(), lo_.end(), L2e);
    return it == lo_.begin() ? 0 : static_cast<std::size_t>(it - lo_.begin()) - 1;
}

std::vector<double> LengthTable::sample_panel(double lo, double hi, std::vector<double>* loads) const {
    // The panel's own nodes give the derivatives too (ChebyshevPanel), so
    // each node costs one mode solve and one set of integrals.
    std::vector<double> out;
    for (const BasisAtLength& basis : basis_on_panel(b_, ChebyshevPanel{lo, hi, kNodes}, n_)) {
        LoadTerms node_loads;
        const std::vector<double> f = pack_length_data(basis, length_terms(b_, L2_, basis, loads ? &node_loads : nullptr));
        out.insert(out.end(), f.begin(), f.end());
        if (loads) {
            const std::vector<double> g = pack_load_data(node_loads);
            loads->insert(loads->end(), g.begin(), g.end());
        }
    }
    if (out.size() != kNodes * width_) throw std::logic_error("L2e table: packed layout and packed_width disagree");
    return out;
}

void LengthTable::evaluate(double L2e, BasisAtLength& basis, LengthTerms& terms) const {
    if (grid_panels_.empty()) return evaluate_panels(L2e, basis, terms);
    const GridPanel& g = grid_panels_[panel_of(L2e)];
    const HermiteCell c = hermite_cell(g, L2e);
    const double h00 = c.h00, h10 = c.h10, h01 = c.h01, h11 = c.h11;
    const double* a = grid_.data() + g.offset + c.k * 2 * width_;
    const double* b = a + 2 * width_;
    const std::size_t w = width_;
    // The table and the terms never overlap: said so, the loop runs on vector registers.
    auto hermite = [&](std::size_t from, std::size_t size, double* __restrict dst) {
        const double* __restrict fa = a + from;
        const double* __restrict da = a + w + from;
        const double* __restrict fb = b + from;
        const double* __restrict db = b + w + from;
        for (std::size_t j = 0; j < size; ++j) dst[j] = h00 * fa[j] + h10 * da[j] + h01 * fb[j] + h11 * db[j];
    };
    const std::size_t jets = mode_jet_width(b_.stages) * static_cast<std::size_t>(n_);
    double modes[mode_jet_width(kMaxStages) * kMaxModes];
    hermite(0, jets, modes);
    set_modes(modes, n_, b_.stages, L2e, basis);
    hermite(jets, 1, &terms.m_e);
    Span spans[kTermSpans];
    const int count = term_spans(n_, b_.stages, terms, spans);
    std::size_t at = jets + 1;
    for (int k = 0; k < count; ++k) {
        hermite(at, spans[k].size, spans[k].dst);
        at += spans[k].size;
    }
    finish_terms(n_, L2e, terms);
    set_joint_positions(b_, L2e, terms.X_more.data());
}

namespace {
// dst = h00 fa + h10 da + h01 fb + h11 db: the table and the terms never
// overlap, said so as parameters, the loop runs on vector registers.
template <std::size_t size, class Cell>
void hermite_rows(const Cell& c, const double* __restrict fa, const double* __restrict da,
                  const double* __restrict fb, const double* __restrict db, double* __restrict dst) {
    const double h00 = c.h00, h10 = c.h10, h01 = c.h01, h11 = c.h11;
    for (std::size_t j = 0; j < size; ++j) dst[j] = h00 * fa[j] + h10 * da[j] + h01 * fb[j] + h11 * db[j];
}
}  // namespace

void LengthTable::evaluate_step(double L2e, unsigned parts, StepTerms& t) const {
    const StepLayout& s = step_layout_;
    if (step_grid_.empty()) {
        const std::size_t p = panel_of(L2e);
        const double L = std::min(std::max(L2e, lo_[p]), hi_[p]);
        double flat[kMaxWidth], rows[kMaxStepWidth];
        interpolate_panel(samples_.data() + p * kNodes * width_, lo_[p], hi_[p], L, flat);
        step_rows(flat, s, rows);
        unpack_step_terms(rows, s, L, t);
        set_joint_positions(b_, L, t.X_more);
        return;
    }
    const GridPanel& g = grid_panels_[panel_of(L2e)];
    const HermiteCell c = hermite_cell(g, L2e);
    const std::size_t w = s.width();
    const double* a = step_grid_.data() + g.offset / width_ * w + c.k * 2 * w;
    const double* b = a + 2 * w;
    // At the L2e of t's last lookup only the parts missing; else the common
    // part, the joints and the parts asked for.
    const bool fresh = t.parts == 0 || t.L2e != L2e;
    if (fresh) {
        size_step_terms(s, L2e, t);
        t.parts = 0;
        t.Mb = t.Kb = nullptr;
    }
    const unsigned missing = fresh ? parts : parts & ~t.parts;
    // Straight into the terms, in the layout's order (step_terms.h), each
    // part's size known to the compiler.
    with_fixed_size(n_, [&](auto size) {
        constexpr std::size_t n = decltype(size)::value, nn = n * n;
        std::size_t at = 0;
        auto next = [&](auto count, double* dst) {
            constexpr std::size_t m = decltype(count)::value;
            hermite_rows<m>(c, a + at, a + w + at, b + at, b + w + at, dst);
            at += m;
        };
        using One = std::integral_constant<std::size_t, 1>;
        using N = std::integral_constant<std::size_t, n>;
        using NN = std::integral_constant<std::size_t, nn>;
        if (fresh) {
            next(One{}, &t.m_e);
            for (Vec* v : {&t.omega, &t.UJ, &t.UJ_L, &t.UJ_LL, &t.fb, &t.fx, &t.f2}) next(N{}, v->data());
            next(NN{}, t.A.data());
            next(NN{}, t.K2.data());
            if (s.printed) next(NN{}, t.Cm.data());
            at = s.omega_jets();
            next(std::integral_constant<std::size_t, 3 * n>{}, t.omega_jets);
            for (int j = 0; j + 2 < s.stages; ++j) {  // the joints of stages 3 and 4
                at = s.joint(j);
                next(One{}, &t.m_e_more[j]);
                for (Vec* v : {&t.UK[j], &t.UK_L[j], &t.UK_LL[j]}) next(N{}, v->data());
            }
        }
        if (missing & kTipPart) {
            at = s.tip();
            for (Vec* v : {&t.Ut, &t.Ut_L, &t.Ut_LL}) next(N{}, v->data());
        }
        for (int seg = 0; seg < s.stages; ++seg)
            if (missing & segment_part(seg)) {
                at = s.segment(seg);
                next(std::integral_constant<std::size_t, 12 * n>{}, t.coef_jets[seg]);
            }
    });
    t.parts |= missing;
    if (fresh) set_joint_positions(b_, L2e, t.X_more);
}

void LengthTable::evaluate_panels(double L2e, BasisAtLength& basis, LengthTerms& terms) const {
    const std::size_t p = panel_of(L2e);
    const double L = std::min(std::max(L2e, lo_[p]), hi_[p]);
    evaluate_panel(samples_.data() + p * kNodes * width_, lo_[p], hi_[p], L, basis, terms);
}

void LengthTable::evaluate_loads(double L2e, LoadTerms& loads) const {
    const std::size_t p = panel_of(L2e);
    if (!load_grid_.empty()) {
        const GridPanel& g = grid_panels_[p];
        const HermiteCell c = hermite_cell(g, L2e);
        const std::size_t lw = packed_load_width(n_);
        const double* __restrict fa = load_grid_.data() + g.offset / width_ * lw + c.k * 2 * lw;
        const double* __restrict da = fa + lw;
        const double* __restrict fb = fa + 2 * lw;
        const double* __restrict db = fa + 3 * lw;
        double flat[packed_load_width(kMaxModes)];
        for (std::size_t j = 0; j < lw; ++j) flat[j] = c.h00 * fa[j] + c.h10 * da[j] + c.h01 * fb[j] + c.h11 * db[j];
        unpack_load_data(flat, n_, std::min(std::max(L2e, lo_[p]), hi_[p]), loads);
        return;
    }
    const double L = std::min(std::max(L2e, lo_[p]), hi_[p]);
    const std::size_t w = packed_load_width(n_);
    double weights[kNodes];
    barycentric_weights(lo_[p], hi_[p], L, weights);
    double flat[packed_load_width(kMaxModes)];
    std::fill(flat, flat + w, 0.0);
    const double* base = load_samples_.data() + p * kNodes * w;
    for (int j = 0; j < kNodes; ++j) {
        const double c = weights[j];
        if (c == 0.0) continue;
        for (std::size_t k = 0; k < w; ++k) flat[k] += c * base[j * w + k];
    }
    unpack_load_data(flat, n_, L, loads);
}

void LengthTable::evaluate_panel(const double* base, double lo, double hi, double L, BasisAtLength& basis,
                                 LengthTerms& terms) const {
    double flat[kMaxWidth];
    interpolate_panel(base, lo, hi, L, flat);
    unpack_length_data(flat, n_, L, basis, terms, b_.stages);
    set_joint_positions(b_, L, terms.X_more.data());
}

void LengthTable::interpolate_panel(const double* base, double lo, double hi, double L, double* flat) const {
    double weights[kNodes];
    barycentric_weights(lo, hi, L, weights);
    std::fill(flat, flat + width_, 0.0);
    for (int j = 0; j < kNodes; ++j) {
        const double c = weights[j];
        if (c == 0.0) continue;
        const double* row = base + j * width_;
        for (std::size_t k = 0; k < width_; ++k) flat[k] += c * row[k];
    }
}

}  // namespace tb
