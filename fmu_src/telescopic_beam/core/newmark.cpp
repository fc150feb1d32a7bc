#include "hidden_symbols.h"
#include "newmark.h"

#include <cmath>
#include <utility>

namespace tb TB_HIDDEN {
namespace {

// y -= a x over two distinct columns, said so with __restrict so that the
// elimination's inner loop runs on vector registers.
void subtract_scaled(Eigen::Index n, double a, const double* __restrict x, double* __restrict y) {
    for (Eigen::Index i = 0; i < n; ++i) y[i] -= x[i] * a;
}

// Gaussian elimination with partial pivoting on A x = rhs, in place (A is
// overwritten, rhs becomes x). The same arithmetic as an LU with partial
// pivoting, without the factor kept: at n <= 16 Eigen's dynamic-size LU
// spends a third of its 320 ns (n = 8) on blocking logic it does not need.
void solve_in_place(Mat& A, Vec& rhs) {
    const Eigen::Index n = A.rows();
    for (Eigen::Index k = 0; k < n; ++k) {
        Eigen::Index p = k;
        for (Eigen::Index i = k + 1; i < n; ++i)
            if (std::abs(A(i, k)) > std::abs(A(p, k))) p = i;
        if (p != k) {
            for (Eigen::Index j = k; j < n; ++j) std::swap(A(k, j), A(p, j));
            std::swap(rhs[k], rhs[p]);
        }
        const double inv = 1.0 / A(k, k);
        for (Eigen::Index i = k + 1; i < n; ++i) A(i, k) *= inv;
        for (Eigen::Index j = k + 1; j < n; ++j) subtract_scaled(n - k - 1, A(k, j), &A(k + 1, k), &A(k + 1, j));
        for (Eigen::Index i = k + 1; i < n; ++i) rhs[i] -= A(i, k) * rhs[k];
    }
    for (Eigen::Index k = n - 1; k >= 0; --k) {
        double x = rhs[k];
        for (Eigen::Index j = k + 1; j < n; ++j) x -= A(k, j) * rhs[j];
        rhs[k] = x / A(k, k);
    }
}

}  // namespace

void newmark_step(const ModalSystem& sys, double h, NewmarkState& s) {
    const Vec q_pred = s.q + h * s.qd + (0.25 * h * h) * s.qdd;
    const Vec qd_pred = s.qd + (0.5 * h) * s.qdd;
    Mat A = sys.M + (0.5 * h) * sys.C + (0.25 * h * h) * sys.K;
    Vec qdd_new = sys.F - sys.C * qd_pred - sys.K * q_pred;
    // C and K are not symmetric once the drives move: partial pivoting.
    solve_in_place(A, qdd_new);
    s.q = q_pred + (0.25 * h * h) * qdd_new;
    s.qd = qd_pred + (0.5 * h) * qdd_new;
    s.qdd = qdd_new;
}

}  // namespace tb
