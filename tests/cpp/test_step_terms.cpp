// What the step interpolates (step_terms.h) and the Newmark system built from
// it (modal_matrices.h, newmark_system) against the fields of the basis and
// the assembled M, C, K: the same numbers to rounding, for both formulations.
#include <gtest/gtest.h>

#include <algorithm>

#include "length_table.h"
#include "modal_matrices.h"
#include "step_terms.h"

namespace tb {
namespace {

const BeamSegments kPaper{10.7, 85.0, 3.5e7, 46.0, 3.5e7};
constexpr double kRounding = 1e-13;  // relative to each quantity's largest entry

template <class A, class B>
double relative(const A& a, const B& b) {
    const double scale = b.cwiseAbs().maxCoeff();
    return scale > 0.0 ? (a - b).cwiseAbs().maxCoeff() / scale : (a - b).cwiseAbs().maxCoeff();
}

class StepTermsTest : public ::testing::TestWithParam<Formulation> {};

// The step rows' grid against the step rows of the full grid, and the point
// terms from them against modal_basis.h's from the basis.
TEST_P(StepTermsTest, StepRowsAreTheFieldsCombined) {
    const Formulation f = GetParam();
    const LengthTable table(kPaper, 10.7, 8, 0.5, 9.3, f);
    ASSERT_TRUE(table.has_step_grid());
    for (double L : {0.5, 0.77, 3.1, 6.3, 8.95, 9.3}) {
        BasisAtLength basis;
        LengthTerms terms;
        table.evaluate(L, basis, terms);
        StepTerms from_fields, from_grid;
        step_terms_of(basis, terms, f, from_fields);
        table.evaluate_step(L, false, true, from_grid);
        for (const auto& [a, b] : {std::pair{&from_grid.A, &from_fields.A}, std::pair{&from_grid.K2, &from_fields.K2}})
            EXPECT_LT(relative(*a, *b), kRounding) << "L2e " << L;
        EXPECT_LT(relative(from_grid.C_matrix(), from_fields.C_matrix()), kRounding);
        for (const auto& [a, b] : {std::pair{&from_grid.UJ, &from_fields.UJ}, std::pair{&from_grid.UJ_LL, &from_fields.UJ_LL},
                                   std::pair{&from_grid.fb, &from_fields.fb}, std::pair{&from_grid.Ut_L, &from_fields.Ut_L}})
            EXPECT_LT(relative(*a, *b), kRounding) << "L2e " << L;
        for (double x : {0.0, 4.0, kPaper.L1, kPaper.L1 + 0.3 * L, kPaper.L1 + L}) {
            const PointTerms old_terms = point_terms(kPaper, basis, x);
            PointTerms new_terms;
            point_terms(kPaper, from_grid, x, new_terms);
            for (const auto& [a, b] : {std::pair{&new_terms.U, &old_terms.U}, std::pair{&new_terms.U_L, &old_terms.U_L},
                                       std::pair{&new_terms.U_LL, &old_terms.U_LL}, std::pair{&new_terms.Ux, &old_terms.Ux},
                                       std::pair{&new_terms.Ux_L, &old_terms.Ux_L}, std::pair{&new_terms.Uxx, &old_terms.Uxx}})
                EXPECT_LT(relative(*a, *b), kRounding) << "L2e " << L << " x " << x;
        }
    }
}

// M + h/2 C + h^2/4 K and F - C qd - K q from the factors against the same
// from the assembled system, with damping, the base moving and the drives
// accelerating.
TEST_P(StepTermsTest, NewmarkSystemIsTheAssembledOne) {
    const Formulation f = GetParam();
    const LengthTable table(kPaper, 10.7, 8, 0.5, 9.3, f);
    const LoadCase lc{400.0, 9.81, 0.03, f, kPaper.L1};
    const double h = 5e-4;
    for (double L : {1.2, 6.3}) {
        StepTerms t;
        table.evaluate_step(L, false, true, t);
        for (double x : {3.0, kPaper.L1 + 0.5 * L}) {
            PointTerms p;
            point_terms(kPaper, t, x, p);
            const Motion mo{0.5, -0.7, 1.5 + (x > kPaper.L1 ? 0.5 : 0.0), 0.4, BaseMotion{0.8, 0.05, -0.3, 0.2, 0.1}};
            ModalSystem s;
            assemble_system(t, p, mo, lc, s);
            Vec q(8), qd(8);
            for (int i = 0; i < 8; ++i) {
                q[i] = 1e-3 * (i + 1) * (i % 2 ? -1.0 : 1.0);
                qd[i] = 2e-2 / (i + 1);
            }
            const Mat A_assembled = s.M + (0.5 * h) * s.C + (0.25 * h * h) * s.K;
            const Vec rhs_assembled = s.F - s.C * qd - s.K * q;
            Mat A;
            Vec rhs;
            newmark_system(t, p, mo, lc, h, q, qd, A, rhs);
            EXPECT_LT(relative(A, A_assembled), kRounding) << "L2e " << L << " x " << x;
            EXPECT_LT(relative(rhs, rhs_assembled), kRounding) << "L2e " << L << " x " << x;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(BothFormulations, StepTermsTest,
                         ::testing::Values(Formulation::consistent, Formulation::printed));

}  // namespace
}  // namespace tb
