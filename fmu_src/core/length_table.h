// Table of everything that depends on L2e alone (issue 5): the mode jets and
// the L2e-only integrals, sampled once per instance on Chebyshev points of
// panels covering [L2e_min, L2e_max] and interpolated barycentrically. All of
// it is analytic in L2e (the roots are simple and stay ordered), so the
// piecewise polynomial converges spectrally. The panel count is doubled until
// the terms at the panel midpoints agree with direct evaluation to 1e-9 (each
// block relative to its own largest entry) or until the deviation reaches the
// round-off floor of the second L2e-derivatives; the assembled M, C, K, F then
// agree with direct evaluation far below 1e-8 relative (a test samples random L2e).
#pragma once

#include <vector>

#include "modal_basis.h"

namespace tb {

// Flat layout of (BasisAtLength, LengthTerms) so one interpolation serves all.
std::vector<double> pack_length_data(const BasisAtLength& basis, const LengthTerms& terms);
void unpack_length_data(const double* flat, int n, double L2e, BasisAtLength& basis, LengthTerms& terms);

// Largest deviation of (b1, t1) from (b0, t0), each block relative to its own largest entry.
double length_data_deviation(const BasisAtLength& b0, const LengthTerms& t0, const BasisAtLength& b1,
                             const LengthTerms& t1);

class LengthTable {
public:
    LengthTable(const BeamSegments& b, double L2, int n_modes, double L2e_min, double L2e_max);

    void evaluate(double L2e, BasisAtLength& basis, LengthTerms& terms) const;

    int panels() const { return panels_; }
    // Largest relative deviation from direct evaluation seen at the panel midpoints.
    double midpoint_error() const { return midpoint_error_; }

    static constexpr double kMidpointTolerance = 1e-9;
    static constexpr int kMaxPanels = 64;
    static constexpr int kNodes = 16;  // Chebyshev points per panel (degree 15)

private:
    void build(int panels);
    double relative_deviation(double L2e) const;

    BeamSegments b_;
    double L2_;
    int n_;
    double lo_, hi_;
    int panels_ = 0;
    std::size_t width_ = 0;       // doubles per sample
    std::vector<double> samples_;  // [panel][node][width_]
    double midpoint_error_ = 0.0;
};

}  // namespace tb
