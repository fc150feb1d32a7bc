// The telescopic stages as the loads see them (docs/model.md#more-stages-loads):
// stage k >= 2 of line density rhoA_k over its whole length [a_k, X_k], the
// hidden part included, its material moving at (k - 1) v_B. The equation of
// motion lumps the hidden parts at the joints instead; the loads on the base
// and the axial balances weigh them where they are.
#pragma once

#include "hidden_symbols.h"
#include "parameters.h"

namespace tb TB_HIDDEN {

struct StageSpan {
    int k = 2;            // the stage
    double rhoA = 0.0;    // [kg/m]
    double L = 0.0;       // whole length [m]
    double start = 0.0;   // a_k, where its hidden part begins
    double joint = 0.0;   // X_(k-1), where it comes out of stage k - 1
    double end = 0.0;     // X_k, its outer end (the tip for k = N)
    double speed = 1.0;   // k - 1: its material moves at speed v_B
    double mass() const { return rhoA * L; }
};

// Stage 3 or 4's parameters (a switch on a constant index, not upper[k - 3]).
inline const UpperStage& upper_stage(const Parameters& p, int k) { return k == 3 ? p.upper[0] : p.upper[1]; }

// f(StageSpan) for stages 2..N at L2e, inward to outward. Stage k's exposed
// length is L2e + (L_ke0 - L2e0), as beam_segments() has it; a_2 = L1 - L2 + L2e
// and X_2 = L1 + L2e are the two-stage formulas' arithmetic.
template <class F>
void for_each_stage(const Parameters& p, double L2e, F&& f) {
    double X = p.L1;  // X_(k-1)
    for (int k = 2; k <= p.n_stages; ++k) {
        StageSpan s;
        s.k = k;
        double Le = L2e;
        if (k == 2) {
            s.rhoA = p.rhoA2;
            s.L = p.L2;
        } else {
            const UpperStage& u = upper_stage(p, k);
            s.rhoA = u.rhoA;
            s.L = u.L;
            Le = L2e + (u.Le0 - p.L2e0);
        }
        s.joint = X;
        s.start = X - s.L + Le;
        s.end = X + Le;
        s.speed = k - 1.0;
        f(s);
        X = s.end;
    }
}

// The rigid boom's mass and its moments about the root at (L2e, x_P), the real
// distribution with the mass (docs/model.md#base-coupling), and the axial
// momentum of the stages' material per unit v_B with its moment.
struct RigidInertia {
    double m_boom = 0.0, S_root = 0.0, J_root = 0.0;
    double momentum = 0.0;         // sum_k rhoA_k L_k (k - 1)
    double momentum_moment = 0.0;  // sum_k rhoA_k (k - 1) (X_k^2 - a_k^2) / 2
};

inline RigidInertia rigid_inertia(const Parameters& p, double L2e, double x_P) {
    RigidInertia r;
    const double L1 = p.L1;
    r.m_boom = p.rhoA1 * L1;
    r.S_root = p.rhoA1 * L1 * L1 / 2.0;
    r.J_root = p.rhoA1 * L1 * L1 * L1 / 3.0;
    for_each_stage(p, L2e, [&](const StageSpan& s) {
        const double e = s.end, a = s.start;
        r.m_boom += s.mass();
        r.S_root += s.rhoA * (e * e - a * a) / 2.0;
        r.J_root += s.rhoA * (e * e * e - a * a * a) / 3.0;
        r.momentum += s.mass() * s.speed;
        r.momentum_moment += s.rhoA * (e * e - a * a) / 2.0 * s.speed;
    });
    r.m_boom += p.m_P;
    r.S_root += p.m_P * x_P;
    r.J_root += p.m_P * x_P * x_P;
    return r;
}

}  // namespace tb
