// Tests of solver::NearPairCollector: the threads' blocks of near pairs joined in block order,
// current only for the step, list revision and range they were found at, and only when wanted.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "solver/NearPairCollector.hpp"
#include "solver/RandomBed.hpp"
#include "solver/RowBlocks.hpp"

namespace pendular::solver {
namespace {

using test::kD;
using test::RandomBed;

TEST(NearPairCollector, JoinsTheBlocksInBlockOrderAndIsCurrentOnlyWhereFound) {
    RandomBed bed(800, 8.0 * kD, 0.02 * kD, 41);
    RowBlocks blocks;
    blocks.sync(bed.list, 3);
    NearPairCollector near;
    EXPECT_FALSE(near.wanted());
    near.setWanted(true);
    near.prepare(blocks);
    // Each block writes every other pair of its own.
    const auto off = bed.list.offsets();
    std::vector<std::uint32_t> expect;
    for (int tid = 0; tid < 3; ++tid) {
        std::uint32_t* o = near.block(tid);
        std::size_t count = 0;
        for (std::uint32_t k = off[blocks.start(tid)]; k < off[blocks.start(tid + 1)]; k += 2) {
            o[count++] = k;
            expect.push_back(k);
        }
        near.setCount(tid, count);
    }
    const std::uint64_t revision = bed.list.revision();
    near.finish(17, revision, bed.range);
    const auto pairs = near.current(17, revision, bed.range);
    ASSERT_TRUE(pairs.has_value());
    EXPECT_EQ(std::vector<std::uint32_t>(pairs->slots.begin(), pairs->slots.end()), expect);
    EXPECT_EQ(pairs->range, bed.range);
    EXPECT_FALSE(near.current(18, revision, bed.range).has_value());
    EXPECT_FALSE(near.current(17, revision + 1, bed.range).has_value());
    EXPECT_FALSE(near.current(17, revision, 2.0 * bed.range).has_value());
    near.setWanted(false);
    EXPECT_FALSE(near.current(17, revision, bed.range).has_value());
}

TEST(NearPairCollector, NothingBeforeTheFirstPass) {
    NearPairCollector near;
    near.setWanted(true);
    EXPECT_FALSE(near.current(0, 0, 0.0).has_value());
}

}  // namespace
}  // namespace pendular::solver
