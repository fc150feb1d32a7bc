// Newmark average acceleration (gamma = 1/2, beta = 1/4), docs/model.md#time-integration:
// implicit, with the matrices of the new time level.
#pragma once

#include "hidden_symbols.h"
#include "modal_matrices.h"
#include "modal_types.h"

namespace tb TB_HIDDEN {

struct NewmarkState {
    Vec q, qd, qdd;
};

// Advances s by h with sys evaluated at t + h.
void newmark_step(const ModalSystem& sys, double h, NewmarkState& s);

// The same in two halves, for a system given by its step matrix and
// right-hand side (modal_matrices.h, newmark_system): the predictors of q
// and qd, then, with A = M + h/2 C + h^2/4 K and rhs = F - C qd_pred - K q_pred,
// the solve and the update of s. A and rhs are overwritten.
void newmark_predict(double h, const NewmarkState& s, Vec& q_pred, Vec& qd_pred);
void newmark_correct(double h, Mat& A, Vec& rhs, const Vec& q_pred, const Vec& qd_pred, NewmarkState& s);

}  // namespace tb
