// The axial force of the boom on the base and the forces the two drives push
// (docs/model.md#axial-load): momentum balances of the rigid bodies along x.
#pragma once

#include <array>

#include "hidden_symbols.h"
#include "modal_matrices.h"
#include "parameters.h"

namespace tb TB_HIDDEN {

// Where the bodies are and how the drives accelerate them, relative to the base.
struct AxialMotion {
    double L2e = 0.0, x_P = 0.0;
    double a_B = 0.0;  // the telescopic beam's acceleration dv_B/dt
    double a_P = 0.0;  // the mass's acceleration relative to its beam dv_P/dt
};

struct AxialLoads {
    double N_root = 0.0;     // of the boom on the base, positive along -x [N]
    double F_drive_P = 0.0;  // of the trolley's drive on the mass, along +x [N]
    double F_drive_B = 0.0;  // of the extension drive on the telescopic beam, along +x [N]
};

// The rigid bodies' constants of one parameter set, what the axial balances
// read every internal step: the stages' masses, lengths and speed factors
// (stage k's material moves at (k - 1) v_B) and the offsets L_ke0 - L2e0 of
// their exposed lengths (docs/model.md#more-stages-loads).
struct AxialBodies {
    double L1 = 0.0, g = 0.0, m_P = 0.0;
    double m_boom = 0.0;         // the whole boom with the mass
    double S1 = 0.0, J1 = 0.0;   // the constant beam's first and second moments about the root
    double momentum_rate = 0.0;  // sum over the telescopic stages of m_k (k - 1)
    int count = 0;               // telescopic stages, n_stages - 1
    std::array<double, kMaxStages - 1> rhoA{}, L{}, half_L{}, mass{}, speed{}, offset{};
    explicit AxialBodies(const Parameters& p);
};

// Rigid bodies: the deflection's axial effects are of second order and left
// out. The centripetal term of the whole boom takes its first moment S_root
// (docs/model.md#base-coupling) at this configuration, summed in the same
// walk over the stages as their centres.
AxialLoads axial_loads(const AxialBodies& bodies, const AxialMotion& m, const BaseMotion& b);
AxialLoads axial_loads(const Parameters& p, const AxialMotion& m, const BaseMotion& b);

// The rigid boom's mass and its moments about the root at (L2e, x_P), over
// the real distribution with the mass (docs/model.md#base-coupling,
// #more-stages-loads: every stage over its whole [a_k, X_k]), and the axial
// momentum of the stages' material per unit v_B with its moment.
struct RigidInertia {
    double m_boom = 0.0, S_root = 0.0, J_root = 0.0;
    double momentum = 0.0;         // sum_k rhoA_k L_k (k - 1)
    double momentum_moment = 0.0;  // sum_k rhoA_k (k - 1) (X_k^2 - a_k^2) / 2
};
RigidInertia rigid_inertia(const AxialBodies& bodies, double L2e, double x_P);

// The first moment of the boom's mass about the root at (L2e, x_P)
// (docs/model.md#base-coupling: S_root, the hidden parts included): each
// stage's mass at its centre X_k - L_k / 2.
double first_moment(const Parameters& p, double L2e, double x_P);

// The axial loads' impulses since the outputs were last evaluated. A master
// holds an output over its whole communication step, so the outputs are the
// means over that interval, not the last internal step's values: within an
// internal step the drives' accelerations are constant, so the mean is the
// axial momentum's change over the interval divided by its length, and an
// end stop's velocity step -v within one internal step passes the impulse
// m v for any communication step (docs/model.md#axial-load).
struct AxialImpulse {
    AxialLoads sum;     // each internal step's loads times its length [N s]
    double span = 0.0;  // the interval's length [s]; 0: no step since the last evaluation

    void add(const AxialLoads& l, double h) {
        sum.N_root += l.N_root * h;
        sum.F_drive_P += l.F_drive_P * h;
        sum.F_drive_B += l.F_drive_B * h;
        span += h;
    }
    AxialLoads mean() const { return AxialLoads{sum.N_root / span, sum.F_drive_P / span, sum.F_drive_B / span}; }
};

}  // namespace tb
