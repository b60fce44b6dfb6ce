// Tests of solver::PairScreening: screen() finds exactly the touching pairs (and the near pairs) of
// a random sheared bed, with or without prefetching and through a slot list, and resets the pairs
// that stopped touching; selectInner() keeps exactly the pairs within its cut; gather() copies the
// inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "solver/ContactBatch.hpp"
#include "solver/PairScreening.hpp"
#include "solver/RandomBed.hpp"

namespace pendular::solver {
namespace {

using B = ContactBatch;
using test::kD;
using test::RandomBed;

/// Runs screen() over every listed pair in batches, as the pair loop does (slots: null for
/// every pair, else the slots screened); returns the list slots of the touching pairs, in order,
/// and checks each touching pair's batch columns against the box's minimum image.
template <bool Near, bool Prefetch>
std::vector<std::uint32_t> screenAll(RandomBed& bed, const std::vector<std::uint32_t>* slots,
                                     std::vector<std::uint32_t>& near) {
    near.assign(bed.list.pairCount(), 0);
    PairScreening::Input in = bed.input(near.data());
    const std::size_t end = slots ? slots->size() : bed.list.pairCount();
    in.pairEnd = static_cast<std::uint32_t>(end);
    ContactBatch batch;
    std::vector<std::uint32_t> slotOf(B::capacity), touching;
    std::size_t nearCount = 0;
    for (std::size_t q = 0; q < end; q += B::capacity) {
        const std::size_t q1 = std::min(end, q + B::capacity);
        const std::size_t m = PairScreening::screen<Near, Prefetch>(
            in, slots ? slots->data() : nullptr, q, q1, batch, slotOf.data(), nearCount);
        EXPECT_LE(m, q1 - q);
        for (std::size_t c = 0; c < m; ++c) {
            const std::uint32_t k = slotOf[c];
            double dvx = 0.0;
            const Vec3 d = bed.separation(k, &dvx);
            EXPECT_EQ(batch[B::dx][c], d.x());
            EXPECT_EQ(batch[B::dy][c], d.y());
            EXPECT_EQ(batch[B::dz][c], d.z());
            EXPECT_DOUBLE_EQ(batch[B::r2][c], d.squaredNorm());  // to FMA contraction
            EXPECT_EQ(batch[B::sr][c], bed.radiusSum(k));
            EXPECT_EQ(batch[B::rvx][c], dvx);
            touching.push_back(k);
        }
    }
    near.resize(nearCount);
    return touching;
}

TEST(PairScreening, ScreenFindsExactlyTheTouchingAndNearPairs) {
    const double range = 0.05 * kD;
    RandomBed bed(400, 7.0 * kD, range, 11);
    // Touched at the last step: every third pair, with a spring (those that no longer touch
    // must be reset, the others kept).
    auto hist = bed.list.history();
    for (std::size_t k = 0; k < hist.size(); k += 3) {
        bed.touched[k] = 1;
        hist[k].touched = true;
        hist[k].springT = Vec3(1e-6, 2e-6, 3e-6);
    }
    std::vector<std::uint32_t> expectTouching, expectNear;
    for (std::uint32_t k = 0; k < bed.list.pairCount(); ++k) {
        const double dd = bed.separation(k).squaredNorm(), sum = bed.radiusSum(k);
        if (dd < sum * sum) expectTouching.push_back(k);
        if (dd <= (sum + range) * (sum + range) * (1.0 + 1e-9)) expectNear.push_back(k);
    }
    ASSERT_GT(expectTouching.size(), 300u);  // several batches
    ASSERT_GT(expectNear.size(), expectTouching.size());

    std::vector<std::uint32_t> near;
    EXPECT_EQ((screenAll<true, false>(bed, nullptr, near)), expectTouching);
    EXPECT_EQ(near, expectNear);
    for (std::uint32_t k = 0; k < bed.list.pairCount(); ++k) {
        const bool touching = std::binary_search(expectTouching.begin(), expectTouching.end(), k);
        ASSERT_EQ(bed.touched[k], touching ? 1 : 0) << k;
        if (k % 3 == 0 && !touching) {
            EXPECT_FALSE(hist[k].touched);
            EXPECT_EQ(hist[k].springT, Vec3::Zero());
        } else if (k % 3 == 0) {
            EXPECT_EQ(hist[k].springT, Vec3(1e-6, 2e-6, 3e-6));  // left to the scatter
        }
    }
    // Again, prefetching and without near pairs: the same.
    EXPECT_EQ((screenAll<true, true>(bed, nullptr, near)), expectTouching);
    EXPECT_EQ(near, expectNear);
    EXPECT_EQ((screenAll<false, true>(bed, nullptr, near)), expectTouching);
    EXPECT_EQ((screenAll<false, false>(bed, nullptr, near)), expectTouching);
    EXPECT_TRUE(near.empty());
}

TEST(PairScreening, ScreenThroughSlotsSeesOnlyThoseSlots) {
    RandomBed bed(400, 7.0 * kD, 0.0, 12);
    std::vector<std::uint32_t> slots, expect, near;
    for (std::uint32_t k = 0; k < bed.list.pairCount(); ++k) {
        if (k % 4 == 1) continue;
        slots.push_back(k);
        const double sum = bed.radiusSum(k);
        if (bed.separation(k).squaredNorm() < sum * sum) expect.push_back(k);
    }
    EXPECT_EQ((screenAll<false, false>(bed, &slots, near)), expect);
    EXPECT_EQ((screenAll<false, true>(bed, &slots, near)), expect);
}

TEST(PairScreening, SelectInnerKeepsThePairsWithinTheCutAndResetsTheOthers) {
    RandomBed bed(400, 7.0 * kD, 0.0, 13);
    const double cut = 0.04 * kD;
    auto hist = bed.list.history();
    for (std::size_t k = 0; k < hist.size(); ++k) {  // as if every pair touched at the last step
        bed.touched[k] = 1;
        hist[k].touched = true;
        hist[k].springT = Vec3(1e-6, 0.0, 0.0);
    }
    const auto pairs = static_cast<std::uint32_t>(bed.list.pairCount());
    const std::uint32_t k0 = pairs / 5, k1 = pairs - pairs / 7;  // a block in the middle
    std::vector<std::uint32_t> o(k1 - k0), expect;
    for (std::uint32_t k = k0; k < k1; ++k) {
        const double reach = bed.radiusSum(k) + cut;
        if (bed.separation(k).squaredNorm() < reach * reach) expect.push_back(k);
    }
    ASSERT_GT(expect.size(), 0u);
    ASSERT_LT(expect.size(), k1 - k0);
    const std::size_t m = PairScreening::selectInner(bed.input(), k0, k1, cut, o.data());
    o.resize(m);
    EXPECT_EQ(o, expect);
    for (std::uint32_t k = 0; k < pairs; ++k) {
        const bool kept = k < k0 || k >= k1 || std::binary_search(expect.begin(), expect.end(), k);
        ASSERT_EQ(bed.touched[k], kept ? 1 : 0) << k;
        ASSERT_EQ(hist[k].touched, kept) << k;
        ASSERT_EQ(hist[k].springT, kept ? Vec3(1e-6, 0.0, 0.0) : Vec3::Zero()) << k;
    }
}

TEST(PairScreening, GatherCopiesTheInputsOfTheTouchingPairs) {
    RandomBed bed(200, 6.0 * kD, 0.0, 14);
    auto hist = bed.list.history();
    for (std::size_t k = 0; k < hist.size(); ++k)
        hist[k].springT = Vec3(1e-7 * static_cast<double>(k), -2e-7, 3e-7);
    // Pairs 0, 3, 6, ... as if they touched, their image velocities as screen() leaves them.
    ContactBatch batch;
    std::vector<std::uint32_t> slot;
    for (std::uint32_t k = 0; k < bed.list.pairCount() && slot.size() < B::capacity; k += 3) {
        double dvx = 0.0;
        bed.separation(k, &dvx);
        batch[B::rvx][slot.size()] = dvx;
        slot.push_back(k);
    }
    const auto& p = bed.particles;
    PairScreening::gather(slot.size(), batch, slot.data(), bed.list.pairRows().data(),
                          bed.list.neighbours().data(), p.velocity().data(),
                          p.angularVelocity().data(), p.radius().data(), p.inverseMass().data(),
                          hist.data());
    for (std::size_t c = 0; c < slot.size(); ++c) {
        const std::uint32_t k = slot[c];
        const std::uint32_t a = bed.list.pairRows()[k], b = bed.list.neighbours()[k];
        double dvx = 0.0;
        bed.separation(k, &dvx);
        const Vec3 rv = p.velocity()[a] - p.velocity()[b];
        EXPECT_EQ(batch[B::rvx][c], rv.x() + dvx);
        EXPECT_EQ(batch[B::rvy][c], rv.y());
        EXPECT_EQ(batch[B::rvz][c], rv.z());
        EXPECT_EQ(Vec3(batch[B::wix][c], batch[B::wiy][c], batch[B::wiz][c]),
                  p.angularVelocity()[a]);
        EXPECT_EQ(Vec3(batch[B::wjx][c], batch[B::wjy][c], batch[B::wjz][c]),
                  p.angularVelocity()[b]);
        EXPECT_EQ(batch[B::ri][c], p.radius()[a]);
        EXPECT_EQ(batch[B::rj][c], p.radius()[b]);
        EXPECT_EQ(batch[B::meff][c], 1.0 / (p.inverseMass()[a] + p.inverseMass()[b]));
        EXPECT_EQ(Vec3(batch[B::sx][c], batch[B::sy][c], batch[B::sz][c]), hist[k].springT);
    }
}

}  // namespace
}  // namespace pendular::solver
