// vector_math.h against the C library's long double functions (x87 extended
// precision here, 11 more bits than double): every result within a few ulps
// of the exact value on the fast ranges, the C library's own result outside
// them, and the same bits in whichever lane of the vector loop an argument
// lands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "vector_math.h"

namespace tb {
namespace {

constexpr double kUlp = DBL_EPSILON;  // 2^-52

std::vector<double> uniform(double lo, double hi, int count, unsigned seed) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> d(lo, hi);
    std::vector<double> x(count);
    for (double& v : x) v = d(gen);
    return x;
}

// exp: relative error, the result a normal number on [-708, 708].
TEST(VectorMath, ExpIsWithinTwoUlpsOnItsFastRange) {
    static_assert(sizeof(long double) > sizeof(double), "the yardstick needs extended precision");
    std::vector<double> x = uniform(-708.0, 708.0, 200000, 1);
    for (double v : uniform(-1.0, 1.0, 20000, 2)) x.push_back(v);
    const double ln2 = std::log(2.0);
    for (double v : {0.0, -0.0, 1e-300, -1e-300, 0.5 * ln2, -0.5 * ln2, ln2, -ln2, 1.0, -1.0, -708.0, 708.0})
        x.push_back(v);
    std::vector<double> e(x.size());
    exp_each(x.data(), e.data(), static_cast<int>(x.size()));
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const long double exact = std::exp(static_cast<long double>(x[i]));
        worst = std::max(worst, static_cast<double>(std::fabs((e[i] - exact) / exact)));
    }
    EXPECT_LE(worst, 2.0 * kUlp);
}

// sin and cos: absolute error (their values are at most 1, and the point
// terms add them with coefficients of one size).
TEST(VectorMath, SinCosAreWithinTwoUlpsOfOneOnTheirFastRange) {
    std::vector<double> x = uniform(-1e5, 1e5, 200000, 3);
    for (double v : uniform(-20.0, 20.0, 20000, 4)) x.push_back(v);
    const double pio4 = std::atan(1.0);
    for (int k = -64; k <= 64; ++k)  // at and about the quadrants' edges
        for (double d : {-1e-9, 0.0, 1e-9}) {
            x.push_back(k * pio4 + d);
            x.push_back(std::nextafter(k * pio4, 1e9));
        }
    for (double v : {0.0, -0.0, 1e-300, 1e5, -1e5}) x.push_back(v);
    std::vector<double> s(x.size()), c(x.size());
    sin_cos_each(x.data(), s.data(), c.data(), static_cast<int>(x.size()));
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const long double xl = x[i];
        worst = std::max({worst, static_cast<double>(std::fabs(s[i] - std::sin(xl))),
                          static_cast<double>(std::fabs(c[i] - std::cos(xl)))});
    }
    EXPECT_LE(worst, 2.0 * kUlp);
}

// Outside the fast ranges, and for NaN and infinities, the C library's results.
TEST(VectorMath, OutsideTheFastRangesTheCLibraryAnswers) {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> x = {-708.5, -745.0, -746.0, -1e300, 709.0, 709.7, 710.0, 1e300, inf, -inf, nan,
                                   1e5 + 1.0, -2e5, 1e22, -1e300};
    std::vector<double> e(x.size()), s(x.size()), c(x.size());
    exp_each(x.data(), e.data(), static_cast<int>(x.size()));
    sin_cos_each(x.data(), s.data(), c.data(), static_cast<int>(x.size()));
    auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!(std::fabs(x[i]) <= 708.0)) {
            EXPECT_TRUE(same(e[i], std::exp(x[i]))) << x[i];
        }
        if (!(std::fabs(x[i]) <= 1e5)) {
            EXPECT_TRUE(same(s[i], std::sin(x[i]))) << x[i];
            EXPECT_TRUE(same(c[i], std::cos(x[i]))) << x[i];
        }
    }
}

// The vector loop's lanes, its remainder and a call of one argument give the
// same bits for the same argument.
TEST(VectorMath, EveryLaneGivesTheSameBits) {
    const std::vector<double> x = uniform(-30.0, 30.0, 17, 5);
    std::vector<double> e(17), s(17), c(17);
    exp_each(x.data(), e.data(), 17);
    sin_cos_each(x.data(), s.data(), c.data(), 17);
    for (int n = 1; n <= 17; ++n)
        for (int i = 0; i < n; ++i) {
            double e1, s1, c1;
            exp_each(&x[i], &e1, 1);
            sin_cos_each(&x[i], &s1, &c1, 1);
            EXPECT_EQ(e1, e[i]);
            EXPECT_EQ(s1, s[i]);
            EXPECT_EQ(c1, c[i]);
        }
}

}  // namespace
}  // namespace tb
