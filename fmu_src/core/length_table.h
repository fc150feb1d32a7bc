// Table of everything that depends on L2e alone (issue 5): the mode jets and
// the L2e-only integrals, sampled once per instance on Chebyshev points of
// panels covering [L2e_min, L2e_max] and interpolated barycentrically. All of
// it is analytic in L2e (the roots are simple and stay ordered), so the
// piecewise polynomial converges spectrally. Panels are halved where needed
// (short extensions vary fastest) until the assembled M, C, K, F at the panel
// midpoints agree with direct evaluation to 1e-9 relative, or until halving
// stops paying (the L2e-derivatives come from the panel polynomial, whose
// round-off grows like 1/width^2).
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

    void evaluate(double L2e, BasisAtLength& basis, LengthTerms& terms) const;

    int panels() const { return static_cast<int>(lo_.size()); }
    // Largest deviation from direct evaluation seen at the final panels' midpoints.
    double midpoint_error() const { return midpoint_error_; }

    static constexpr double kTolerance = 1e-9;
    static constexpr double kMinWidth = 0.05;  // [m]
    static constexpr int kNodes = 16;          // Chebyshev points per panel (degree 15)

private:
    std::vector<double> sample_panel(double lo, double hi);  // sets width_
    void evaluate_panel(const double* samples, double lo, double hi, double L2e, BasisAtLength& basis,
                        LengthTerms& terms) const;
    double deviation(const std::vector<double>& samples, double lo, double hi, double L2e) const;

    BeamSegments b_;
    double L2_;
    int n_;
    std::size_t width_ = 0;        // doubles per sample
    std::vector<double> lo_, hi_;  // panels, ascending
    std::vector<double> samples_;  // [panel][node][width_]
    double midpoint_error_ = 0.0;
};

}  // namespace tb
