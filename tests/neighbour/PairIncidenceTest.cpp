// Tests of neighbour::PairIncidence: each particle's entries of a pair subset, as i (a
// contiguous run) and as j (ascending), against a brute-force scan, for 1 and 2 threads.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "neighbour/PairIncidence.hpp"

namespace pendular::neighbour {
namespace {

TEST(PairIncidence, RowsAndColumnsOfASubsetMatchABruteForceScan) {
    constexpr double d = 1e-3, h = 8 * d;
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(0.0, h);
    core::Particles p;
    for (int i = 0; i < 300; ++i) p.add(i, Vec3(u(rng), u(rng), u(rng)), 0.5 * d, 1000.0);
    VerletList list(0.3 * d);
    list.build(p, core::LeesEdwardsBox(h, 0.0), 0.0, 0.0);
    ASSERT_GT(list.pairCount(), 200u);
    std::vector<std::uint32_t> slots;
    std::bernoulli_distribution keep(0.4);
    for (std::uint32_t k = 0; k < list.pairCount(); ++k)
        if (keep(rng)) slots.push_back(k);
    const auto off = list.offsets();
    const auto nb = list.neighbours();
    for (const int threads : {1, 2, 3}) {
        PairIncidence inc;
        inc.build(list, slots, threads);
        for (std::size_t q = 0; q < p.size(); ++q) {
            std::vector<std::uint32_t> rows, columns;
            for (std::uint32_t e = 0; e < slots.size(); ++e) {
                const std::uint32_t k = slots[e];
                if (k >= off[q] && k < off[q + 1]) rows.push_back(e);
                if (nb[k] == q) columns.push_back(e);
            }
            ASSERT_EQ(inc.rowEnd(q) - inc.rowBegin(q), rows.size()) << "particle " << q;
            for (std::size_t r = 0; r < rows.size(); ++r) EXPECT_EQ(inc.rowBegin(q) + r, rows[r]);
            const auto c = inc.column(q);
            ASSERT_EQ(std::vector<std::uint32_t>(c.begin(), c.end()), columns) << "particle " << q;
        }
    }
}

}  // namespace
}  // namespace pendular::neighbour
