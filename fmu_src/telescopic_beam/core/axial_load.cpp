#include "hidden_symbols.h"
#include "axial_load.h"

#include <cmath>

namespace tb TB_HIDDEN {

AxialBodies::AxialBodies(const Parameters& p) : L1(p.L1), g(p.g), m_P(p.m_P) {
    m_boom = p.rhoA1 * p.L1;
    S1 = p.rhoA1 * p.L1 * p.L1 / 2.0;
    J1 = p.rhoA1 * p.L1 * p.L1 * p.L1 / 3.0;
    // Stage k's exposed length is L2e + offset: L_ke - L2e stays L_ke0 - L2e0
    // (docs/model.md#more-stages-kinematics), as beam_segments() has it.
    for (int k = 2; k <= p.n_stages; ++k) {
        const int i = count++;
        const UpperStage& u = k == 3 ? p.upper[0] : p.upper[1];  // stages 3 and 4
        rhoA[i] = k == 2 ? p.rhoA2 : u.rhoA;
        L[i] = k == 2 ? p.L2 : u.L;
        offset[i] = k == 2 ? 0.0 : u.Le0 - p.L2e0;
        half_L[i] = L[i] / 2.0;
        mass[i] = rhoA[i] * L[i];
        speed[i] = k - 1.0;
        m_boom += mass[i];
        momentum_rate += mass[i] * speed[i];
    }
    m_boom += p.m_P;
}

AxialLoads axial_loads(const AxialBodies& bodies, const AxialMotion& m, const BaseMotion& b) {
    // Each point feels the base's axial acceleration, gravity's axial
    // component and the centripetal -omega^2 x of the pitching base.
    const double along = b.ax + bodies.g * std::sin(b.theta);
    const double w2 = b.omega * b.omega;
    // Stage k accelerates at (k - 1) a_B, the mass at a_P + (k_P - 1) a_B on
    // its stage k_P (docs/model.md#more-stages-loads). The step of its ground
    // speed at a joint is an impulse, not part of a_m.
    double F_stages = 0.0, S_root = bodies.S1, speed_P = 0.0, X = bodies.L1;  // X: the joint X_(k-1)
    for (int i = 0; i < bodies.count; ++i) {
        if (m.x_P > X) speed_P = bodies.speed[i];
        X += m.L2e + bodies.offset[i];            // X_k, the stage's outer end
        const double x_c = X - bodies.half_L[i];  // the stage's centre, its hidden part included
        S_root += bodies.mass[i] * x_c;
        F_stages += bodies.mass[i] * (along - w2 * x_c + bodies.speed[i] * m.a_B);
    }
    S_root += bodies.m_P * m.x_P;
    const bool riding = speed_P > 0.0;
    const double a_m = riding ? m.a_P + speed_P * m.a_B : m.a_P;
    AxialLoads out;
    out.F_drive_P = bodies.m_P * (along - w2 * m.x_P + a_m);
    // The one extension system pushes every telescopic stage, and carries the
    // mass's drive force while the mass rides one of them.
    out.F_drive_B = F_stages + (riding ? out.F_drive_P : 0.0);
    out.N_root = bodies.m_boom * along - w2 * S_root + bodies.momentum_rate * m.a_B + bodies.m_P * a_m;
    return out;
}

AxialLoads axial_loads(const Parameters& p, const AxialMotion& m, const BaseMotion& b) {
    return axial_loads(AxialBodies(p), m, b);
}

RigidInertia rigid_inertia(const AxialBodies& bodies, double L2e, double x_P) {
    RigidInertia r;
    r.m_boom = bodies.m_boom;
    r.S_root = bodies.S1;
    r.J_root = bodies.J1;
    r.momentum = bodies.momentum_rate;
    double X = bodies.L1;  // the joint X_(k-1)
    for (int i = 0; i < bodies.count; ++i) {
        const double Le = L2e + bodies.offset[i];
        const double a = X - bodies.L[i] + Le, e = X + Le;  // the stage spans [a_k, X_k]
        r.S_root += bodies.mass[i] * (e - bodies.half_L[i]);  // at its centre, as axial_loads has it
        r.J_root += bodies.rhoA[i] * (e * e * e - a * a * a) / 3.0;
        r.momentum_moment += bodies.rhoA[i] * (e * e - a * a) / 2.0 * bodies.speed[i];
        X = e;
    }
    r.S_root += bodies.m_P * x_P;
    r.J_root += bodies.m_P * x_P * x_P;
    return r;
}

double first_moment(const Parameters& p, double L2e, double x_P) { return rigid_inertia(AxialBodies(p), L2e, x_P).S_root; }

}  // namespace tb
