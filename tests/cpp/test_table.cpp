// The L2e table (parameter tabulate) against direct evaluation.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "beam_model.h"
#include "length_table.h"
#include "modal_matrices.h"

namespace tb {
namespace {

const BeamSegments kPaper{10.7, 85.0, 3.5e7, 46.0, 3.5e7};

double relative(const Mat& a, const Mat& b) { return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff(); }

// Worst relative deviation of the systems assembled from the table from those
// assembled by direct evaluation, over random lengths and mass positions.
double worst_table_deviation(const BeamSegments& seg, double L2, double lo, double hi, int n, int points,
                             unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> length(lo, hi), position(0.0, 1.0);
    const LengthTable table(seg, L2, n, lo, hi);
    double worst = 0.0;
    for (int k = 0; k < points; ++k) {
        const double L = length(rng), xP = position(rng) * (seg.L1 + L);
        const BasisAtLength direct = basis_at_length(seg, L, n);
        BasisAtLength bt;
        LengthTerms tt;
        table.evaluate(L, bt, tt);
        const LoadCase lc{400.0, 9.81, 0.0, Formulation::consistent};
        const Motion mo{0.5, 0.3, 2.0, -0.4, BaseMotion{}};  // paper speeds, non-zero accelerations
        ModalSystem sd, st;
        assemble_system(length_terms(seg, L2, direct), point_terms(seg, direct, xP), mo, lc, sd);
        assemble_system(tt, point_terms(seg, bt, xP), mo, lc, st);
        worst = std::max({worst, relative(st.M, sd.M), relative(st.C, sd.C), relative(st.K, sd.K),
                          (st.F - sd.F).cwiseAbs().maxCoeff() / sd.F.cwiseAbs().maxCoeff()});
    }
    return worst;
}

TEST(LengthTable, AssembledMatricesMatchDirectEvaluation) {
    // The table's target: under 1e-8 relative over the whole range, at random L2e. Every
    // mode count takes another path: a Hermite grid (<= 8 modes on the paper's
    // boom) or the panels themselves (more modes: the grid would not fit).
    for (int n : {4, 6, 8, 12, 16})
        EXPECT_LT(worst_table_deviation(kPaper, 10.7, 0.5, 9.3, n, 30, 20261213 + n), 1e-8) << "n " << n;
}

TEST(LengthTable, UpToTenModesStepOnGridsWithinTheMemoryCap) {
    // So that the test above covers both paths, and the step-cost target (2 us
    // at 8 modes) and the defaults (9 modes, docs/model.md#defaults) are met
    // on the Hermite grids, not the slower panels; the loads too.
    for (int n : {4, 6, 8, 9, 10}) {
        const LengthTable table(kPaper, 10.7, n, 0.5, 9.3);
        EXPECT_TRUE(table.has_grid()) << "n " << n;
        EXPECT_TRUE(table.has_step_grid()) << "n " << n;
        EXPECT_TRUE(table.has_load_grid()) << "n " << n;
        EXPECT_LE(table.grid_bytes(), LengthTable::kMaxGridBytes) << "n " << n;
        EXPECT_LT(table.grid_error(), LengthTable::kGridTolerance) << "n " << n;
        // Finer where the modes change fastest, at short extension.
        EXPECT_LT(table.finest_spacing(), 0.5 * table.coarsest_spacing()) << "n " << n;
    }
    EXPECT_FALSE(LengthTable(kPaper, 10.7, 16, 0.5, 9.3).has_grid());
}

TEST(LengthTable, AnotherBoomMatchesDirectEvaluationToo) {
    // A shorter, stiffer constant beam with a lighter, softer telescopic one
    // (wavenumber ratio 1.7): the panel widths and the grid spacing adapt.
    const BeamSegments other{6.0, 150.0, 9.0e7, 30.0, 1.2e7};
    for (int n : {3, 8, 12})
        EXPECT_LT(worst_table_deviation(other, 7.0, 0.3, 7.0, n, 30, 7 + n), 1e-8) << "n " << n;
    // Stiffer still (wavenumber ratio 3.2): with 12 modes the modes veer
    // within millimetres at short extension and the table needs 2 cm panels
    // there (it was off by 9e-6 with a 5 cm floor on the panel width).
    const BeamSegments stiff{5.2, 171.0, 7.0e8, 37.0, 1.5e6};
    EXPECT_LT(worst_table_deviation(stiff, 4.85, 0.3, 4.85, 12, 30, 1), 1e-8);
}

TEST(LengthTable, VeeringWithinMillimetresIsResolved) {
    // Wavenumber ratio 16.5 (a very soft telescopic beam): with 12 modes the
    // modes veer within millimetres near L2e = 0.32 m and the table needs
    // 5 mm panels there (a 1 cm floor left 1.7e-8). Scanned every 3.7 mm
    // over the short end, against the direct basis, whose own panel narrows
    // there (BasisDerivatives.DirectPanelNarrowsWhereTheModesVeer).
    const BeamSegments soft{7.6, 155.0, 5.3e7, 94.0, 4.4e2};
    const LengthTable table(soft, 4.5, 12, 0.3, 4.5);
    EXPECT_LE(table.estimated_error(), LengthTable::kTolerance);
    double worst = 0.0;
    for (double L = 0.3; L < 0.6; L += 0.0037) {
        BasisAtLength bt;
        LengthTerms tt;
        table.evaluate(L, bt, tt);
        const BasisAtLength direct = basis_at_length(soft, L, 12);
        worst = std::max(worst, length_data_deviation(soft, direct, length_terms(soft, 4.5, direct), bt, tt));
    }
    EXPECT_LT(worst, 1e-8);
}

TEST(LengthTable, ErrorEstimateCoversTheTrueError) {
    // The panels are chosen by an estimate built from their last Chebyshev
    // coefficients, never by direct evaluation: on panels of every width it
    // must not fall below the true deviation (direct evaluation at points
    // across the panel) wherever truncation, not round-off, dominates.
    int judged = 0;
    for (int n : {8, 12}) {
        LengthTable table(kPaper, 10.7, n, 0.5, 9.3);
        EXPECT_LE(table.estimated_error(), LengthTable::kTolerance);
        for (double w : {2.0, 1.0, 0.5})
            for (double lo = 0.5; lo + w <= 9.3; lo += 1.1 * w) {
                const double hi = lo + w;
                const std::vector<double> samples = table.sample_panel(lo, hi);
                const double estimate = table.estimate_error(samples, lo, hi);
                double truth = 0.0;
                for (double s : {-0.9, -0.45, 0.05, 0.55, 0.95}) {
                    const double L = 0.5 * (lo + hi) + 0.5 * (hi - lo) * s;
                    const BasisAtLength direct = basis_at_length(kPaper, L, n);
                    BasisAtLength bp;
                    LengthTerms tp;
                    table.evaluate_panel_samples(samples, lo, hi, L, bp, tp);
                    truth = std::max(truth,
                                     length_data_deviation(kPaper, direct, length_terms(kPaper, 10.7, direct), bp, tp));
                }
                // Where the reference itself is uncertain (its 1 cm derivative
                // panel agrees with a 5 mm one to 1.1e-10), nothing is judged.
                if (truth < 5e-10) continue;
                ++judged;
                EXPECT_GT(estimate, 0.5 * truth) << "n " << n << " panel [" << lo << ", " << hi << "]";
                EXPECT_LT(estimate, 30.0 * truth) << "n " << n << " panel [" << lo << ", " << hi << "] (too pessimistic)";
            }
    }
    EXPECT_GE(judged, 8);
}

TEST(LengthTable, SameTipHistoryAsDirectPath) {
    // MOTB-PFM-2 (docs/model.md#table-1): mass crosses onto the extending telescopic beam.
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
