// Tests of solver::InnerList: on only for 0 < innerSkin < the list's skin; each thread selects
// exactly its block's pairs within r_i + r_j + range + innerSkin and records their positions;
// a new selection is due whenever the list, the range, the thread count or the skin changed, or
// the displacements since the selection (or the shear) may have used up the inner skin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "solver/InnerList.hpp"
#include "solver/RandomBed.hpp"
#include "solver/RowBlocks.hpp"

namespace pendular::solver {
namespace {

using test::kD;
using test::RandomBed;

TEST(InnerList, IsOnOnlyForAnInnerSkinBetweenZeroAndTheListSkin) {
    EXPECT_FALSE(InnerList(0.0, 0.2 * kD).on());
    EXPECT_TRUE(InnerList(0.03 * kD, 0.2 * kD).on());
    EXPECT_FALSE(InnerList(0.2 * kD, 0.2 * kD).on());
    EXPECT_FALSE(InnerList(0.3 * kD, 0.2 * kD).on());
    InnerList inner(0.0, 0.2 * kD);
    inner.setSkin(0.05 * kD);
    EXPECT_TRUE(inner.on());
    EXPECT_EQ(inner.skin(), 0.05 * kD);
    EXPECT_EQ(inner.selectionCount(), 0u);
}

/// Each block of `threads` selects its inner pairs, one block after another, as the threads of
/// a pair loop do; then selected() records it at `time`.
void selectAll(InnerList& inner, RandomBed& bed, RowBlocks& blocks, int threads, double time) {
    blocks.sync(bed.list, threads);
    inner.prepare(bed.list, blocks);
    const auto off = bed.list.offsets();
    for (int tid = 0; tid < threads; ++tid)
        inner.select(tid, bed.input(), off[blocks.start(tid)], off[blocks.start(tid + 1)],
                     blocks.start(tid), blocks.start(tid + 1), bed.particles.position().data(),
                     bed.range);
    inner.selected(bed.list, time, bed.range, bed.particles.maxRadius(), threads);
}

TEST(InnerList, EachBlockSelectsItsPairsWithinRangePlusInnerSkin) {
    const double range = 0.02 * kD, skin = 0.03 * kD;
    RandomBed bed(1000, 9.0 * kD, range, 31);
    const std::size_t n = bed.particles.size();
    InnerList inner(skin, bed.list.skin());
    RowBlocks blocks;
    selectAll(inner, bed, blocks, 3, 0.25);
    EXPECT_EQ(inner.selectionCount(), 1u);
    EXPECT_EQ(inner.time(), 0.25);
    EXPECT_TRUE(inner.tracks(n));
    EXPECT_FALSE(inner.tracks(n + 1));
    const auto off = bed.list.offsets();
    std::size_t selected = 0;
    for (int tid = 0; tid < 3; ++tid) {
        std::vector<std::uint32_t> expect;
        for (std::uint32_t k = off[blocks.start(tid)]; k < off[blocks.start(tid + 1)]; ++k) {
            const double reach = bed.radiusSum(k) + range + skin;
            if (bed.separation(k).squaredNorm() < reach * reach) expect.push_back(k);
        }
        const std::vector<std::uint32_t> got(inner.slots(tid), inner.slots(tid) + inner.count(tid));
        EXPECT_EQ(got, expect) << tid;
        selected += got.size();
    }
    EXPECT_GT(selected, 0u);
    EXPECT_LT(selected, bed.list.pairCount());
    // The positions at the selection, as floats: each coordinate within 2^-24 H.
    const double rounding = std::sqrt(3.0) * std::ldexp(bed.box.length(), -24);
    for (std::size_t i = 0; i < n; ++i)
        ASSERT_LE(
            std::sqrt(inner.displacementSquared(i, bed.particles.position()[i], bed.box, 0.0)),
            rounding)
            << i;
}

TEST(InnerList, NeedsSelectionWhenTheListRangeThreadsOrSkinChanged) {
    RandomBed bed(600, 8.0 * kD, 0.01 * kD, 32);
    InnerList inner(0.03 * kD, bed.list.skin());
    const auto& box = bed.box;
    EXPECT_TRUE(inner.needsSelection(0.0, bed.list, box, 0.0, bed.range, 2));  // never selected
    RowBlocks blocks;
    selectAll(inner, bed, blocks, 2, 0.0);
    EXPECT_FALSE(inner.needsSelection(0.0, bed.list, box, 0.0, bed.range, 2));
    EXPECT_TRUE(inner.needsSelection(0.0, bed.list, box, 0.0, 1.5 * bed.range, 2));
    EXPECT_TRUE(inner.needsSelection(0.0, bed.list, box, 0.0, bed.range, 1));
    bed.list.build(bed.particles, bed.box, 0.0, bed.range);
    EXPECT_TRUE(inner.needsSelection(0.0, bed.list, box, 0.0, bed.range, 2));
    selectAll(inner, bed, blocks, 2, 0.0);
    EXPECT_EQ(inner.selectionCount(), 2u);
    EXPECT_FALSE(inner.needsSelection(0.0, bed.list, box, 0.0, bed.range, 2));
    inner.setSkin(0.04 * kD);
    EXPECT_TRUE(inner.needsSelection(0.0, bed.list, box, 0.0, bed.range, 2));
}

TEST(InnerList, NeedsSelectionOnceDisplacementsOrShearMayHaveUsedUpTheSkin) {
    RandomBed bed(600, 8.0 * kD, 0.01 * kD, 33);
    const double skin = 0.03 * kD, t0 = 0.5;
    InnerList inner(skin, bed.list.skin());
    RowBlocks blocks;
    selectAll(inner, bed, blocks, 1, t0);
    const auto& box = bed.box;
    // The test of the Verlet list with the inner skin, 2 max|a_i| + γ r_cut (t − t_s) > skin,
    // with max|a_i| enlarged by twice the float positions' rounding √3 2^-24 H (1 + γ (t − t_s)).
    const double rounding = 2.0 * std::sqrt(3.0) * std::ldexp(box.length(), -24);
    const double below = 0.5 * skin - rounding - 1e-12 * kD,
                 at = 0.5 * skin - rounding + 1e-12 * kD;
    EXPECT_FALSE(inner.needsSelection(below * below, bed.list, box, t0, bed.range, 1));
    EXPECT_TRUE(inner.needsSelection(at * at, bed.list, box, t0, bed.range, 1));
    // Without displacements, the shear alone: r_cut = 2 r_max + range + skin.
    const double cut = 2.0 * bed.particles.maxRadius() + bed.range + skin;
    const double elapsed = skin / (box.shearRate() * cut);
    EXPECT_FALSE(inner.needsSelection(0.0, bed.list, box, t0 + 0.99 * elapsed, bed.range, 1));
    EXPECT_TRUE(inner.needsSelection(0.0, bed.list, box, t0 + 1.01 * elapsed, bed.range, 1));
}

TEST(InnerList, ReducesTheThreadsMaximaExactly) {
    InnerList inner(0.03 * kD, 0.2 * kD);
    inner.setThreads(3);
    inner.threadMax(0) = 2.5e-12;
    inner.threadMax(1) = 7.25e-12;
    inner.threadMax(2) = 1.0e-12;
    EXPECT_EQ(inner.maxDisplacementSquared(), 7.25e-12);
}

}  // namespace
}  // namespace pendular::solver
