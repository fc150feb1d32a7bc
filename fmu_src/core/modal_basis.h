// The time-dependent Galerkin basis at one exposed length L2e (MODEL.md
// section 4): the modes with their first and second L2e-derivatives, and
// everything that depends on L2e alone (integrals over the boom, values at the
// joint x = L1 and along the moving tip), apart from what depends on the mass
// position (point_terms) so that the former can be tabulated once.
#pragma once

#include <vector>

#include "mode_shape.h"
#include "modal_types.h"
#include "stepped_modes.h"

namespace tb {

struct BasisAtLength {
    double L2e = 0.0;
    std::vector<ModeJet> modes;
};

// Step of the 5-point stencils in L2e [m]. Truncation error ~ (h/scale)^4 with
// scale ~ 1/beta of the highest mode (> 0.3 m for 16 modes); round-off ~
// eps/h^2 in U_LL. 2 mm balances the two near 1e-10 relative.
constexpr double kLengthStep = 2e-3;

// Modes and their L2e-derivatives by 4th-order central differences of the
// normalised, signed mode solutions at L2e + k h, k = -2..2.
BasisAtLength basis_by_differences(const BeamSegments& b, double L2e, int n, double h = kLengthStep);

// Equivalent overlap mass at the joint (paper Eq. 4), a = L1 - L2 + L2e.
double overlap_mass(double L1, double L2, double rhoA2, double L2e);

struct LengthTerms {
    double L2e = 0.0;
    double m_e = 0.0;
    Vec omega;               // natural frequencies of the bare stepped beam [rad/s]
    Mat Mb;                  // int rhoA U U^T            (= I up to quadrature)
    Mat Kb;                  // int EI U'' U''^T          (= diag omega^2)
    Mat S1, S2;              // int rhoA U U_L^T, int rhoA U U_LL^T
    Mat G1, G2, G3;          // int_seg2 rhoA2 U U'^T, U U'_L^T, U U''^T
    Vec fb;                  // int rhoA U
    Vec UJ, UJ_L, UJ_LL;     // U, U_L, U_LL at the joint x = L1
    Vec Ut, Ut_L, Ut_LL;     // U at the tip x = L1 + L2e and its total L2e-derivatives along it
};

LengthTerms length_terms(const BeamSegments& b, double L2, const BasisAtLength& basis);

struct PointTerms {
    bool telescopic = false;  // x > L1
    Vec U, U_L, U_LL;         // at fixed x
    Vec Ux, Ux_L, Uxx;        // U', U'_L, U''
};

PointTerms point_terms(const BeamSegments& b, const BasisAtLength& basis, double x);

}  // namespace tb
