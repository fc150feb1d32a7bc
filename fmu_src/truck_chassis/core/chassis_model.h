// The chassis of docs/vehicle.md as a co-simulation unit: heave z and roll phi
// of a rigid chassis on a spring and a damper each side,
//
//     M x'' + C x' + K x = Q,   x = (z, phi),
//     M = diag(m_c, I_c + m_boom h^2),  C = diag(2c, 2c b^2),  K = diag(2k, 2k b^2 - h m_boom g),
//     Q = (-F_root, -(e F_root + M_root) + h (N_root - N_held)),
//
// the boom's rigid axial inertia and axial weight on the turret height kept in
// M and K from m_boom, and of the boom's axial force N_root only what the
// rigid part at the held motion, N_held = m_boom (ax_base + g theta_base)
// of the last step, leaves: the drives' part, exchanged explicitly
// (docs/vehicle.md, the axial force). It gives the turret's motion to first
// order in phi (docs/model.md#base-coupling, #axial-load): a_base = z'' + e phi'',
// omega_base = phi', alpha_base = phi'', ax_base = -h phi'', theta_base = phi.
// Over a step the loads are held and the state advances by the exact
// zero-order-hold transition.
#pragma once

#include <string>

#include "chassis_parameters.h"
#include "hidden_symbols.h"
#include "small_matrix.h"
#include "zoh_transition.h"

namespace truck TB_HIDDEN {

struct ChassisState {
    double time = 0.0;
    double z = 0.0, phi = 0.0;            // [m], [rad]
    double z_rate = 0.0, phi_rate = 0.0;  // [m/s], [rad/s]
    // The turret's motion the boom was given over the last step: with
    // boom_inertia_on_chassis the boom's loads are taken less the rigid
    // inertia at these accelerations (zero before the first step).
    double a_base_held = 0.0, alpha_base_held = 0.0;
    // theta_base given over the last step (ax_base's is -h alpha_base_held):
    // the boom's N_root is taken less its rigid part at them. Nothing is held
    // at the start: the boom's start is level (theta_base = 0), as the harness,
    // the container and fmpy give it; with start_loads = 1 the first step takes
    // no N_root at all (start_loads()).
    double theta_base_held = 0.0;
};

struct TurretMotion {
    double a_base = 0.0, omega_base = 0.0, alpha_base = 0.0;
    double ax_base = 0.0, theta_base = 0.0;  // along the boom's +x; its pitch (boom sideways)
};

// Half the chassis's weight plus what the spring and the damper of a side carry.
struct WheelLoads {
    double far = 0.0;   // y = -b [N]
    double boom = 0.0;  // y = +b [N]
    double smallest() const { return far < boom ? far : boom; }
};

// The boom's axial force on the turret as a rigid body, to first order:
// N_x = m_boom (g theta_base + ax_base) = m_boom (g phi - h phi'').
double rigid_axial_force(const ChassisParameters& p, double m_boom, double alpha_base, double theta_base);
Matrix2 mass_matrix(const ChassisParameters& p, const BoomLoads& loads);
Matrix2 damping_matrix(const ChassisParameters& p);
Matrix2 stiffness_matrix(const ChassisParameters& p, const BoomLoads& loads);
// Q on (z, phi) from the boom's loads; held: the turret's motion of the last
// step (the accelerations used with boom_inertia_on_chassis only).
Vector2 generalized_forces(const ChassisParameters& p, const BoomLoads& loads, const ChassisState& held);

// The loads the chassis starts from (p.start_loads): the inputs, or the
// start_* parameters with the inputs' S_root and J_root and no axial force
// (its rigid part is the matrices', the drives' is nil at rest).
BoomLoads start_loads(const ChassisParameters& p, const BoomLoads& inputs);

class ChassisModel {
public:
    // At rest in its static equilibrium K x = Q under the transverse `loads`
    // (N_root adds nothing at rest, docs/vehicle.md#the-start), at start_time.
    // Throws std::invalid_argument when the parameters or the loads admit none.
    ChassisModel(const ChassisParameters& p, const BoomLoads& loads, double start_time);

    // At the current state, with these loads (they act at once).
    TurretMotion turret_motion(const BoomLoads& loads) const;
    // The turret's motion at the start, at rest in the start pose: what the
    // outputs give while initialization lasts, whatever inputs are set then.
    TurretMotion start_motion() const;
    WheelLoads wheel_loads() const;

    // Advances by h > 0 with the loads held over the step; "" or why not (the
    // state is then unchanged).
    std::string advance(double h, const BoomLoads& loads) { return advance_from(s_.time, h, loads); }
    // The same from the master's communication point `from` (the current time
    // up to rounding): the time becomes from + h, so the clock follows the master's.
    std::string advance_from(double from, double h, const BoomLoads& loads);

    const ChassisParameters& parameters() const { return p_; }
    const ChassisState& state() const { return s_; }
    // A state of a model with the same parameters (the caller checks its values).
    void restore(const ChassisState& s) { s_ = s; }

private:
    Vector2 accelerations(const Matrix2& M, const Matrix2& K, const Vector2& Q) const;
    const ZohTransition& transition(double h, const Matrix2& M, const Matrix2& K);

    ChassisParameters p_;
    Matrix2 C_;
    ChassisState s_;
    // The transition is computed again only when h, M or K changed: never in
    // a run at a fixed step with the direct coupling (M and K hold m_boom only).
    struct CachedTransition {
        bool valid = false;
        double h = 0.0;
        Matrix2 M, K;
        ZohTransition t;
    } cache_;
};

// Why the mass matrix of these loads is not positive definite, or "" (only
// boom_inertia_on_chassis can make it so, through S_root and J_root).
std::string inertia_problem(const ChassisParameters& p, const BoomLoads& loads);

}  // namespace truck
