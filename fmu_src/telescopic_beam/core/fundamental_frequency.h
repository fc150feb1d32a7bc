// f1 of docs/model.md#outputs: the lowest natural frequency of K_bend x = w^2 M x
// with m_e and m_P, and the static solve of u_static, once per communication step.
#pragma once

#include <array>

#include "hidden_symbols.h"
#include "modal_types.h"

namespace tb TB_HIDDEN {

// The loaded boom's mass matrix in the bare stepped beam's modes
// (docs/model.md#galerkin): the modes are K_bend- and mass-orthonormal, so
// K_bend = diag(w_i^2) and M = I + m_e U_J U_J^T + m_P U U^T, a rank-2
// update of the identity, to rounding.
struct LoadedModes {
    const Mat& Kb;   // K_bend
    const Mat& M;    // the full mass matrix, as assembled
    const Vec& UJ;   // the modes at the joint x = L1, carrying m_e
    double m_e;
    const Vec& U;    // the modes at the mass
    double m_P;
    // docs/model.md#more-stages: the joint masses m_e,k of stages 3 and 4 and
    // the modes at their joints (none for two stages).
    int more = 0;
    std::array<const Vec*, 2> UK{};
    std::array<double, 2> m_more{};
};

// Lowest eigenvalue w^2 of Kb x = w^2 M x. The structure above makes it the
// smallest root of a 2 x 2 secular equation (r x r for r point masses, up to
// 4 with more stages) below the lowest bare w_i^2: a
// handful of Newton steps on n terms each, where a dense solve needs
// factorizations. The root's eigenvector then gives the Rayleigh quotient of
// the full Kb and M, so that the result is that of the matrices as assembled
// (Kb and M off the structure by rounding change it at second order only).
// Nothing depends on history: a restored run gives the same bits. Should the
// iteration fail (not finite, no convergence), the dense generalized
// eigensolver answers.
double lowest_eigenvalue(const LoadedModes& m);

// Every eigenvalue of K x = lambda M x, ascending, by Eigen's dense
// generalized eigensolver (the fallback above). One definition for the core
// and its tests: the solver is the costliest template of the core to compile.
Vec generalized_eigenvalues(const Mat& K, const Mat& M);

// x = Kb^-1 F for K_bend diagonal to rounding: the diagonal solve and one
// step of iterative refinement with the full Kb.
Vec solve_bending(const Mat& Kb, const Vec& F);

}  // namespace tb
