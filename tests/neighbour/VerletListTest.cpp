// Tests of neighbour::VerletList: the listed pairs, pair history carried by id across rebuilds
// and reordering, bridged pairs kept, and the Lees–Edwards-aware rebuild test (docs/physics.md §2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "neighbour/VerletList.hpp"

namespace pendular::neighbour {
namespace {

constexpr double kD = 1e-3;  // diameter [m]
constexpr double kR = 0.5 * kD;
constexpr double kDensity = 1000.0;

/// Threads of the list under test: ctest runs this binary once with 1 and once with 2
/// (PENDULAR_TEST_THREADS, tests/neighbour/CMakeLists.txt); results must hold for both.
int testThreads() {
    const char* s = std::getenv("PENDULAR_TEST_THREADS");
    return s ? std::max(1, std::atoi(s)) : 1;
}

/// A list with the test's thread count.
VerletList makeList(double skin) {
    VerletList list(skin);
    list.setThreads(testThreads());
    return list;
}

using IdPair = std::pair<std::int64_t, std::int64_t>;

IdPair idPair(std::int64_t a, std::int64_t b) { return {std::min(a, b), std::max(a, b)}; }

/// The listed pairs by (smaller id, larger id); checks the half-list layout on the way.
std::set<IdPair> listedPairs(const VerletList& list, const core::Particles& p) {
    std::set<IdPair> pairs;
    const auto off = list.offsets();
    const auto nb = list.neighbours();
    EXPECT_EQ(off.size(), p.size() + 1);
    for (std::size_t i = 0; i + 1 < off.size(); ++i)
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
            EXPECT_GT(nb[k], i) << "half list: j > i";
            EXPECT_LT(nb[k], p.size());
            const bool inserted = pairs.insert(idPair(p.id()[i], p.id()[nb[k]])).second;
            EXPECT_TRUE(inserted) << "pair listed twice";
        }
    return pairs;
}

/// Index k in the list of the pair of the particles at indices a and b, or none.
std::size_t slotOf(const VerletList& list, std::size_t a, std::size_t b) {
    const std::size_t i = std::min(a, b), j = std::max(a, b);
    const auto off = list.offsets();
    const auto nb = list.neighbours();
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k)
        if (nb[k] == j) return k;
    return static_cast<std::size_t>(-1);
}

/// Random centres with a mild minimum separation (0.8 d), radii between 0.4 d and 0.6 d.
core::Particles randomParticles(std::size_t n, double h, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    core::Particles p;
    std::vector<Vec3> x;
    const core::LeesEdwardsBox plain(h, 0.0);
    while (x.size() < n) {
        const Vec3 c(u(rng) * h, u(rng) * h, u(rng) * h);
        bool ok = true;
        for (const Vec3& y : x) {
            Vec3 d = c - y;
            plain.minimumImage(d);
            if (d.norm() < 0.8 * kD) {
                ok = false;
                break;
            }
        }
        if (!ok) continue;
        x.push_back(c);
        p.add(static_cast<std::int64_t>(x.size() - 1), c, kR * (0.8 + 0.4 * u(rng)), kDensity);
    }
    return p;
}

struct ListCase {
    double skinInDiameters;
    const char* path;
};

class VerletListPairs : public ::testing::TestWithParam<ListCase> {};

TEST_P(VerletListPairs, ListsExactlyThePairsWithinTheCutOff) {
    // H = 8 d; the largest cut-off 2 r_max + range + skin decides the cells per side:
    // skin 0.2 d → 6 cells, 1.6 d → 3 cells (smallest cell grid), 3 d → all-pairs fallback.
    const double h = 8.0 * kD, skin = GetParam().skinInDiameters * kD, range = 0.1 * kD;
    core::Particles p = randomParticles(250, h, 42);
    for (double offset : {0.0, 0.37, 0.81}) {
        core::LeesEdwardsBox box(h, 10.0);
        box.setOffset(offset * h);
        VerletList list = makeList(skin);
        list.build(p, box, 0.0, range);
        std::set<IdPair> expected;
        int acrossY = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
            for (std::size_t j = i + 1; j < p.size(); ++j) {
                Vec3 d = p.position()[i] - p.position()[j];
                const double dy = d.y();
                box.minimumImage(d);
                const double rc = p.radius()[i] + p.radius()[j] + range + skin;
                if (d.norm() < rc) {
                    expected.insert(idPair(p.id()[i], p.id()[j]));
                    if (std::abs(dy) > 0.5 * h) ++acrossY;
                }
            }
        EXPECT_EQ(listedPairs(list, p), expected) << GetParam().path << ", offset " << offset;
        EXPECT_GT(acrossY, 10);  // pairs across the sheared boundary were part of the check
        EXPECT_EQ(list.pairCount(), expected.size());
    }
}

INSTANTIATE_TEST_SUITE_P(CellsAndFallback, VerletListPairs,
                         ::testing::Values(ListCase{0.2, "six cells"}, ListCase{1.6, "three cells"},
                                           ListCase{3.0, "all pairs"}),
                         [](const auto& info) {
                             return std::string(info.param.skinInDiameters == 0.2   ? "SixCells"
                                                : info.param.skinInDiameters == 1.6 ? "ThreeCells"
                                                                                    : "AllPairs");
                         });

/// History of a pair as seen from its particle of smaller id; the list stores it as seen from
/// its particle of smaller index (the spring u_t and the rates flip, the share n becomes 1 − n).
struct Expected {
    Vec3 spring;
    double ratio;
    double rateToSmallerId;
    double rateToLargerId;
    double volume;
};

PairHistory historyFor(const Expected& e, bool smallerIdFirst) {
    PairHistory h;
    h.springT = smallerIdFirst ? e.spring : Vec3(-e.spring);
    h.bridgeRatio = smallerIdFirst ? e.ratio : 1.0 - e.ratio;
    h.rateI = smallerIdFirst ? e.rateToSmallerId : e.rateToLargerId;
    h.rateJ = smallerIdFirst ? e.rateToLargerId : e.rateToSmallerId;
    h.bridgeVolume = e.volume;
    h.touched = true;
    h.hasBridge = e.volume > 0.0;
    return h;
}

/// A row of touching particles along x (pairs (k, k+1) overlap by 1 % of d) plus loose ones.
core::Particles touchingRow(std::size_t n, double h) {
    core::Particles p;
    for (std::size_t k = 0; k < n; ++k)
        p.add(static_cast<std::int64_t>(k), Vec3(1.5 * kD + k * 0.99 * kD, 0.5 * h, 0.5 * h), kR,
              kDensity);
    // Loose particles far from the row.
    for (std::size_t k = 0; k < 4; ++k)
        p.add(static_cast<std::int64_t>(n + k), Vec3(1.5 * kD + 2.0 * k * kD, 0.2 * h, 0.8 * h), kR,
              kDensity);
    return p;
}

void setHistories(VerletList& list, const core::Particles& p,
                  const std::map<IdPair, Expected>& expected) {
    for (const auto& [ids, e] : expected) {
        const auto index = p.indexOfId();
        const std::size_t a = index[static_cast<std::size_t>(ids.first)];
        const std::size_t b = index[static_cast<std::size_t>(ids.second)];
        const std::size_t k = slotOf(list, a, b);
        ASSERT_NE(k, static_cast<std::size_t>(-1));
        list.history()[k] = historyFor(e, a < b);
    }
}

void expectHistories(const VerletList& list, const core::Particles& p,
                     const std::map<IdPair, Expected>& expected, const char* when) {
    const auto index = p.indexOfId();
    for (const auto& [ids, e] : expected) {
        const std::size_t a = index[static_cast<std::size_t>(ids.first)];
        const std::size_t b = index[static_cast<std::size_t>(ids.second)];
        const std::size_t k = slotOf(list, a, b);
        ASSERT_NE(k, static_cast<std::size_t>(-1)) << when << ": pair lost";
        const PairHistory want = historyFor(e, a < b);
        const PairHistory& got = list.history()[k];
        EXPECT_EQ(got.springT, want.springT) << when << ", pair " << ids.first << "-" << ids.second;
        EXPECT_NEAR(got.bridgeRatio, want.bridgeRatio, 1e-15) << when;  // 1 − (1 − n)
        EXPECT_EQ(got.rateI, want.rateI) << when;
        EXPECT_EQ(got.rateJ, want.rateJ) << when;
        EXPECT_EQ(got.bridgeVolume, want.bridgeVolume) << when;
        EXPECT_EQ(got.touched, want.touched) << when;
        EXPECT_EQ(got.hasBridge, want.hasBridge) << when;
    }
    // Pairs without a carried history start afresh.
    const auto off = list.offsets();
    const auto nb = list.neighbours();
    for (std::size_t i = 0; i + 1 < off.size(); ++i)
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k)
            if (!expected.count(idPair(p.id()[i], p.id()[nb[k]]))) {
                EXPECT_FALSE(list.history()[k].carriesState()) << when;
                EXPECT_EQ(list.history()[k].bridgeRatio, 0.5) << when;
            }
}

std::map<IdPair, Expected> rowHistories(std::size_t n) {
    std::map<IdPair, Expected> e;
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const double s = 1e-7 * static_cast<double>(k + 1);
        e[idPair(static_cast<std::int64_t>(k), static_cast<std::int64_t>(k + 1))] =
            Expected{Vec3(0.0, s, -2.0 * s), 0.1 + 0.1 * static_cast<double>(k),
                     1e-12 * static_cast<double>(k + 1), -2e-12 * static_cast<double>(k + 1),
                     (k % 2 == 0) ? 1e-12 : 0.0};
    }
    return e;
}

TEST(VerletList, HistoryIsCarriedAcrossRebuilds) {
    const double h = 12.0 * kD;
    core::Particles p = touchingRow(6, h);
    const core::LeesEdwardsBox box(h, 0.0);
    VerletList list = makeList(0.2 * kD);
    list.build(p, box, 0.0, 0.0);
    const auto expected = rowHistories(6);
    setHistories(list, p, expected);
    // Small displacements (no reordering) and a rebuild.
    for (std::size_t i = 0; i < p.size(); ++i) p.position()[i] += Vec3(1e-6, -2e-6, 1e-6);
    list.build(p, box, 1e-4, 0.0);
    EXPECT_EQ(list.buildCount(), 2u);
    expectHistories(list, p, expected, "after rebuild");
}

TEST(VerletList, HistoryFollowsTheParticlesWhenTheyAreReordered) {
    const double h = 12.0 * kD;
    core::Particles p = touchingRow(6, h);
    const core::LeesEdwardsBox box(h, 0.0);
    VerletList list = makeList(0.2 * kD);
    list.build(p, box, 0.0, 0.0);
    const auto expected = rowHistories(6);
    setHistories(list, p, expected);

    // Reverse the order: every pair of the row now has its particles the other way round, so
    // the history must be seen from the other particle (u_t → −u_t, n → 1 − n, Q_i ↔ Q_j).
    std::vector<std::size_t> order(p.size());
    std::iota(order.rbegin(), order.rend(), std::size_t{0});
    p.reorder(order);
    list.build(p, box, 1e-4, 0.0);
    expectHistories(list, p, expected, "after reversal");

    // A random permutation, twice.
    std::mt19937_64 rng(5);
    for (int round = 0; round < 2; ++round) {
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::shuffle(order.begin(), order.end(), rng);
        p.reorder(order);
        list.build(p, box, 2e-4 + round * 1e-4, 0.0);
        expectHistories(list, p, expected, "after shuffle");
    }
}

TEST(VerletList, ReorderedSpringStillPushesTheSameWay) {
    // The physical content of the orientation rule: the tangential spring force on particle 0,
    // −k_t u_t when 0 is first in the pair and +k_t u_t when it is second, must not change.
    const double h = 12.0 * kD;
    core::Particles p = touchingRow(2, h);
    const core::LeesEdwardsBox box(h, 0.0);
    VerletList list = makeList(0.2 * kD);
    list.build(p, box, 0.0, 0.0);
    const Vec3 spring(0.0, 3e-7, 1e-7);
    list.history()[slotOf(list, 0, 1)].springT = spring;  // particle 0 (index 0) first
    list.history()[slotOf(list, 0, 1)].touched = true;
    const Vec3 onZeroBefore = -spring;  // per unit k_t

    const std::vector<std::size_t> swap{1, 0, 2, 3, 4, 5};
    p.reorder(swap);
    list.build(p, box, 1e-4, 0.0);
    const auto index = p.indexOfId();
    const std::size_t zero = index[0], one = index[1];
    const Vec3 u = list.history()[slotOf(list, zero, one)].springT;
    const Vec3 onZeroAfter = zero < one ? Vec3(-u) : u;
    EXPECT_EQ(onZeroAfter, onZeroBefore);
}

TEST(VerletList, BridgedPairIsKeptWhenFarApart) {
    const double h = 12.0 * kD, skin = 0.2 * kD;
    core::Particles p = touchingRow(3, h);
    const core::LeesEdwardsBox box(h, 0.0);
    VerletList list = makeList(skin);
    list.build(p, box, 0.0, 0.0);
    std::map<IdPair, Expected> expected;
    expected[idPair(0, 1)] = Expected{Vec3::Zero(), 0.3, 0.0, 0.0, 5e-12};
    setHistories(list, p, expected);
    // Pull particle 0 away to 2 d + 3 skin beyond particle 1: far outside the cut-off.
    p.position()[0].x() = p.position()[1].x() - 2.0 * kD - 3.0 * skin;
    p.position()[0].y() += 0.5 * kD;
    list.build(p, box, 1e-4, 0.0);
    {
        const std::set<IdPair> pairs = listedPairs(list, p);
        EXPECT_TRUE(pairs.count(idPair(0, 1))) << "bridged pair dropped";
    }
    expectHistories(list, p, expected, "bridge far apart");
    // Still kept, the right way round, after reordering.
    const std::vector<std::size_t> order{2, 1, 0, 3, 4, 5, 6};
    p.reorder(order);
    list.build(p, box, 2e-4, 0.0);
    expectHistories(list, p, expected, "bridge after reorder");
    // Once the bridge has ruptured the pair is dropped at the next rebuild.
    const auto index = p.indexOfId();
    list.history()[slotOf(list, index[0], index[1])] = PairHistory{};
    list.build(p, box, 3e-4, 0.0);
    EXPECT_FALSE(listedPairs(list, p).count(idPair(0, 1)));
}

TEST(VerletList, RebuildWhenAParticleHasMovedHalfTheSkin) {
    // Two particles can approach each other by twice the largest displacement, so the list
    // stays valid while 2 max|x − x_0| <= skin.
    const double h = 10.0 * kD, skin = 0.2 * kD;
    core::Particles p = randomParticles(60, h, 3);
    const core::LeesEdwardsBox box(h, 0.0);
    VerletList list = makeList(skin);
    EXPECT_TRUE(list.needsRebuild(p, box, 0.0, 0.0));  // never built
    list.build(p, box, 0.0, 0.0);
    EXPECT_FALSE(list.needsRebuild(p, box, 0.0, 0.0));
    const Vec3 x0 = p.position()[7];
    const Vec3 dir = Vec3(1, -2, 2) / 3.0;
    p.position()[7] = x0 + 0.49 * skin * dir;
    EXPECT_FALSE(list.needsRebuild(p, box, 0.0, 0.0));
    p.position()[7] = x0 + 0.51 * skin * dir;
    EXPECT_TRUE(list.needsRebuild(p, box, 0.0, 0.0));
    // A growing interaction range also needs a new list.
    p.position()[7] = x0;
    EXPECT_FALSE(list.needsRebuild(p, box, 0.0, 0.0));
    EXPECT_TRUE(list.needsRebuild(p, box, 0.0, 0.05 * kD));
    // Particles added or removed.
    p.add(1000, Vec3(0.5 * h, 0.5 * h, 0.5 * h), kR, kDensity);
    EXPECT_TRUE(list.needsRebuild(p, box, 0.0, 0.0));
}

TEST(VerletList, CrossingAPeriodicBoundaryIsNotADisplacement) {
    // A particle that moves a little and is wrapped (x plain periodic, y through the sheared
    // boundary) has moved only a little: no rebuild.
    const double h = 10.0 * kD, skin = 0.2 * kD, gamma = 10.0;
    core::Particles p;
    p.add(0, Vec3(h - 0.01 * skin, 0.5 * h, 0.5 * h), kR, kDensity);
    p.add(1, Vec3(0.3 * h, h - 0.01 * skin, 0.5 * h), kR, kDensity);
    core::LeesEdwardsBox box(h, gamma);
    box.setOffset(0.3 * h);
    VerletList list = makeList(skin);
    list.build(p, box, 0.0, 0.0);
    // Both move by 0.2 skin; particle 1 follows the flow u = γ (y − H/2) in x meanwhile.
    const double tau = 1e-6;
    box.advance(tau);
    for (std::size_t i = 0; i < 2; ++i) {
        Vec3 v(0.0, 0.0, 0.0);
        Vec3& x = p.position()[i];
        x.x() += box.meanVelocity(x.y()) * tau;
        x += (i == 0 ? Vec3(0.2 * skin, 0, 0) : Vec3(0, 0.2 * skin, 0));
        box.wrap(x, v);
    }
    ASSERT_LT(p.position()[0].x(), 0.5 * h);  // wrapped in x
    ASSERT_LT(p.position()[1].y(), 0.5 * h);  // wrapped in y, shifted by −Δ in x
    EXPECT_FALSE(list.needsRebuild(p, box, tau, 0.0));
}

TEST(VerletList, LeesEdwardsDriftTriggersRebuildBeforeImagesTouch) {
    // Two particles at rest, one just below the top and one just above the bottom. The image
    // of the bottom one above moves with γH in x and passes the top one; their y gap (0.9 d)
    // is less than a diameter, so they overlap while |Δx| < 0.436 d. Displacements alone never
    // trigger a rebuild here; the affine drift must.
    const double h = 8.0 * kD, skin = 0.1 * kD, gamma = 20.0;
    core::Particles p;
    p.add(0, Vec3(0.25 * h, h - 0.45 * kD, 0.5 * h), kR, kDensity);
    p.add(1, Vec3(0.75 * h, 0.45 * kD, 0.5 * h), kR, kDensity);
    core::LeesEdwardsBox box(h, gamma);
    VerletList list = makeList(skin);
    list.build(p, box, 0.0, 0.0);
    EXPECT_EQ(list.pairCount(), 0u);
    // The image moves 0.01 d per step; run until it has passed by 1 d.
    const double dt = 0.01 * kD / (gamma * h);
    double t = 0.0;
    int touchingSteps = 0;
    while (box.offset() < 0.5 * h + 1.0 * kD) {
        box.advance(dt);
        t += dt;
        if (list.needsRebuild(p, box, t, 0.0)) list.build(p, box, t, 0.0);
        Vec3 d = p.position()[0] - p.position()[1];
        box.minimumImage(d);
        if (d.norm() < 2.0 * kR) {
            ++touchingSteps;
            ASSERT_EQ(list.pairCount(), 1u)
                << "image touches an unlisted particle at Δ = " << box.offset() / kD << " d";
        }
    }
    EXPECT_GT(touchingSteps, 50);
    EXPECT_GT(list.buildCount(), 2u);
}

TEST(VerletList, BuildDoesNotDependOnTheThreadCount) {
    // Rows are collected in blocks per thread and concatenated; histories matched by id.
    const double h = 10.0 * kD;
    core::Particles p = randomParticles(500, h, 9);
    core::LeesEdwardsBox box(h, 10.0);
    box.setOffset(0.3 * h);
    VerletList one(0.2 * kD), two(0.2 * kD);
    one.setThreads(1);
    two.setThreads(2);
    one.build(p, box, 0.0, 0.05 * kD);
    two.build(p, box, 0.0, 0.05 * kD);
    // Give every third pair some state, reorder the particles, rebuild: carried alike.
    for (auto* list : {&one, &two})
        for (std::size_t k = 0; k < list->pairCount(); k += 3) {
            list->history()[k].touched = true;
            list->history()[k].springT = Vec3(1e-6 * static_cast<double>(k), 2e-7, -3e-7);
            list->history()[k].hasBridge = k % 2 == 0;
            list->history()[k].bridgeVolume = 1e-12 * static_cast<double>(k);
        }
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937_64(3));
    p.reorder(order);
    one.build(p, box, 0.0, 0.05 * kD);
    two.build(p, box, 0.0, 0.05 * kD);
    ASSERT_GT(one.pairCount(), 800u);
    EXPECT_TRUE(std::equal(one.offsets().begin(), one.offsets().end(), two.offsets().begin(),
                           two.offsets().end()));
    EXPECT_TRUE(std::equal(one.neighbours().begin(), one.neighbours().end(),
                           two.neighbours().begin(), two.neighbours().end()));
    EXPECT_TRUE(std::equal(one.pairRows().begin(), one.pairRows().end(), two.pairRows().begin(),
                           two.pairRows().end()));
    std::size_t carried = 0;
    for (std::size_t k = 0; k < one.pairCount(); ++k) {
        const auto &a = one.history()[k], &b = two.history()[k];
        EXPECT_EQ(a.springT, b.springT);
        EXPECT_EQ(a.bridgeVolume, b.bridgeVolume);
        EXPECT_EQ(a.hasBridge, b.hasBridge);
        carried += a.touched ? 1 : 0;
        EXPECT_EQ(one.pairRows()[k],
                  std::upper_bound(one.offsets().begin(), one.offsets().end(), k) -
                      one.offsets().begin() - 1);
    }
    EXPECT_GT(carried, 250u);
}

TEST(VerletList, ExportedStateContinuesBitIdentically) {
    const double h = 8.0 * kD, skin = 0.2 * kD;
    core::Particles p = randomParticles(200, h, 11);
    core::LeesEdwardsBox box(h, 10.0);
    VerletList a = makeList(skin);
    a.build(p, box, 0.0, 0.0);
    for (std::size_t k = 0; k < a.pairCount(); k += 2) a.history()[k].touched = true;
    VerletList b = makeList(skin);
    b.importState(a.exportState());
    EXPECT_EQ(b.buildCount(), a.buildCount());
    // Move the particles; both lists decide alike and rebuild alike.
    std::mt19937_64 rng(1);
    std::normal_distribution<double> step(0.0, 0.02 * kD);
    double t = 0.0;
    for (int s = 0; s < 40; ++s) {
        for (auto& x : p.position()) x += Vec3(step(rng), step(rng), step(rng));
        for (std::size_t i = 0; i < p.size(); ++i) box.wrap(p.position()[i], p.velocity()[i]);
        t += 1e-4;
        box.advance(1e-4);
        const bool ra = a.needsRebuild(p, box, t, 0.0), rb = b.needsRebuild(p, box, t, 0.0);
        ASSERT_EQ(ra, rb);
        if (ra) {
            a.build(p, box, t, 0.0);
            b.build(p, box, t, 0.0);
        }
    }
    EXPECT_GT(a.buildCount(), 2u);
    const auto sa = a.exportState(), sb = b.exportState();
    EXPECT_EQ(sa.offsets, sb.offsets);
    EXPECT_EQ(sa.neighbours, sb.neighbours);
    EXPECT_EQ(sa.ids, sb.ids);
    EXPECT_EQ(sa.builtTime, sb.builtTime);
    EXPECT_EQ(sa.builds, sb.builds);
    ASSERT_EQ(sa.history.size(), sb.history.size());
    for (std::size_t k = 0; k < sa.history.size(); ++k)
        EXPECT_EQ(sa.history[k].touched, sb.history[k].touched);
}

TEST(VerletList, ImportRejectsAnInconsistentState) {
    const double h = 8.0 * kD;
    core::Particles p = randomParticles(100, h, 12);
    VerletList a = makeList(0.2 * kD);
    a.build(p, core::LeesEdwardsBox(h, 0.0), 0.0, 0.0);
    ASSERT_GT(a.pairCount(), 10u);
    VerletList other = makeList(0.3 * kD);
    EXPECT_THROW(other.importState(a.exportState()), std::invalid_argument);  // skin differs
    auto s = a.exportState();
    s.history.pop_back();
    EXPECT_THROW(a.importState(s), std::invalid_argument);
    s = a.exportState();
    s.neighbours[0] = 0;  // j > i violated
    EXPECT_THROW(a.importState(s), std::invalid_argument);
    s = a.exportState();
    s.x0.pop_back();
    EXPECT_THROW(a.importState(s), std::invalid_argument);
    EXPECT_NO_THROW(a.importState(a.exportState()));
}

}  // namespace
}  // namespace pendular::neighbour
