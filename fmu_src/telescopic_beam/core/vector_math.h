// sin, cos and exp of a short array of arguments at once, for the point terms
// of every internal step (step_terms.cpp: one sin, cos and two exp per mode at
// the mass). The C library evaluates one argument per call, behind a call and
// its branches; these loops have no calls and no data-dependent branches on
// their fast path, so the compiler runs them on vector registers, two or more
// modes per instruction. docs/performance.md#fast-start-and-fast-step says
// what they save.
//
// The same method for each: reduce the argument by a multiple k of ln 2 (exp)
// or pi/2 (sin, cos) found by rounding, evaluate the Taylor series on the
// reduced range to beyond double precision, rebuild the result from k with
// integer operations on the bits. Cody and Waite's splitting of ln 2 and pi/2
// into a short high part, whose product with k is exact, and a low part keeps
// the reduced argument accurate to an ulp; the series' terms are 1/j!, to be
// read off, not fitted. Arguments outside the fast range (|x| > 708 for exp,
// |x| > 1e5 for sin and cos, NaN, infinities) go to the C library's
// functions afterwards, so every argument gets a result within a few ulps of
// the correctly rounded one (tests/cpp/test_vector_math.cpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hidden_symbols.h"

namespace tb TB_HIDDEN {
namespace vector_math_detail TB_HIDDEN {

inline std::uint64_t bits_of(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}
inline double double_of(std::uint64_t u) {
    double x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}
// x + 1.5 * 2^52 - 1.5 * 2^52 rounds x to the nearest integer k (|x| < 2^51),
// and the low bits of x + 1.5 * 2^52 are k in two's complement.
constexpr double kRoundShift = 6755399441055744.0;  // 1.5 * 2^52
constexpr double kExpBound = 708.0;                 // exp(-708) is still normal
constexpr double kTrigBound = 1e5;                  // k pi/2's high part exact up to k = 2^20

// Horner's scheme, highest power first: c[0] z^(N-1) + ... + c[N-1].
template <std::size_t N>
inline double horner(double z, const double (&c)[N]) {
    double p = c[0];
    for (std::size_t j = 1; j < N; ++j) p = p * z + c[j];
    return p;
}

// The series' coefficients, 1/j!, highest power first.
// exp r = sum_(j <= 13) r^j / j!: the next term is below 5e-18 for |r| <= ln 2 / 2.
constexpr double kExpSeries[] = {1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0,
                                 1.0 / 362880.0,     1.0 / 40320.0,     1.0 / 5040.0,     1.0 / 720.0,
                                 1.0 / 120.0,        1.0 / 24.0,        1.0 / 6.0,        0.5,
                                 1.0,                1.0};
// sin r = r + r z (-1/3! + z/5! - ... + z^7/17!) with z = r^2, cos r = 1 + z (-1/2! + ... + z^7/16!):
// the next terms are below 1e-19 and 3e-18 for |r| <= pi/4.
constexpr double kSinSeries[] = {1.0 / 355687428096000.0, -1.0 / 1307674368000.0, 1.0 / 6227020800.0,
                                 -1.0 / 39916800.0,       1.0 / 362880.0,          -1.0 / 5040.0,
                                 1.0 / 120.0,             -1.0 / 6.0};
constexpr double kCosSeries[] = {1.0 / 20922789888000.0, -1.0 / 87178291200.0, 1.0 / 479001600.0,
                                 -1.0 / 3628800.0,       1.0 / 40320.0,        -1.0 / 720.0,
                                 1.0 / 24.0,             -0.5};

}  // namespace vector_math_detail

// out[i] = exp(x[i]), i < n.
inline void exp_each(const double* __restrict x, double* __restrict out, int n) {
    using namespace vector_math_detail;
    constexpr double log2e = 1.4426950408889634074;
    constexpr double ln2_hi = 6.93147180369123816490e-01;  // 32 bits: k ln2_hi exact
    constexpr double ln2_lo = 1.90821492927058770002e-10;  // ln 2 - ln2_hi
    for (int i = 0; i < n; ++i) {
        const double a = x[i];  // outside the fast range: garbage here, replaced below
        const double t = a * log2e + kRoundShift;
        const double k = t - kRoundShift;
        const double r = (a - k * ln2_hi) - k * ln2_lo;  // |r| <= ln 2 / 2
        const double p = horner(r, kExpSeries);
        // 2^k from its exponent field; -1022 <= k <= 1022 on the fast range.
        const std::uint64_t ki = bits_of(t) - bits_of(kRoundShift);
        out[i] = p * double_of((ki + 1023u) << 52);
    }
    for (int i = 0; i < n; ++i)
        if (!(x[i] >= -kExpBound && x[i] <= kExpBound)) out[i] = std::exp(x[i]);
}

// s[i] = sin(x[i]), c[i] = cos(x[i]), i < n.
inline void sin_cos_each(const double* __restrict x, double* __restrict s, double* __restrict c, int n) {
    using namespace vector_math_detail;
    constexpr double two_over_pi = 6.36619772367581382433e-01;
    constexpr double pio2_hi = 1.57079632673412561417e+00;  // 33 bits: k pio2_hi exact
    constexpr double pio2_lo = 6.07710050650619224932e-11;  // pi/2 - pio2_hi
    for (int i = 0; i < n; ++i) {
        const double a = x[i];
        const double t = a * two_over_pi + kRoundShift;
        const double k = t - kRoundShift;
        const double r = (a - k * pio2_hi) - k * pio2_lo;  // |r| <= pi/4 (and an ulp)
        const double z = r * r;
        const double sr = r + (r * z) * horner(z, kSinSeries);
        const double cr = 1.0 + z * horner(z, kCosSeries);
        // x = k pi/2 + r: quadrant q = k mod 4 swaps sin r and cos r (q odd)
        // and flips the sign of sin (q = 2, 3) and of cos (q = 1, 2).
        const std::uint64_t q = bits_of(t) - bits_of(kRoundShift);
        const std::uint64_t swap = 0u - (q & 1u);
        const std::uint64_t bs = bits_of(sr), bc = bits_of(cr);
        const std::uint64_t sin_bits = (bs & ~swap) | (bc & swap), cos_bits = (bc & ~swap) | (bs & swap);
        s[i] = double_of(sin_bits ^ ((q & 2u) << 62));
        c[i] = double_of(cos_bits ^ (((q + 1u) & 2u) << 62));
    }
    for (int i = 0; i < n; ++i)
        if (!(x[i] >= -kTrigBound && x[i] <= kTrigBound)) {
            s[i] = std::sin(x[i]);
            c[i] = std::cos(x[i]);
        }
}

}  // namespace tb
