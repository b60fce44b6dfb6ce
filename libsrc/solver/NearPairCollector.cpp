// The near pairs the pair loop's screening finds for the liquid and heat passes.
#include "solver/NearPairCollector.hpp"

namespace pendular::solver {

void NearPairCollector::prepare(const neighbour::VerletList& list, const RowBlocks& blocks) {
    if (!wanted_) return;
    const int threads = blocks.threads();
    const auto off = list.offsets();
    firsts_.resize(static_cast<std::size_t>(threads) + 1);
    for (int t = 0; t <= threads; ++t) firsts_[static_cast<std::size_t>(t)] = off[blocks.start(t)];
    pairs_.prepare(firsts_);
}

void NearPairCollector::finish(std::int64_t step, std::uint64_t revision, double range) {
    pairs_.gather();
    step_ = step;
    revision_ = revision;
    range_ = range;
}

std::optional<neighbour::NearPairs> NearPairCollector::current(std::int64_t step,
                                                               std::uint64_t revision,
                                                               double range) const {
    if (!wanted_ || step_ != step || revision_ != revision || range_ != range) return std::nullopt;
    return neighbour::NearPairs{pairs_.items(), range_};
}

}  // namespace pendular::solver
