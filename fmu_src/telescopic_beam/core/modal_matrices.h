// M q'' + C q' + K q = F of docs/model.md#galerkin from the L2e-only terms, the
// point terms at the mass and the motion of the drives.
#pragma once

#include "hidden_symbols.h"
#include "modal_basis.h"
#include "modal_types.h"
#include "parameters.h"
#include "step_terms.h"

namespace tb TB_HIDDEN {

// The rigid motion of the base, small angles (docs/model.md#base-coupling).
struct BaseMotion {
    double a = 0.0;      // a_base: acceleration of the root along +u [m/s^2]
    double omega = 0.0;  // omega_base: pitch rate, positive tip rising [rad/s]
    double alpha = 0.0;  // alpha_base: its derivative [rad/s^2]
    // The axial part (docs/model.md#axial-load): only the root's axial load and
    // the drive forces see these; the transverse equations keep g along -u.
    double ax = 0.0;     // ax_base: acceleration of the root along +x [m/s^2]
    double theta = 0.0;  // theta_base: pitch angle, tip up positive, for g sin(theta) [rad]
};

struct Motion {
    double v_B = 0.0, a_B = 0.0;  // extension velocity and acceleration
    double v = 0.0, a = 0.0;      // ground velocity and acceleration of the mass (relative to the base)
    BaseMotion base;
};

struct ModalSystem {
    Mat M, C, K;
    Vec F;
};

struct LoadCase {
    double m_P = 0.0, g = 0.0, zeta = 0.0;
    Formulation formulation = Formulation::consistent;
    double L1 = 0.0;  // where m_e sits: its share of alpha_base x
};

// From the fields of the basis (the table's measure and the tests' reference).
void assemble_system(const LengthTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc,
                     ModalSystem& out);
// From what the step interpolates (step_terms.h), with M_b = I and
// K_b = diag(omega^2): the same system to rounding. t must be combined for
// lc.formulation.
void assemble_system(const StepTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc,
                     ModalSystem& out);

// The implicit Newmark step's matrix M + h/2 C + h^2/4 K and right-hand side
// F - C qd - K q (docs/model.md#time-integration) of the system the
// StepTerms overload of assemble_system gives, from its factors, without
// forming M, C and K: a quarter of their entries' work.
void newmark_system(const StepTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc, double h,
                    const Vec& q, const Vec& qd, Mat& A, Vec& rhs);
// M = I + m_e U_J U_J^T + m_P U U^T of that system.
void mass_matrix(const StepTerms& t, const PointTerms& p, double m_P, Mat& M);

// F alone: -(g + A) projected on the modes (docs/model.md#base-coupling). Formulation 2
// changes only M, C and K: here w = v is the mass's real speed in both.
Vec load_vector(const LengthTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc);
Vec load_vector(const StepTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc);

}  // namespace tb
