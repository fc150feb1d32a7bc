// The chassis core (fmu_src/truck_chassis/core) against closed forms of the
// 2-DOF system of docs/vehicle.md: the statics of a truck under a root moment,
// and the free heave and roll, whose mass, damping and stiffness matrices are
// diagonal with the direct coupling, so that each is a damped oscillator with
// omega^2 = K_ii / M_ii and zeta = C_ii / (2 sqrt(K_ii M_ii)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "chassis_model.h"

namespace truck {
namespace {

// The harness's default truck (docs/vehicle.md, the truck).
ChassisParameters truck_of_the_docs() {
    ChassisParameters p;
    p.mass = 26000.0;
    p.roll_inertia = 33000.0;
    p.half_track = 1.25;
    p.spring = 1.2e6;
    p.damper = 4.0e4;
    p.turret_height = 1.2;
    p.turret_offset = 0.5;
    p.g = 9.81;
    return p;
}

BoomLoads loads(double F, double M, double m_boom) {
    BoomLoads b;
    b.F_root = F;
    b.M_root = M;
    b.m_boom = m_boom;
    return b;
}

// The loads of a boom that is a rigid body on the turret with its drives at
// rest: its axial force answers the motion the chassis gave it over the last
// step, N_root = m_boom (g theta_base + ax_base) with ax_base = -h phi'' and
// theta_base = phi (docs/vehicle.md, the axial force), plus a drives' thrust.
BoomLoads with_axial(BoomLoads b, const ChassisParameters& p, const ChassisState& s, double thrust = 0.0) {
    b.N_root = b.m_boom * (p.g * s.theta_base_held - p.turret_height * s.alpha_base_held) + thrust;
    return b;
}

// x(t) of x'' + 2 zeta omega x' + omega^2 x = 0 from x0 at rest (zeta < 1).
double free_response(double x0, double omega, double zeta, double t) {
    const double wd = omega * std::sqrt(1.0 - zeta * zeta);
    return x0 * std::exp(-zeta * omega * t) *
           (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
}

TEST(TruckChassis, StaticRollAndWheelLoadsUnderARootMomentAreTheTrucksStatics) {
    // A rigid truck under a moment M at the turret and a force F there: the
    // wheel loads carry the weight m_c g + F and the moment M + e F over the
    // track, (W_boom - W_far) b = M + e F; the springs k each side give
    // z = -F / (2k) and phi = -(M + e F) / (2 k b^2). The model starts there.
    const ChassisParameters p = truck_of_the_docs();
    const double F = 6.0e3, M = 2.4e5, b = p.half_track, e = p.turret_offset;
    const ChassisModel chassis(p, loads(F, M, 0.0), 0.0);
    const WheelLoads w = chassis.wheel_loads();
    EXPECT_NEAR(w.far + w.boom, p.mass * p.g + F, 1e-9 * p.mass * p.g);
    EXPECT_NEAR((w.boom - w.far) * b, M + e * F, 1e-9 * M);
    EXPECT_NEAR(w.far, (p.mass * p.g + F) / 2.0 - (M + e * F) / (2.0 * b), 1e-9 * p.mass * p.g);
    EXPECT_NEAR(chassis.state().phi, -(M + e * F) / (2.0 * p.spring * b * b), 1e-12);
    EXPECT_NEAR(chassis.state().z, -F / (2.0 * p.spring), 1e-15);
    EXPECT_DOUBLE_EQ(w.smallest(), w.far);
}

TEST(TruckChassis, AStepOfTheRootMomentSettlesToTheStaticRollSoftenedByTheBoomsAxialWeight) {
    // From rest unloaded, a held moment: the damped roll settles at
    // phi = -M / (2 k b^2 - h m_boom g), the turret height's softening.
    const ChassisParameters p = truck_of_the_docs();
    const double M = 1.5e5, m_boom = 1500.0;
    ChassisModel chassis(p, loads(0.0, 0.0, m_boom), 0.0);
    for (int k = 0; k < 400; ++k)
        ASSERT_EQ(chassis.advance(0.05, with_axial(loads(0.0, M, m_boom), p, chassis.state())), "");
    const double k_roll = 2.0 * p.spring * p.half_track * p.half_track - p.turret_height * m_boom * p.g;
    EXPECT_NEAR(chassis.state().phi, -M / k_roll, 1e-12);
    EXPECT_NEAR(chassis.state().phi_rate, 0.0, 1e-12);
    EXPECT_NEAR(chassis.state().time, 20.0, 1e-12);
}

TEST(TruckChassis, TheBoomsAxialWeightGSinPhiAndADrivesThrustSetTheStaticRoll) {
    // The boom's axial force fed back with gravity's axial part exact,
    // N_root = m_boom (g sin(theta_base) - h phi'') + N_d: at rest the roll
    // balances 2 k b^2 phi = -M + h (m_boom g sin(phi) + N_d), whose root
    // Newton's iteration finds; the chassis's linear m_boom g phi in K and the
    // held N_root's exchange cancel there, whatever the split.
    const ChassisParameters p = truck_of_the_docs();
    const double M = 1.5e5, m_boom = 1500.0, N_d = 2.0e3, h = p.turret_height;
    const double k_springs = 2.0 * p.spring * p.half_track * p.half_track;
    double phi = 0.0;
    for (int i = 0; i < 50; ++i)
        phi -= (k_springs * phi + M - h * (m_boom * p.g * std::sin(phi) + N_d)) /
               (k_springs - h * m_boom * p.g * std::cos(phi));
    ChassisModel chassis(p, loads(0.0, 0.0, m_boom), 0.0);
    for (int k = 0; k < 400; ++k) {
        const ChassisState& s = chassis.state();
        BoomLoads b = loads(0.0, M, m_boom);
        b.N_root = m_boom * (p.g * std::sin(s.theta_base_held) - h * s.alpha_base_held) + N_d;
        ASSERT_EQ(chassis.advance(0.05, b), "");
    }
    EXPECT_NEAR(chassis.state().phi, phi, 1e-12);
    // Not the linear roll (the sine's share, about 5e-8 rad, is seen).
    EXPECT_GT(std::fabs(phi - (-(M - h * N_d) / (k_springs - h * m_boom * p.g))), 1e-9);
    // Left at zero, N_root removes the axial load: the springs alone.
    ChassisModel bare(p, loads(0.0, 0.0, m_boom), 0.0);
    for (int k = 0; k < 400; ++k) ASSERT_EQ(bare.advance(0.05, loads(0.0, M, m_boom)), "");
    EXPECT_NEAR(bare.state().phi, -M / k_springs, 1e-12);
}

TEST(TruckChassis, TheStartIsTheStaticRollSoftenedOnceWhateverPitchTheBoomsAxialForceAnswered) {
    // The start of docs/vehicle.md#the-start: at rest under F, M and the boom's
    // mass, 2 k b^2 phi = -(M + e F) + h m_boom g phi, the rigid axial weight on
    // the turret height counted once, by the stiffness. A boom that computed its
    // N_root at the pitch phi (a master that propagates the turret's motion at
    // initialization), at 0 (one that does not) or any other gives that start.
    const ChassisParameters p = truck_of_the_docs();
    const double F = 1.77e4, M = 1.9e5, m_boom = 1800.0, e = p.turret_offset, h = p.turret_height;
    const double k_roll = 2.0 * p.spring * p.half_track * p.half_track - h * m_boom * p.g;
    const double phi = -(M + e * F) / k_roll;
    for (const double pitch : {0.0, phi, 2.0 * phi}) {
        BoomLoads b = loads(F, M, m_boom);
        b.N_root = m_boom * p.g * pitch;
        const ChassisModel chassis(p, b, 0.0);
        EXPECT_NEAR(chassis.state().phi, phi, 1e-15) << "pitch " << pitch;
        EXPECT_NEAR(chassis.state().z, -F / (2.0 * p.spring), 1e-15);
    }
    // Counted twice it would be -(M + e F) / (k_roll - h m_boom g): 0.56 % more roll here.
    EXPECT_GT(std::fabs(-(M + e * F) / (k_roll - h * m_boom * p.g) - phi), 5e-3 * std::fabs(phi));
}

TEST(TruckChassis, TheStartLoadsComeFromTheInputsOrFromTheStartParameters) {
    ChassisParameters p = truck_of_the_docs();
    p.start_F_root = 1.5e4;
    p.start_M_root = 2.0e5;
    p.start_m_boom = 1700.0;
    BoomLoads inputs = loads(0.0, 0.0, 0.0);
    inputs.S_root = 1.0e4;
    inputs.J_root = 1.0e5;
    inputs.N_root = 3.0e3;
    p.start_loads = kStartFromInputs;
    const BoomLoads given = start_loads(p, inputs);
    EXPECT_EQ(given.F_root, 0.0);
    EXPECT_EQ(given.N_root, 3.0e3);
    p.start_loads = kStartFromParameters;
    const BoomLoads start = start_loads(p, inputs);
    EXPECT_EQ(start.F_root, 1.5e4);
    EXPECT_EQ(start.M_root, 2.0e5);
    EXPECT_EQ(start.m_boom, 1700.0);
    EXPECT_EQ(start.S_root, 1.0e4);  // the inertias a master gives, for the rigid-on-chassis mass matrix
    EXPECT_EQ(start.J_root, 1.0e5);
    // The same start as the inputs F, M, m_boom give
    const ChassisModel from_parameters(p, start, 0.0);
    const ChassisModel from_inputs(p, loads(1.5e4, 2.0e5, 1700.0), 0.0);
    EXPECT_EQ(from_parameters.state().phi, from_inputs.state().phi);
    EXPECT_EQ(from_parameters.state().z, from_inputs.state().z);
}

TEST(TruckChassis, FreeHeaveHasTheOscillatorsFrequencyAndDampingRatio) {
    // Released at rest from the equilibrium under F with M = -e F (no roll).
    const ChassisParameters p = truck_of_the_docs();
    const double F = 2.0e4, m_boom = 1500.0;
    ChassisModel chassis(p, loads(F, -p.turret_offset * F, m_boom), 0.0);
    const double z0 = -F / (2.0 * p.spring);
    const double omega = std::sqrt(2.0 * p.spring / p.mass);
    const double zeta = 2.0 * p.damper / (2.0 * std::sqrt(2.0 * p.spring * p.mass));
    EXPECT_NEAR(omega / (2.0 * M_PI), 1.53, 0.01);  // docs/vehicle.md: about 1.5 Hz
    EXPECT_NEAR(zeta, 0.16, 0.01);                  // about 17 % of critical (with the roll's)
    double worst = 0.0;
    for (int k = 1; k <= 3000; ++k) {
        ASSERT_EQ(chassis.advance(1e-3, loads(0.0, 0.0, m_boom)), "");
        worst = std::max(worst, std::fabs(chassis.state().z - free_response(z0, omega, zeta, k * 1e-3)));
        ASSERT_NEAR(chassis.state().phi, 0.0, 1e-15);
    }
    EXPECT_LT(worst, 1e-12 * std::fabs(z0));
}

TEST(TruckChassis, FreeRollHasTheFrequencyAndDampingRatioOfItsRowOfTheEigenproblem) {
    // M_phi = I_c + m_boom h^2, K_phi = 2 k b^2 - h m_boom g, C_phi = 2 c b^2.
    const ChassisParameters p = truck_of_the_docs();
    const double M = 2.0e5, m_boom = 1500.0, b = p.half_track, h = p.turret_height;
    ChassisModel chassis(p, loads(0.0, M, m_boom), 0.0);
    const double inertia = p.roll_inertia + m_boom * h * h;
    const double stiffness = 2.0 * p.spring * b * b - h * m_boom * p.g;
    const double omega = std::sqrt(stiffness / inertia);
    const double zeta = 2.0 * p.damper * b * b / (2.0 * std::sqrt(stiffness * inertia));
    const double phi0 = -M / stiffness;
    EXPECT_NEAR(omega / (2.0 * M_PI), 1.6, 0.05);  // docs/vehicle.md: about 1.6 Hz
    EXPECT_NEAR(zeta, 0.17, 0.01);
    double worst = 0.0;
    // At a step that is not a divisor of the period, and a variable one: the
    // transition is exact for any h.
    double t = 0.0;
    for (int k = 1; k <= 1500; ++k) {
        const double step = (k % 3 == 0) ? 2.7e-3 : 1.3e-3;
        ASSERT_EQ(chassis.advance(step, with_axial(loads(0.0, 0.0, m_boom), p, chassis.state())), "");
        t += step;
        worst = std::max(worst, std::fabs(chassis.state().phi - free_response(phi0, omega, zeta, t)));
        ASSERT_NEAR(chassis.state().z, 0.0, 1e-15);
    }
    EXPECT_LT(worst, 1e-12 * std::fabs(phi0));
}

TEST(TruckChassis, WithTheBoomsRigidInertiaTheFreeVibrationIsTheCoupledEigenproblemSolvedByHand) {
    // boom_inertia_on_chassis, undamped, fed the loads of a rigid boom answering the motion it was
    // given (F = m a + S alpha, M = S a + J alpha at the held accelerations): the chassis then meets
    // no force and vibrates freely with M = M_c + R, whose off-diagonal m e + S couples heave and
    // roll. det(K - lambda M) = 0 is a quadratic in lambda = omega^2, with mode shapes
    // (lambda M_12, K_11 - lambda M_11); from a static deflection at rest the motion is the modal sum
    // x(t) = sum_i phi_i (phi_i' M x0) / (phi_i' M phi_i) cos(omega_i t).
    ChassisParameters p = truck_of_the_docs();
    p.damper = 0.0;
    p.boom_inertia_on_chassis = true;
    BoomLoads start = loads(2.0e4, 1.5e5, 1801.7);  // the boom's rest values (docs/model.md#base-coupling)
    start.S_root = 12384.355;
    start.J_root = 132713.484;
    ChassisModel chassis(p, start, 0.0);
    const double x0[2] = {chassis.state().z, chassis.state().phi};
    const double m = start.m_boom, S = start.S_root, J = start.J_root, e = p.turret_offset, h = p.turret_height;
    const double M11 = p.mass + m, M12 = m * e + S, M22 = p.roll_inertia + m * h * h + m * e * e + 2 * e * S + J;
    const double K11 = 2 * p.spring, K22 = 2 * p.spring * p.half_track * p.half_track - h * m * p.g;
    const double det = M11 * M22 - M12 * M12, sum = K11 * M22 + K22 * M11;
    const double root = std::sqrt(sum * sum - 4 * det * K11 * K22);
    double omega[2], shape[2][2], weight[2];
    for (int i = 0; i < 2; ++i) {
        const double lambda = (sum + (i == 0 ? -root : root)) / (2 * det);
        omega[i] = std::sqrt(lambda);
        shape[i][0] = lambda * M12;
        shape[i][1] = K11 - lambda * M11;
        const double Mx0[2] = {M11 * x0[0] + M12 * x0[1], M12 * x0[0] + M22 * x0[1]};
        const double Mphi[2] = {M11 * shape[i][0] + M12 * shape[i][1], M12 * shape[i][0] + M22 * shape[i][1]};
        weight[i] = (shape[i][0] * Mx0[0] + shape[i][1] * Mx0[1]) /
                    (shape[i][0] * Mphi[0] + shape[i][1] * Mphi[1]);
    }
    // Two distinct modes (0.72 Hz, mostly roll, slowed by the boom's J; 1.51 Hz, mostly heave), both
    // in the heave from this start.
    EXPECT_GT(omega[1] / omega[0], 1.2);
    EXPECT_GT(std::fabs(weight[0] * shape[0][0]), 0.05 * std::fabs(x0[0]));
    EXPECT_GT(std::fabs(weight[1] * shape[1][0]), 0.05 * std::fabs(x0[0]));
    double worst[2] = {0.0, 0.0};
    for (int k = 1; k <= 2000; ++k) {
        const ChassisState& s = chassis.state();
        BoomLoads rigid = start;
        rigid.F_root = m * s.a_base_held + S * s.alpha_base_held;
        rigid.M_root = S * s.a_base_held + J * s.alpha_base_held;
        ASSERT_EQ(chassis.advance(1e-3, with_axial(rigid, p, s)), "");
        const double t = k * 1e-3;
        for (int j = 0; j < 2; ++j) {
            double exact = 0.0;
            for (int i = 0; i < 2; ++i) exact += weight[i] * shape[i][j] * std::cos(omega[i] * t);
            const double got = j == 0 ? chassis.state().z : chassis.state().phi;
            worst[j] = std::max(worst[j], std::fabs(got - exact));
        }
    }
    EXPECT_LT(worst[0], 1e-10 * std::fabs(x0[0]));
    EXPECT_LT(worst[1], 1e-10 * std::fabs(x0[1]));
}

TEST(TruckChassis, TurretMotionAnswersALoadStepAtOnce) {
    // At rest in equilibrium under nothing, a load step: z'' = -F / m_c and
    // phi'' = -(e F + M) / (I_c + m_boom h^2); a_base = z'' + e phi''.
    const ChassisParameters p = truck_of_the_docs();
    const double F = 3.0e3, M = 4.0e4, m_boom = 1200.0, e = p.turret_offset;
    const ChassisModel chassis(p, loads(0.0, 0.0, m_boom), 0.0);
    const TurretMotion u = chassis.turret_motion(loads(F, M, m_boom));
    const double z_acc = -F / p.mass;
    const double phi_acc = -(e * F + M) / (p.roll_inertia + m_boom * p.turret_height * p.turret_height);
    EXPECT_NEAR(u.alpha_base, phi_acc, 1e-12 * std::fabs(phi_acc));
    EXPECT_NEAR(u.a_base, z_acc + e * phi_acc, 1e-12 * std::fabs(z_acc + e * phi_acc));
    EXPECT_EQ(u.omega_base, 0.0);
    // The boom's axial input: its root at height h moves along the boom's -x as the chassis rolls.
    EXPECT_NEAR(u.ax_base, -p.turret_height * phi_acc, 1e-12 * std::fabs(phi_acc));
    EXPECT_EQ(u.theta_base, chassis.state().phi);
}

TEST(TruckChassis, ABoomTooHeavyForTheTurretHeightHasNoEquilibrium) {
    const ChassisParameters p = truck_of_the_docs();
    const double limit = 2.0 * p.spring * p.half_track * p.half_track / (p.turret_height * p.g);
    EXPECT_THROW(ChassisModel(p, loads(0.0, 0.0, 1.001 * limit), 0.0), std::invalid_argument);
    ChassisModel chassis(p, loads(0.0, 0.0, 0.5 * limit), 0.0);
    EXPECT_NE(chassis.advance(1e-3, loads(0.0, 0.0, 1.001 * limit)).find("m_boom"), std::string::npos);
    EXPECT_EQ(chassis.state().time, 0.0);
}

TEST(TruckChassis, ParameterErrorsNameEachParameter) {
    ChassisParameters p = truck_of_the_docs();
    p.spring = 0.0;
    p.damper = -1.0;
    const auto errors = parameter_errors(p);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0].find("spring = 0"), std::string::npos);
    EXPECT_NE(errors[1].find("damper = -1"), std::string::npos);
}

}  // namespace
}  // namespace truck
