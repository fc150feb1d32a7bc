// f1's secular equation and the bending solve of u_static against Eigen's
// dense generalized eigensolver and LDLT factorization.
#include <gtest/gtest.h>

#include <algorithm>

#include "fundamental_frequency.h"
#include "modal_basis.h"

namespace tb {
namespace {

const BeamSegments kSegments{10.7, 85.0, 3.5e7, 46.0, 3.5e7};

TEST(FundamentalFrequency, MatchesTheGeneralizedEigensolver) {
    for (int n : {1, 4, 8, 16})
        for (double L : {0.5, 4.0, 9.3})
            // At the root (no mass on the modes), inside both beams, at the joint and at the tip.
            for (double xP : {0.0, 2.0, 10.7, 10.7 + 0.5 * L, 10.7 + L}) {
                const BasisAtLength b = basis_at_length(kSegments, L, n);
                const LengthTerms t = length_terms(kSegments, 10.7, b);
                const Vec U = point_terms(kSegments, b, xP).U;
                for (double mP : {0.0, 400.0, 5000.0, 1e6}) {
                    Mat M = t.Mb;
                    M.noalias() += t.m_e * t.UJ * t.UJ.transpose() + mP * U * U.transpose();
                    const double dense = generalized_eigenvalues(t.Kb, M)[0];
                    // The symmetric eigensolver's error bound, eps ||K|| (times a small
                    // constant), relative to the lowest eigenvalue.
                    const double bound = 50.0 * 2.2e-16 * t.Kb.diagonal().maxCoeff() / dense;
                    const double w2 = lowest_eigenvalue(LoadedModes{t.Kb, M, t.UJ, t.m_e, U, mP});
                    EXPECT_NEAR(w2 / dense, 1.0, std::max(bound, 1e-13))
                        << "n " << n << " L2e " << L << " x_P " << xP << " m_P " << mP;
                }
            }
}

TEST(FundamentalFrequency, NoMassGivesTheBareFirstMode) {
    const BasisAtLength b = basis_at_length(kSegments, 4.0, 8);
    const LengthTerms t = length_terms(kSegments, 10.7, b);
    const Vec zero = Vec::Zero(8);
    const double w2 = lowest_eigenvalue(LoadedModes{t.Kb, t.Mb, zero, 0.0, zero, 0.0});
    EXPECT_NEAR(w2 / (t.omega[0] * t.omega[0]), 1.0, 1e-13);
}

TEST(BendingSolve, MatchesTheFactorization) {
    for (double L : {0.5, 4.0, 9.3}) {
        const BasisAtLength b = basis_at_length(kSegments, L, 8);
        const LengthTerms t = length_terms(kSegments, 10.7, b);
        const Vec F = -9.81 * (t.fb + t.m_e * t.UJ);
        const Vec exact = t.Kb.ldlt().solve(F);
        EXPECT_LE((solve_bending(t.Kb, F) - exact).norm(), 1e-14 * exact.norm()) << "L2e " << L;
    }
}

}  // namespace
}  // namespace tb

// docs/model.md#more-stages: f1 with every point mass (m_e at X_1, m_e,3 at X_2,
// m_P), against the dense solver, on the illustrative three-stage boom.
namespace tb {
namespace {

TEST(FundamentalFrequency, EveryPointMassOfThreeStages) {
    BeamSegments b{7.5, 85.0, 3.5e7, 55.0, 2.2e7};
    b.stages = 3;
    b.offset[0] = -0.5;
    b.rhoA_more[0] = 35.0;
    b.EI_more[0] = 1.3e7;
    b.L_more[0] = 6.9;
    for (int n : {4, 8, 16})
        for (double L : {1.0, 4.5, 6.5})
            for (double xP : {0.0, 2.0, 7.5, 7.5 + L, 7.5 + 2.0 * L - 0.5}) {
                const BasisAtLength basis = basis_at_length(b, L, n);
                const LengthTerms t = length_terms(b, 7.2, basis);
                const Vec U = point_terms(b, basis, xP).U;
                for (double mP : {0.0, 400.0, 1e5}) {
                    Mat M = t.Mb;
                    M.noalias() += t.m_e * t.UJ * t.UJ.transpose();
                    M.noalias() += t.m_e_more[0] * t.UK[0] * t.UK[0].transpose();
                    M.noalias() += mP * U * U.transpose();
                    const double dense = generalized_eigenvalues(t.Kb, M)[0];
                    const double bound = 50.0 * 2.2e-16 * t.Kb.diagonal().maxCoeff() / dense;
                    LoadedModes lm{t.Kb, M, t.UJ, t.m_e, U, mP};
                    lm.more = 1;
                    lm.UK[0] = &t.UK[0];
                    lm.m_more[0] = t.m_e_more[0];
                    EXPECT_NEAR(lowest_eigenvalue(lm) / dense, 1.0, std::max(bound, 1e-13))
                        << "n " << n << " L2e " << L << " x_P " << xP << " m_P " << mP;
                }
            }
    // Without m_P at the table's 16 m configuration: f1 = 1.7361 Hz
    // (docs/model.md#more-stages-figures), from 8 modes to 5e-5.
    const BasisAtLength basis = basis_at_length(b, 4.5, 8);
    const LengthTerms t = length_terms(b, 7.2, basis);
    const Vec zero = Vec::Zero(8);
    Mat M = t.Mb;
    M.noalias() += t.m_e * t.UJ * t.UJ.transpose();
    M.noalias() += t.m_e_more[0] * t.UK[0] * t.UK[0].transpose();
    LoadedModes lm{t.Kb, M, t.UJ, t.m_e, zero, 0.0};
    lm.more = 1;
    lm.UK[0] = &t.UK[0];
    lm.m_more[0] = t.m_e_more[0];
    EXPECT_NEAR(std::sqrt(lowest_eigenvalue(lm)) / (2.0 * std::acos(-1.0)) / 1.7361, 1.0, 5e-5);
}

}  // namespace
}  // namespace tb
