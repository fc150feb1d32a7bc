// The L2e table (parameter tabulate, issue 5) against direct evaluation.
#include <gtest/gtest.h>

#include <random>

#include "beam_model.h"
#include "length_table.h"
#include "modal_matrices.h"

namespace tb {
namespace {

const BeamSegments kPaper{10.7, 85.0, 3.5e7, 46.0, 3.5e7};

double relative(const Mat& a, const Mat& b) { return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff(); }

TEST(LengthTable, AssembledMatricesMatchDirectEvaluation) {
    std::mt19937 rng(20261213);
    std::uniform_real_distribution<double> length(0.5, 9.3), position(0.0, 1.0);
    for (int n : {4, 8, 12}) {
        const LengthTable table(kPaper, 10.7, n, 0.5, 9.3);
        for (int k = 0; k < 8; ++k) {
            const double L = length(rng), xP = position(rng) * (10.7 + L);
            const BasisAtLength direct = basis_at_length(kPaper, L, n);
            BasisAtLength bt;
            LengthTerms tt;
            table.evaluate(L, bt, tt);
            const LoadCase lc{400.0, 9.81, 0.0, Formulation::consistent};
            const Motion mo{0.5, 0.3, 2.0, -0.4};  // paper speeds, non-zero accelerations
            ModalSystem sd, st;
            assemble_system(length_terms(kPaper, 10.7, direct), point_terms(kPaper, direct, xP), mo, lc, sd);
            assemble_system(tt, point_terms(kPaper, bt, xP), mo, lc, st);
            EXPECT_LT(relative(st.M, sd.M), 1e-8) << "n " << n << " L2e " << L;
            EXPECT_LT(relative(st.C, sd.C), 1e-8) << "n " << n << " L2e " << L;
            EXPECT_LT(relative(st.K, sd.K), 1e-8) << "n " << n << " L2e " << L;
            EXPECT_LT((st.F - sd.F).cwiseAbs().maxCoeff() / sd.F.cwiseAbs().maxCoeff(), 1e-8);
        }
    }
}

TEST(LengthTable, SameTipHistoryAsDirectPath) {
    // MOTB-PFM-2 (MODEL.md section 7): mass crosses onto the extending telescopic beam.
    Parameters p;
    p.L2e0 = 17.0 - 10.7;
    p.xP0 = 10.7;
    DriveInputs in;
    in.v_P = 1.5;
    in.v_B = 0.5;
    p.tabulate = true;
    BeamModel tab(p, in);
    p.tabulate = false;
    BeamModel direct(p, in);
    for (int k = 0; k < 30; ++k) {
        tab.advance(0.05, in);
        direct.advance(0.05, in);
        EXPECT_NEAR(tab.outputs().u_tip, direct.outputs().u_tip, 1e-9) << "t " << tab.time();
    }
}

}  // namespace
}  // namespace tb
