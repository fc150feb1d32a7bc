// What an internal step needs of the L2e-dependent basis, and no more
// (docs/model.md#galerkin, #time-integration): the L2e-only matrices combined
// as M, C and K use them, the vectors of F and of the joint, the tip values
// for the outputs, and the modes' jets of the mass's segment for the point
// terms. The L2e table interpolates these rows instead of every field of
// (BasisAtLength, LengthTerms): 425 numbers at 8 modes instead of 617, of
// which a step reads 329.
//
// The combinations are linear in the fields, so interpolating them gives the
// combinations of the interpolated fields up to rounding:
//   A  = S1 + G1                       (a_B's matrix in K; consistent C = 2 v_B A)
//   K2 = S2 + k_mixed G2 + k_curv G3   (v_B^2's matrix in K: 2, 1 consistent; 4, 4 as printed)
//   Cm = S1 + 2 G1                     (as printed only: C = 2 v_B Cm)
#pragma once

#include <cstddef>

#include "hidden_symbols.h"
#include "modal_basis.h"
#include "modal_types.h"
#include "parameters.h"

namespace tb TB_HIDDEN {

struct StepTerms {
    double L2e = 0.0;
    bool printed = false;  // the formulation the matrices are combined for
    double m_e = 0.0;
    Vec omega, UJ, UJ_L, UJ_LL, fb, fx, f2;  // as in LengthTerms
    Mat A, K2, Cm;                           // above; Cm empty unless printed
    Vec Ut, Ut_L, Ut_LL;                     // the tip, for the outputs
    // The modes' jets (value, d/dL2e, d^2/dL2e^2), component by component so
    // that a loop over the modes reads them with unit stride: omega's jet
    // component k of mode i at k n + i, and of the coefficients of segment s
    // (0 constant beam, 1 telescopic, 2, 3 the stages beyond) c_j's component
    // k of mode i at (3 (j - 1) + k) n + i.
    double omega_jets[3 * kMaxModes] = {};
    double coef_jets[kMaxStages][12 * kMaxModes] = {};
    // Which of the parts a step may leave out are filled (step_part,
    // kTipPart); 0: none, nor the rest.
    unsigned parts = 0;
    // docs/model.md#more-stages: the joints X_2, X_3 of stages 3 and 4 (as in
    // LengthTerms), with where they are now (for alpha_base x).
    int stages = 2;
    double m_e_more[kMaxStages - 2] = {};
    double X_more[kMaxStages - 2] = {};
    Vec UK[kMaxStages - 2], UK_L[kMaxStages - 2], UK_LL[kMaxStages - 2];
    // The direct path (no table) keeps the quadrature's M_b and K_b, which
    // are I and diag(omega^2) to 1e-12 only; null: exactly those (the table's).
    const Mat* Mb = nullptr;
    const Mat* Kb = nullptr;

    // C's matrix of v_B (over 2 v_B).
    const Mat& C_matrix() const { return printed ? Cm : A; }
};

// The parts of StepTerms a lookup may leave out: the jets of a segment (a
// step needs those of the mass's segment only) and the tip's values (the
// outputs need them, once per communication point, not every internal step).
constexpr unsigned segment_part(int segment) { return 1u << segment; }
constexpr unsigned all_segment_parts(int stages) { return (1u << stages) - 1u; }
constexpr unsigned kTipPart = 1u << kMaxStages;

// Numbers per L2e in the packed layout, and where its parts start: m_e and the
// vectors omega, UJ, UJ_L, UJ_LL, fb, fx, f2 and the matrices A, K2, [Cm]
// (the common part), the tip's Ut, Ut_L, Ut_LL, the omega jets, the
// coefficient jets of each segment, then for each joint of stages 3 and 4
// m_e,k, UK, UK_L, UK_LL (none for two stages).
struct StepLayout {
    int n;
    bool printed;
    int stages = 2;
    constexpr std::size_t matrices() const { return printed ? 3 : 2; }
    constexpr std::size_t common() const { return 1 + 7 * static_cast<std::size_t>(n) + matrices() * n * n; }
    constexpr std::size_t tip() const { return common(); }
    constexpr std::size_t omega_jets() const { return tip() + 3 * static_cast<std::size_t>(n); }
    constexpr std::size_t segment(int s) const {
        return omega_jets() + 3 * static_cast<std::size_t>(n) + 12 * static_cast<std::size_t>(s) * n;
    }
    constexpr std::size_t joint(int j) const {  // j = 0: stage 3's
        return segment(stages) + static_cast<std::size_t>(j) * (1 + 3 * static_cast<std::size_t>(n));
    }
    constexpr std::size_t width() const { return joint(stages - 2); }
};
constexpr std::size_t kMaxStepWidth = StepLayout{kMaxModes, true, kMaxStages}.width();

// The step rows from one packed row of (BasisAtLength, LengthTerms)
// (length_table.h, pack_length_data): a linear map, so it also maps the
// rows' L2e-derivatives.
void step_rows(const double* full, const StepLayout& layout, double* out);
// StepTerms from step rows; every segment.
void unpack_step_terms(const double* rows, const StepLayout& layout, double L2e, StepTerms& t);
// Sizes t's vectors and matrices for the layout (no heap: fixed-size storage).
void size_step_terms(const StepLayout& layout, double L2e, StepTerms& t);
// The same from the direct evaluation (allocates; not on the tabulated step's path).
void step_terms_of(const BasisAtLength& basis, const LengthTerms& terms, Formulation f, StepTerms& t);

// The point terms at x from the jets of x's segment (point_terms of
// modal_basis.h, in the arithmetic its jets need and no more). x's
// segment (segment_of) must be filled.
void point_terms(const BeamSegments& b, const StepTerms& t, double x, PointTerms& p);

}  // namespace tb
