// f1 by inverse iteration against Eigen's generalized eigensolver.
#include <gtest/gtest.h>

#include <algorithm>

#include "fundamental_frequency.h"
#include "modal_basis.h"

namespace tb {
namespace {

TEST(FundamentalFrequency, MatchesTheGeneralizedEigensolver) {
    const BeamSegments seg{10.7, 85.0, 3.5e7, 46.0, 3.5e7};
    for (int n : {1, 4, 8, 16})
        for (double L : {0.5, 4.0, 9.3})
            for (double xP : {0.0, 2.0, 10.7, 10.7 + L}) {
                const BasisAtLength b = basis_at_length(seg, L, n);
                const LengthTerms t = length_terms(seg, 10.7, b);
                const Vec U = point_terms(seg, b, xP).U;
                for (double mP : {0.0, 400.0, 5000.0}) {
                    Mat M = t.Mb;
                    M.noalias() += t.m_e * t.UJ * t.UJ.transpose() + mP * U * U.transpose();
                    Eigen::GeneralizedSelfAdjointEigenSolver<Mat> ges(t.Kb, M, Eigen::EigenvaluesOnly);
                    // The symmetric eigensolver's error bound, eps ||K|| (times a small
                    // constant), relative to the lowest eigenvalue.
                    const double bound = 50.0 * 2.2e-16 * t.Kb.diagonal().maxCoeff() / ges.eigenvalues()[0];
                    EXPECT_NEAR(lowest_eigenvalue(t.Kb, M) / ges.eigenvalues()[0], 1.0, std::max(bound, 1e-13))
                        << "n " << n << " L2e " << L << " x_P " << xP << " m_P " << mP;
                }
            }
}

}  // namespace
}  // namespace tb
