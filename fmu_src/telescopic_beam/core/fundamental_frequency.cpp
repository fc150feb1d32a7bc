#include "hidden_symbols.h"
#include "fundamental_frequency.h"

#include <cmath>
#include <limits>

namespace tb TB_HIDDEN {
namespace {

// A(lambda) = lambda W^T (Kd - lambda)^-1 W with W = [sqrt(m_e) U_J, sqrt(m_P) U]:
// the pencil Kd - lambda M is positive definite exactly while the largest
// eigenvalue of this 2 x 2 matrix stays below 1, so the lowest eigenvalue is
// where it reaches 1. A and its derivative are convex and increasing in
// lambda on (0, min Kd).
struct Secular {
    double mu = 0.0;       // largest eigenvalue of A(lambda), minus 1
    double slope = 0.0;    // its derivative in lambda
    double s1 = 0.0, s2 = 0.0;  // its eigenvector
};

Secular secular(const LoadedModes& m, double lambda) {
    double a11 = 0.0, a12 = 0.0, a22 = 0.0, d11 = 0.0, d12 = 0.0, d22 = 0.0;
    const Eigen::Index n = m.Kb.rows();
    for (Eigen::Index i = 0; i < n; ++i) {
        const double k = m.Kb(i, i), gap = k - lambda;
        const double w1 = m.UJ[i], w2 = m.U[i];
        const double r = lambda / gap, dr = k / (gap * gap);  // lambda / (k - lambda) and its derivative
        a11 += r * w1 * w1;
        a12 += r * w1 * w2;
        a22 += r * w2 * w2;
        d11 += dr * w1 * w1;
        d12 += dr * w1 * w2;
        d22 += dr * w2 * w2;
    }
    const double sm = std::sqrt(m.m_e * m.m_P);
    a11 *= m.m_e, a12 *= sm, a22 *= m.m_P, d11 *= m.m_e, d12 *= sm, d22 *= m.m_P;
    const double half_trace = 0.5 * (a11 + a22), half_diff = 0.5 * (a11 - a22);
    const double root = std::sqrt(half_diff * half_diff + a12 * a12);
    Secular s;
    s.mu = half_trace + root - 1.0;
    // Eigenvector of the larger eigenvalue, from whichever row is better conditioned.
    if (half_diff >= 0.0) {
        s.s1 = half_diff + root, s.s2 = a12;
    } else {
        s.s1 = a12, s.s2 = root - half_diff;
    }
    const double norm = std::sqrt(s.s1 * s.s1 + s.s2 * s.s2);
    if (norm > 0.0) {
        s.s1 /= norm, s.s2 /= norm;
    } else {
        s.s1 = 1.0, s.s2 = 0.0;
    }
    s.slope = s.s1 * s.s1 * d11 + 2.0 * s.s1 * s.s2 * d12 + s.s2 * s.s2 * d22;
    return s;
}

// The same for r point masses (more stages): A(lambda) = lambda W^T (Kd -
// lambda)^-1 W with W's columns sqrt(m_j) u_j, its largest eigenvalue by the
// symmetric eigensolver of the r x r matrix.
constexpr int kMaxPointMasses = 4;
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxPointMasses, kMaxPointMasses>;

struct PointMasses {
    int r = 0;
    std::array<const Vec*, kMaxPointMasses> u{};
    std::array<double, kMaxPointMasses> m{};
};

PointMasses point_masses(const LoadedModes& m) {
    PointMasses p;
    p.u[p.r] = &m.UJ, p.m[p.r++] = m.m_e;
    for (int k = 0; k < m.more; ++k) p.u[p.r] = m.UK[k], p.m[p.r++] = m.m_more[k];
    p.u[p.r] = &m.U, p.m[p.r++] = m.m_P;
    return p;
}

struct SecularMany {
    double mu = 0.0, slope = 0.0;
    std::array<double, kMaxPointMasses> s{};  // the eigenvector, per point mass
};

SecularMany secular_many(const LoadedModes& m, const PointMasses& pm, double lambda) {
    const int r = pm.r;
    Small A = Small::Zero(r, r), D = Small::Zero(r, r);
    const Eigen::Index n = m.Kb.rows();
    for (Eigen::Index i = 0; i < n; ++i) {
        const double k = m.Kb(i, i), gap = k - lambda;
        const double q = lambda / gap, dq = k / (gap * gap);
        for (int a = 0; a < r; ++a)
            for (int b = a; b < r; ++b) {
                const double uu = (*pm.u[a])[i] * (*pm.u[b])[i];
                A(a, b) += q * uu;
                D(a, b) += dq * uu;
            }
    }
    for (int a = 0; a < r; ++a)
        for (int b = a; b < r; ++b) {
            const double w = a == b ? pm.m[a] : std::sqrt(pm.m[a] * pm.m[b]);
            A(a, b) *= w, D(a, b) *= w;
            A(b, a) = A(a, b), D(b, a) = D(a, b);
        }
    const Eigen::SelfAdjointEigenSolver<Small> es(A);
    SecularMany out;
    out.mu = es.eigenvalues()[r - 1] - 1.0;
    const auto v = es.eigenvectors().col(r - 1);
    for (int a = 0; a < r; ++a) out.s[a] = v[a];
    out.slope = v.dot(D * v);
    return out;
}

// lowest_eigenvalue for more than two point masses: the same Newton descent
// and Rayleigh quotient as the two-mass path below.
double lowest_eigenvalue_many(const LoadedModes& m) {
    const PointMasses pm = point_masses(m);
    const Eigen::Index n = m.Kb.rows();
    Eigen::Index first = 0;
    for (Eigen::Index i = 1; i < n; ++i)
        if (m.Kb(i, i) < m.Kb(first, first)) first = i;
    double lambda = m.Kb(first, first) / m.M(first, first);
    SecularMany s;
    bool converged = false;
    for (int it = 0; it < 40 && !converged; ++it) {
        s = secular_many(m, pm, lambda);
        if (!std::isfinite(s.mu) || !std::isfinite(s.slope)) break;
        if (s.mu <= 0.0 || s.slope <= 0.0) {
            converged = true;
            break;
        }
        const double step = s.mu / s.slope;
        lambda -= step;
        converged = step <= 4.0 * std::numeric_limits<double>::epsilon() * lambda;
    }
    if (converged && lambda > 0.0) {
        Vec x = Vec::Zero(n);
        for (int a = 0; a < pm.r; ++a) x += (std::sqrt(pm.m[a]) * s.s[a]) * *pm.u[a];
        for (Eigen::Index i = 0; i < n; ++i) x[i] /= m.Kb(i, i) - lambda;
        const double rq = x.dot(m.Kb * x) / x.dot(m.M * x);
        if (std::isfinite(rq) && rq > 0.0 && std::abs(rq - lambda) <= 1e-8 * lambda) return rq;
    }
    return generalized_eigenvalues(m.Kb, m.M)[0];
}

}  // namespace

Vec generalized_eigenvalues(const Mat& K, const Mat& M) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Mat> ges(K, M, Eigen::EigenvaluesOnly);
    return ges.eigenvalues();
}

double lowest_eigenvalue(const LoadedModes& m) {
    if (m.more > 0) return lowest_eigenvalue_many(m);
    const Eigen::Index n = m.Kb.rows();
    Eigen::Index first = 0;
    for (Eigen::Index i = 1; i < n; ++i)
        if (m.Kb(i, i) < m.Kb(first, first)) first = i;
    // Start at the Rayleigh quotient of the lowest bare mode: an upper bound
    // of the root, so Newton on the convex increasing secular function
    // descends monotonically onto it and never reaches a pole.
    double lambda = m.Kb(first, first) / m.M(first, first);
    Secular s;
    bool converged = false;
    for (int it = 0; it < 40 && !converged; ++it) {
        s = secular(m, lambda);
        if (!std::isfinite(s.mu) || !std::isfinite(s.slope)) break;
        if (s.mu <= 0.0 || s.slope <= 0.0) {  // on the root to rounding
            converged = true;
            break;
        }
        const double step = s.mu / s.slope;
        lambda -= step;
        converged = step <= 4.0 * std::numeric_limits<double>::epsilon() * lambda;
    }
    if (converged && lambda > 0.0) {
        // The root's eigenvector (Kd - lambda)^-1 W s, for the Rayleigh quotient of the full matrices.
        const double we = std::sqrt(m.m_e) * s.s1, wp = std::sqrt(m.m_P) * s.s2;
        Vec x(n);
        for (Eigen::Index i = 0; i < n; ++i) x[i] = (we * m.UJ[i] + wp * m.U[i]) / (m.Kb(i, i) - lambda);
        const double rq = x.dot(m.Kb * x) / x.dot(m.M * x);
        if (std::isfinite(rq) && rq > 0.0 && std::abs(rq - lambda) <= 1e-8 * lambda) return rq;
    }
    return generalized_eigenvalues(m.Kb, m.M)[0];
}

Vec solve_bending(const Mat& Kb, const Vec& F) {
    const Vec d = Kb.diagonal();
    Vec x = F.cwiseQuotient(d);
    x += (F - Kb * x).cwiseQuotient(d);
    return x;
}

}  // namespace tb
