#include "hidden_symbols.h"
#include "stepped_modes.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "eigen_dense.h"
#include "mode_shape.h"
#include "quadrature.h"

namespace tb TB_HIDDEN {
namespace {

const double kPi = std::acos(-1.0);

// Scaled derivatives of order m = 0..3 of the four basis functions, divided
// by b^m, at both ends of a member of length l:
//   cos(b xi + m pi/2), sin(b xi + m pi/2), (-1)^m exp(-b xi), exp(-b (l - xi)).
// One cos/sin and one exp serve all 32 values (the root search evaluates
// them thousands of times).
struct MemberEnds {
    std::array<std::array<double, 4>, 4> start, end;  // [m][function] at xi = 0 and xi = l
};

MemberEnds member_ends(double b, double l) {
    const double th = b * l;
    const double c = std::cos(th), s = std::sin(th), e = std::exp(-th);
    static constexpr double cs[4][2] = {{1, 0}, {0, -1}, {-1, 0}, {0, 1}};  // cos(th + m pi/2) = a cos + b sin
    MemberEnds r;
    for (int m = 0; m < 4; ++m) {
        const double sign = (m % 2) ? -1.0 : 1.0;
        r.start[m] = {cs[m][0], -cs[m][1], sign, e};
        r.end[m] = {cs[m][0] * c + cs[m][1] * s, -cs[m][1] * c + cs[m][0] * s, sign * e, 1.0};
    }
    return r;
}

template <int NS>
using BoundaryMatrix = Eigen::Matrix<double, 4 * NS, 4 * NS>;

// Rows: u(0), u'(0) on the constant beam; continuity of u, u', EI u'', EI u'''
// at each joint; u'' = u''' = 0 at the tip (paper Eq. 8). Each row is divided
// by its largest physical scale so that all entries are O(1). NS segments,
// four coefficients each.
template <int NS>
BoundaryMatrix<NS> boundary_system(const BeamSegments& b, double L2e, double omega) {
    std::array<double, NS> beta;
    std::array<MemberEnds, NS> ends;
    for (int s = 0; s < NS; ++s) {
        beta[s] = std::sqrt(omega * std::sqrt(segment_rhoA(b, s) / segment_EI(b, s)));
        ends[s] = member_ends(beta[s], segment_length(b, s, L2e));
    }
    BoundaryMatrix<NS> A = BoundaryMatrix<NS>::Zero();
    for (int m = 0; m < 2; ++m)
        for (int k = 0; k < 4; ++k) A(m, k) = ends[0].start[m][k];
    for (int j = 0; j + 1 < NS; ++j) {  // the joint between segments j and j + 1
        const double EIa = segment_EI(b, j), EIb = segment_EI(b, j + 1);
        double p1 = 1.0, p2 = 1.0;  // beta_j^m, beta_(j+1)^m
        for (int m = 0; m < 4; ++m, p1 *= beta[j], p2 *= beta[j + 1]) {
            const double s1 = p1 * (m >= 2 ? EIa : 1.0);
            const double s2 = p2 * (m >= 2 ? EIb : 1.0);
            const double scale = std::max(s1, s2);
            for (int k = 0; k < 4; ++k) {
                A(2 + 4 * j + m, 4 * j + k) = ends[j].end[m][k] * s1 / scale;
                A(2 + 4 * j + m, 4 * (j + 1) + k) = -ends[j + 1].start[m][k] * s2 / scale;
            }
        }
    }
    for (int m = 2; m < 4; ++m)
        for (int k = 0; k < 4; ++k) A(4 * NS - 4 + m, 4 * (NS - 1) + k) = ends[NS - 1].end[m][k];
    return A;
}

template <int NS>
double determinant_of(const BeamSegments& b, double L2e, double omega) {
    return boundary_system<NS>(b, L2e, omega).partialPivLu().determinant();
}

// The mode's coefficients: the null vector of the boundary system at its
// root. A rank-revealing LU finds it at a tenth of the cost of an SVD.
template <int NS>
void null_vector(const BeamSegments& b, double L2e, double omega, Mode& md) {
    const BoundaryMatrix<NS> A = boundary_system<NS>(b, L2e, omega);
    Eigen::FullPivLU<BoundaryMatrix<NS>> lu(A);
    lu.setThreshold(1e-10);
    Eigen::Matrix<double, 4 * NS, 1> c;
    if (lu.dimensionOfKernel() == 1) {
        c = lu.kernel().col(0);
    } else {
        Eigen::JacobiSVD<BoundaryMatrix<NS>> svd(A, Eigen::ComputeFullV);
        c = svd.matrixV().col(4 * NS - 1);
    }
    md.coef.fill(0.0);
    for (int k = 0; k < 4 * NS; ++k) md.coef[k] = c[k];
}

// Negative eigenvalues of the global dynamic stiffness of the segments'
// members (DOFs w, w' at each joint and at the tip; the root is clamped).
template <int NS>
int negative_eigenvalues(const std::array<Eigen::Matrix4d, NS>& member) {
    // One matrix type, sized at run time, for every segment count: the
    // eigensolver is instantiated once, not for each fixed size 4, 6 and 8,
    // which took a third of this file's compile time. Its eigenvalues are
    // equal to the bit; the table costs 0.5 % more instructions to build
    // (docs/verification.md#what-make-test-costs).
    using Global = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2 * kMaxStages, 2 * kMaxStages>;
    Global K = Global::Zero(2 * NS, 2 * NS);
    K.template topLeftCorner<2, 2>() += member[0].template bottomRightCorner<2, 2>();
    for (int s = 1; s < NS; ++s) K.template block<4, 4>(2 * (s - 1), 2 * (s - 1)) += member[s];
    const auto ev = Eigen::SelfAdjointEigenSolver<Global>(K, Eigen::EigenvaluesOnly).eigenvalues();
    int negative = 0;
    for (int i = 0; i < 2 * NS; ++i) negative += ev[i] < 0.0;
    return negative;
}

// Calls f(std::integral_constant<int, NS>{}) for the boom's segment count.
template <class F>
auto with_segments(const BeamSegments& b, F&& f) {
    switch (b.stages) {
        case 2: return f(std::integral_constant<int, 2>{});
        case 3: return f(std::integral_constant<int, 3>{});
        case 4: return f(std::integral_constant<int, 4>{});
    }
    throw std::invalid_argument("stepped beam: " + std::to_string(b.stages) + " stages, allowed 2 to 4");
}

// Clamped-clamped natural frequencies of a uniform member below lambda = b l:
// roots of cos(lambda) cosh(lambda) = 1, counted in closed form.
int clamped_clamped_below(double lambda) {
    // The first root is lambda = 4.7300. Below it 1/cosh - cos ~ lambda^4 / 6
    // is positive but drowns in round-off for lambda < 1e-4, where the sign
    // test below would count -1 (the fuzzer found a negative total count).
    if (lambda < 4.0) return 0;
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

// The same matrix for a member short against its wavelength (b l < 1), from
// the Krylov functions S, T, U, V of z = b xi (the solutions with unit value
// of one of w, w', w'', w''' at xi = 0), summed as power series. The
// exponential basis loses ~(b l)^-3 of its digits there (measured: 1e-3
// relative at b l = 1e-3, garbage at 1e-4: spurious negative eigenvalues,
// spurious modes counted); these series have no cancellation.
Eigen::Matrix4d member_dynamic_stiffness_short(double EI, double b, double l) {
    // S = sum z^4k/(4k)!, T = sum z^(4k+1)/(4k+1)!, U: z^(4k+2), V: z^(4k+3),
    // divided by powers of b to stay finite as b -> 0: Tb = T/b, Ub = U/b^2, Vb = V/b^3.
    const double b4 = b * b * b * b, l4 = l * l * l * l;
    double S = 0.0, Tb = 0.0, Ub = 0.0, Vb = 0.0;
    double term = 1.0;  // (b l)^(4k) / (4k)!
    for (int k = 0; k < 8; ++k) {
        const double n = 4.0 * k;
        S += term;
        Tb += term * l / (n + 1);
        Ub += term * l * l / ((n + 1) * (n + 2));
        Vb += term * l * l * l / ((n + 1) * (n + 2) * (n + 3));
        term *= b4 * l4 / ((n + 1) * (n + 2) * (n + 3) * (n + 4));
    }
    // y(l) = transfer * y(0) for y = (w, w', w'', w'''), since S' = b V,
    // T' = b S, U' = b T, V' = b U.
    const double bV = b4 * Vb, b2U = b4 * Ub, b3T = b4 * Tb;
    Eigen::Matrix4d transfer;
    transfer << S, Tb, Ub, Vb,  //
        bV, S, Tb, Ub,          //
        b2U, bV, S, Tb,         //
        b3T, b2U, bV, S;
    // End displacements d = (w(0), w'(0), w(l), w'(l)) = P y(0), end forces
    // (EI w'''(0), -EI w''(0), -EI w'''(l), EI w''(l)) = Q y(0), as in B below.
    Eigen::Matrix4d P = Eigen::Matrix4d::Zero(), Q = Eigen::Matrix4d::Zero();
    P(0, 0) = 1.0;
    P(1, 1) = 1.0;
    P.row(2) = transfer.row(0);
    P.row(3) = transfer.row(1);
    Q(0, 3) = EI;
    Q(1, 2) = -EI;
    Q.row(2) = -EI * transfer.row(3);
    Q.row(3) = EI * transfer.row(2);
    const Eigen::Matrix4d K = Q * P.inverse();
    return 0.5 * (K + K.transpose());
}

// Dynamic stiffness of a uniform member, end DOFs (w0, w0', wl, wl'): the
// matrix whose quadratic form is int (EI w''^2 - omega^2 rhoA w^2) dx over
// the exact harmonic solution with those end values.
Eigen::Matrix4d member_dynamic_stiffness(double EI, double rhoA, double l, double omega) {
    const double b = std::pow(omega * omega * rhoA / EI, 0.25);
    if (b * l < 1.0) return member_dynamic_stiffness_short(EI, b, l);
    const MemberEnds e = member_ends(b, l);
    Eigen::Matrix4d D, B;
    for (int k = 0; k < 4; ++k) {
        D(0, k) = e.start[0][k];
        D(1, k) = b * e.start[1][k];
        D(2, k) = e.end[0][k];
        D(3, k) = b * e.end[1][k];
        B(0, k) = EI * b * b * b * e.start[3][k];
        B(1, k) = -EI * b * b * e.start[2][k];
        B(2, k) = -EI * b * b * b * e.end[3][k];
        B(3, k) = EI * b * b * e.end[2][k];
    }
    Eigen::Matrix4d K = B * D.inverse();
    return 0.5 * (K + K.transpose());
}

// Refines a root bracketed by [lo, hi] (one natural frequency inside) on the
// continuous determinant, whose values at the ends are flo and fhi; falls back
// to bisection on the exact count when they have the same sign.
double refine_root(const BeamSegments& b, double L2e, double lo, double hi, double flo, double fhi, int index) {
    if (flo == 0.0) return lo;
    if (fhi == 0.0) return hi;
    if ((flo > 0) == (fhi > 0)) {
        for (int it = 0; it < 200 && hi - lo > 4e-16 * hi; ++it) {
            const double mid = 0.5 * (lo + hi);
            if (modes_below(b, L2e, mid) >= index) hi = mid; else lo = mid;
        }
        return 0.5 * (lo + hi);
    }
    // Secant steps through the two latest points, kept inside the bracket
    // (bisection when a step leaves it), until a step moves by less than
    // 4 ulp. Unlike false position, whose far end stays put, the steps
    // themselves shrink to zero: two or three determinants from a guess
    // extrapolated along a table panel.
    constexpr double eps = std::numeric_limits<double>::epsilon();
    double a = lo, fa = flo, c = hi, fc = fhi;  // c: the latest point
    for (int it = 0; it < 200; ++it) {
        double x = fc != fa ? c - fc * (c - a) / (fc - fa) : 0.5 * (lo + hi);
        // Converged (the step may round to nothing, landing on an end).
        if (std::abs(x - c) <= 4.0 * eps * std::abs(c)) return c;
        if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
        const double fx = frequency_determinant(b, L2e, x);
        if (fx == 0.0) return x;
        if ((fx > 0) == (flo > 0)) {
            lo = x;
            flo = fx;
        } else {
            hi = x;
            fhi = fx;
        }
        a = c;
        fa = fc;
        c = x;
        fc = fx;
        if (hi - lo <= 4.0 * eps * hi) break;
    }
    return std::abs(flo) < std::abs(fhi) ? lo : hi;
}

double refine_root(const BeamSegments& b, double L2e, double lo, double hi, int index) {
    return refine_root(b, L2e, lo, hi, frequency_determinant(b, L2e, lo), frequency_determinant(b, L2e, hi), index);
}

// A sign change of the determinant around the guess g, the bracket growing
// from g (1 -+ width) by 4x up to 16 times and kept inside (floor, ceiling).
// Returns false when none is found.
bool bracket_near(const BeamSegments& b, double L2e, double g, double width, double floor, double ceiling,
                  double& lo, double& hi, double& flo, double& fhi) {
    double w = width;
    for (int k = 0; k < 16; ++k, w *= 4.0) {
        lo = std::max(g * (1.0 - w), floor);
        hi = std::min(g * (1.0 + w), ceiling);
        if (!(lo < hi)) return false;
        flo = frequency_determinant(b, L2e, lo);
        fhi = frequency_determinant(b, L2e, hi);
        if ((flo > 0) != (fhi > 0) || flo == 0.0 || fhi == 0.0) return true;
    }
    return false;
}

}  // namespace

double frequency_determinant(const BeamSegments& b, double L2e, double omega) {
    return with_segments(b, [&](auto ns) { return determinant_of<decltype(ns)::value>(b, L2e, omega); });
}

int modes_below(const BeamSegments& b, double L2e, double omega) {
    if (omega <= 0.0) return 0;
    return with_segments(b, [&](auto ns) {
        constexpr int NS = decltype(ns)::value;
        std::array<Eigen::Matrix4d, NS> member;
        int count = 0;
        for (int s = 0; s < NS; ++s) {
            const double rhoA = segment_rhoA(b, s), EI = segment_EI(b, s), l = segment_length(b, s, L2e);
            member[s] = member_dynamic_stiffness(EI, rhoA, l, omega);
            count += clamped_clamped_below(std::pow(omega * omega * rhoA / EI, 0.25) * l);
        }
        return count + negative_eigenvalues<NS>(member);
    });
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

std::vector<double> eigen_roots_near(const BeamSegments& b, double L2e, const std::vector<double>& guess,
                                     double width) {
    const int n = static_cast<int>(guess.size());
    std::vector<double> roots(n);
    double floor = 0.0;
    for (int i = 0; i < n; ++i) {
        const double ceiling = i + 1 < n ? 0.5 * (guess[i] + guess[i + 1]) : 2.0 * guess[i];
        double lo, hi, flo, fhi;
        if (!(guess[i] > floor) || !bracket_near(b, L2e, guess[i], width, floor, ceiling, lo, hi, flo, fhi))
            return eigen_roots(b, L2e, n);
        roots[i] = refine_root(b, L2e, lo, hi, flo, fhi, i + 1);
        floor = roots[i];
    }
    // Each root is a zero of the determinant, whose zeros are exactly the
    // natural frequencies; counts between them prove that they are the first
    // n, each once. The last separator sits just above the n-th root.
    int expected = 0;
    if (modes_below(b, L2e, 0.5 * roots[0]) != 0) return eigen_roots(b, L2e, n);
    for (int i = 0; i < n; ++i) {
        ++expected;
        const double separator = i + 1 < n ? std::sqrt(roots[i] * roots[i + 1]) : roots[i] * (1.0 + 1e-7);
        if (!(separator > roots[i]) || modes_below(b, L2e, separator) != expected) return eigen_roots(b, L2e, n);
    }
    return roots;
}

std::vector<Mode> modes_at_roots(const BeamSegments& b, double L2e, const std::vector<double>& omegas) {
    const int n = static_cast<int>(omegas.size());
    std::vector<Mode> modes(n);
    for (int i = 0; i < n; ++i) {
        Mode& md = modes[i];
        md.omega = omegas[i];
        with_segments(b, [&](auto ns) { null_vector<decltype(ns)::value>(b, L2e, md.omega, md); });
        // Unit modal mass of the beam alone, then U''(0) > 0.
        const double mass = modal_mass_of_shape(b, L2e, md);
        const double sign = mode_value(b, L2e, md, 0.0, 2) >= 0.0 ? 1.0 : -1.0;
        const double scale = sign / std::sqrt(mass);
        for (double& ck : md.coef) ck *= scale;
    }
    return modes;
}

std::vector<Mode> stepped_modes(const BeamSegments& b, double L2e, int n) {
    return modes_at_roots(b, L2e, eigen_roots(b, L2e, n));
}

}  // namespace tb
