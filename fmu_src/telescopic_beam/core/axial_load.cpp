#include "hidden_symbols.h"
#include "axial_load.h"

#include <cmath>

namespace tb TB_HIDDEN {

AxialLoads axial_loads(const Parameters& p, const AxialMotion& m, const BaseMotion& b, double S_root) {
    // Each point feels the base's axial acceleration, gravity's axial
    // component and the centripetal -omega^2 x of the pitching base.
    const double along = b.ax + p.g * std::sin(b.theta);
    const double w2 = b.omega * b.omega;
    const bool on_telescopic = m.x_P > p.L1;
    // The mass rides the telescopic beam's acceleration there; the step of its
    // ground speed at the joint is an impulse, not part of a_m.
    const double a_m = m.a_P + (on_telescopic ? m.a_B : 0.0);
    const double m_2 = p.rhoA2 * p.L2;
    const double x_c2 = p.L1 + m.L2e - p.L2 / 2.0;  // the telescopic beam's centre, overlap included
    const double m_boom = p.rhoA1 * p.L1 + m_2 + p.m_P;
    AxialLoads out;
    out.F_drive_P = p.m_P * (along - w2 * m.x_P + a_m);
    // The extension drive carries the mass's drive force while the mass rides its beam.
    out.F_drive_B = m_2 * (along - w2 * x_c2 + m.a_B) + (on_telescopic ? out.F_drive_P : 0.0);
    out.N_root = m_boom * along - w2 * S_root + m_2 * m.a_B + p.m_P * a_m;
    return out;
}

double first_moment(const Parameters& p, double L2e, double x_P) {
    const double tip = p.L1 + L2e, overlap = p.L1 - p.L2 + L2e;
    return p.rhoA1 * p.L1 * p.L1 / 2.0 + p.rhoA2 * (tip * tip - overlap * overlap) / 2.0 + p.m_P * x_P;
}

}  // namespace tb
