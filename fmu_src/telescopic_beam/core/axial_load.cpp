#include "hidden_symbols.h"
#include "axial_load.h"

#include <cmath>

#include "rigid_stages.h"

namespace tb TB_HIDDEN {

AxialBodies::AxialBodies(const Parameters& p) : L1(p.L1), g(p.g), m_P(p.m_P) {
    m_boom = p.rhoA1 * p.L1;
    S1 = p.rhoA1 * p.L1 * p.L1 / 2.0;
    // Stage k's exposed length is L2e + offset.
    for_each_stage(p, 0.0, [&](const StageSpan& s) {
        const int i = count++;
        rhoA[i] = s.rhoA;
        L[i] = s.L;
        half_L[i] = s.L / 2.0;
        mass[i] = s.mass();
        speed[i] = s.speed;
        offset[i] = s.k == 2 ? 0.0 : upper_stage(p, s.k).Le0 - p.L2e0;  // as for_each_stage
        m_boom += s.mass();
        momentum_rate += s.mass() * s.speed;
    });
    m_boom += p.m_P;
}

AxialLoads axial_loads(const AxialBodies& bodies, const AxialMotion& m, const BaseMotion& b, double S_root) {
    // Each point feels the base's axial acceleration, gravity's axial
    // component and the centripetal -omega^2 x of the pitching base.
    const double along = b.ax + bodies.g * std::sin(b.theta);
    const double w2 = b.omega * b.omega;
    // Stage k accelerates at (k - 1) a_B, the mass at a_P + (k_P - 1) a_B on
    // its stage k_P (docs/model.md#more-stages-loads). The step of its ground
    // speed at a joint is an impulse, not part of a_m.
    double F_stages = 0.0, speed_P = 0.0, X = bodies.L1;  // X: the joint X_(k-1)
    for (int i = 0; i < bodies.count; ++i) {
        if (m.x_P > X) speed_P = bodies.speed[i];
        X += m.L2e + bodies.offset[i];  // X_k, the stage's outer end
        const double x_c = X - bodies.half_L[i];  // the stage's centre, its hidden part included
        F_stages += bodies.mass[i] * (along - w2 * x_c + bodies.speed[i] * m.a_B);
    }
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

AxialLoads axial_loads(const Parameters& p, const AxialMotion& m, const BaseMotion& b, double S_root) {
    return axial_loads(AxialBodies(p), m, b, S_root);
}

double first_moment(const AxialBodies& bodies, double L2e, double x_P) {
    double S = bodies.S1, X = bodies.L1;
    for (int i = 0; i < bodies.count; ++i) {
        const double Le = L2e + bodies.offset[i];
        const double a = X - bodies.L[i] + Le, e = X + Le;  // the stage spans [a_k, X_k]
        S += bodies.rhoA[i] * (e * e - a * a) / 2.0;
        X = e;
    }
    return S + bodies.m_P * x_P;
}

double first_moment(const Parameters& p, double L2e, double x_P) { return first_moment(AxialBodies(p), L2e, x_P); }

}  // namespace tb
