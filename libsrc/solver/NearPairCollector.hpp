// The near pairs the pair loop's screening finds for the liquid and heat passes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "core/BlockOutput.hpp"
#include "neighbour/NearPairs.hpp"
#include "solver/RowBlocks.hpp"

namespace pendular::solver {

/// Collects, when wanted (DemSolver::setNearPairsWanted), the slots and squared distances of
/// the listed pairs within the interaction range of contact, and of the held pairs, that the
/// pair loop's screening writes (PairScreening::screen with Near), one output block per
/// thread's pairs, joined in block order: the same pairs, in list order, for any thread count.
/// They are valid for the step, list revision and range they were found at
/// (docs/performance.md, "The liquid pass on near pairs").
class NearPairCollector {
public:
    void setWanted(bool wanted) { wanted_ = wanted; }
    bool wanted() const { return wanted_; }

    /// Before a pair loop (when wanted): room for every pair of each block (at most every pair
    /// is near); block t writes from the first pair of its rows.
    void prepare(const RowBlocks& blocks) {
        if (!wanted_) return;
        pairs_.prepare(blocks.pairStarts());
        distance2_.prepare(blocks.pairStarts());
    }
    /// Where thread tid writes its near pairs and their |d|², and how many it wrote.
    std::uint32_t* block(int tid) { return pairs_.block(tid); }
    double* distanceBlock(int tid) { return distance2_.block(tid); }
    void setCount(int tid, std::size_t count) {
        pairs_.setCount(tid, count);
        distance2_.setCount(tid, count);
    }
    /// After the pair loop: joins the blocks and records what they are valid for.
    void finish(std::int64_t step, std::uint64_t revision, double range);
    /// The near pairs, if wanted and found at this step, list revision and range; otherwise
    /// std::nullopt.
    std::optional<neighbour::NearPairs> current(std::int64_t step, std::uint64_t revision,
                                                double range) const;

private:
    bool wanted_ = false;
    core::BlockOutput<std::uint32_t> pairs_;
    core::BlockOutput<double> distance2_;
    std::int64_t step_ = -1;
    std::uint64_t revision_ = 0;
    double range_ = 0.0;
};

}  // namespace pendular::solver
