// Table of everything that depends on L2e alone (issue 5): the mode jets and
// the L2e-only integrals, sampled once per instance on Chebyshev points of
// panels covering [L2e_min, L2e_max] and interpolated barycentrically. All of
// it is analytic in L2e (the roots are simple and stay ordered), so the
// piecewise polynomial converges spectrally. Panels are halved where needed
// (short extensions vary fastest) until the assembled M, C, K, F at the panel
// midpoints agree with direct evaluation to 1e-9 relative, or until halving
// stops paying (the L2e-derivatives come from the panel polynomial, whose
// round-off grows like 1/width^2).
//
// Evaluating a degree-15 panel polynomial over every entry costs ~16 x width
// operations per step, so the panels are resampled once, at initialization,
// onto a uniform grid of values and L2e-derivatives: a step then costs one
// cubic Hermite (4 x width). The grid spacing is halved until the Hermite
// interpolant meets the same 1e-9 at every cell midpoint.
#pragma once

#include <vector>

#include "modal_basis.h"

namespace tb {

// Flat layout of (BasisAtLength, LengthTerms) so one interpolation serves all.
std::vector<double> pack_length_data(const BasisAtLength& basis, const LengthTerms& terms);
void unpack_length_data(const double* flat, int n, double L2e, BasisAtLength& basis, LengthTerms& terms);

// Largest deviation of the modal systems assembled from (b1, t1) from those
// assembled from (b0, t0) at representative mass positions and paper-scale
// motion, each matrix relative to its largest entry; also the tip values.
double length_data_deviation(const BeamSegments& seg, const BasisAtLength& b0, const LengthTerms& t0,
                             const BasisAtLength& b1, const LengthTerms& t1);

class LengthTable {
public:
    LengthTable(const BeamSegments& b, double L2, int n_modes, double L2e_min, double L2e_max);

    // The fast path of every step: cubic Hermite on the uniform grid (the
    // panels when the grid would exceed kMaxGridBytes).
    void evaluate(double L2e, BasisAtLength& basis, LengthTerms& terms) const;
    // The Chebyshev panels themselves (the grid's source).
    void evaluate_panels(double L2e, BasisAtLength& basis, LengthTerms& terms) const;

    int panels() const { return static_cast<int>(lo_.size()); }
    double grid_spacing() const { return h_; }  // 0: no grid, steps use the panels
    double grid_error() const { return grid_error_; }
    // Largest deviation from direct evaluation seen at the final panels' midpoints.
    double midpoint_error() const { return midpoint_error_; }

    static constexpr double kTolerance = 1e-9;
    static constexpr double kMinWidth = 0.05;  // [m]
    static constexpr int kNodes = 16;          // Chebyshev points per panel (degree 15)
    // The grid is judged on the assembled system like the panels; issue 5 asks
    // for 1e-8 against direct evaluation, the panels hold 1e-9 of that.
    static constexpr double kGridTolerance = 5e-9;
    static constexpr std::size_t kMaxGridBytes = 64u << 20;

private:
    std::vector<double> sample_panel(double lo, double hi);  // sets width_
    void evaluate_panel(const double* samples, double lo, double hi, double L2e, BasisAtLength& basis,
                        LengthTerms& terms) const;
    // Barycentric interpolation of one panel's node rows into out[0..width_).
    void interpolate_panel(const double* rows, double lo, double hi, double L2e, double* out) const;
    std::size_t panel_of(double L2e) const;
    void build_grid(double h);
    void drop_grid();
    double deviation(const std::vector<double>& samples, double lo, double hi, double L2e) const;

    BeamSegments b_;
    double L2_;
    int n_;
    std::size_t width_ = 0;        // doubles per sample
    std::vector<double> lo_, hi_;  // panels, ascending
    std::vector<double> samples_;      // [panel][node][width_]
    std::vector<double> derivatives_;  // d/dL2e of the panel polynomials at the nodes, same layout
    double midpoint_error_ = 0.0;
    double grid_lo_ = 0.0, h_ = 0.0;
    std::size_t cells_ = 0;
    std::vector<double> grid_;  // [point][value row, derivative row] each width_
    double grid_error_ = 0.0;
};

}  // namespace tb
