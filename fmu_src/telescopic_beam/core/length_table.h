// Table of everything that depends on L2e alone (for speed): the mode jets and
// the L2e-only integrals, sampled once per instance on Chebyshev points of
// panels covering [L2e_min, L2e_max] and interpolated barycentrically. All of
// it is analytic in L2e (the roots are simple and stay ordered), so the
// piecewise polynomial converges spectrally. The panels are chosen marching
// up the range, each judged by an estimate of its interpolation error on the
// assembled M, C, K, F built from its last Chebyshev coefficients (1e-9
// relative), which needs no mode solves beyond the panel's own nodes.
//
// Evaluating a degree-15 panel polynomial over every entry costs ~16 x width
// operations per step, so the panels are resampled once, at initialization,
// onto uniform grids (one spacing per panel) of values and L2e-derivatives:
// a step then costs one cubic Hermite (4 x width). The spacings are predicted
// from coarse grids by the h^4 law and checked on a sample of cell midpoints.
#pragma once

#include <vector>

#include "hidden_symbols.h"
#include "modal_basis.h"
#include "step_terms.h"

namespace tb TB_HIDDEN {

// Flat layout of (BasisAtLength, LengthTerms) so one interpolation serves all:
// the mode jets (per mode omega and the 4 coefficients of each segment, each a
// jet: 27 numbers for two stages), m_e, S1, S2, G1, G2, G3, then omega, fb,
// UJ, UJ_L, UJ_LL, Ut, Ut_L, Ut_LL, fx, f2, then for each joint of stages 3
// and 4 (docs/model.md#more-stages) m_e,k, UK, UK_L, UK_LL.
constexpr std::size_t mode_jet_width(int stages) { return static_cast<std::size_t>(3 + 12 * stages); }
constexpr std::size_t packed_width(int n, int stages = 2) {
    return mode_jet_width(stages) * n + static_cast<std::size_t>(1 + 5 * n * n + 10 * n + (stages - 2) * (1 + 3 * n));
}
// LoadTerms in the order of its declaration, kept apart: the steps never
// interpolate them, the outputs do once per communication step.
constexpr std::size_t packed_load_width(int n) { return static_cast<std::size_t>(kLoadVectors * n); }
std::vector<double> pack_load_data(const LoadTerms& loads);
void unpack_load_data(const double* flat, int n, double L2e, LoadTerms& loads);
constexpr std::size_t kMaxWidth = packed_width(kMaxModes, kMaxStages);
std::vector<double> pack_length_data(const BasisAtLength& basis, const LengthTerms& terms);
void unpack_length_data(const double* flat, int n, double L2e, BasisAtLength& basis, LengthTerms& terms,
                        int stages = 2);

// Largest deviation of the modal systems assembled from (b1, t1) from those
// assembled from (b0, t0) at representative mass positions and paper-scale
// motion, each matrix relative to its largest entry; also the tip values.
double length_data_deviation(const BeamSegments& seg, const BasisAtLength& b0, const LengthTerms& t0,
                             const BasisAtLength& b1, const LengthTerms& t1);

class LengthTable {
public:
    // formulation: how the step rows combine the matrices (step_terms.h).
    LengthTable(const BeamSegments& b, double L2, int n_modes, double L2e_min, double L2e_max,
                Formulation formulation = Formulation::consistent);

    // The fast path of every step: cubic Hermite on the panel's grid (the
    // panels themselves when the grids would exceed kMaxGridBytes).
    void evaluate(double L2e, BasisAtLength& basis, LengthTerms& terms) const;
    // What a step needs (step_terms.h), with the parts asked for (the jets
    // of the mass's segment, stepped_modes.h: segment_of; the tip): cubic
    // Hermite on the step rows' grid, which holds the step rows of the grid
    // above, else the step rows of the panels (all parts). If terms were last
    // filled by this table at this L2e, only the parts they lack.
    void evaluate_step(double L2e, unsigned parts, StepTerms& terms) const;
    StepLayout step_layout() const { return step_layout_; }
    // The Chebyshev panels themselves (the grid's source).
    void evaluate_panels(double L2e, BasisAtLength& basis, LengthTerms& terms) const;
    // The load integrals, once per communication point: cubic Hermite on the
    // steps' grid where the memory cap leaves room for them, else the panels
    // (16 x width, several times the Hermite's cost; docs/performance.md).
    // The panels and the grid are chosen on the assembled system alone, not
    // on the loads, so that the steps interpolate the same values with or
    // without them; the loads' own agreement with direct evaluation is held
    // by the table's tests.
    void evaluate_loads(double L2e, LoadTerms& loads) const;

    int panels() const { return static_cast<int>(lo_.size()); }
    bool has_grid() const { return !grid_panels_.empty(); }  // false: steps use the panels
    // Finest and coarsest grid spacing over the panels (0 without a grid).
    double finest_spacing() const;
    double coarsest_spacing() const;
    bool has_load_grid() const { return !load_grid_.empty(); }  // false: the loads use the panels
    std::size_t grid_bytes() const { return (grid_.size() + load_grid_.size()) * sizeof(double); }
    bool has_step_grid() const { return !step_grid_.empty(); }
    // All the table holds (samples, derivatives, grids).
    std::size_t bytes() const {
        return (samples_.size() + derivatives_.size() + load_samples_.size() + grid_.size() + load_grid_.size() +
                step_grid_.size()) * sizeof(double) + sizeof(*this);
    }
    double grid_error() const { return grid_error_; }  // on the checked cell midpoints
    // Largest estimated interpolation error of the kept panels.
    double estimated_error() const { return estimated_error_; }
    // The estimate for any panel of this table's data (tests compare it with
    // direct evaluation): samples at the panel's kNodes Chebyshev points.
    double estimate_error(const std::vector<double>& samples, double lo, double hi) const;
    std::vector<double> sample_panel(double lo, double hi) const { return sample_panel(lo, hi, nullptr); }
    // The polynomial of such samples at L.
    void evaluate_panel_samples(const std::vector<double>& samples, double lo, double hi, double L,
                                BasisAtLength& basis, LengthTerms& terms) const {
        evaluate_panel(samples.data(), lo, hi, L, basis, terms);
    }

    static constexpr double kTolerance = 1e-9;
    // Narrowest panel: modes can veer within millimetres at short extension
    // on stiff constant beams (with 12 modes a 5.2 m one of 7e8 N m^2 needs
    // 2 cm panels there; a wavenumber ratio of 16.5 needs 5 mm, where a 1 cm
    // floor left 1.7e-8). At 1 cm the round-off of the L2e-derivatives is
    // still ~2e-9; the estimate does not see round-off.
    static constexpr double kMinWidth = 0.005;  // [m]
    static constexpr double kStartWidth = 1.0;  // [m], the first panel at the short end
    static constexpr int kNodes = 16;           // Chebyshev points per panel (degree 15)
    static constexpr double kCoarseSpacing = 0.05;  // [m], the grid that predicts the spacing
    static constexpr std::size_t kGridChecks = 256; // cell midpoints checked on the final grid
    // The grid is judged on the assembled system like the panels; the table's
    // target is 1e-8 against direct evaluation, the panels hold 1e-9 of that.
    static constexpr double kGridTolerance = 5e-9;
    static constexpr std::size_t kMaxGridBytes = 16u << 20;

private:
    void evaluate_panel(const double* samples, double lo, double hi, double L2e, BasisAtLength& basis,
                        LengthTerms& terms) const;
    // Weights of the panel's node values for the value at L (sum to 1).
    static void barycentric_weights(double lo, double hi, double L, double* weights);
    // Barycentric interpolation of one panel's node rows into out[0..width_).
    void interpolate_panel(const double* rows, double lo, double hi, double L2e, double* out) const;
    std::size_t panel_of(double L2e) const;
    // The panel's node samples; with `loads`, the load integrals at the same nodes too.
    std::vector<double> sample_panel(double lo, double hi, std::vector<double>* loads) const;
    void build_grid(const std::vector<double>& spacing);  // one spacing per panel
    void build_load_grid();  // the load integrals on the accepted grid
    void build_step_grid();  // the step rows of the accepted grid
    // Column c: the barycentric weights of panel p's nodes at its grid point c.
    Eigen::MatrixXd grid_weights(std::size_t p) const;
    void drop_grid();
    // Largest deviation of each panel's grid from the panel at about `checks`
    // cell midpoints spread over all panels (0: every cell midpoint).
    std::vector<double> grid_deviation(std::size_t checks) const;

    BeamSegments b_;
    double L2_;
    int n_;
    std::size_t width_;            // doubles per sample, packed_width(n_)
    std::vector<double> lo_, hi_;  // panels, ascending
    std::vector<double> samples_;      // [panel][node][width_]
    std::vector<double> derivatives_;  // d/dL2e of the panel polynomials at the nodes, same layout
    std::vector<double> load_samples_; // [panel][node][packed_load_width(n_)]
    double estimated_error_ = 0.0;
    struct GridPanel {
        double lo = 0.0, h = 0.0;  // first point and spacing
        std::size_t cells = 0;
        std::size_t offset = 0;    // into grid_
    };
    std::vector<GridPanel> grid_panels_;  // parallel to lo_, hi_
    std::vector<double> grid_;  // per panel: [point][value row, derivative row] each width_
    std::vector<double> load_grid_;  // the same points, rows of packed_load_width(n_)
    StepLayout step_layout_;
    std::vector<double> step_grid_;  // the same points, [value rows, derivative rows] each step_layout_.width()
    struct HermiteCell {
        std::size_t k = 0;                             // the cell [L_k, L_k+1] of a grid panel
        double h00 = 0.0, h10 = 0.0, h01 = 0.0, h11 = 0.0;  // its cubic Hermite weights at L2e
    };
    static HermiteCell hermite_cell(const GridPanel& g, double L2e);
    double grid_error_ = 0.0;
};

}  // namespace tb
