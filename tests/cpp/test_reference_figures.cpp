// The figures of docs/model.md#reference-figures (a fine finite-element model, not the
// FMU): frequencies with m_e and static tip sags with m_P, reached as the mode
// count grows.
#include <gtest/gtest.h>

#include <cmath>

#include "fundamental_frequency.h"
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
    const Vec lambda = generalized_eigenvalues(t.Kb, M);
    std::vector<double> f;
    for (int i = 0; i < 4; ++i) f.push_back(std::sqrt(lambda[i]) / (2.0 * kPi));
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
    // The modal series of a distributed load converges like n^-4, that of a
    // point load only like n^-3; for the tip load the test checks that order
    // and that the limit it extrapolates to is the closed form to 1e-6.
    const BeamSegments u{4.0, 10.0, 2.0e5, 10.0, 2.0e5};
    const double L = 7.0, q = 10.0 * 9.81, P = 50.0 * 9.81, EI = 2.0e5;
    auto sags = [&](int n, double a, double& self, double& point) {
        const BasisAtLength b = basis_at_length(u, 3.0, n);
        const LengthTerms t = length_terms(u, 10.0, b);  // L2 only sets m_e, unused here
        self = -t.Ut.dot(t.Kb.ldlt().solve(Vec(-9.81 * t.fb)));
        point = -t.Ut.dot(t.Kb.ldlt().solve(Vec(-P * point_terms(u, b, a).U)));
    };
    double self16, tip8, tip16, inner16, unused;
    sags(16, L, self16, tip16);
    sags(8, L, unused, tip8);
    sags(16, 5.5, unused, inner16);
    EXPECT_NEAR(self16 / (q * std::pow(L, 4) / (8.0 * EI)), 1.0, 1e-6);
    const double tip_ref = P * L * L * (2.0 * L) / (6.0 * EI);
    const double ratio = (tip8 - tip_ref) / (tip16 - tip_ref);
    EXPECT_NEAR(ratio, 8.0, 0.5);  // order 3
    const double extrapolated = tip16 + (tip16 - tip8) / 7.0;  // Richardson, p = 3
    EXPECT_NEAR(extrapolated / tip_ref, 1.0, 1e-6);
    // An inner load, by the same n^-3 law (the tip constant, 0.04 / n^3).
    const double inner_ref = P * 5.5 * 5.5 * (3.0 * L - 5.5) / (6.0 * EI);
    EXPECT_LT(std::abs(inner16 / inner_ref - 1.0), 0.04 / std::pow(16.0, 3));
}

}  // namespace
}  // namespace tb
