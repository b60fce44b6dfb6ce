// The near pairs the pair loop's screening finds for the liquid and heat passes.
#include "solver/NearPairCollector.hpp"

namespace pendular::solver {

void NearPairCollector::finish(std::int64_t step, std::uint64_t revision, double range) {
    pairs_.gather();
    distance2_.gather();
    step_ = step;
    revision_ = revision;
    range_ = range;
}

std::optional<neighbour::NearPairs> NearPairCollector::current(std::int64_t step,
                                                               std::uint64_t revision,
                                                               double range) const {
    if (!wanted_ || step_ != step || revision_ != revision || range_ != range) return std::nullopt;
    return neighbour::NearPairs{.slots = pairs_.items(),
                                .range = range_,
                                .distance2 = distance2_.items(),
                                .includesHeld = true};
}

}  // namespace pendular::solver
