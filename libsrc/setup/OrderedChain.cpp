// A straight chain of equal touching spheres along y (the static-chain test of docs/physics.md §8).
#include "setup/OrderedChain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pendular::setup {

OrderedChainResult OrderedChain::generate(std::size_t count, double diameter, double density,
                                          std::optional<double> spacing) {
    if (count < 1) throw std::invalid_argument("OrderedChain: needs at least one particle");
    if (!(diameter > 0.0) || !std::isfinite(diameter))
        throw std::invalid_argument("OrderedChain: diameter must be positive");
    if (!(density > 0.0) || !std::isfinite(density))
        throw std::invalid_argument("OrderedChain: density must be positive");
    const double s = spacing.value_or(diameter * defaultSpacingFactor);
    if (!(s > 0.5 * diameter) || !std::isfinite(s))
        throw std::invalid_argument(
            "OrderedChain: spacing must exceed half a diameter (only neighbours may touch)");

    const double np = static_cast<double>(count);
    OrderedChainResult result;
    result.spacing = s;
    result.boxLength = std::max((np + 3.0) * diameter, (np - 1.0) * s + 4.0 * diameter);
    const double centre = 0.5 * result.boxLength;
    for (std::size_t k = 0; k < count; ++k) {
        const double y = centre + (static_cast<double>(k) - 0.5 * (np - 1.0)) * s;
        result.particles.add(static_cast<std::int64_t>(k), Vec3(centre, y, centre), 0.5 * diameter,
                             density);
    }
    return result;
}

}  // namespace pendular::setup
