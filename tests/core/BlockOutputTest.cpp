// Per-thread block outputs gathered in input order (core::BlockOutput).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/BlockOutput.hpp"

namespace pendular::core {
namespace {

/// Keeps the even inputs of 0..n−1, block by block as a pass on `blocks` threads would.
std::vector<std::uint32_t> evens(BlockOutput<std::uint32_t>& out, std::size_t n, int blocks) {
    out.prepare(n, blocks);
    for (int t = 0; t < blocks; ++t) {
        std::uint32_t* items = out.block(t);
        std::size_t count = 0;
        for (std::size_t c = out.first(t); c < out.first(t + 1); ++c) {
            items[count] = static_cast<std::uint32_t>(c);
            count += c % 2 == 0 ? 1u : 0u;
        }
        out.setCount(t, count);
    }
    out.gather();
    return {out.begin(), out.end()};
}

TEST(BlockOutput, BlocksCoverTheInputsAndGatherInInputOrder) {
    BlockOutput<std::uint32_t> out;
    for (const int blocks : {1, 2, 3, 7}) {
        for (const std::size_t n :
             {std::size_t{0}, std::size_t{1}, std::size_t{10}, std::size_t{1001}}) {
            const auto got = evens(out, n, blocks);
            std::vector<std::uint32_t> want;
            for (std::size_t c = 0; c < n; c += 2) want.push_back(static_cast<std::uint32_t>(c));
            EXPECT_EQ(got, want) << n << " inputs, " << blocks << " blocks";
            EXPECT_EQ(out.size(), want.size());
            EXPECT_EQ(out.first(0), 0u);
            EXPECT_EQ(out.first(blocks), n);
        }
    }
}

TEST(BlockOutput, KeepsItsStorageForSmallerPasses) {
    BlockOutput<std::uint32_t> out;
    evens(out, 1000, 2);
    const std::uint32_t* storage = out.data();
    evens(out, 400, 2);
    EXPECT_EQ(out.data(), storage) << "a smaller pass reallocated";
    EXPECT_EQ(out.size(), 200u);
    evens(out, 1000, 1);
    EXPECT_EQ(out.data(), storage);
    EXPECT_EQ(out.size(), 500u);
}

TEST(BlockOutput, OneBlockWritesInPlace) {
    BlockOutput<std::uint32_t> out;
    out.prepare(5, 1);
    EXPECT_EQ(out.block(0), out.data());
    out.block(0)[0] = 7;
    out.setCount(0, 1);
    out.gather();
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], 7u);
    EXPECT_FALSE(out.empty());
    out.prepare(5, 1);
    EXPECT_TRUE(out.empty()) << "prepare forgets the last items";
}

TEST(BlockOutput, BlocksMayStartAtGivenInputs) {
    // Blocks of 3, 0 and 5 inputs (as the force loop's blocks of rows hold unequal pair counts).
    BlockOutput<std::uint32_t> out;
    const std::vector<std::size_t> firsts = {0, 3, 3, 8};
    out.prepare(firsts);
    for (int t = 0; t < 3; ++t) {
        std::size_t count = 0;
        for (std::size_t c = out.first(t); c < out.first(t + 1); ++c)
            out.block(t)[count++] = static_cast<std::uint32_t>(10 * c);
        out.setCount(t, count);
    }
    out.gather();
    EXPECT_EQ(std::vector<std::uint32_t>(out.begin(), out.end()),
              (std::vector<std::uint32_t>{0, 10, 20, 30, 40, 50, 60, 70}));
}

TEST(BlockOutput, CopyHoldsTheGatheredItems) {
    BlockOutput<std::uint32_t> out;
    const auto items = evens(out, 9, 2);
    const BlockOutput<std::uint32_t> copy = out;
    EXPECT_EQ(std::vector<std::uint32_t>(copy.begin(), copy.end()), items);
    EXPECT_NE(copy.data(), out.data());
}

}  // namespace
}  // namespace pendular::core
