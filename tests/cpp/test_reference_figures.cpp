// The figures of MODEL.md section 8 (a fine finite-element model, not the
// FMU): frequencies with m_e and static tip sags with m_P, reached as the mode
// count grows.
#include <gtest/gtest.h>

#include <cmath>

#include "modal_basis.h"

namespace tb {
namespace {

const BeamSegments kPaper{10.7, 85.0, 3.5e7, 46.0, 3.5e7};
const double kPi = std::acos(-1.0);

std::vector<double> frequencies_hz(double tip, int n) {
    const BasisAtLength b = basis_at_length(kPaper, tip - 10.7, n);
    const LengthTerms t = length_terms(kPaper, 10.7, b);
    Mat M = t.Mb;
    M.noalias() += t.m_e * t.UJ * t.UJ.transpose();
    Eigen::GeneralizedSelfAdjointEigenSolver<Mat> ges(t.Kb, M, Eigen::EigenvaluesOnly);
    std::vector<double> f;
    for (int i = 0; i < 4; ++i) f.push_back(std::sqrt(ges.eigenvalues()[i]) / (2.0 * kPi));
    return f;
}

// Downward tip sag [mm] under self-weight, m_e and (x_P >= 0) a 400 kg mass.
double static_sag_mm(double tip, double xP, int n) {
    const BasisAtLength b = basis_at_length(kPaper, tip - 10.7, n);
    const LengthTerms t = length_terms(kPaper, 10.7, b);
    Vec F = -9.81 * (t.fb + t.m_e * t.UJ);
    if (xP >= 0.0) F += -9.81 * 400.0 * point_terms(kPaper, b, xP).U;
    return -1000.0 * t.Ut.dot(t.Kb.ldlt().solve(F));
}

struct FreqRow { double tip, me, f[4]; };
const FreqRow kFreq[] = {{15.5, 164.85, {1.6623, 10.2131, 26.0866, 53.6365}},
                         {17.0, 141.74, {1.4787, 8.3435, 22.6036, 47.5870}},
                         {19.0, 91.98, {1.2619, 6.7346, 19.5417, 38.0985}},
                         {20.0, 58.10, {1.1655, 6.2133, 18.1308, 34.3024}}};

TEST(ReferenceFigures, OverlapMass) {
    for (const FreqRow& r : kFreq) EXPECT_NEAR(overlap_mass(10.7, 10.7, 46.0, r.tip - 10.7), r.me, 0.005);
}

TEST(ReferenceFigures, FrequenciesConvergeInModeCount) {
    for (const FreqRow& r : kFreq) {
        const std::vector<double> f4 = frequencies_hz(r.tip, 4), f8 = frequencies_hz(r.tip, 8);
        const std::vector<double> f16 = frequencies_hz(r.tip, 16);
        for (int i = 0; i < 4; ++i) {
            const double e4 = std::abs(f4[i] / r.f[i] - 1.0), e8 = std::abs(f8[i] / r.f[i] - 1.0);
            const double e16 = std::abs(f16[i] / r.f[i] - 1.0);
            // Rayleigh-Ritz: from above, closer with more modes.
            EXPECT_GE(f8[i], r.f[i] * (1.0 - 5e-5));
            EXPECT_LE(e16, e8 + 5e-5);
            EXPECT_LE(e8, e4 + 5e-5);
            EXPECT_LT(e8, 1e-3) << "tip " << r.tip << " f" << i + 1;  // 0.1 % at 8 modes
            EXPECT_LT(e16, 2e-4) << "tip " << r.tip << " f" << i + 1;
        }
        // f1, f2 already at the default 6 modes.
        const std::vector<double> f6 = frequencies_hz(r.tip, 6);
        EXPECT_LT(std::abs(f6[0] / r.f[0] - 1.0), 1e-4);
        EXPECT_LT(std::abs(f6[1] / r.f[1] - 1.0), 1e-3);
    }
}

TEST(ReferenceFigures, StaticSagsConvergeInModeCount) {
    const double xs[] = {-1.0, 2.0, 5.0, 10.7, 13.7, 15.5};
    const double tips[] = {15.5, 19.0, 20.0};
    const double sag[3][6] = {{153.211, 156.537, 172.598, 229.799, 268.245, 292.378},
                              {269.244, 273.354, 293.535, 368.294, 421.102, 455.547},
                              {311.849, 316.184, 337.542, 417.317, 474.228, 511.620}};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 6; ++c) {
            const double e4 = std::abs(static_sag_mm(tips[r], xs[c], 4) / sag[r][c] - 1.0);
            const double e6 = std::abs(static_sag_mm(tips[r], xs[c], 6) / sag[r][c] - 1.0);
            const double e16 = std::abs(static_sag_mm(tips[r], xs[c], 16) / sag[r][c] - 1.0);
            EXPECT_LT(e6, 1e-3) << "tip " << tips[r] << " x_P " << xs[c];  // 0.1 % at the default 6 modes
            EXPECT_LT(e16, 5e-5) << "tip " << tips[r] << " x_P " << xs[c];
            EXPECT_LT(e16, e4 + 1e-5);
        }
}

TEST(ReferenceFigures, UniformCantileverStaticSags) {
    // Self-weight: q L^4 / (8 EI); point load P at a: P a^2 (3L - a) / (6 EI).
    // The modal series of a distributed load converges like n^-4, of a point load like n^-3.
    const BeamSegments u{4.0, 10.0, 2.0e5, 10.0, 2.0e5};
    const double L = 7.0, q = 10.0 * 9.81, P = 50.0 * 9.81, a = 5.5;
    for (int n : {8, 16}) {
        const BasisAtLength b = basis_at_length(u, 3.0, n);
        const LengthTerms t = length_terms(u, 10.0, b);  // L2 irrelevant here
        const double self = -t.Ut.dot(t.Kb.ldlt().solve(Vec(-9.81 * t.fb)));
        const double point = -t.Ut.dot(t.Kb.ldlt().solve(Vec(-P * point_terms(u, b, a).U)));
        const double self_ref = q * std::pow(L, 4) / (8.0 * 2.0e5), point_ref = P * a * a * (3 * L - a) / (6 * 2.0e5);
        EXPECT_LT(std::abs(self / self_ref - 1.0), n == 16 ? 1e-6 : 2e-5) << n;
        EXPECT_LT(std::abs(point / point_ref - 1.0), n == 16 ? 5e-5 : 3e-4) << n;
    }
}

}  // namespace
}  // namespace tb
