// core::CompensatedSum against sums whose exact value is known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/CompensatedSum.hpp"

using pendular::core::CompensatedSum;

// A million equal films (one rank's share of a 10^6-sphere drum): the exact sum is n x, which
// long double's 64-bit mantissa gives to far below a double's rounding.
TEST(CompensatedSum, AMillionEqualTermsSumToWithinARoundingOfTheExactValue) {
    const double x = 0.1;
    const int n = 1000000;
    CompensatedSum sum;
    double plain = 0.0;
    for (int i = 0; i < n; ++i) {
        sum.add(x);
        plain += x;
    }
    const double exact = static_cast<double>(static_cast<long double>(x) * n);
    const double eps = std::numeric_limits<double>::epsilon();
    EXPECT_LE(std::abs(sum.value() - exact), eps * exact);
    // The plain sum is what the books had: far beyond a rounding (so the size matters).
    EXPECT_GT(std::abs(plain - exact), 100 * eps * exact);
}

// Terms much larger than the result that cancel (Neumaier's case, which Kahan's sum loses).
TEST(CompensatedSum, LargeTermsThatCancelLeaveTheSmallOnes) {
    CompensatedSum sum;
    for (const double v : {1.0, 1e100, 1.0, -1e100}) sum.add(v);
    EXPECT_EQ(sum.value(), 2.0);
}
