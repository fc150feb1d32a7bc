// The drives of docs/model.md#kinematics.
#include <gtest/gtest.h>

#include <vector>

#include "kinematics.h"

namespace tb {
namespace {

const DriveLimits kLim{10.7, 0.5, 9.3};

TEST(Kinematics, GroundSpeedRule) {
    EXPECT_DOUBLE_EQ(ground_speed(5.0, 10.7, 1.5, 0.5), 1.5);
    EXPECT_DOUBLE_EQ(ground_speed(10.7, 10.7, 1.5, 0.5), 1.5);  // x_P <= L1: constant beam
    EXPECT_DOUBLE_EQ(ground_speed(12.0, 10.7, 1.5, -0.5), 1.0);
}

TEST(Kinematics, TrapezoidPositionsAndRampAcceleration) {
    DriveState s = initial_drive_state(6.3, 12.0, 1.5, 0.0, kLim);
    const DriveStep st = drive_step(s, 1.5, 0.5, 1e-3, kLim);  // v_B ramps 0 -> 0.5 over the step
    EXPECT_NEAR(st.next.L2e, 6.3 + 0.5e-3 * 0.5, 1e-15);
    EXPECT_NEAR(st.a_B, 500.0, 1e-9);
    EXPECT_NEAR(st.next.v, 2.0, 1e-15);
    EXPECT_NEAR(st.next.x_P, 12.0 + 0.5e-3 * (1.5 + 2.0), 1e-14);
    EXPECT_NEAR(st.a, 500.0, 1e-9);
}

TEST(Kinematics, CrossingTheJointSwitchesTheGroundSpeed) {
    DriveState s = initial_drive_state(6.3, 10.7 - 1e-4, 1.5, 0.5, kLim);
    const DriveStep st = drive_step(s, 1.5, 0.5, 1e-3, kLim);
    EXPECT_GT(st.next.x_P, 10.7);
    EXPECT_DOUBLE_EQ(st.next.v, 2.0);
    EXPECT_NEAR(st.a, 0.5 / 1e-3, 1e-6);  // the jump of v spread over one step
}

TEST(Kinematics, PushedAgainstTheJointFromBothSidesRestsThere) {
    // Forward on the constant beam at 0.2 m/s, but the telescopic beam retracts
    // at 0.5 m/s: on the telescopic side it would move backwards.
    DriveState s = initial_drive_state(6.3, 10.7 - 1e-5, 0.2, -0.5, kLim);
    const DriveStep st = drive_step(s, 0.2, -0.5, 1e-3, kLim);
    EXPECT_DOUBLE_EQ(st.next.x_P, 10.7);
    EXPECT_DOUBLE_EQ(st.next.v, 0.0);
}

TEST(Kinematics, ExtensionStopsAndReleases) {
    DriveState s = initial_drive_state(9.2999, 2.0, 0.0, 0.5, kLim);
    DriveStep st = drive_step(s, 0.0, 0.5, 1e-3, kLim);
    EXPECT_TRUE(st.extension_stop_hit);
    EXPECT_DOUBLE_EQ(st.next.L2e, 9.3);
    EXPECT_DOUBLE_EQ(st.next.v_B, 0.0);
    st = drive_step(st.next, 0.0, 0.5, 1e-3, kLim);
    EXPECT_FALSE(st.extension_stop_hit);
    EXPECT_TRUE(st.next.extension_stopped);
    st = drive_step(st.next, 0.0, -0.5, 1e-3, kLim);
    EXPECT_FALSE(st.next.extension_stopped);
    EXPECT_LT(st.next.L2e, 9.3);
}

TEST(Kinematics, ReachingAStopAtAStepsEndDoesNotHangOnRounding) {
    // 0.5 m/s for 0.5 ms from a few ulps short of the stop (the trapezoid sums of a
    // run that reaches 9.3 m at a step's end): the stop is reached in that step.
    for (double short_by : {0.0, 1e-15, 4e-15, 2e-12}) {
        DriveState s = initial_drive_state(9.3 - 2.5e-4 - short_by, 5.0, 0.0, 0.5, kLim);
        const DriveStep st = drive_step(s, 0.0, 0.5, 5e-4, kLim);
        EXPECT_TRUE(st.next.extension_stopped) << short_by;
        EXPECT_EQ(st.next.L2e, 9.3) << short_by;
        EXPECT_EQ(st.next.v_B, 0.0) << short_by;
    }
    // 1 um short is a real gap: the beam goes on.
    DriveState s = initial_drive_state(9.3 - 2.5e-4 - 1e-6, 5.0, 0.0, 0.5, kLim);
    EXPECT_FALSE(drive_step(s, 0.0, 0.5, 5e-4, kLim).next.extension_stopped);
}

TEST(Kinematics, MassRidingAtTheTipIsNoStop) {
    // MOTB-PBM-4: v_P = 0 with the mass at the tip while the beam retracts.
    DriveState s = initial_drive_state(7.8, 18.5, 0.0, -0.5, kLim);
    for (int k = 0; k < 1000; ++k) {
        const DriveStep st = drive_step(s, 0.0, -0.5, 1e-3, kLim);
        EXPECT_FALSE(st.mass_stop_hit);
        s = st.next;
    }
    EXPECT_NEAR(s.x_P, 18.0, 1e-12);
    EXPECT_FALSE(s.mass_stopped);
}

TEST(Kinematics, MassStopsAtTheRoot) {
    DriveState s = initial_drive_state(7.0, 0.001, -1.5, 0.0, kLim);
    const DriveStep st = drive_step(s, -1.5, 0.0, 1e-3, kLim);
    EXPECT_TRUE(st.mass_stop_hit);
    EXPECT_DOUBLE_EQ(st.next.x_P, 0.0);
    EXPECT_DOUBLE_EQ(st.next.v, 0.0);
}

}  // namespace
}  // namespace tb

// docs/model.md#more-stages-kinematics: three stages, stage 3 0.5 m shorter out
// than stage 2 (the illustrative boom's second row: X_1 = 7.5 m, L2e = 4.5 m,
// L3e = 4.0 m). The joint X_2 moves at v_B, the tip at 2 v_B.
namespace tb {
namespace {

const DriveLimits kThree{7.5, 1.0, 6.0, 3, {-0.5, 0.0}};

struct Crossing {
    int step, joint;
    double jump;
};

// Runs at constant commands, recording each joint crossing.
DriveState run(DriveState s, double vP, double vB, double h, int steps, std::vector<Crossing>& crossings,
               int* held = nullptr) {
    for (int k = 1; k <= steps; ++k) {
        const DriveStep st = drive_step(s, vP, vB, h, kThree);
        if (st.crossed_joint) crossings.push_back({k, st.joint, st.joint_step});
        if (held && st.held_at_joint) ++*held;
        s = st.next;
    }
    return s;
}

TEST(Kinematics, JointsOfThreeStagesMoveWithTheExtension) {
    EXPECT_DOUBLE_EQ(joint_position(kThree, 1, 4.5), 7.5);
    EXPECT_DOUBLE_EQ(joint_position(kThree, 2, 4.5), 12.0);
    EXPECT_DOUBLE_EQ(joint_position(kThree, 3, 4.5), 16.0);  // the tip
    EXPECT_DOUBLE_EQ(joint_position(kThree, 3, 5.0), 17.0);  // 2 per unit of L2e
    EXPECT_EQ(mass_segment(kThree, 7.5, 4.5), 0);            // at a joint: the inner segment
    EXPECT_EQ(mass_segment(kThree, 12.0, 4.5), 1);
    EXPECT_EQ(mass_segment(kThree, 12.01, 4.5), 2);
    const DriveState s = initial_drive_state(4.5, 13.0, 1.0, 0.2, kThree);
    EXPECT_DOUBLE_EQ(s.v, 1.4);  // v_P + 2 v_B on stage 3
}

TEST(Kinematics, TheMassCrossesBothJointsOutwardAndBack) {
    // Outward at v_P = 1 m/s while extending at 0.2 m/s from x = 7 m: on the
    // constant beam at 1.0 until X_1 (t = 0.5 s), on stage 2 at 1.2 until it
    // meets X_2 = 12 + 0.2 t (t = 5.1 s), then at 1.4 on stage 3.
    const double h = 1e-3;
    std::vector<Crossing> out;
    DriveState s = run(initial_drive_state(4.5, 7.0, 1.0, 0.2, kThree), 1.0, 0.2, h, 6000, out);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].joint, 1);
    EXPECT_NEAR(out[0].step * h, 0.5, 1.5 * h);
    EXPECT_DOUBLE_EQ(out[0].jump, 0.2);
    EXPECT_EQ(out[1].joint, 2);
    EXPECT_NEAR(out[1].step * h, 5.1, 1.5 * h);
    EXPECT_DOUBLE_EQ(out[1].jump, 0.2);
    EXPECT_DOUBLE_EQ(s.v, 1.4);
    // x(6 s) = X_2(5.1 s) + 1.4 * 0.9 = 13.02 + 1.26; each crossing spreads its
    // speed step over one step (a position error of h jump / 2).
    EXPECT_NEAR(s.x_P, 14.28, 2.0 * h * 0.2);
    EXPECT_NEAR(s.L2e, 4.5 + 1.2, 1e-10);  // the trapezoid's sums of 6000 steps
    // Back at v_P = -1 m/s while retracting at 0.2 m/s: -1.4 on stage 3 until
    // X_2, which comes in at 0.2 m/s; then -1.2 on stage 2 until X_1 = 7.5; then
    // -1.0. Each crossing back steps the ground speed by -v_B = +0.2.
    std::vector<Crossing> back;
    const double x0 = s.x_P, X2 = joint_position(kThree, 2, s.L2e);
    s = run(s, -1.0, -0.2, h, 9000, back);
    ASSERT_EQ(back.size(), 2u);
    const double t_at_X2 = (x0 - X2) / 1.2, x_at_X2 = X2 - 0.2 * t_at_X2;
    EXPECT_EQ(back[0].joint, 2);
    EXPECT_DOUBLE_EQ(back[0].jump, 0.2);
    EXPECT_NEAR(back[0].step * h, t_at_X2, 2.0 * h);
    EXPECT_EQ(back[1].joint, 1);
    EXPECT_DOUBLE_EQ(back[1].jump, 0.2);
    EXPECT_NEAR(back[1].step * h, t_at_X2 + (x_at_X2 - 7.5) / 1.2, 3.0 * h);
    EXPECT_DOUBLE_EQ(s.v, -1.0);
}

TEST(Kinematics, HeldAtAMovingJointItRidesWithIt) {
    // Outward at 0.1 m/s on stage 2 while retracting at 0.3 m/s: on stage 2
    // the mass moves at -0.2, X_2 at -0.3, so the joint reaches it; on stage 3
    // it would move at 0.1 - 0.6 = -0.5, faster back than the joint. It rides
    // with X_2 on stage 2 until the commands change.
    const double h = 1e-3;
    std::vector<Crossing> crossings;
    int held = 0;
    DriveState s = run(initial_drive_state(4.5, 11.9, 0.1, -0.3, kThree), 0.1, -0.3, h, 2000, crossings, &held);
    EXPECT_TRUE(crossings.empty());
    EXPECT_GT(held, 1000);
    EXPECT_DOUBLE_EQ(s.x_P, joint_position(kThree, 2, s.L2e));
    EXPECT_EQ(mass_segment(kThree, s.x_P, s.L2e), 1);
    EXPECT_DOUBLE_EQ(s.v, -0.3);
    // Extending again, the outward drive carries it onto stage 3.
    s = run(s, 0.1, 0.3, h, 10, crossings);
    ASSERT_EQ(crossings.size(), 1u);
    EXPECT_EQ(crossings[0].joint, 2);
}

TEST(Kinematics, TheMassStopsAtTheTipOfTheLastStageAndRidesWithIt) {
    const double h = 1e-3;
    std::vector<Crossing> crossings;
    DriveState s = initial_drive_state(4.5, 15.9, 0.5, 0.2, kThree);
    bool hit = false;
    for (int k = 0; k < 1000; ++k) {
        const DriveStep st = drive_step(s, 0.5, 0.2, h, kThree);
        hit = hit || st.mass_stop_hit;
        s = st.next;
    }
    EXPECT_TRUE(hit);
    EXPECT_TRUE(s.mass_stopped);
    EXPECT_DOUBLE_EQ(s.x_P, joint_position(kThree, 3, s.L2e));
    EXPECT_DOUBLE_EQ(s.v, 0.4);  // 2 v_B, with the tip
}

}  // namespace
}  // namespace tb
