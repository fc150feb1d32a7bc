// The axial balances of docs/model.md#axial-load against the contract's table,
// and the drive slopes they are fed (the joint's speed step kept out).
#include <gtest/gtest.h>

#include <cmath>

#include "axial_load.h"
#include "beam_model.h"
#include "kinematics.h"

namespace tb {
namespace {

// S_root of docs/model.md#base-coupling for the paper's boom, written out here.
double root_moment(const Parameters& p, double L2e, double x_P) {
    const double Lt = p.L1 + L2e, a = p.L1 - p.L2 + L2e;
    return p.rhoA1 * p.L1 * p.L1 / 2.0 + p.rhoA2 * (Lt * Lt - a * a) / 2.0 + p.m_P * x_P;
}

struct Row {
    double L2e, x_P, a_B, a_P;
    BaseMotion base;
    double N_root, F_drive_P, F_drive_B;  // the contract's figures, 4 decimals
};

TEST(AxialLoad, ContractTable) {
    const Parameters p;  // the paper's boom
    BaseMotion pitched;
    pitched.theta = 0.05;
    BaseMotion turning;
    turning.omega = 0.2;
    const Row rows[] = {
        {9.3, 15.5, 0.0, 0.0, pitched, 883.3657, 196.1183, 437.4418},
        {8.3, 2.0, 0.0, 0.0, pitched, 883.3657, 196.1183, 241.3235},
        {8.3, 2.0, 0.0, 0.0, turning, -495.3742, -32.0, -268.7412},
        {8.3, 15.5, 0.5, 0.0, BaseMotion{}, 446.1, 200.0, 446.1},
    };
    for (const Row& r : rows) {
        const AxialLoads got =
            axial_loads(p, AxialMotion{r.L2e, r.x_P, r.a_B, r.a_P}, r.base);
        EXPECT_NEAR(got.N_root, r.N_root, 6e-5);
        EXPECT_NEAR(got.F_drive_P, r.F_drive_P, 6e-5);
        EXPECT_NEAR(got.F_drive_B, r.F_drive_B, 6e-5);
    }
}

TEST(AxialLoad, RootForceIsTheConstantBeamPlusTheDriveReactions) {
    const Parameters p;
    BaseMotion b;
    b.ax = 0.7;
    b.theta = -0.3;
    b.omega = 0.15;
    for (double x_P : {3.0, 10.7, 12.0}) {
        const double L2e = 5.0;
        const AxialLoads got = axial_loads(p, AxialMotion{L2e, x_P, -0.4, 0.9}, b);
        const double along = b.ax + p.g * std::sin(b.theta);
        const double constant_beam = p.rhoA1 * p.L1 * (along - b.omega * b.omega * p.L1 / 2.0);
        EXPECT_NEAR(got.N_root, constant_beam + got.F_drive_B + (x_P > p.L1 ? 0.0 : got.F_drive_P), 1e-10)
            << "x_P " << x_P;
    }
}

TEST(AxialLoad, CrossingTheJointStepsTheGroundSpeedButNotTheDriveSlopes) {
    const DriveLimits lim{10.7, 0.5, 9.3};
    DriveState now = initial_drive_state(5.0, 10.699, 1.5, 0.4, lim);
    const DriveStep on = drive_step(now, 1.5, 0.4, 1e-3, lim);
    ASSERT_TRUE(on.crossed_joint);
    EXPECT_DOUBLE_EQ(on.joint_step, 0.4);
    EXPECT_DOUBLE_EQ(on.a_P, 0.0);
    EXPECT_NEAR(on.a, 0.4 / 1e-3, 1e-9);  // the ground acceleration holds the step
    now = initial_drive_state(5.0, 10.7005, -1.5, 0.4, lim);
    const DriveStep off = drive_step(now, -1.2, 0.4, 1e-3, lim);
    ASSERT_TRUE(off.crossed_joint);
    EXPECT_DOUBLE_EQ(off.joint_step, -0.4);
    EXPECT_NEAR(off.a_P, 0.3 / 1e-3, 1e-9);
    const DriveStep stay = drive_step(on.next, 1.6, 0.4, 1e-3, lim);
    EXPECT_FALSE(stay.crossed_joint);
    EXPECT_NEAR(stay.a_P, 0.1 / 1e-3, 1e-9);
}

TEST(AxialLoad, TheCoreAndTheTestAgreeOnTheFirstMoment) {
    const Parameters p;
    for (double L2e : {0.5, 5.0, 9.3}) EXPECT_NEAR(first_moment(p, L2e, 3.0), root_moment(p, L2e, 3.0), 1e-9);
}

// The extension runs into its end stop at 0.5 m/s with the mass on the
// constant beam and the base at rest: the only axial load is the stop's
// velocity step, the impulse -m_2 v_B along +x. A master holding N_root over
// its step H passes sum N_root H = -m_2 v_B for every H (the point value of the
// last internal step would pass H/dt times it, or nothing), and the held
// value of the stop's step is that impulse over H.
TEST(AxialLoad, AnEndStopPassesItsImpulseForAnyCommunicationStep) {
    Parameters p;
    p.n_modes = 4;
    p.L2e0 = 9.0;  // the stop L2e_max = 9.3 m is reached at 0.6 s
    p.xP0 = 2.0;
    const double m_2 = p.rhoA2 * p.L2, v_B = 0.5;
    for (double H : {1e-3, 5e-3, 10e-3}) {
        DriveInputs in;
        in.v_B = v_B;
        BeamModel m(p, in);
        double impulse = 0.0, largest = 0.0;
        const long steps = std::lround(0.7 / H);
        for (long k = 0; k < steps; ++k) {
            m.advance_from(k * H, H, in);
            impulse += m.outputs().N_root * H;
            if (std::abs(m.outputs().N_root) > std::abs(largest)) largest = m.outputs().N_root;
        }
        ASSERT_TRUE(m.outputs().at_end_stop) << "H " << H;
        EXPECT_NEAR(impulse, -m_2 * v_B, 1e-9 * m_2 * v_B) << "H " << H;
        EXPECT_NEAR(largest, -m_2 * v_B / H, 1e-9 * m_2 * v_B / H) << "H " << H;
    }
}

}  // namespace
}  // namespace tb
