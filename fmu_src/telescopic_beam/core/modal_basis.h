// The time-dependent Galerkin basis at one exposed length L2e (docs/model.md#galerkin):
// the modes with their first and second L2e-derivatives, and
// everything that depends on L2e alone (integrals over the boom, values at the
// joint x = L1 and along the moving tip), apart from what depends on the mass
// position (point_terms) so that the former can be tabulated once.
#pragma once

#include <array>
#include <vector>

#include "hidden_symbols.h"
#include "mode_shape.h"
#include "modal_types.h"
#include "stepped_modes.h"

namespace tb TB_HIDDEN {

struct BasisAtLength {
    double L2e = 0.0;
    std::vector<ModeJet> modes;
};

// The L2e-derivatives of the modes come from differentiating the polynomial
// through the normalised, signed mode solutions at Chebyshev points of a
// short interval of L2e: spectrally accurate, and its round-off grows only
// like m^4 eps / w^2 (a 5-point difference with a step small enough for the
// highest mode leaves ~1e-7 relative noise in U_LL).
struct ChebyshevPanel {
    double lo, hi;
    int points;
    std::vector<double> nodes() const;
    // Rows: d/dL and d^2/dL^2 at each node of the interpolant through the node values.
    void differentiation(Eigen::MatrixXd& D1, Eigen::MatrixXd& D2) const;
    // The last two Chebyshev polynomials T_{N-1}, T_N (N = points - 1) at the
    // nodes (points x 2), and the weights W (points x 2) that give their
    // coefficients in the interpolant of node values v as v^T W. What the
    // polynomial leaves out is of the size of these two coefficients.
    void last_polynomials(Eigen::MatrixXd& T, Eigen::MatrixXd& W) const;
};

// The modes with their jets at each node of the panel.
std::vector<BasisAtLength> basis_on_panel(const BeamSegments& b, const ChebyshevPanel& panel, int n);

// Width and points of the centred panel used for one L2e on its own (the
// direct path and the tests' reference). Measured: 0.2 m with 15 points left
// 1e-13 over the paper's range, but on stiffer constant beams the modes veer
// within millimetres at short extension: 0.2 m was off by 5e-5 (L2e = 0.3 m,
// 12 modes, a 6 m constant beam of 9e7 N m^2), 0.05 m by 3e-3 (16 modes, a
// 5.2 m one of 7e8 N m^2), 1 cm by 1.5e-7 (12 modes, wavenumber ratio 16.5).
// So the panel starts at 1 cm (which agrees with 5 mm to 1.1e-10 in the
// assembled systems on the paper's boom) and is halved while halving changes
// the jets' derivatives by more than kDirectAgreement. Their round-off
// between 1 cm and 5 mm panels is 5e-8 to 1.5e-7 (relative to the mode's
// largest coefficient, per metre and per square metre, four booms, 8-16
// modes); where the modes veer too fast it is 2e-6 to 2e-2.
constexpr double kDirectPanelWidth = 0.01;  // [m]
constexpr int kDirectPanelPoints = 15;     // odd: L2e itself is the middle node
constexpr double kDirectAgreement = 1e-6;
// Halving is tried only when the 1 cm panel's last Chebyshev coefficients
// stand out of round-off. Measured, relative to each mode's largest value:
// 1e-15 to 5e-14 on three booms at 12 modes, 1e-10 to 2e-8 where the modes
// veer (wavenumber ratio 16.5, L2e near 0.32 m).
constexpr double kDirectTail = 1e-13;

// The basis at one L2e, its derivatives from a centred panel.
BasisAtLength basis_at_length(const BeamSegments& b, double L2e, int n);

// Equivalent overlap mass at the joint (paper Eq. 4), a = L1 - L2 + L2e.
double overlap_mass(double L1, double L2, double rhoA2, double L2e);
// The same weighting for any stage (docs/model.md#more-stages-geometry): the
// hidden part [a, X] of a stage of line density rhoA, lumped at the joint X.
double joint_mass(double X, double a, double rhoA);
// m_e,k of stage k = 3 or 4 at L2e, lumped at its joint X_(k-1).
double stage_joint_mass(const BeamSegments& b, int k, double L2e);
// a_k = X_(k-1) - L_k + L_ke, where stage k >= 2 starts (L2 is stage 2's length).
double hidden_start(const BeamSegments& b, double L2, int k, double L2e);

struct LengthTerms {
    double L2e = 0.0;
    double m_e = 0.0;
    Vec omega;               // natural frequencies of the bare stepped beam [rad/s]
    Mat Mb;                  // int rhoA U U^T            (= I up to quadrature)
    Mat Kb;                  // int EI U'' U''^T          (= diag omega^2)
    Mat S1, S2;              // int rhoA U U_L^T, int rhoA U U_LL^T
    Mat G1, G2, G3;          // int_seg2 rhoA2 U U'^T, U U'_L^T, U U''^T
    Vec fb;                  // int rhoA U
    // The base's motion in F (docs/model.md#base-coupling): the load alpha_base x and
    // the Coriolis load 2 omega_base v_B of the exposed telescopic material.
    Vec fx;                  // int rhoA U x
    Vec f2;                  // int_seg2 rhoA2 U
    Vec UJ, UJ_L, UJ_LL;     // U, U_L, U_LL at the joint x = L1
    Vec Ut, Ut_L, Ut_LL;     // U at the tip and its total L2e-derivatives along it
    // Stages 3 and 4 (docs/model.md#more-stages), filled when they exist: the
    // lumped masses m_e,k at the joints X_(k-1), and U there (on the inner
    // segment) with its total L2e-derivatives along the moving joint. The
    // convective matrices G1, G2, G3 and f2 above carry each segment's speed
    // factor: s for G1, G2, f2 and s^2 for G3 on segment s (1 for two stages).
    int stages = 2;
    std::array<double, kMaxStages - 2> m_e_more{};
    std::array<Vec, kMaxStages - 2> UK, UK_L, UK_LL;
    std::array<double, kMaxStages - 2> X_more{};  // where those joints are (for alpha_base x)
};

// X_2, X_3 at L2e into X[0], X[1], for the joints of stages that exist.
void set_joint_positions(const BeamSegments& b, double L2e, double* X);

LengthTerms length_terms(const BeamSegments& b, double L2, const BasisAtLength& basis);

// The L2e-only integrals of the loads on the base (docs/model.md#base-coupling), over
// the real mass distribution rho(x): rhoA1 on [0, L1] plus the whole
// telescopic beam, rhoA2 on [a, L1 + L2e], whose overlap [a, L1] takes the
// constant beam's deflection (the equation of motion lumps it into m_e
// instead; the loads must weigh it where it is). Only the outputs need them,
// once per communication step, so they are kept apart from LengthTerms.
struct LoadTerms {
    double L2e = 0.0;
    Vec P0, P0_L, P0_LL;     // int rho U, U_L, U_LL: the local acceleration u_tt
    Vec P1, P1_L, P1_LL;     // the same, times x
    Vec T0x, T0x_L, T0xx;    // int_a^(L1+L2e) rhoA2 U', U'_L, U'': the telescopic material's convective terms
    Vec T1x, T1x_L, T1xx;    // the same, times x
};
constexpr int kLoadVectors = 12;

LoadTerms load_terms(const BeamSegments& b, double L2, const BasisAtLength& basis);
// The L2e strictly inside (lo, hi) where a hidden part's start a_k passes a
// joint X_j (j < k - 1), ascending: there the loads' integrals change their
// pieces and are smooth only on either side (a table's panels end there).
// None for two stages, whose a_2 stays on the constant beam.
std::vector<double> hidden_start_crossings(const BeamSegments& b, double L2, double lo, double hi);
// Both from one evaluation of the modes' fields (loads may be null).
LengthTerms length_terms(const BeamSegments& b, double L2, const BasisAtLength& basis, LoadTerms* loads);

struct PointTerms {
    bool telescopic = false;  // x > L1
    double x = 0.0;           // where they are evaluated
    Vec U, U_L, U_LL;         // at fixed x
    Vec Ux, Ux_L, Uxx;        // U', U'_L, U''
};

PointTerms point_terms(const BeamSegments& b, const BasisAtLength& basis, double x);

}  // namespace tb
