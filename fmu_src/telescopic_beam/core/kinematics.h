// The drives of docs/model.md#kinematics: extension L2e(t) and the mass position
// x_P(t), trapezoid rule, end stops, the ground-speed rule and the crossing of
// the joints; with more stages (docs/model.md#more-stages-kinematics) every
// stage extends at v_B out of the one before it, so the joints X_j move at
// (j - 1) v_B and the mass on segment s rides at v_P + s v_B.
#pragma once
#include <array>

#include "hidden_symbols.h"
#include "stepped_modes.h"

namespace tb TB_HIDDEN {

struct DriveLimits {
    // L2e's range: for more stages the first of all the stages' limits
    // (the stages are locked together), computed from the parameters.
    double L1 = 0.0, L2e_min = 0.0, L2e_max = 0.0;
    int stages = 2;
    std::array<double, kMaxStages - 2> offset{};  // as BeamSegments::offset
};

struct DriveState {
    double L2e = 0.0, x_P = 0.0;
    double v_B = 0.0;  // applied extension velocity (0 while held at a stop)
    double v_P = 0.0;  // applied velocity of the mass relative to its beam
    double v = 0.0;    // ground velocity of the mass
    bool extension_stopped = false, mass_stopped = false;
};

struct DriveStep {
    DriveState next;
    double a_B = 0.0, a = 0.0;  // slopes of the piecewise linear velocities over the step
    // Slope of v_P, the mass's velocity relative to its beam: its drive's
    // acceleration (docs/model.md#axial-load), which a leaves out only at a joint.
    double a_P = 0.0;
    // The mass crossed the joint X_joint (1: x = L1): its ground speed stepped
    // by joint_step = +v_B onto the outer segment, -v_B back onto the inner
    // one (part of a, not of a_P and a_B).
    bool crossed_joint = false;
    int joint = 0;
    double joint_step = 0.0;
    // Driven against a joint from both sides (outward on the inner segment,
    // carried back faster on the outer one): it rides with the joint, on the
    // inner segment, until a speed changes sign.
    bool held_at_joint = false;
    bool extension_stop_hit = false, mass_stop_hit = false;  // newly at a stop
};

// X_j along the boom at L2e: X_1 = L1, X_j = X_(j-1) + L_je; j = stages is the tip.
double joint_position(const DriveLimits& lim, int j, double L2e);
// The segment x lies on (0: the constant beam); a point at a joint is on the inner one.
int mass_segment(const DriveLimits& lim, double x, double L2e);

// Ground speed of the mass on segment s: v_P + s v_B (paper Eq. 3 for s = 0, 1).
inline double ground_speed(int segment, double v_P, double v_B) { return v_P + segment * v_B; }
// The same for two stages, by position: v_P on the constant beam, v_P + v_B on the telescopic one.
inline double ground_speed(double x_P, double L1, double v_P, double v_B) { return x_P > L1 ? v_P + v_B : v_P; }

// The state at the start of a run with commanded velocities (held at a stop if they push into one).
DriveState initial_drive_state(double L2e0, double xP0, double vP_cmd, double vB_cmd, const DriveLimits& lim);

// One internal step of length h to commanded velocities vP_cmd, vB_cmd at its end.
DriveStep drive_step(const DriveState& now, double vP_cmd, double vB_cmd, double h, const DriveLimits& lim);

}  // namespace tb
