// Tests of solver::RowBlocks: blocks of contiguous rows with about equal pair counts, the foreign
// particles (reached by a pair of an earlier block) exactly, re-derivation only when the list or
// the thread count changes, and a reduction that adds the buffers in block order, zeroes them
// and finishes each foreign particle exactly once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "solver/RandomBed.hpp"
#include "solver/RowBlocks.hpp"

namespace pendular::solver {
namespace {

using test::kD;
using test::RandomBed;

/// Block of row i.
int blockOf(const RowBlocks& blocks, std::size_t i) {
    int t = 0;
    while (blocks.start(t + 1) <= i) ++t;
    return t;
}

TEST(RowBlocks, BlocksHaveAboutEqualPairCountsAndForeignParticlesAreExact) {
    RandomBed bed(1500, 10.0 * kD, 0.0, 21);
    const auto off = bed.list.offsets();
    const auto nb = bed.list.neighbours();
    const std::size_t n = bed.particles.size(), pairs = bed.list.pairCount();
    std::uint32_t longestRow = 0;
    for (std::size_t i = 0; i < n; ++i) longestRow = std::max(longestRow, off[i + 1] - off[i]);
    for (int threads : {1, 2, 3, 4, 7}) {
        RowBlocks blocks;
        ASSERT_TRUE(blocks.sync(bed.list, threads));
        ASSERT_EQ(blocks.threads(), threads);
        ASSERT_EQ(blocks.revision(), bed.list.revision());
        ASSERT_EQ(blocks.start(0), 0u);
        ASSERT_EQ(blocks.start(threads), n);
        ASSERT_EQ(blocks.pairStarts().size(), static_cast<std::size_t>(threads) + 1);
        for (int t = 0; t <= threads; ++t)
            ASSERT_EQ(blocks.pairStarts()[static_cast<std::size_t>(t)], off[blocks.start(t)]);
        for (int t = 0; t < threads; ++t) {
            ASSERT_LE(blocks.start(t), blocks.start(t + 1));
            // Block t starts at the first row at or after its share of the pairs.
            const double target = static_cast<double>(pairs) * t / threads;
            EXPECT_GE(off[blocks.start(t)], target - 1.0) << threads << " " << t;
            EXPECT_LE(off[blocks.start(t)], target + longestRow) << threads << " " << t;
        }
        std::vector<std::uint8_t> foreign(n, 0);
        for (std::size_t i = 0; i < n; ++i)
            for (std::uint32_t k = off[i]; k < off[i + 1]; ++k)
                if (blockOf(blocks, nb[k]) != blockOf(blocks, i)) foreign[nb[k]] = 1;
        std::vector<std::uint32_t> list;
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_EQ(blocks.foreign()[i], foreign[i]) << threads << " " << i;
            if (foreign[i]) list.push_back(static_cast<std::uint32_t>(i));
        }
        EXPECT_EQ(blocks.foreignParticles(), list);
        if (threads == 1) {
            EXPECT_TRUE(list.empty());
        } else if (threads == 2) {
            // Spatially sorted: the cell layers at the block boundary and the periodic one.
            EXPECT_LT(list.size(), n / 2);
        }
    }
}

TEST(RowBlocks, SyncReDerivesOnlyWhenTheListOrTheThreadCountChanged) {
    RandomBed bed(600, 8.0 * kD, 0.0, 22);
    RowBlocks blocks;
    EXPECT_TRUE(blocks.sync(bed.list, 2));
    EXPECT_FALSE(blocks.sync(bed.list, 2));
    EXPECT_TRUE(blocks.sync(bed.list, 3));
    EXPECT_FALSE(blocks.sync(bed.list, 3));
    bed.list.build(bed.particles, bed.box, 0.0, 0.0);
    EXPECT_TRUE(blocks.sync(bed.list, 3));
    EXPECT_EQ(blocks.revision(), bed.list.revision());
    EXPECT_FALSE(blocks.sync(bed.list, 3));
}

TEST(RowBlocks, ReduceAddsTheBuffersInBlockOrderAndFinishesEachForeignParticleOnce) {
    RandomBed bed(1500, 10.0 * kD, 0.0, 23);
    const int threads = 3;
    const std::size_t n = bed.particles.size();
    RowBlocks blocks;
    blocks.sync(bed.list, threads);
    const auto& foreign = blocks.foreignParticles();
    ASSERT_FALSE(foreign.empty());
    // The buffers' foreign entries are zero after sync(); fill them as a pair loop would.
    std::vector<Vec3> f(n), t(n), expectF(n), expectT(n);
    for (std::size_t i = 0; i < n; ++i) {
        f[i] = Vec3(1.0 + 1e-3 * static_cast<double>(i), -2.0, 0.5);
        t[i] = Vec3(0.25, 1e-4 * static_cast<double>(i), -1.0);
    }
    expectF = f;
    expectT = t;
    for (const std::uint32_t a : foreign) {
        for (int s = 0; s + 1 < threads && blocks.start(s + 1) <= a; ++s) {
            const std::size_t at = a - blocks.start(s + 1);
            ASSERT_EQ(blocks.forceBuffer(s)[at], Vec3::Zero());
            ASSERT_EQ(blocks.torqueBuffer(s)[at], Vec3::Zero());
            const Vec3 fs(0.1 * (s + 1), 1e-5 * a, 3.0), ts(-0.3, 0.7 * (s + 1), 1e-6 * a);
            blocks.forceBuffer(s)[at] = fs;
            blocks.torqueBuffer(s)[at] = ts;
            expectF[a] += fs;  // in block order
            expectT[a] += ts;
        }
    }
    std::vector<int> done(n, 0);
    for (int tid = 0; tid < threads; ++tid)  // the threads' shares, one after another
        blocks.reduce(tid, f.data(), t.data(), [&](std::size_t a) { ++done[a]; });
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(f[i], expectF[i]) << i;  // bit for bit
        ASSERT_EQ(t[i], expectT[i]) << i;
        ASSERT_EQ(done[i], blocks.foreign()[i] ? 1 : 0) << i;
    }
    for (const std::uint32_t a : foreign)
        for (int s = 0; s + 1 < threads && blocks.start(s + 1) <= a; ++s) {
            EXPECT_EQ(blocks.forceBuffer(s)[a - blocks.start(s + 1)], Vec3::Zero());
            EXPECT_EQ(blocks.torqueBuffer(s)[a - blocks.start(s + 1)], Vec3::Zero());
        }
}

}  // namespace
}  // namespace pendular::solver
