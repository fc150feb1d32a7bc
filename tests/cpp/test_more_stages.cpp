// The stepped basis of more than two stages (docs/model.md#more-stages): the
// three-stage boom's joint masses, frequencies and static sags of
// docs/model.md#more-stages-figures (a finite-element model of 80 or more
// elements, not this code), reached as the mode count grows; three equal
// stages fully extended are a uniform cantilever (closed forms of
// docs/model.md#reference-figures); a stage retracting to nothing leaves the
// two-stage boom with its hidden part as a tip mass; the L2e-derivatives of
// the modes along the synchronous path.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fundamental_frequency.h"
#include "length_table.h"
#include "modal_matrices.h"
#include "step_terms.h"
#include "modal_basis.h"
#include "parameters.h"
#include "stepped_modes.h"

namespace tb {
namespace {

const double kPi = std::acos(-1.0);
constexpr double kG = 9.81, kMassP = 400.0;

// docs/model.md#more-stages-figures: L = 7.5 / 7.2 / 6.9 m, rhoA = 85 / 55 / 35 kg/m,
// EI = 3.5e7 / 2.2e7 / 1.3e7 N m^2. Stage 3's exposed length is L2e + (L3e - L2e).
constexpr double kL2 = 7.2;
BeamSegments three_stage(double L2e, double L3e) {
    BeamSegments b{7.5, 85.0, 3.5e7, 55.0, 2.2e7};
    b.stages = 3;
    b.offset[0] = L3e - L2e;
    b.rhoA_more[0] = 35.0;
    b.EI_more[0] = 1.3e7;
    b.L_more[0] = 6.9;
    return b;
}

// A four-stage boom of different sections (not from a table: for the checks
// that hold on any boom).
BeamSegments four_stage() {
    BeamSegments b{6.0, 120.0, 6.0e7, 70.0, 3.0e7};
    b.stages = 4;
    b.offset = {-0.5, -1.2};
    b.rhoA_more = {45.0, 25.0};
    b.EI_more = {1.5e7, 6.0e6};
    b.L_more = {5.5, 5.0};
    return b;
}

// The boom at rest in one configuration: its modes and every point mass of
// docs/model.md#more-stages-equation (m_e at X_1, m_e,k at X_(k-1)).
struct Loaded {
    BasisAtLength basis;
    LengthTerms t;
    Mat M;  // I + sum of m U U^T over the joint masses
};

Loaded loaded(const BeamSegments& b, double L2e, int n) {
    Loaded r{basis_at_length(b, L2e, n), {}, {}};
    r.t = length_terms(b, kL2, r.basis);
    r.M = r.t.Mb;
    r.M.noalias() += r.t.m_e * r.t.UJ * r.t.UJ.transpose();
    for (int k = 3; k <= b.stages; ++k)
        r.M.noalias() += r.t.m_e_more[k - 3] * r.t.UK[k - 3] * r.t.UK[k - 3].transpose();
    return r;
}

std::vector<double> frequencies_hz(const Loaded& r, int count) {
    const Vec lambda = generalized_eigenvalues(r.t.Kb, r.M);
    std::vector<double> f;
    for (int i = 0; i < count; ++i) f.push_back(std::sqrt(lambda[i]) / (2.0 * kPi));
    return f;
}

// Downward tip sag [mm] under self-weight, the joint masses and (x_P >= 0) m_P.
double static_sag_mm(const BeamSegments& b, const Loaded& r, double xP) {
    Vec F = -kG * (r.t.fb + r.t.m_e * r.t.UJ);
    for (int k = 3; k <= b.stages; ++k) F += -kG * r.t.m_e_more[k - 3] * r.t.UK[k - 3];
    if (xP >= 0.0) F += -kG * kMassP * point_terms(b, r.basis, xP).U;
    return -1000.0 * r.t.Ut.dot(r.t.Kb.ldlt().solve(F));
}

struct Row {
    double L2e, L3e, me2, me3, f[4], sag[6];
};
const Row kRows[] = {
    {3.0, 2.5, 139.051, 107.017, {2.2947, 13.0315, 35.7288, 61.428}, {81.185, 83.950, 114.293, 126.964, 141.239, 167.607}},
    {4.5, 4.0, 109.271, 83.282, {1.7361, 8.6009, 22.9279, 41.3144}, {146.976, 150.414, 189.545, 216.220, 248.538, 316.246}},
    {6.0, 5.5, 58.114, 45.196, {1.3344, 6.3384, 16.1021, 32.6274}, {246.527, 250.637, 298.555, 345.452, 405.993, 543.291}},
    {6.7, 5.8, 26.126, 36.265, {1.2166, 5.8726, 14.7827, 29.7900}, {292.572, 296.907, 347.753, 404.920, 480.403, 642.705}},
};
// The sags' columns: no m_P, then m_P at 2 m, X_1, mid segment 2, X_2, the tip.
std::vector<double> sag_positions(const Row& r) {
    const double X1 = 7.5, X2 = X1 + r.L2e;
    return {-1.0, 2.0, X1, X1 + 0.5 * r.L2e, X2, X2 + r.L3e};
}

TEST(MoreStages, JointMassesAreTheTables) {
    for (const Row& row : kRows) {
        const BeamSegments b = three_stage(row.L2e, row.L3e);
        EXPECT_NEAR(overlap_mass(7.5, kL2, 55.0, row.L2e), row.me2, 5e-4) << "L2e " << row.L2e;
        EXPECT_NEAR(stage_joint_mass(b, 3, row.L2e), row.me3, 5e-4) << "L2e " << row.L2e;
        const LengthTerms t = length_terms(b, kL2, basis_at_length(b, row.L2e, 4));
        EXPECT_EQ(t.m_e_more[0], stage_joint_mass(b, 3, row.L2e));
    }
}

TEST(MoreStages, FrequenciesConvergeInModeCount) {
    for (const Row& row : kRows) {
        const BeamSegments b = three_stage(row.L2e, row.L3e);
        const std::vector<double> f4 = frequencies_hz(loaded(b, row.L2e, 4), 4);
        const std::vector<double> f8 = frequencies_hz(loaded(b, row.L2e, 8), 4);
        const std::vector<double> f16 = frequencies_hz(loaded(b, row.L2e, 16), 4);
        for (int i = 0; i < 4; ++i) {
            const double e4 = std::abs(f4[i] / row.f[i] - 1.0), e8 = std::abs(f8[i] / row.f[i] - 1.0);
            const double e16 = std::abs(f16[i] / row.f[i] - 1.0);
            // Rayleigh-Ritz: from above (to the table's rounding), closer with more modes.
            EXPECT_GE(f16[i], row.f[i] * (1.0 - 5e-5)) << "L2e " << row.L2e << " f" << i + 1;
            EXPECT_LE(f16[i], f8[i]);
            EXPECT_LE(f8[i], f4[i]);
            EXPECT_LE(e16, e8 + 5e-5);
            EXPECT_LE(e8, e4 + 5e-5);
            EXPECT_LT(e8, 2e-3) << "L2e " << row.L2e << " f" << i + 1;
            EXPECT_LT(e16, 2e-4) << "L2e " << row.L2e << " f" << i + 1;
        }
        // f1, f2 at the default 8 modes.
        EXPECT_LT(std::abs(f8[0] / row.f[0] - 1.0), 5e-5);
        EXPECT_LT(std::abs(f8[1] / row.f[1] - 1.0), 5e-4);
    }
}

TEST(MoreStages, StaticSagsConvergeInModeCount) {
    for (const Row& row : kRows) {
        const BeamSegments b = three_stage(row.L2e, row.L3e);
        const Loaded r4 = loaded(b, row.L2e, 4), r8 = loaded(b, row.L2e, 8), r16 = loaded(b, row.L2e, 16);
        const std::vector<double> xs = sag_positions(row);
        for (int c = 0; c < 6; ++c) {
            const double e4 = std::abs(static_sag_mm(b, r4, xs[c]) / row.sag[c] - 1.0);
            const double e8 = std::abs(static_sag_mm(b, r8, xs[c]) / row.sag[c] - 1.0);
            const double e16 = std::abs(static_sag_mm(b, r16, xs[c]) / row.sag[c] - 1.0);
            EXPECT_LT(e8, 1e-3) << "L2e " << row.L2e << " column " << c;
            EXPECT_LT(e16, 5e-5) << "L2e " << row.L2e << " column " << c;
            EXPECT_LE(e16, e4 + 5e-5);
        }
    }
}

// Three equal stages of L/3 each, fully extended (no hidden part: every
// m_e,k = 0), are one uniform cantilever (docs/model.md#reference-figures).
TEST(MoreStages, ThreeEqualStagesFullyExtendedAreAUniformCantilever) {
    const double rhoA = 30.0, EI = 4.0e6, l = 5.0, L = 3.0 * l;
    BeamSegments b{l, rhoA, EI, rhoA, EI};
    b.stages = 3;
    b.rhoA_more[0] = rhoA;
    b.EI_more[0] = EI;
    b.L_more[0] = l;
    const double betaL[] = {1.875104068711961, 4.694091132974175, 7.854757438237613, 10.99554073487547};
    const std::vector<double> w = eigen_roots(b, l, 4);
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(std::sqrt(w[i]) * std::pow(rhoA / EI, 0.25) * L / betaL[i], 1.0, 1e-6) << "mode " << i + 1;
    // Unit modal mass: |U(L)| = 2 / sqrt(rhoA L) for every mode of a uniform cantilever.
    for (const Mode& m : stepped_modes(b, l, 4))
        EXPECT_NEAR(std::abs(mode_value(b, l, m, L, 0)), 2.0 / std::sqrt(rhoA * L), 1e-12);
    // Self-weight q L^4 / (8 EI), and a point load P at a: P a^2 (3L - a) / (6 EI),
    // at the joints X_1, X_2, from 16 modes.
    const BasisAtLength basis = basis_at_length(b, l, 16);
    const LengthTerms t = length_terms(b, l, basis);
    EXPECT_EQ(t.m_e, 0.0);
    EXPECT_EQ(t.m_e_more[0], 0.0);
    const double q = rhoA * kG;
    const double self = -t.Ut.dot(t.Kb.ldlt().solve(Vec(-kG * t.fb)));
    EXPECT_NEAR(self / (q * std::pow(L, 4) / (8.0 * EI)), 1.0, 1e-6);
    for (double a : {l, 2.0 * l}) {
        const double P = 1000.0;
        const double sag = -t.Ut.dot(t.Kb.ldlt().solve(Vec(-P * point_terms(b, basis, a).U)));
        EXPECT_NEAR(sag / (P * a * a * (3.0 * L - a) / (6.0 * EI)), 1.0, 1e-4) << "a " << a;
    }
}

// Stage 3 retracting to nothing: its exposed part and its hidden part, lumped
// at X_2, become a tip mass on the two-stage boom of the same two first
// stages; the frequencies approach those continuously, about linearly in L3e.
// (Below a few millimetres the count of roots loses its sign to round-off:
// the short member's stiffness, EI / l^3, dwarfs the others.)
TEST(MoreStages, ARetractingThirdStageBecomesATipMass) {
    const double L2e = 5.0;
    const BeamSegments two{7.5, 85.0, 3.5e7, 55.0, 2.2e7};
    const BasisAtLength b2 = basis_at_length(two, L2e, 12);
    const LengthTerms t2 = length_terms(two, kL2, b2);
    double last = 1.0;
    for (double L3e : {0.2, 0.1, 0.05, 0.02, 0.01, 0.005}) {
        const BeamSegments b = three_stage(L2e, L3e);
        const Loaded r = loaded(b, L2e, 12);
        const double tip_mass = r.t.m_e_more[0] + 35.0 * L3e;
        Mat M = t2.Mb;
        M.noalias() += t2.m_e * t2.UJ * t2.UJ.transpose();
        M.noalias() += tip_mass * t2.Ut * t2.Ut.transpose();
        const Vec lambda2 = generalized_eigenvalues(t2.Kb, M);
        const std::vector<double> f3 = frequencies_hz(r, 4);
        double worst = 0.0;
        for (int i = 0; i < 4; ++i)
            worst = std::max(worst, std::abs(f3[i] / (std::sqrt(lambda2[i]) / (2.0 * kPi)) - 1.0));
        EXPECT_LT(worst, 0.7 * last) << "L3e " << L3e;  // closer at each shorter stage
        last = worst;
    }
    EXPECT_LT(last, 3e-5);  // measured 1.9e-5 at 5 mm: about linear in L3e
}

// The modes' L2e-derivatives along the synchronous path (every exposed length
// grows with L2e) against central differences of independent solves, at fixed
// x on each segment, along the moving tip and along the moving joint X_2.
TEST(MoreStages, DerivativesAlongTheSynchronousPath) {
    const double L2e = 4.5, h = 1e-3;
    const BeamSegments b = three_stage(L2e, 4.0);
    const int n = 8;
    const BasisAtLength at = basis_at_length(b, L2e, n);
    const BasisAtLength lo = basis_at_length(b, L2e - h, n), hi = basis_at_length(b, L2e + h, n);
    for (double x : {3.0, 7.5 + 0.3 * L2e, 7.5 + L2e + 2.0}) {  // segments 0, 1, 2
        const PointTerms p = point_terms(b, at, x), pl = point_terms(b, lo, x), ph = point_terms(b, hi, x);
        const double scale = p.U.cwiseAbs().maxCoeff();
        for (int i = 0; i < n; ++i) {
            EXPECT_NEAR(p.U_L[i], (ph.U[i] - pl.U[i]) / (2.0 * h), 1e-5 * scale) << "x " << x << " mode " << i;
            EXPECT_NEAR(p.U_LL[i], (ph.U[i] - 2.0 * p.U[i] + pl.U[i]) / (h * h), 2e-3 * scale) << "x " << x << " mode " << i;
        }
    }
    const LengthTerms t = length_terms(b, kL2, at), tl = length_terms(b, kL2, lo), th = length_terms(b, kL2, hi);
    const Vec* along[][4] = {{&t.Ut, &t.Ut_L, &tl.Ut, &th.Ut}, {&t.UK[0], &t.UK_L[0], &tl.UK[0], &th.UK[0]}};
    for (const auto& v : along) {
        const double scale = v[0]->cwiseAbs().maxCoeff();
        for (int i = 0; i < n; ++i)
            EXPECT_NEAR((*v[1])[i], ((*v[3])[i] - (*v[2])[i]) / (2.0 * h), 1e-5 * scale) << "mode " << i;
    }
}

// Orthonormality of the quadrature's M_b and K_b: the interface conditions at
// every joint hold (K_b = diag(omega^2) needs EI u'' and EI u''' continuous),
// for three and four stages of different sections.
TEST(MoreStages, ModesAreOrthonormalOnThreeAndFourStages) {
    const BeamSegments four = four_stage();
    for (const BeamSegments& b : {three_stage(4.5, 4.0), four}) {
        const int n = 12;
        const BasisAtLength basis = basis_at_length(b, 4.0, n);
        const LengthTerms t = length_terms(b, kL2, basis);
        Mat K = Mat::Zero(n, n);
        for (int i = 0; i < n; ++i) K(i, i) = t.omega[i] * t.omega[i];
        EXPECT_LT((t.Mb - Mat::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-10) << b.stages << " stages";
        EXPECT_LT((t.Kb - K).cwiseAbs().maxCoeff() / K(n - 1, n - 1), 1e-10) << b.stages << " stages";
        for (int i = 0; i + 1 < n; ++i) EXPECT_LT(t.omega[i], t.omega[i + 1]);
    }
}

// The table of three and four stages against direct evaluation: the
// assembled M, C, K and F (with the mass on every segment and the joint
// masses of stages 3 and 4) at random lengths, as test_table.cpp holds two.
TEST(MoreStages, TheTableMatchesDirectEvaluation) {
    // a_3 = X_2 - L3 + L3e = 2 L2e + 0.1 passes X_1 = 7.5 at L2e = 3.7: the
    // loads' panels end there (their integrals change pieces).
    const std::vector<double> breaks = hidden_start_crossings(three_stage(4.5, 4.0), kL2, 1.0, 6.5);
    ASSERT_EQ(breaks.size(), 1u);
    EXPECT_NEAR(breaks[0], 3.7, 1e-12);
    const BeamSegments four = four_stage();
    struct Boom { BeamSegments b; double L2, lo, hi; };
    for (const Boom& boom : {Boom{three_stage(4.5, 4.0), kL2, 1.0, 6.5}, Boom{four, 5.8, 1.7, 4.5}}) {
        // The default basis (docs/model.md#defaults): still on the Hermite grids.
        const int n = Parameters{}.n_modes;
        const LengthTable table(boom.b, boom.L2, n, boom.lo, boom.hi);
        EXPECT_TRUE(table.has_grid());
        EXPECT_TRUE(table.has_step_grid());
        EXPECT_TRUE(table.has_load_grid());
        double worst = 0.0, worst_loads = 0.0;
        for (int k = 0; k < 23; ++k) {
            const double L = boom.lo + (boom.hi - boom.lo) * std::fmod(0.137 + 0.618034 * k, 1.0);
            const BasisAtLength direct = basis_at_length(boom.b, L, n);
            const LengthTerms td = length_terms(boom.b, boom.L2, direct);
            BasisAtLength tabulated;
            LengthTerms tt;
            table.evaluate(L, tabulated, tt);
            worst = std::max(worst, length_data_deviation(boom.b, direct, td, tabulated, tt));
            // The loads' integrals, held as test_base_coupling.cpp holds two stages'.
            const LoadTerms ld = load_terms(boom.b, boom.L2, direct);
            LoadTerms lt;
            table.evaluate_loads(L, lt);
            const Vec* a[] = {&lt.P0, &lt.P1, &lt.T0x, &lt.T0x_L, &lt.T0xx, &lt.T1x, &lt.T1x_L, &lt.T1xx};
            const Vec* e[] = {&ld.P0, &ld.P1, &ld.T0x, &ld.T0x_L, &ld.T0xx, &ld.T1x, &ld.T1x_L, &ld.T1xx};
            for (int i = 0; i < 8; ++i)
                worst_loads = std::max(worst_loads, (*a[i] - *e[i]).cwiseAbs().maxCoeff() / e[i]->cwiseAbs().maxCoeff());
            // The joints' data itself.
            for (int j = 0; j + 2 < boom.b.stages; ++j) {
                EXPECT_NEAR(tt.m_e_more[j], td.m_e_more[j], 1e-8 * td.m_e_more[j]);
                EXPECT_LT((tt.UK[j] - td.UK[j]).cwiseAbs().maxCoeff(), 1e-8 * td.UK[j].cwiseAbs().maxCoeff());
                EXPECT_EQ(tt.X_more[j], td.X_more[j]);
            }
        }
        EXPECT_LT(worst, 1e-8) << boom.b.stages << " stages";
        EXPECT_LT(worst_loads, 1e-8) << boom.b.stages << " stages";
    }
}

// The step's own arithmetic (step_terms.h: the point terms from the
// coefficient jets of the mass's segment; Newmark's system from the factors)
// against the basis' jets and the assembled system, on every segment of
// three stages and with the joint mass of stage 3.
TEST(MoreStages, StepTermsMatchTheBasisOnEverySegment) {
    const double L2e = 4.5;
    const BeamSegments b = three_stage(L2e, 4.0);
    const int n = 8;
    const BasisAtLength basis = basis_at_length(b, L2e, n);
    const LengthTerms terms = length_terms(b, kL2, basis);
    StepTerms st;
    step_terms_of(basis, terms, Formulation::consistent, st);
    EXPECT_EQ(st.stages, 3);
    EXPECT_EQ(st.m_e_more[0], terms.m_e_more[0]);
    const LoadCase lc{400.0, 9.81, 0.01, Formulation::consistent, 7.5};
    const Motion mo{0.4, 0.7, 1.2, 0.3, BaseMotion{0.5, 0.02, 0.01, 0.0, 0.0}};
    for (double x : {3.0, 7.5, 7.5 + 0.3 * L2e, 7.5 + L2e, 7.5 + L2e + 2.0, 7.5 + 2.0 * L2e - 0.5}) {
        const PointTerms exact = point_terms(b, basis, x);
        PointTerms fast;
        point_terms(b, st, x, fast);
        EXPECT_EQ(fast.telescopic, exact.telescopic);
        const Vec* pairs[][2] = {{&exact.U, &fast.U}, {&exact.U_L, &fast.U_L}, {&exact.U_LL, &fast.U_LL},
                                 {&exact.Ux, &fast.Ux}, {&exact.Ux_L, &fast.Ux_L}, {&exact.Uxx, &fast.Uxx}};
        for (const auto& pr : pairs)
            EXPECT_LT((*pr[0] - *pr[1]).cwiseAbs().maxCoeff(), 1e-11 * std::max(1.0, pr[0]->cwiseAbs().maxCoeff()))
                << "x " << x;
        // Newmark's matrix and right-hand side from the factors against M + h/2 C + h^2/4 K
        // and F - C qd - K q of the assembled system.
        ModalSystem s;
        assemble_system(terms, exact, mo, lc, s);
        Vec q(n), qd(n);
        for (int i = 0; i < n; ++i) q[i] = 1e-3 * std::cos(1.0 + i), qd[i] = 1e-2 * std::sin(2.0 + i);
        const double h = 5e-4;
        Mat A;
        Vec rhs;
        newmark_system(st, fast, mo, lc, h, q, qd, A, rhs);
        const Mat A_ref = s.M + 0.5 * h * s.C + 0.25 * h * h * s.K;
        const Vec r_ref = s.F - s.C * qd - s.K * q;
        EXPECT_LT((A - A_ref).cwiseAbs().maxCoeff(), 1e-10 * A_ref.cwiseAbs().maxCoeff()) << "x " << x;
        EXPECT_LT((rhs - r_ref).cwiseAbs().maxCoeff(), 1e-10 * r_ref.cwiseAbs().maxCoeff()) << "x " << x;
        // M holds the joint mass of stage 3 at X_2: its share of the kinetic energy.
        Mat M;
        mass_matrix(st, fast, lc.m_P, M);
        EXPECT_LT((M - s.M).cwiseAbs().maxCoeff(), 1e-12 * s.M.cwiseAbs().maxCoeff());
        Mat M_ref = terms.Mb;
        M_ref.noalias() += terms.m_e * terms.UJ * terms.UJ.transpose();
        M_ref.noalias() += terms.m_e_more[0] * terms.UK[0] * terms.UK[0].transpose();
        M_ref.noalias() += lc.m_P * exact.U * exact.U.transpose();
        EXPECT_LT((s.M - M_ref).cwiseAbs().maxCoeff(), 1e-12 * M_ref.cwiseAbs().maxCoeff());
    }
}


// docs/model.md#more-stages-loads: the loads' integrals over the real mass
// distribution, every stage k over its whole [a_k, X_k] at its speed k - 1.
// The convective ones are integrals of derivatives in x, so they are the
// end values (U, U_L and U' are continuous along the boom); the local ones
// come from an independent composite Simpson rule over the mode shapes at
// points, cut at every joint and hidden start.
struct StageSpanOf { double rhoA, a, X, speed; };

std::vector<StageSpanOf> spans(const BeamSegments& b, double L2, double L2e) {
    std::vector<StageSpanOf> out;
    double X = b.L1;
    for (int k = 2; k <= b.stages; ++k) {
        const double Le = k == 2 ? L2e : L2e + b.offset[k - 3];
        const double L = k == 2 ? L2 : b.L_more[k - 3];
        const double rho = k == 2 ? b.rhoA2 : b.rhoA_more[k - 3];
        out.push_back({rho, X - L + Le, X + Le, k - 1.0});
        X += Le;
    }
    return out;
}

// int_lo^hi rho x^power U(x) dx by Simpson on pieces cut at the joints.
Vec simpson(const BeamSegments& b, const BasisAtLength& basis, double rho, double lo, double hi, int power) {
    std::vector<double> cuts{lo};
    for (int s = 1; s < b.stages; ++s) {
        const double X = segment_start(b, s, basis.L2e);
        if (X > lo && X < hi) cuts.push_back(X);
    }
    cuts.push_back(hi);
    Vec sum = Vec::Zero(static_cast<Eigen::Index>(basis.modes.size()));
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
        const int m = 400;  // intervals per piece (even)
        const double h = (cuts[c + 1] - cuts[c]) / m;
        for (int i = 0; i <= m; ++i) {
            // Nodes strictly inside a piece or at its ends, evaluated on its own segment.
            const double x = i == m ? cuts[c + 1] : cuts[c] + i * h;
            const double inside = i == 0 ? x + 1e-12 : (i == m ? x - 1e-12 : x);
            const PointTerms pt = point_terms(b, basis, inside);
            const double w = (i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            sum += (w * h / 3.0 * rho * std::pow(x, power)) * pt.U;
        }
    }
    return sum;
}

TEST(MoreStages, LoadIntegralsWeighEveryStageWhereItLies) {
    struct Boom { BeamSegments b; double L2, L2e; };
    for (const Boom& boom : {Boom{three_stage(4.5, 4.0), kL2, 4.5}, Boom{three_stage(3.0, 2.5), kL2, 3.0},
                             Boom{four_stage(), 5.8, 3.0}}) {
        const int n = 8;
        const BasisAtLength basis = basis_at_length(boom.b, boom.L2e, n);
        const LoadTerms ld = load_terms(boom.b, boom.L2, basis);
        Vec T0x = Vec::Zero(n), T0x_L = Vec::Zero(n), T0xx = Vec::Zero(n), T1x = Vec::Zero(n);
        Vec P0 = simpson(boom.b, basis, boom.b.rhoA1, 0.0, boom.b.L1, 0);
        Vec P1 = simpson(boom.b, basis, boom.b.rhoA1, 0.0, boom.b.L1, 1);
        for (const StageSpanOf& s : spans(boom.b, boom.L2, boom.L2e)) {
            const PointTerms end = point_terms(boom.b, basis, s.X), start = point_terms(boom.b, basis, s.a);
            T0x += s.speed * s.rhoA * (end.U - start.U);
            T0x_L += s.speed * s.rhoA * (end.U_L - start.U_L);
            T0xx += s.speed * s.speed * s.rhoA * (end.Ux - start.Ux);
            // int x U' = [x U] - int U
            const Vec intU = simpson(boom.b, basis, s.rhoA, s.a, s.X, 0);
            T1x += s.speed * (s.rhoA * (s.X * end.U - s.a * start.U) - intU);
            P0 += intU;
            P1 += simpson(boom.b, basis, s.rhoA, s.a, s.X, 1);
        }
        auto rel = [](const Vec& x, const Vec& y) { return (x - y).cwiseAbs().maxCoeff() / y.cwiseAbs().maxCoeff(); };
        EXPECT_LT(rel(ld.T0x, T0x), 1e-9) << boom.b.stages;
        EXPECT_LT(rel(ld.T0x_L, T0x_L), 1e-7) << boom.b.stages;
        EXPECT_LT(rel(ld.T0xx, T0xx), 1e-9) << boom.b.stages;
        EXPECT_LT(rel(ld.T1x, T1x), 1e-8) << boom.b.stages;
        EXPECT_LT(rel(ld.P0, P0), 1e-8) << boom.b.stages;
        EXPECT_LT(rel(ld.P1, P1), 1e-8) << boom.b.stages;
    }
}

}  // namespace
}  // namespace tb
