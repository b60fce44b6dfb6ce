// Expected speed of a run from benchmark measurements, for --dry-run and sweep scheduling.
#include "run/CostModel.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::run {

namespace {

struct Anchor {
    double phi, speed;
};
constexpr Anchor dryAnchors[] = {{0.30, 2.0e7}, {0.50, 1.2e7}, {0.64, 4.0e6}};

double dry(double phi) {
    const auto& first = dryAnchors[0];
    const auto& last = dryAnchors[std::size(dryAnchors) - 1];
    if (phi <= first.phi) return first.speed;
    for (std::size_t k = 1; k < std::size(dryAnchors); ++k) {
        const auto& a = dryAnchors[k - 1];
        const auto& b = dryAnchors[k];
        if (phi <= b.phi || k + 1 == std::size(dryAnchors)) {
            const double t = (phi - a.phi) / (b.phi - a.phi);
            return std::exp(std::log(a.speed) + t * (std::log(b.speed) - std::log(a.speed)));
        }
    }
    return last.speed;
}

/// Linear in φ between the factors measured at 0.5 and 0.64, held outside.
double factor(double phi, double at050, double at064) {
    const double t = std::clamp((phi - 0.5) / 0.14, 0.0, 1.0);
    return at050 + t * (at064 - at050);
}

}  // namespace

double CostModel::particleStepsPerSecond(double volumeFraction, const std::string& transport,
                                         int threads, bool frozen) {
    double cost = 1.0;
    if (transport == "B2")
        cost = factor(volumeFraction, 1.64, 1.40);
    else if (transport == "C")
        cost = factor(volumeFraction, 1.92, 1.65);
    else if (transport != "none")
        cost = 1.3;
    const double speedUp = 1.0 + 0.6 * (std::max(threads, 1) - 1);
    return dry(volumeFraction) / cost * speedUp * (frozen ? 2.0 : 1.0);
}

const char* CostModel::basis() {
    return "benchmarkShear speeds of a 2-vCPU AMD EPYC guest; another machine may differ by 2x";
}

}  // namespace pendular::run
