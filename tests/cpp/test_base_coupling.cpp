// The base's motion in and the loads on the base out (docs/model.md#base-coupling),
// held against numbers from outside the load code: the momentum balance of
// the state history, closed forms of the uniform cantilever, and direct
// evaluation for the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "beam_model.h"
#include "length_table.h"
#include "modal_basis.h"
#include "modal_matrices.h"

namespace tb {
namespace {

const BeamSegments kPaper{10.7, 85.0, 3.5e7, 46.0, 3.5e7};

double relative(const Vec& approx, const Vec& exact) {
    return (approx - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
}

TEST(BaseCoupling, TableHoldsTheLoadIntegralsAndTheBaseTermsOfF) {
    // The panels are chosen on the system with the base at rest; the new
    // columns ride on them and must still match direct evaluation to the
    // 1e-8 the table holds for M, C, K and F.
    for (int n : {4, 8, 12}) {
        const LengthTable table(kPaper, 10.7, n, 0.5, 9.3);
        std::mt19937 rng(20261215 + n);
        std::uniform_real_distribution<double> length(0.5, 9.3), position(0.0, 1.0);
        double worst_loads = 0.0, worst_LL = 0.0, worst_F = 0.0;
        for (int k = 0; k < 20; ++k) {
            const double L = length(rng), xP = position(rng) * (kPaper.L1 + L);
            const BasisAtLength direct = basis_at_length(kPaper, L, n);
            const LoadTerms ld = load_terms(kPaper, 10.7, direct);
            LoadTerms lt;
            table.evaluate_loads(L, lt);
            const Vec* a[] = {&lt.P0, &lt.P0_L, &lt.P0_LL, &lt.P1, &lt.P1_L, &lt.P1_LL,
                              &lt.T0x, &lt.T0x_L, &lt.T0xx, &lt.T1x, &lt.T1x_L, &lt.T1xx};
            const Vec* b[] = {&ld.P0, &ld.P0_L, &ld.P0_LL, &ld.P1, &ld.P1_L, &ld.P1_LL,
                              &ld.T0x, &ld.T0x_L, &ld.T0xx, &ld.T1x, &ld.T1x_L, &ld.T1xx};
            for (int i = 0; i < kLoadVectors; ++i) {
                const bool second_derivative = i == 2 || i == 5;  // P0_LL, P1_LL
                (second_derivative ? worst_LL : worst_loads) = std::max(second_derivative ? worst_LL : worst_loads,
                                                                        relative(*a[i], *b[i]));
            }
            BasisAtLength bt;
            LengthTerms tt;
            table.evaluate(L, bt, tt);
            const LoadCase lc{400.0, 9.81, 0.0, Formulation::consistent, kPaper.L1};
            const Motion mo{0.5, 0.3, 2.0, -0.4, BaseMotion{1.5, 0.2, 0.8}};
            const Vec Fd = load_vector(length_terms(kPaper, 10.7, direct), point_terms(kPaper, direct, xP), mo, lc);
            const Vec Ft = load_vector(tt, point_terms(kPaper, bt, xP), mo, lc);
            worst_F = std::max(worst_F, relative(Ft, Fd));
        }
        EXPECT_LT(worst_loads, 1e-8) << "n " << n;
        // The direct path's own U_LL carries 5e-8 to 1.5e-7 of round-off
        // (modal_basis.h), and so do its integrals: measured 1.3e-8 to 5.5e-8.
        EXPECT_LT(worst_LL, 2e-7) << "n " << n;
        EXPECT_LT(worst_F, 1e-8) << "n " << n;
    }
}

// The transverse momentum of the boom and its moment about the root from a
// state, by an independent composite Simpson rule over the modes' shapes:
// velocity U q' + v_B U_L q of the local deflection, plus w u' for material
// moving along the boom at w (v_B for the telescopic beam, overlap included;
// v for the mass). Also the flux term sum(w V) of the moment balance.
struct Momentum {
    double p = 0.0;      // int V dm
    double h = 0.0;      // int x V dm
    double flux = 0.0;   // int w V dm
};

Momentum momentum(const Parameters& prm, const IntegratorState& s) {
    const BeamSegments seg{prm.L1, prm.rhoA1, prm.EI1, prm.rhoA2, prm.EI2};
    const int n = prm.n_modes;
    const DriveState& d = s.drive;
    const Vec &q = s.nm.q, &qd = s.nm.qd;
    const BasisAtLength basis = basis_at_length(seg, d.L2e, n);
    // u_t + w u' at x on the constant beam's or the telescopic beam's shape.
    auto velocity = [&](double x, bool tele, double w) {
        double V = 0.0;
        for (int i = 0; i < n; ++i) {
            const ModeJet& md = basis.modes[i];
            Jet f[2];
            shape_derivatives<Jet>(seg, md.omega, md.coef, Jet(d.L2e, 1.0, 0.0), Jet(x), tele, 2, f);
            V += f[0].v * qd[i] + (d.v_B * f[0].d + w * f[1].v) * q[i];
        }
        return V;
    };
    Momentum m;
    auto simpson = [&](double lo, double hi, bool tele, double rhoA, double w) {
        const int N = 800;
        const double dx = (hi - lo) / N;
        for (int k = 0; k <= N; ++k) {
            const double x = lo + k * dx;
            const double c = (k == 0 || k == N) ? 1.0 : (k % 2 ? 4.0 : 2.0);
            const double V = rhoA * c * dx / 3.0 * velocity(x, tele, w);
            m.p += V;
            m.h += x * V;
            m.flux += w * V;
        }
    };
    const double a = prm.L1 - prm.L2 + d.L2e;
    simpson(0.0, prm.L1, false, prm.rhoA1, 0.0);
    if (a < prm.L1) simpson(a, prm.L1, false, prm.rhoA2, d.v_B);  // the overlap rides on the constant beam
    simpson(prm.L1, prm.L1 + d.L2e, true, prm.rhoA2, d.v_B);
    const double VP = velocity(d.x_P, d.x_P > prm.L1, d.v);
    m.p += prm.m_P * VP;
    m.h += prm.m_P * d.x_P * VP;
    m.flux += prm.m_P * d.v * VP;
    return m;
}

TEST(BaseCoupling, LoadsAreTheWeightPlusTheRateOfChangeOfMomentum) {
    // Released undeformed (every mode vibrates) while the beam extends and
    // the mass moves on the constant beam: F_root - weight = dp/dt and
    // M_root - g S_root = dh/dt - flux (the moment of momentum of material
    // that moves along x changes by w V as well). Newmark's trapezoid rule
    // makes the step's difference quotient of p the mean of its two end
    // rates, up to the slow change of the basis over a step.
    for (const Formulation form : {Formulation::consistent, Formulation::printed}) {
        Parameters p;
        p.n_modes = 6;
        p.tabulate = false;  // the test's basis_at_length is then the model's own
        p.initial_state = InitialState::undeformed;
        p.formulation = form;
        p.L2e0 = 6.3;
        p.xP0 = 2.0;
        DriveInputs in;
        in.v_P = 1.5;
        in.v_B = 0.5;
        BeamModel m(p, in);
        const double h = p.dt;
        IntegratorState s0 = m.state();
        Outputs o0 = m.outputs();
        Momentum m0 = momentum(p, s0);
        double worst_F = 0.0, worst_M = 0.0, scale_F = 0.0, scale_M = 0.0;
        for (int k = 0; k < 150; ++k) {
            m.advance(h, in);
            const IntegratorState s1 = m.state();
            const Outputs o1 = m.outputs();
            const Momentum m1 = momentum(p, s1);
            const double W = p.g * o1.m_boom;
            const double F_dyn = 0.5 * (o0.F_root + o1.F_root) - W;
            const double M_dyn = 0.5 * (o0.M_root + o1.M_root) - 0.5 * p.g * (o0.S_root + o1.S_root);
            worst_F = std::max(worst_F, std::abs(F_dyn - (m1.p - m0.p) / h));
            worst_M = std::max(worst_M, std::abs(M_dyn - ((m1.h - m0.h) / h - 0.5 * (m0.flux + m1.flux))));
            scale_F = std::max(scale_F, std::abs(F_dyn));
            scale_M = std::max(scale_M, std::abs(M_dyn));
            o0 = o1;
            m0 = m1;
        }
        // Measured: 0.11 N against 16.8 kN of F_root - weight, 0.4 N m against 112 kN m.
        EXPECT_GT(scale_F, 0.05 * p.g * o0.m_boom) << "the run must shake the boom";
        EXPECT_LT(worst_F, 1e-4 * scale_F) << "formulation " << static_cast<int>(form);
        EXPECT_LT(worst_M, 1e-4 * scale_M) << "formulation " << static_cast<int>(form);
    }
}

// A uniform cantilever of length L: the telescopic beam fully exposed
// (L2e = L2, so a = L1 and m_e = 0), equal sections, no moving mass.
Parameters uniform_cantilever(int n) {
    Parameters p;
    p.rhoA1 = p.rhoA2 = 60.0;
    p.EI1 = p.EI2 = 3.5e7;
    p.L2 = p.L2e0 = 8.3;
    p.m_P = 0.0;
    p.xP0 = 0.0;
    p.n_modes = n;
    p.zeta = 0.05;
    return p;
}

// Tip deflection and M_root after alpha_base is ramped smoothly from 0 to
// alpha over T = 8 s and held for 8 s (the boom's first period is 0.9 s).
// The damping (zeta = 0.3, which leaves the static answer alone) lets the
// start and end of the ramp ring out: with zeta = 0.05 and 2 s of hold the
// first mode's residue is 1.6e-4 of M_root, with 0.3 and 8 s 1e-11.
std::pair<double, double> ramped_alpha(int n, double alpha, bool tabulate) {
    Parameters p = uniform_cantilever(n);
    p.tabulate = tabulate;
    p.zeta = 0.3;
    BeamModel m(p);
    const double T = 8.0, h = 0.01;
    DriveInputs in;
    for (int k = 1; k <= 1600; ++k) {
        const double t = k * h;
        in.base.alpha = t < T ? alpha * 0.5 * (1.0 - std::cos(std::acos(-1.0) * t / T)) : alpha;
        m.advance(h, in);
    }
    return {m.outputs().u_tip, m.outputs().M_root};
}

TEST(BaseCoupling, RampedAngularAccelerationGivesTheTriangularLoadDeflection) {
    // Quasi-static under rhoA alpha x: u_tip = -11 rhoA alpha L^5 / (120 EI)
    // on top of the gravity sag, and M_root = rhoA alpha L^3 / 3 on top of
    // the weight's moment g rhoA L^2 / 2. The tip deflection converges with
    // the modes; M_root by force summation carries the load exactly.
    const double alpha = 0.5, L = 10.7 + 8.3, rhoA = 60.0, EI = 3.5e7, g = 9.81;
    const double u_exact = -11.0 * rhoA * alpha * std::pow(L, 5) / (120.0 * EI);
    const double M_exact = rhoA * alpha * L * L * L / 3.0 + g * rhoA * L * L / 2.0;
    double previous = 1.0;
    for (int n : {1, 2, 4, 8}) {
        const auto [u_tip, M_root] = ramped_alpha(n, alpha, true);
        const auto [u_rest, M_rest] = ramped_alpha(n, 0.0, true);
        const double error = std::abs((u_tip - u_rest) / u_exact - 1.0);
        // Measured: 3.9e-3, 1.7e-4, 4.3e-6, 8e-8 (the modal convergence).
        EXPECT_LT(error, n == 1 ? 1e-2 : 0.1 * previous) << "n " << n;
        previous = error;
        EXPECT_NEAR(M_root / M_exact, 1.0, 1e-9) << "n " << n;
        EXPECT_NEAR(M_rest / (g * rhoA * L * L / 2.0), 1.0, 1e-9) << "n " << n;
    }
    EXPECT_LT(previous, 1e-6);
    const auto [u_direct, M_direct] = ramped_alpha(4, alpha, false);
    const auto [u_table, M_table] = ramped_alpha(4, alpha, true);
    EXPECT_NEAR(u_direct, u_table, 1e-9);
    EXPECT_NEAR(M_direct / M_table, 1.0, 1e-9);
}

TEST(BaseCoupling, ForceSummationConvergesFasterInTheModesThanTheRootCurvature) {
    // The uniform cantilever under the moving mass at paper speed, 1.2 s
    // after the start: M_root (integrals of the modal accelerations) against
    // the bending moment -EI u''(0) of the same modal solution. Both tend to
    // the same limit (m_e = 0: the equation of motion carries the real mass
    // distribution); the reference is M_root with 16 modes.
    auto at = [](int n, double& M_root, double& bending) {
        Parameters p = uniform_cantilever(n);
        p.m_P = 400.0;
        p.xP0 = 2.0;
        p.zeta = 0.0;
        p.tabulate = false;
        DriveInputs in;
        in.v_P = 1.5;
        BeamModel m(p, in);
        for (int k = 0; k < 120; ++k) m.advance(0.01, in);
        const BeamSegments seg{p.L1, p.rhoA1, p.EI1, p.rhoA2, p.EI2};
        const IntegratorState s = m.state();
        const PointTerms root = point_terms(seg, basis_at_length(seg, s.drive.L2e, n), 0.0);
        bending = -p.EI1 * root.Uxx.dot(s.nm.q);
        M_root = m.outputs().M_root;
    };
    // Measured, relative to the reference: force summation 5.4e-6, 2.8e-6,
    // 3.2e-6 (already at the time integration's level) against 7.1e-2,
    // 1.2e-2, 1.1e-3 for EI u''(0) with 2, 4, 8 modes.
    double M_ref, bending_ref;
    at(16, M_ref, bending_ref);
    EXPECT_NEAR(bending_ref / M_ref, 1.0, 0.01);  // the same limit
    for (int n : {2, 4, 8}) {
        double M_root, bending;
        at(n, M_root, bending);
        const double e_sum = std::abs(M_root / M_ref - 1.0), e_bend = std::abs(bending / M_ref - 1.0);
        EXPECT_LT(e_sum, 0.01 * e_bend) << "n " << n << ": force summation " << e_sum << ", EI u''(0) " << e_bend;
    }
}

TEST(BaseCoupling, ConstantHeaveActsLikeGravity) {
    // docs/model.md#base-coupling: a constant a_base is g + a_base, in both
    // formulations, under the drives' motion. The direct path (tabulate =
    // false) is held to the same through the FMU (tests/fmu/test_fmu_base_coupling.py);
    // here it would cost minutes under the sanitizers.
    for (const Formulation form : {Formulation::consistent, Formulation::printed})
        for (const bool tabulate : {true}) {
            Parameters p;
            p.formulation = form;
            p.tabulate = tabulate;
            p.L2e0 = 6.3;
            p.xP0 = 10.0;  // crosses the joint
            DriveInputs in;
            in.v_P = 1.5;
            in.v_B = 0.5;
            Parameters heavier = p;
            heavier.g = p.g + 2.5;
            DriveInputs heave = in;
            heave.base.a = 2.5;
            BeamModel a(p, heave), b(heavier, in);
            for (int k = 0; k < 50; ++k) {
                a.advance(0.02, heave);
                b.advance(0.02, in);
            }
            const Outputs &oa = a.outputs(), &ob = b.outputs();
            EXPECT_NEAR(oa.u_tip, ob.u_tip, 1e-12);
            EXPECT_NEAR(oa.v_tip, ob.v_tip, 1e-11);
            EXPECT_NEAR(oa.a_tip, ob.a_tip, 1e-10);
            EXPECT_NEAR(oa.u_P, ob.u_P, 1e-12);
            EXPECT_NEAR(oa.F_root / ob.F_root, 1.0, 1e-12);
            EXPECT_NEAR(oa.M_root / ob.M_root, 1.0, 1e-12);
            // u_static is the sag under gravity alone: 9.81 / 12.31 of the other.
            EXPECT_NEAR(oa.u_static / ob.u_static, p.g / heavier.g, 1e-12);
        }
}

}  // namespace
}  // namespace tb
