// What the step interpolates (step_terms.h) and the Newmark system built from
// it (modal_matrices.h, newmark_system) against the fields of the basis and
// the assembled M, C, K: the same numbers to rounding, for both formulations.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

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
        table.evaluate_step(L, all_segment_parts(kPaper.stages) | kTipPart, from_grid);
        for (const auto& [a, b] : {std::pair{&from_grid.A, &from_fields.A}, std::pair{&from_grid.K2, &from_fields.K2}})
            EXPECT_LT(relative(*a, *b), kRounding) << "L2e " << L;
        EXPECT_LT(relative(from_grid.C_matrix(), from_fields.C_matrix()), kRounding);
        for (const auto& [a, b] : {std::pair{&from_grid.UJ, &from_fields.UJ}, std::pair{&from_grid.UJ_LL, &from_fields.UJ_LL},
                                   std::pair{&from_grid.fb, &from_fields.fb}, std::pair{&from_grid.Ut_L, &from_fields.Ut_L}})
            EXPECT_LT(relative(*a, *b), kRounding) << "L2e " << L;
        // Each of the six relative to its largest entry along the beam: at the
        // free tip U'' is zero up to the rounding of terms the size of those at
        // the root, which either evaluation rounds its own way.
        const std::vector<double> xs = {0.0, 4.0, kPaper.L1, kPaper.L1 + 0.3 * L, kPaper.L1 + L};
        std::vector<PointTerms> old_terms, new_terms(xs.size());
        double scale[6] = {};
        for (std::size_t k = 0; k < xs.size(); ++k) {
            old_terms.push_back(point_terms(kPaper, basis, xs[k]));
            point_terms(kPaper, from_grid, xs[k], new_terms[k]);
            const PointTerms& o = old_terms.back();
            int j = 0;
            for (const Vec* v : {&o.U, &o.U_L, &o.U_LL, &o.Ux, &o.Ux_L, &o.Uxx})
                scale[j] = std::max(scale[j], v->cwiseAbs().maxCoeff()), ++j;
        }
        for (std::size_t k = 0; k < xs.size(); ++k) {
            const PointTerms &o = old_terms[k], &n = new_terms[k];
            int j = 0;
            for (const auto& [a, b] : {std::pair{&n.U, &o.U}, std::pair{&n.U_L, &o.U_L}, std::pair{&n.U_LL, &o.U_LL},
                                       std::pair{&n.Ux, &o.Ux}, std::pair{&n.Ux_L, &o.Ux_L}, std::pair{&n.Uxx, &o.Uxx}})
                EXPECT_LT((*a - *b).cwiseAbs().maxCoeff() / scale[j++], kRounding) << "L2e " << L << " x " << xs[k];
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
        table.evaluate_step(L, all_segment_parts(kPaper.stages) | kTipPart, t);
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

// A step reads the jets of the mass's segment alone and the outputs add the
// tip's values at the same L2e: the parts filled one after the other are the
// bits of one lookup of all, and a lookup at another L2e forgets them.
TEST_P(StepTermsTest, PartsFilledLaterAreTheBitsOfOneLookup) {
    const LengthTable table(kPaper, 10.7, 8, 0.5, 9.3, GetParam());
    ASSERT_TRUE(table.has_step_grid());
    const unsigned all = all_segment_parts(kPaper.stages) | kTipPart;
    StepTerms parts;
    for (double L : {0.77, 6.3, 9.3}) {
        StepTerms whole;
        table.evaluate_step(L, all, whole);
        table.evaluate_step(L, segment_part(1), parts);
        EXPECT_EQ(parts.parts, segment_part(1)) << "L2e " << L;
        table.evaluate_step(L, kTipPart, parts);
        table.evaluate_step(L, segment_part(0), parts);
        EXPECT_EQ(parts.parts, all) << "L2e " << L;
        for (const auto& [a, b] : {std::pair{&parts.Ut, &whole.Ut}, std::pair{&parts.Ut_L, &whole.Ut_L},
                                   std::pair{&parts.Ut_LL, &whole.Ut_LL}, std::pair{&parts.omega, &whole.omega},
                                   std::pair{&parts.UJ, &whole.UJ}, std::pair{&parts.fb, &whole.fb}})
            EXPECT_TRUE(*a == *b) << "L2e " << L;
        EXPECT_TRUE(parts.A == whole.A && parts.K2 == whole.K2) << "L2e " << L;
        EXPECT_TRUE(std::equal(parts.omega_jets, parts.omega_jets + 3 * 8, whole.omega_jets)) << "L2e " << L;
        for (int seg = 0; seg < 2; ++seg)
            EXPECT_TRUE(std::equal(parts.coef_jets[seg], parts.coef_jets[seg] + 12 * 8, whole.coef_jets[seg]))
                << "L2e " << L << " segment " << seg;
        table.evaluate_step(L - 0.1, segment_part(0), parts);
        EXPECT_EQ(parts.parts, segment_part(0)) << "L2e " << L;
        EXPECT_EQ(parts.L2e, L - 0.1);
    }
}

INSTANTIATE_TEST_SUITE_P(BothFormulations, StepTermsTest,
                         ::testing::Values(Formulation::consistent, Formulation::printed));

}  // namespace
}  // namespace tb
