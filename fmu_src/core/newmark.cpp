#include "newmark.h"

namespace tb {

void newmark_step(const ModalSystem& sys, double h, NewmarkState& s) {
    const Vec q_pred = s.q + h * s.qd + (0.25 * h * h) * s.qdd;
    const Vec qd_pred = s.qd + (0.5 * h) * s.qdd;
    Mat A = sys.M + (0.5 * h) * sys.C + (0.25 * h * h) * sys.K;
    const Vec rhs = sys.F - sys.C * qd_pred - sys.K * q_pred;
    // C and K are not symmetric once the drives move: LU with partial pivoting.
    const Vec qdd_new = A.partialPivLu().solve(rhs);
    s.q = q_pred + (0.25 * h * h) * qdd_new;
    s.qd = qd_pred + (0.5 * h) * qdd_new;
    s.qdd = qdd_new;
}

}  // namespace tb
