#pragma once
// Neumaier's compensated sum: the books of liquid and heat add up millions of similar values
// per check, and a plain sum loses about one rounding per term (measured: 5.6e-12 relative for
// the ~5e5 equal films of one rank of a 10^6-sphere drum), which a balance of 1e-12 cannot
// afford. The compensation keeps the error at a rounding or two of the result.
#include <cmath>

namespace pendular::core {

struct CompensatedSum {
    double sum = 0.0;
    double carry = 0.0;  ///< what the rounding of sum lost so far

    void add(double v) {
        const double t = sum + v;
        carry += std::abs(sum) >= std::abs(v) ? (sum - t) + v : (v - t) + sum;
        sum = t;
    }
    double value() const { return sum + carry; }
};

}  // namespace pendular::core
