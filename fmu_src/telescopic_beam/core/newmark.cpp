#include "hidden_symbols.h"
#include "newmark.h"

#include <cmath>
#include <utility>

#include "parameters.h"

namespace tb TB_HIDDEN {
namespace {

// y -= a x over two distinct columns of m entries, said so with __restrict so
// that the elimination's inner loop runs on vector registers.
template <Eigen::Index m>
void subtract_scaled(double a, const double* __restrict x, double* __restrict y) {
    for (Eigen::Index i = 0; i < m; ++i) y[i] -= x[i] * a;
}

// Gaussian elimination with partial pivoting on A x = rhs, in place (A is
// overwritten, rhs becomes x). The same arithmetic as an LU with partial
// pivoting, without the factor kept: at n <= 16 the blocking logic of
// Eigen's dynamic-size LU costs more than it saves (docs/performance.md).
// The size n and the column k are known to the compiler, so every loop has
// a fixed count and unrolls; the operations and their order are those of
// the textbook loops for any n.
template <Eigen::Index n, Eigen::Index k>
void eliminate(double* __restrict A, double* __restrict rhs) {
    if constexpr (k < n) {
        auto at = [A](Eigen::Index i, Eigen::Index j) -> double& { return A[i + j * n]; };
        Eigen::Index p = k;
        for (Eigen::Index i = k + 1; i < n; ++i)
            if (std::abs(at(i, k)) > std::abs(at(p, k))) p = i;
        if (p != k) {
            for (Eigen::Index j = k; j < n; ++j) std::swap(at(k, j), at(p, j));
            std::swap(rhs[k], rhs[p]);
        }
        const double inv = 1.0 / at(k, k);
        for (Eigen::Index i = k + 1; i < n; ++i) at(i, k) *= inv;
        for (Eigen::Index j = k + 1; j < n; ++j) subtract_scaled<n - k - 1>(at(k, j), &at(k + 1, k), &at(k + 1, j));
        for (Eigen::Index i = k + 1; i < n; ++i) rhs[i] -= at(i, k) * rhs[k];
        eliminate<n, k + 1>(A, rhs);
    }
}

template <Eigen::Index N>
void solve_fixed(double* __restrict A, double* __restrict rhs) {
    constexpr Eigen::Index n = N;
    eliminate<n, 0>(A, rhs);
    for (Eigen::Index k = n - 1; k >= 0; --k) {
        double x = rhs[k];
        for (Eigen::Index j = k + 1; j < n; ++j) x -= A[k + j * n] * rhs[j];
        rhs[k] = x / A[k + k * n];
    }
}

template <Eigen::Index... N>
void solve_sized(Eigen::Index n, double* A, double* rhs, std::integer_sequence<Eigen::Index, N...>) {
    // One instance per n = 1 .. kMaxModes; the one of this n runs.
    (void)((n == N + 1 ? (solve_fixed<N + 1>(A, rhs), true) : false) || ...);
}

void solve_in_place(Mat& A, Vec& rhs) {
    solve_sized(A.rows(), A.data(), rhs.data(), std::make_integer_sequence<Eigen::Index, kMaxModes>{});
}

}  // namespace

void newmark_predict(double h, const NewmarkState& s, Vec& q_pred, Vec& qd_pred) {
    q_pred = s.q + h * s.qd + (0.25 * h * h) * s.qdd;
    qd_pred = s.qd + (0.5 * h) * s.qdd;
}

void newmark_correct(double h, Mat& A, Vec& rhs, const Vec& q_pred, const Vec& qd_pred, NewmarkState& s) {
    // C and K are not symmetric once the drives move: partial pivoting.
    solve_in_place(A, rhs);
    s.q = q_pred + (0.25 * h * h) * rhs;
    s.qd = qd_pred + (0.5 * h) * rhs;
    s.qdd = rhs;
}

void newmark_step(const ModalSystem& sys, double h, NewmarkState& s) {
    Vec q_pred, qd_pred;
    newmark_predict(h, s, q_pred, qd_pred);
    Mat A = sys.M + (0.5 * h) * sys.C + (0.25 * h * h) * sys.K;
    Vec qdd_new = sys.F - sys.C * qd_pred - sys.K * q_pred;
    newmark_correct(h, A, qdd_new, q_pred, qd_pred, s);
}

}  // namespace tb
