// Running time average of a series with a block-averaging error estimate.
#include "measure/BlockAverage.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::measure {

double BlockAverage::mean() const {
    if (samples_.empty()) return 0.0;
    double s = 0.0;
    for (double x : samples_) s += x;
    return s / static_cast<double>(samples_.size());
}

double BlockAverage::error() const {
    if (samples_.size() < 2) return 0.0;
    std::vector<double> b = samples_;
    const double m = mean();
    double best = 0.0;
    bool first = true;
    while (b.size() >= std::max<std::size_t>(2, minBlocks_) || first) {
        const double n = static_cast<double>(b.size());
        double var = 0.0;
        for (double x : b) var += (x - m) * (x - m);
        var /= n;
        best = std::max(best, std::sqrt(var / (n - 1.0)));
        first = false;
        if (b.size() < 4) break;
        std::vector<double> c(b.size() / 2);
        for (std::size_t k = 0; k < c.size(); ++k) c[k] = 0.5 * (b[2 * k] + b[2 * k + 1]);
        b.swap(c);
    }
    return best;
}

}  // namespace pendular::measure
