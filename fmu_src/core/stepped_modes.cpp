#include "stepped_modes.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mode_shape.h"
#include "quadrature.h"

namespace tb {
namespace {

const double kPi = std::acos(-1.0);

// Scaled derivative of order m of the four basis functions at xi, divided by b^m:
// cos(b xi + m pi/2), sin(b xi + m pi/2), (-1)^m exp(-b xi), exp(-b (l - xi)).
std::array<double, 4> scaled_basis(double b, double xi, double l, int m) {
    const double th = b * xi;
    const double c = std::cos(th), s = std::sin(th);
    static constexpr double cs[4][2] = {{1, 0}, {0, -1}, {-1, 0}, {0, 1}};  // cos(th + m pi/2) = a cos + b sin
    const double cosm = cs[m][0] * c + cs[m][1] * s;
    const double sinm = -cs[m][1] * c + cs[m][0] * s;  // sin(th + m pi/2)
    const double e3 = std::exp(-th) * ((m % 2) ? -1.0 : 1.0);
    const double e4 = std::exp(-b * (l - xi));
    return {cosm, sinm, e3, e4};
}

using Mat8 = Eigen::Matrix<double, 8, 8>;

// Rows: u(0), u'(0) on the constant beam; continuity of u, u', EI u'', EI u'''
// at x = L1; u'' = u''' = 0 at the tip (paper Eq. 8). Each row is divided by
// its largest physical scale so that all entries are O(1).
Mat8 boundary_system(const BeamSegments& b, double L2e, double omega) {
    const double b1 = std::pow(omega * omega * b.rhoA1 / b.EI1, 0.25);
    const double b2 = std::pow(omega * omega * b.rhoA2 / b.EI2, 0.25);
    Mat8 A = Mat8::Zero();
    for (int m = 0; m < 2; ++m) {
        const auto r = scaled_basis(b1, 0.0, b.L1, m);
        for (int k = 0; k < 4; ++k) A(m, k) = r[k];
    }
    for (int m = 0; m < 4; ++m) {
        const double s1 = std::pow(b1, m) * (m >= 2 ? b.EI1 : 1.0);
        const double s2 = std::pow(b2, m) * (m >= 2 ? b.EI2 : 1.0);
        const double scale = std::max(s1, s2);
        const auto r1 = scaled_basis(b1, b.L1, b.L1, m);
        const auto r2 = scaled_basis(b2, 0.0, L2e, m);
        for (int k = 0; k < 4; ++k) {
            A(2 + m, k) = r1[k] * s1 / scale;
            A(2 + m, 4 + k) = -r2[k] * s2 / scale;
        }
    }
    for (int m = 2; m < 4; ++m) {
        const auto r = scaled_basis(b2, L2e, L2e, m);
        for (int k = 0; k < 4; ++k) A(4 + m, 4 + k) = r[k];
    }
    return A;
}

// Clamped-clamped natural frequencies of a uniform member below lambda = b l:
// roots of cos(lambda) cosh(lambda) = 1, counted in closed form.
int clamped_clamped_below(double lambda) {
    // Counted in double: lambda / pi may exceed an int for extreme trial frequencies.
    const double j = std::floor(lambda / kPi);
    if (!(j < 1e9)) throw std::runtime_error("eigen_roots: trial frequency beyond any resolvable mode");
    // sign(1 - cosh cos), written as sign(1/cosh - cos) to avoid overflow.
    const double f = 1.0 / std::cosh(std::min(lambda, 700.0)) - std::cos(lambda);
    const int s = f > 0 ? 1 : (f < 0 ? -1 : 0);
    const int jj = static_cast<int>(j);
    const int pm = (jj % 2 == 0) ? 1 : -1;
    return jj - (1 - pm * s) / 2;
}

// Dynamic stiffness of a uniform member, end DOFs (w0, w0', wl, wl'): the
// matrix whose quadratic form is int (EI w''^2 - omega^2 rhoA w^2) dx over
// the exact harmonic solution with those end values.
Eigen::Matrix4d member_dynamic_stiffness(double EI, double rhoA, double l, double omega) {
    const double b = std::pow(omega * omega * rhoA / EI, 0.25);
    Eigen::Matrix4d D, B;
    for (int k = 0; k < 4; ++k) {
        const auto v0 = scaled_basis(b, 0.0, l, 0), d0 = scaled_basis(b, 0.0, l, 1);
        const auto vl = scaled_basis(b, l, l, 0), dl = scaled_basis(b, l, l, 1);
        const auto s0 = scaled_basis(b, 0.0, l, 2), t0 = scaled_basis(b, 0.0, l, 3);
        const auto sl = scaled_basis(b, l, l, 2), tl = scaled_basis(b, l, l, 3);
        D(0, k) = v0[k];
        D(1, k) = b * d0[k];
        D(2, k) = vl[k];
        D(3, k) = b * dl[k];
        B(0, k) = EI * b * b * b * t0[k];
        B(1, k) = -EI * b * b * s0[k];
        B(2, k) = -EI * b * b * b * tl[k];
        B(3, k) = EI * b * b * sl[k];
    }
    Eigen::Matrix4d K = B * D.inverse();
    return 0.5 * (K + K.transpose());
}

// Refines a root bracketed by [lo, hi] (one natural frequency inside) on the
// continuous determinant; falls back to bisection on the exact count.
double refine_root(const BeamSegments& b, double L2e, double lo, double hi, int index) {
    double flo = frequency_determinant(b, L2e, lo), fhi = frequency_determinant(b, L2e, hi);
    if (flo == 0.0) return lo;
    if (fhi == 0.0) return hi;
    if ((flo > 0) == (fhi > 0)) {
        for (int it = 0; it < 200 && hi - lo > 4e-16 * hi; ++it) {
            const double mid = 0.5 * (lo + hi);
            if (modes_below(b, L2e, mid) >= index) hi = mid; else lo = mid;
        }
        return 0.5 * (lo + hi);
    }
    // Illinois false position, safeguarded with bisection.
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        double x = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
        const double fx = frequency_determinant(b, L2e, x);
        if (fx == 0.0) return x;
        if ((fx > 0) == (fhi > 0)) {
            hi = x;
            fhi = fx;
            if (side == 1) flo *= 0.5;
            side = 1;
        } else {
            lo = x;
            flo = fx;
            if (side == -1) fhi *= 0.5;
            side = -1;
        }
        if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi) break;
    }
    return std::abs(flo) < std::abs(fhi) ? lo : hi;
}

}  // namespace

double frequency_determinant(const BeamSegments& b, double L2e, double omega) {
    return boundary_system(b, L2e, omega).partialPivLu().determinant();
}

int modes_below(const BeamSegments& b, double L2e, double omega) {
    if (omega <= 0.0) return 0;
    const Eigen::Matrix4d K1 = member_dynamic_stiffness(b.EI1, b.rhoA1, b.L1, omega);
    const Eigen::Matrix4d K2 = member_dynamic_stiffness(b.EI2, b.rhoA2, L2e, omega);
    // Global DOFs (w, w') at the joint and at the tip; the root is clamped.
    Eigen::Matrix4d K = K2;
    K.topLeftCorner<2, 2>() += K1.bottomRightCorner<2, 2>();
    const Eigen::Vector4d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(K, Eigen::EigenvaluesOnly).eigenvalues();
    int negative = 0;
    for (int i = 0; i < 4; ++i) negative += ev[i] < 0.0;
    const double b1 = std::pow(omega * omega * b.rhoA1 / b.EI1, 0.25);
    const double b2 = std::pow(omega * omega * b.rhoA2 / b.EI2, 0.25);
    return clamped_clamped_below(b1 * b.L1) + clamped_clamped_below(b2 * L2e) + negative;
}

std::vector<double> eigen_roots(const BeamSegments& b, double L2e, int n) {
    // Grow an upper bound until it holds n frequencies.
    double hi = 1.0;
    int chi = modes_below(b, L2e, hi);
    while (chi < n) {
        hi *= 2.0;
        chi = modes_below(b, L2e, hi);
        if (hi > 1e12) throw std::runtime_error("eigen_roots: no upper bound found");
    }
    // Bisect on the count until every bracket holds exactly one frequency and is
    // tight enough (ratio < 1.05) for the determinant refinement.
    struct Bracket { double lo, hi; int clo, chi; };
    std::vector<Bracket> todo{{0.0, hi, 0, chi}};
    std::vector<double> roots(n, 0.0);
    // Each root needs ~60 bisections at most (ratio 1.05 from a factor 2^40);
    // a count that never isolates the roots is a fault, not a reason to spin.
    for (long guard = 0; !todo.empty(); ++guard) {
        if (guard > 4000L * (n + 1)) throw std::runtime_error("eigen_roots: the roots could not be isolated");
        Bracket br = todo.back();
        todo.pop_back();
        if (br.clo >= n || br.chi == br.clo) continue;
        if (br.chi - br.clo == 1 && br.lo > 0.0 && br.hi < 1.05 * br.lo) {
            roots[br.clo] = refine_root(b, L2e, br.lo, br.hi, br.chi);
            continue;
        }
        const double mid = br.lo > 0.0 ? std::sqrt(br.lo * br.hi) : 0.5 * br.hi;
        const int cm = modes_below(b, L2e, mid);
        todo.push_back({br.lo, mid, br.clo, cm});
        todo.push_back({mid, br.hi, cm, br.chi});
    }
    return roots;
}

std::vector<Mode> stepped_modes(const BeamSegments& b, double L2e, int n) {
    const std::vector<double> omegas = eigen_roots(b, L2e, n);
    std::vector<Mode> modes(n);
    for (int i = 0; i < n; ++i) {
        Mode& md = modes[i];
        md.omega = omegas[i];
        // The mode is the null vector of the boundary system at its root; a
        // rank-revealing LU finds it at a tenth of the cost of an SVD.
        const Mat8 A = boundary_system(b, L2e, md.omega);
        Eigen::FullPivLU<Mat8> lu(A);
        lu.setThreshold(1e-10);
        Eigen::Matrix<double, 8, 1> c;
        if (lu.dimensionOfKernel() == 1) {
            c = lu.kernel().col(0);
        } else {
            Eigen::JacobiSVD<Mat8> svd(A, Eigen::ComputeFullV);
            c = svd.matrixV().col(7);
        }
        for (int k = 0; k < 8; ++k) md.coef[k] = c[k];
        // Unit modal mass of the beam alone, then U''(0) > 0.
        const double mass = modal_mass_of_shape(b, L2e, md);
        const double sign = mode_value(b, L2e, md, 0.0, 2) >= 0.0 ? 1.0 : -1.0;
        const double scale = sign / std::sqrt(mass);
        for (double& ck : md.coef) ck *= scale;
    }
    return modes;
}

}  // namespace tb
