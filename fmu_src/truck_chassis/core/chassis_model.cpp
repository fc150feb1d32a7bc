#include "chassis_model.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace truck TB_HIDDEN {

namespace {

// The boom's rigid transverse inertia on (z, phi): the root moves with
// a_base = z'' + e phi'', alpha = phi'', and F = m a + S alpha,
// M + e F = (m e + S) z'' + (m e^2 + 2 e S + J) phi'' (docs/vehicle.md).
Matrix2 rigid_boom_inertia(const ChassisParameters& p, const BoomLoads& b) {
    const double e = p.turret_offset;
    Matrix2 R;
    R(0, 0) = b.m_boom;
    R(0, 1) = R(1, 0) = b.m_boom * e + b.S_root;
    R(1, 1) = b.m_boom * e * e + 2.0 * e * b.S_root + b.J_root;
    return R;
}

std::string first_problem(const ChassisParameters& p, const BoomLoads& loads) {
    const std::vector<std::string> errors = parameter_errors(p);
    if (!errors.empty()) return errors.front();
    std::string problem = load_problem(p, loads);
    if (problem.empty()) problem = inertia_problem(p, loads);
    return problem;
}

}  // namespace

double rigid_axial_force(const ChassisParameters& p, double m_boom, double alpha_base, double theta_base) {
    return m_boom * (p.g * theta_base - p.turret_height * alpha_base);
}

Matrix2 mass_matrix(const ChassisParameters& p, const BoomLoads& loads) {
    const Matrix2 M = Matrix2::diagonal(p.mass, p.roll_inertia + loads.m_boom * p.turret_height * p.turret_height);
    return p.boom_inertia_on_chassis ? M + rigid_boom_inertia(p, loads) : M;
}

Matrix2 damping_matrix(const ChassisParameters& p) {
    return Matrix2::diagonal(2.0 * p.damper, 2.0 * p.damper * p.half_track * p.half_track);
}

Matrix2 stiffness_matrix(const ChassisParameters& p, const BoomLoads& loads) {
    return Matrix2::diagonal(2.0 * p.spring,
                             2.0 * p.spring * p.half_track * p.half_track - p.turret_height * loads.m_boom * p.g);
}

Vector2 generalized_forces(const ChassisParameters& p, const BoomLoads& loads, const ChassisState& held) {
    const double a_held = held.a_base_held, alpha_held = held.alpha_base_held;
    double F = loads.F_root, M = loads.M_root;
    if (p.boom_inertia_on_chassis) {
        // The mass matrix carries the rigid inertia; what the boom transmitted
        // of it answered the motion it was given over the last step.
        F -= loads.m_boom * a_held + loads.S_root * alpha_held;
        M -= loads.S_root * a_held + loads.J_root * alpha_held;
    }
    // M and K carry the rigid axial part m_boom (g phi - h phi'') implicitly;
    // the boom's N_root answered ax_base = -h alpha_held and theta_base =
    // theta_held, so that part at them is taken off and only the rest (the
    // drives', and gravity's beyond first order) acts, held over the step.
    const double N_held = rigid_axial_force(p, loads.m_boom, alpha_held, held.theta_base_held);
    return vector2(-F, -(p.turret_offset * F + M) + p.turret_height * (loads.N_root - N_held));
}

BoomLoads start_loads(const ChassisParameters& p, const BoomLoads& inputs) {
    if (p.start_loads != kStartFromParameters) return inputs;
    BoomLoads start = inputs;
    start.F_root = p.start_F_root;
    start.M_root = p.start_M_root;
    start.m_boom = p.start_m_boom;
    start.N_root = 0.0;
    return start;
}

std::string inertia_problem(const ChassisParameters& p, const BoomLoads& loads) {
    const Matrix2 M = mass_matrix(p, loads);
    const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    if (M(0, 0) > 0.0 && det > 0.0) return "";
    return "S_root = " + std::to_string(loads.S_root) + " and J_root = " + std::to_string(loads.J_root) +
           " make the chassis's mass matrix with the boom's rigid inertia not positive definite (allowed: " +
           "S_root^2 < m_boom J_root, as for any body)";
}

ChassisModel::ChassisModel(const ChassisParameters& p, const BoomLoads& loads, double start_time)
    : p_(p), C_(damping_matrix(p)) {
    const std::string problem = first_problem(p, loads);
    if (!problem.empty()) throw std::invalid_argument(problem);
    const Matrix2 K = stiffness_matrix(p, loads);
    // The static equilibrium K x = Q of the transverse loads, at rest, nothing
    // held. The boom's axial force adds nothing to it: its rigid part at the
    // start roll, m_boom g phi, is the stiffness's -h m_boom g (counted once,
    // whatever pitch the boom was given when it computed its N_root), and the
    // drives' part is a dynamic load that sets things moving after the start
    // (docs/vehicle.md#the-start).
    BoomLoads transverse = loads;
    transverse.N_root = 0.0;
    const Vector2 x = inverse(K) * generalized_forces(p, transverse, ChassisState{});
    s_.time = start_time;
    s_.z = x(0, 0);
    s_.phi = x(1, 0);
}

TurretMotion ChassisModel::start_motion() const {
    TurretMotion m;
    m.theta_base = s_.phi;
    return m;
}

Vector2 ChassisModel::accelerations(const Matrix2& M, const Matrix2& K, const Vector2& Q) const {
    const Vector2 x = vector2(s_.z, s_.phi), v = vector2(s_.z_rate, s_.phi_rate);
    return inverse(M) * (Q - C_ * v - K * x);
}

TurretMotion ChassisModel::turret_motion(const BoomLoads& loads) const {
    const Vector2 acc = accelerations(mass_matrix(p_, loads), stiffness_matrix(p_, loads),
                                      generalized_forces(p_, loads, s_));
    TurretMotion m;
    m.a_base = acc(0, 0) + p_.turret_offset * acc(1, 0);
    m.omega_base = s_.phi_rate;
    m.alpha_base = acc(1, 0);
    m.ax_base = -p_.turret_height * acc(1, 0);
    m.theta_base = s_.phi;
    return m;
}

WheelLoads ChassisModel::wheel_loads() const {
    const double b = p_.half_track, half_weight = 0.5 * p_.mass * p_.g;
    const auto side = [&](double y) {
        return half_weight - p_.spring * (s_.z + y * s_.phi) - p_.damper * (s_.z_rate + y * s_.phi_rate);
    };
    WheelLoads w;
    w.far = side(-b);
    w.boom = side(b);
    return w;
}

const ZohTransition& ChassisModel::transition(double h, const Matrix2& M, const Matrix2& K) {
    if (!(cache_.valid && cache_.h == h && cache_.M == M && cache_.K == K)) {
        cache_.t = zoh_transition(M, C_, K, h);
        cache_.h = h;
        cache_.M = M;
        cache_.K = K;
        cache_.valid = true;
    }
    return cache_.t;
}

std::string ChassisModel::advance_from(double from, double h, const BoomLoads& loads) {
    std::string problem = load_problem(p_, loads);
    if (problem.empty()) problem = inertia_problem(p_, loads);
    if (!problem.empty()) return problem;
    const Matrix2 M = mass_matrix(p_, loads), K = stiffness_matrix(p_, loads);
    const Vector2 Q = generalized_forces(p_, loads, s_);
    const TurretMotion given = turret_motion(loads);
    const ZohTransition& t = transition(h, M, K);
    Matrix<4, 1> state;
    state(0, 0) = s_.z;
    state(1, 0) = s_.phi;
    state(2, 0) = s_.z_rate;
    state(3, 0) = s_.phi_rate;
    const Matrix<4, 1> next = t.A * state + t.B * Q;
    for (double x : next.data)
        if (!std::isfinite(x)) return "the chassis's state became non-finite over this step";
    s_.z = next(0, 0);
    s_.phi = next(1, 0);
    s_.z_rate = next(2, 0);
    s_.phi_rate = next(3, 0);
    s_.a_base_held = given.a_base;
    s_.alpha_base_held = given.alpha_base;
    s_.theta_base_held = given.theta_base;
    s_.time = from + h;
    return "";
}

}  // namespace truck
