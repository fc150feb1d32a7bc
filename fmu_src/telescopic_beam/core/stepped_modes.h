// Eigenfunctions of the stepped clamped-free beam (paper Eq. 10-13, docs/model.md#galerkin)
// at one configuration, without the point masses (as in the paper: m_e,k and
// m_P enter through the Galerkin matrices, not the basis). Two segments are
// the paper's boom; docs/model.md#more-stages adds up to two more.
//
// On each segment s (local coordinate xi in [0, l_s], l_0 = L1, l_1 = L2e, ...)
//   U = c1 cos(b xi) + c2 sin(b xi) + c3 exp(-b xi) + c4 exp(-b (l - xi))
// with b = beta_s = (omega^2 rhoA_s / EI_s)^(1/4). This bounded basis spans the
// same space as the paper's cosh/sinh/cos/sin but never overflows, so the
// 4N x 4N boundary/interface system stays well conditioned for high modes.
#pragma once

#include <array>
#include <vector>
#include "hidden_symbols.h"

namespace tb TB_HIDDEN {

// docs/model.md#more-stages: one constant beam and one to three telescopic beams.
constexpr int kMinStages = 2;
constexpr int kMaxStages = 4;
constexpr int kMaxCoefficients = 4 * kMaxStages;  // per mode, 4 per segment

// The exposed segments of the boom: segment 0 is the constant beam [0, L1],
// segment s >= 1 the exposed part of stage s + 1. Synchronous telescoping
// (every stage extends out of the one before it at the same rate) makes each
// exposed length a function of L2e alone: segment 1 is L2e long, segment
// s >= 2 is L2e + offset[s - 2] (= L_ke0 - L2e0). The fields of stages that
// do not exist (s >= stages) are zero, so equal booms compare equal.
struct BeamSegments {
    double L1, rhoA1, EI1;  // constant beam
    double rhoA2, EI2;      // telescopic beam (its exposed length is the argument)
    int stages = 2;
    // Stages 3 and 4: offset as above, line density, stiffness, and the whole
    // length L_k, whose hidden part is lumped at the stage's joint (m_e,k;
    // stage 2's length is an argument of its own where m_e is computed).
    std::array<double, kMaxStages - 2> offset{}, rhoA_more{}, EI_more{}, L_more{};
};

// Exposed length of segment s >= 1 at L2e under synchronous telescoping.
// (Switches on constant indices: GCC's bounds analysis misreads offset[s - 2].)
static_assert(kMaxStages == 4, "the switches below name every stage");
template <class S>
S exposed_length(const std::array<double, kMaxStages - 2>& offset, int s, const S& L2e) {
    switch (s) {
        case 2: return L2e + S(offset[0]);
        case 3: return L2e + S(offset[1]);
        default: return L2e;
    }
}

inline double segment_rhoA(const BeamSegments& b, int s) {
    switch (s) {
        case 0: return b.rhoA1;
        case 1: return b.rhoA2;
        case 2: return b.rhoA_more[0];
        default: return b.rhoA_more[1];
    }
}
inline double segment_EI(const BeamSegments& b, int s) {
    switch (s) {
        case 0: return b.EI1;
        case 1: return b.EI2;
        case 2: return b.EI_more[0];
        default: return b.EI_more[1];
    }
}
// Length of segment s at L2e (S: double, or a Jet carrying d/dL2e).
template <class S>
S segment_length(const BeamSegments& b, int s, const S& L2e) {
    return s == 0 ? S(b.L1) : exposed_length(b.offset, s, L2e);
}
// Where segment s starts along the boom: 0, X_1 = L1, X_2 = L1 + L2e, ...;
// s = stages gives the tip.
template <class S>
S segment_start(const BeamSegments& b, int s, const S& L2e) {
    if (s == 0) return S(0.0);
    S x = S(b.L1);
    for (int j = 1; j < s; ++j) x = x + segment_length(b, j, L2e);
    return x;
}
// The segment x lies on; a point exactly at a joint is on the inner segment
// (x = L1 is on the constant beam, docs/model.md#more-stages-kinematics).
inline int segment_of(const BeamSegments& b, double x, double L2e) {
    for (int s = 0; s + 1 < b.stages; ++s)
        if (x <= segment_start(b, s + 1, L2e)) return s;
    return b.stages - 1;
}

// One mode at one L2e: natural frequency and the 4 coefficients per segment
// (the first 4 stages of coef), normalised to unit modal mass
// int rhoA U^2 dx = 1 over the boom, sign fixed by U''(0) > 0 (the paper's
// form has cosh-cos coefficient 1, i.e. positive root curvature), which keeps
// the sign continuous in L2e.
struct Mode {
    double omega = 0.0;
    std::array<double, kMaxCoefficients> coef{};
};

// Number of natural frequencies of the stepped clamped-free beam below omega
// (Wittrick-Williams: clamped-clamped member counts plus the negative
// eigenvalues of the global dynamic stiffness matrix). Exact, so no root can be
// missed or counted twice.
int modes_below(const BeamSegments& b, double L2e, double omega);

// The first n natural frequencies [rad/s], ascending.
std::vector<double> eigen_roots(const BeamSegments& b, double L2e, int n);

// The same roots from guesses close to them (the roots at a neighbouring
// L2e), each refined inside a bracket around its guess growing from a relative
// half-width `width`, then all proven by n+1 counts between them; any doubt
// falls back to eigen_roots. A quarter of the counts of a search from scratch.
std::vector<double> eigen_roots_near(const BeamSegments& b, double L2e, const std::vector<double>& guess,
                                     double width);

// The first n modes, normalised and signed as described above.
std::vector<Mode> stepped_modes(const BeamSegments& b, double L2e, int n);
// The modes at known natural frequencies.
std::vector<Mode> modes_at_roots(const BeamSegments& b, double L2e, const std::vector<double>& omegas);

// Determinant of the scaled 4N x 4N boundary and interface system (zero exactly at
// the natural frequencies; continuous in omega).
double frequency_determinant(const BeamSegments& b, double L2e, double omega);

}  // namespace tb
