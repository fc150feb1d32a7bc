// Newmark average acceleration and the model's time stepping.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "basis_source.h"
#include "beam_model.h"
#include "modal_matrices.h"

namespace tb {
namespace {

TEST(Integrator, ConservesEnergyOfFreeVibration) {
    // g = 0, drives at rest, zeta = 0: M and K are constant and average
    // acceleration conserves 1/2 q'Mq' + 1/2 qKq exactly up to round-off.
    Parameters p;
    p.g = 0.0;
    BeamModel m(p);
    IntegratorState s = m.state();
    for (int i = 0; i < p.n_modes; ++i) {
        s.nm.q[i] = 0.01 / (i + 1);
        s.nm.qd[i] = 0.02 * (i % 2 ? -1 : 1);
    }
    // Consistent initial acceleration: M q'' = -K q.
    const BeamSegments seg{p.L1, p.rhoA1, p.EI1, p.rhoA2, p.EI2};
    BasisSource src(seg, p.L2, p.n_modes, false, p.L2e_min, p.L2e_max());
    ModalSystem sys;
    assemble_system(src.terms(p.L2e0), point_terms(seg, src.basis(p.L2e0), p.xP0), Motion{}, LoadCase{p.m_P, 0, 0, p.formulation}, sys);
    s.nm.qdd = sys.M.ldlt().solve(-sys.K * s.nm.q);
    ASSERT_EQ(m.restore(s), "");
    auto energy = [&](const IntegratorState& st) {
        const Vec &a = st.nm.q, &b = st.nm.qd;
        return 0.5 * b.dot(sys.M * b) + 0.5 * a.dot(sys.K * a);
    };
    const double e0 = energy(m.state());
    for (int k = 0; k < 100; ++k) m.advance(1.0, DriveInputs{});  // 10^5 internal steps
    EXPECT_NEAR(energy(m.state()) / e0, 1.0, 1e-9);
    EXPECT_NEAR(m.time(), 100.0, 1e-12);
}

TEST(Integrator, SlowExtensionTracksTheStaticSag) {
    // From tip 17 m to 19 m at 0.01 m/s with the mass parked at x_P = 2 m: the
    // tip follows the static sag, ending at the 273.354 mm of docs/model.md#reference-figures (tip 19 m).
    Parameters p;
    p.L2e0 = 17.0 - 10.7;
    DriveInputs in;
    in.v_B = 0.01;
    BeamModel m(p, in);
    double worst = 0.0;
    for (int k = 0; k < 200; ++k) {
        m.advance(1.0, in);
        worst = std::max(worst, std::abs(m.outputs().u_dyn));
    }
    EXPECT_NEAR(m.outputs().L_tip, 19.0, 1e-9);
    EXPECT_NEAR(-m.outputs().u_tip / 0.273354, 1.0, 1e-3);
    EXPECT_LT(worst, 1e-3 * 0.273354);  // quasi-static: vibration under 0.1 % of the sag
}

TEST(Integrator, DefaultStartIsTheStaticSagOfTheTable) {
    const BeamModel m{Parameters{}};  // tip 19 m, x_P = 2 m
    EXPECT_NEAR(-m.outputs().u_tip / 0.273354, 1.0, 1e-3);
    EXPECT_DOUBLE_EQ(m.outputs().u_dyn, 0.0);
    EXPECT_NEAR(m.outputs().L_tip, 19.0, 1e-12);
}

TEST(Integrator, StartAtSpeedFollowsTheStaticShape) {
    // Drives at speed from t0: the beam starts on its static shape and moves
    // with it, so v_tip(0) = d u_static / dt along the motion. The rate comes
    // here from u_static of models built at the neighbouring configurations.
    for (const auto& c : {std::array<double, 4>{6.3, 12.0, 1.5, 0.5}, std::array<double, 4>{8.3, 5.0, -1.5, -0.5},
                          std::array<double, 4>{7.8, 17.0, -1.5, 0.5}}) {
        Parameters p;
        p.L2e0 = c[0];
        p.xP0 = c[1];
        DriveInputs in;
        in.v_P = c[2];
        in.v_B = c[3];
        const BeamModel m(p, in);
        const double v = c[1] > p.L1 ? c[2] + c[3] : c[2], eps = 1e-3;
        auto u_static_at = [&](double s) {
            Parameters q = p;
            q.L2e0 = c[0] + s * c[3] * eps;
            q.xP0 = c[1] + s * v * eps;
            return BeamModel(q).outputs().u_static;
        };
        const double rate = (u_static_at(1.0) - u_static_at(-1.0)) / (2.0 * eps);
        EXPECT_NEAR(m.outputs().v_tip, rate, 1e-6 * std::abs(rate) + 1e-9) << "L2e0 " << c[0];
        // u_tip and u_static come from two solves of the same static equation: equal to round-off
        // (at 10 modes they differ in the last bit on one of these cases).
        EXPECT_NEAR(m.outputs().u_dyn, 0.0, 4e-16 * std::abs(m.outputs().u_tip)) << "L2e0 " << c[0];
    }
}

TEST(Integrator, CommunicationStepsOnTheInternalGridGiveTheSameRun) {
    // Communication steps that are whole multiples of dt cover the same internal
    // steps, so the runs agree to round-off however the master groups them.
    Parameters p;
    const double dt = p.dt;  // the steps below are multiples of it: 25 dt, and 3, 7, 20, 1, 9, 60 dt
    p.L2e0 = 17.0 - 10.7;
    p.xP0 = 10.7;
    DriveInputs in;
    in.v_P = 1.5;
    in.v_B = 0.5;
    BeamModel a(p, in), b(p, in);
    const double t_end = 2500 * dt;
    for (int k = 0; k < 100; ++k) a.advance(25 * dt, in);
    const int steps[] = {3, 7, 20, 1, 9, 60};
    long done = 0;  // internal steps covered so far
    for (int k = 0; done < 2500; k = (k + 1) % 6) {
        const long n = std::min<long>(steps[k], 2500 - done);
        b.advance(n * dt, in);
        done += n;
    }
    EXPECT_NEAR(b.time(), t_end, 1e-12);
    EXPECT_NEAR(a.outputs().u_tip, b.outputs().u_tip, 1e-12);
    EXPECT_NEAR(a.outputs().x_P, b.outputs().x_P, 1e-12);
}

TEST(Integrator, MassCrossesTheJointWithoutAJump) {
    // x_P from 9.5 m across L1 = 10.7 m with the beam extending: u under the
    // mass and at the tip stay continuous (per 1 ms step they change by about
    // velocity * dt, never by a jump).
    Parameters p;
    p.xP0 = 9.5;
    p.L2e0 = 7.0;
    DriveInputs in;
    in.v_P = 1.5;
    in.v_B = 0.5;
    BeamModel m(p, in);
    double prev_tip = m.outputs().u_tip, prev_P = m.outputs().u_P, worst = 0.0;
    bool crossed = false;
    for (int k = 0; k < 1500; ++k) {
        m.advance(1e-3, in);
        const Outputs& o = m.outputs();
        worst = std::max({worst, std::abs(o.u_tip - prev_tip), std::abs(o.u_P - prev_P)});
        prev_tip = o.u_tip;
        prev_P = o.u_P;
        crossed = crossed || o.on_telescopic;
        ASSERT_TRUE(std::isfinite(o.u_tip));
    }
    EXPECT_TRUE(crossed);
    EXPECT_GT(m.outputs().x_P, 10.7 + 0.5);
    EXPECT_LT(worst, 5e-4);  // |v| < 0.5 m/s here: 0.5 mm per ms
}

TEST(Integrator, ExtensionEndStop) {
    Parameters p;
    p.L2e0 = 9.2;  // 0.1 m below L2e_max = 9.3
    DriveInputs in;
    in.v_B = 0.5;
    BeamModel m(p, in);
    const StepReport r1 = m.advance(0.5, in);
    EXPECT_TRUE(r1.end_stop_hit);
    EXPECT_NE(r1.message.find("end stop"), std::string::npos);
    EXPECT_DOUBLE_EQ(m.outputs().L2e, 9.3);
    EXPECT_TRUE(m.outputs().at_end_stop);
    const StepReport r2 = m.advance(0.5, in);  // still pushing: no new hit
    EXPECT_FALSE(r2.end_stop_hit);
    in.v_B = -0.5;  // retracting releases it
    m.advance(0.5, in);
    EXPECT_FALSE(m.outputs().at_end_stop);
    EXPECT_LT(m.outputs().L2e, 9.3);
}

TEST(Integrator, MassEndStopAtTheTipRidesWithTheBeam) {
    Parameters p;
    p.L2e0 = 8.0;
    p.xP0 = 18.5;
    DriveInputs in;
    in.v_P = 1.0;
    in.v_B = -0.2;
    BeamModel m(p, in);
    const StepReport r = m.advance(0.5, in);
    EXPECT_TRUE(r.end_stop_hit);
    EXPECT_NEAR(m.outputs().x_P, m.outputs().L_tip, 1e-12);
    m.advance(1.0, in);
    EXPECT_NEAR(m.outputs().x_P, m.outputs().L_tip, 1e-12);
    EXPECT_NEAR(m.outputs().L2e, 8.0 - 0.2 * 1.5, 1e-9);
}

TEST(Integrator, RestoreContinuesBitForBit) {
    Parameters p;
    p.xP0 = 10.0;
    DriveInputs in;
    in.v_P = 1.5;
    in.v_B = -0.5;
    BeamModel a(p, in);
    a.advance(0.37, in);
    const IntegratorState s = a.state();
    a.advance(0.5, in);
    BeamModel b(p, in);
    ASSERT_EQ(b.restore(s), "");
    b.advance(0.5, in);
    EXPECT_EQ(a.outputs().u_tip, b.outputs().u_tip);
    EXPECT_EQ(a.outputs().a_tip, b.outputs().a_tip);
}

TEST(Integrator, RunFromAnEpochStartTimeIsTheRunFromZero) {
    // The equations are autonomous (docs/model.md#equation-of-motion) and an
    // input's slope acts from the communication point (#kinematics): stepped
    // from the master's points t0 + k h, with a slope on v_B, the run from
    // t0 = 1.7e9 s (where a double resolves 2.4e-7 s) is the run from 0.
    Parameters p;
    p.n_modes = 4;
    p.tabulate = false;
    p.dt = 1e-4;
    DriveInputs in;
    in.v_P = 1.5;
    in.v_B = 0.2;
    in.dv_B = 0.3;
    in.has_derivatives = true;
    const double epoch = 1.7e9, h = 2.5e-4;  // 2.5 internal steps: a shortened last one
    BeamModel a(p, in, 0.0), b(p, in, epoch);
    for (int k = 0; k < 40; ++k) {
        a.advance_from(0.0 + k * h, h, in);
        b.advance_from(epoch + k * h, h, in);
    }
    const IntegratorState sa = a.state(), sb = b.state();
    EXPECT_EQ(sa.nm.q, sb.nm.q);
    EXPECT_EQ(sa.nm.qd, sb.nm.qd);
    EXPECT_EQ(sa.drive.L2e, sb.drive.L2e);
    EXPECT_EQ(sa.drive.x_P, sb.drive.x_P);
    EXPECT_EQ(a.outputs().u_tip, b.outputs().u_tip);
    EXPECT_EQ(b.time(), epoch + 39 * h + h);  // the last point plus the step
}

}  // namespace
}  // namespace tb
