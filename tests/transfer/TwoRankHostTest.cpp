// The generic transfer passes driven by a host with ghost copies: two "ranks" in one process.
#include <gtest/gtest.h>

#include <algorithm>
#include <barrier>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "transfer/heat/HeatTransferImpl.hpp"
#include "transfer/liquid/LiquidTransferImpl.hpp"

namespace pendular::transfer {
namespace {

constexpr double radius = 1e-3;  // [m]
constexpr double dt = 1e-4;      // [s]
constexpr int steps = 40;
// L_p,0 = (π/2) ε d³ at ε = 0.01: films h = ε r thick, so films touch within 0.02 r.
const double lp0 = 0.5 * std::numbers::pi * 0.01 * std::pow(2.0 * radius, 3);

// Particles that move at constant velocities (the passes read positions only), a fixed half
// list of the pairs close enough to meet during the run (global indices, i < j, in order) and
// which of two ranks owns each particle.
struct System {
    std::vector<Vec3> start, velocity;
    std::vector<double> r, mass, scalar;
    std::vector<std::uint32_t> first, second;
    std::vector<int> owner;

    std::size_t size() const { return r.size(); }
    Vec3 position(std::size_t i, int step) const { return start[i] + (step * dt) * velocity[i]; }
    void listPairs(double reach) {
        for (std::uint32_t i = 0; i < size(); ++i)
            for (std::uint32_t j = i + 1; j < size(); ++j)
                if ((start[i] - start[j]).norm() < r[i] + r[j] + reach) {
                    first.push_back(i);
                    second.push_back(j);
                }
    }
};

// A jittered 4 x 3 x 3 lattice at spacing 2r, radii within ±1 % of r: contacts, film contacts
// (gaps below 0.02 r) and gaps beyond; relative motions of up to ≈ 0.03 r over the run make
// and break them. Split by x: the planes of pairs across x = 3.5 r straddle the ranks.
System lattice() {
    System s;
    std::mt19937 rng(24);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 3; ++c) {
                const Vec3 x =
                    2.0 * radius * Vec3(a, b, c) + 0.004 * radius * Vec3(u(rng), u(rng), u(rng));
                s.start.push_back(x);
                s.velocity.push_back(0.02 * radius / (steps * dt) * Vec3(u(rng), u(rng), u(rng)));
                s.r.push_back(radius * (1.0 + 0.01 * u(rng)));
                s.scalar.push_back(lp0 * (1.0 + u(rng)));
                s.owner.push_back(a < 2 ? 0 : 1);
            }
    s.scalar[5] = 0.0;  // a dry particle
    s.listPairs(0.2 * radius);
    return s;
}

// A small sphere (r/10, owned by rank 0) among four large ones (two on each rank) that touch it
// at once and move away: its takings from four formations (B2) or four separations (B1) exceed
// its film, so the takings limit of a particle with ghosts decides.
System crowd() {
    System s;
    const double small = 0.1 * radius;
    const Vec3 dirs[] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    s.start.push_back(Vec3::Zero());
    s.velocity.push_back(Vec3::Zero());
    s.r.push_back(small);
    s.scalar.push_back(lp0);
    s.owner.push_back(0);
    for (const Vec3& d : dirs) {
        const Vec3 n = d.normalized();
        s.owner.push_back(s.size() <= 2 ? 0 : 1);
        s.start.push_back((small + radius) * (1.0 - 1e-2) * n);
        s.velocity.push_back(0.2 * radius / (steps * dt) * n);
        s.r.push_back(radius);
        s.scalar.push_back(lp0);
    }
    s.listPairs(2.0 * radius);
    return s;
}

// One process, no ghosts, plain distances.
struct SingleHost {
    double squaredDistance(const Vec3& a, const Vec3& b) const { return (a - b).squaredNorm(); }
    void refreshGhosts(double*) const {}
    double globalMax(double v) const { return v; }
};

// The meeting point of the two ranks (what MPI is to LAMMPS's ranks).
struct Exchange {
    std::barrier<> barrier{2};
    double* arrays[2] = {nullptr, nullptr};
    double values[2] = {0.0, 0.0};
};

// One rank: entries [0, owned) its own particles, the rest ghost copies of the other rank's,
// each listed as (index on its owner). Distances are plain differences (ghosts carry their
// image; here there is none).
struct RankHost {
    int rank;
    Exchange* exchange;
    std::size_t owned;
    std::vector<std::uint32_t> ghostSource;  // per ghost: its index on the other rank

    double squaredDistance(const Vec3& a, const Vec3& b) const { return (a - b).squaredNorm(); }
    void refreshGhosts(double* a) const {
        exchange->arrays[rank] = a;
        exchange->barrier.arrive_and_wait();
        const double* other = exchange->arrays[1 - rank];
        for (std::size_t g = 0; g < ghostSource.size(); ++g) a[owned + g] = other[ghostSource[g]];
        exchange->barrier.arrive_and_wait();
    }
    double globalMax(double v) const {
        exchange->values[rank] = v;
        exchange->barrier.arrive_and_wait();
        const double m = std::max(exchange->values[0], exchange->values[1]);
        exchange->barrier.arrive_and_wait();
        return m;
    }
};
static_assert(TransferHostType<SingleHost> && TransferHostType<RankHost>);

// A rank's share of a System: its entries (owned, then ghosts: every other-rank particle of a
// pair it owns a particle of) and the pairs with a particle it owns, in the global order or
// (reversed) in the opposite one.
struct Rank {
    std::vector<std::uint32_t> global;  // per entry: the global index
    std::vector<std::uint32_t> first, second, globalPair;
    std::vector<double> r, mass, scalar;
    std::vector<Vec3> x;
    std::size_t owned = 0;
};

Rank split(const System& s, int q, bool reversed) {
    Rank k;
    std::vector<std::int64_t> local(s.size(), -1);
    for (std::uint32_t i = 0; i < s.size(); ++i)
        if (s.owner[i] == q) {
            local[i] = static_cast<std::int64_t>(k.global.size());
            k.global.push_back(i);
        }
    k.owned = k.global.size();
    for (std::size_t p = 0; p < s.first.size(); ++p) {
        const std::uint32_t i = s.first[p], j = s.second[p];
        if (s.owner[i] != q && s.owner[j] != q) continue;
        for (const std::uint32_t g : {i, j})
            if (local[g] < 0) {
                local[g] = static_cast<std::int64_t>(k.global.size());
                k.global.push_back(g);
            }
        k.first.push_back(static_cast<std::uint32_t>(local[i]));
        k.second.push_back(static_cast<std::uint32_t>(local[j]));
        k.globalPair.push_back(static_cast<std::uint32_t>(p));
    }
    if (reversed) {
        std::reverse(k.first.begin(), k.first.end());
        std::reverse(k.second.begin(), k.second.end());
        std::reverse(k.globalPair.begin(), k.globalPair.end());
    }
    for (const std::uint32_t g : k.global) {
        k.r.push_back(s.r[g]);
        k.mass.push_back(s.mass.empty() ? 0.0 : s.mass[g]);
        k.scalar.push_back(s.scalar[g]);
    }
    k.x.resize(k.global.size());
    return k;
}

// The rank's ghosts' indices on the other rank.
std::vector<std::uint32_t> ghostSources(const Rank& mine, const Rank& other) {
    std::vector<std::uint32_t> where;
    for (std::size_t e = mine.owned; e < mine.global.size(); ++e) {
        const auto it =
            std::find(other.global.begin(), other.global.begin() + other.owned, mine.global[e]);
        where.push_back(static_cast<std::uint32_t>(it - other.global.begin()));
    }
    return where;
}

struct Outcome {
    std::vector<double> scalar;          // per particle (owned values on the ranks)
    std::vector<LiquidPairState> state;  // per global pair
    std::vector<double> heatRates;       // per global pair
    LiquidTransfer::Statistics totals;   // summed over the steps (single host)
    int maxSubSteps = 0;
};

// Runs `pass(host, transfer, particles, pairs, states, step)` for every step on one host.
template <class Pass>
Outcome runSingle(const System& s, Pass&& pass) {
    Outcome out;
    out.scalar = s.scalar;
    out.state.assign(s.first.size(), {});
    std::vector<Vec3> x(s.size());
    LiquidTransfer liquid;
    HeatTransfer heat;
    for (int step = 1; step <= steps; ++step) {
        for (std::size_t i = 0; i < s.size(); ++i) x[i] = s.position(i, step);
        TransferParticles p{x, s.r, out.scalar, s.mass};
        TransferPairs<LiquidPairState> pairs{{s.first, s.second, 1}, out.state, &out, 1};
        pass(SingleHost{}, liquid, heat, p, pairs);
        const auto& st = liquid.statistics();
        out.totals.formations += st.formations;
        out.totals.ruptures += st.ruptures;
        out.totals.exchanges += st.exchanges;
        out.totals.limitedParticles += st.limitedParticles;
        out.maxSubSteps = std::max({out.maxSubSteps, st.subSteps, heat.subSteps()});
    }
    out.heatRates.assign(heat.rates().begin(), heat.rates().end());
    return out;
}

// The same on two ranks, each in its own thread (rank 1's pairs in reverse order if asked);
// the owners' values and the pairs' states of both ranks (pairs with a ghost are computed
// twice).
template <class Pass>
std::array<Outcome, 2> runTwoRanks(const System& s, Pass&& pass, bool reverseRank1 = false) {
    std::array<Rank, 2> ranks{split(s, 0, false), split(s, 1, reverseRank1)};
    Exchange exchange;
    std::array<RankHost, 2> hosts{RankHost{0, &exchange, ranks[0].owned, {}},
                                  RankHost{1, &exchange, ranks[1].owned, {}}};
    hosts[0].ghostSource = ghostSources(ranks[0], ranks[1]);
    hosts[1].ghostSource = ghostSources(ranks[1], ranks[0]);
    std::array<Outcome, 2> out;
    auto run = [&](int q) {
        Rank& k = ranks[q];
        std::vector<LiquidPairState> state(k.first.size());
        LiquidTransfer liquid;
        HeatTransfer heat;
        for (int step = 1; step <= steps; ++step) {
            for (std::size_t e = 0; e < k.global.size(); ++e)
                k.x[e] = s.position(k.global[e], step);
            TransferParticles p{k.x, k.r, k.scalar, k.mass};
            TransferPairs<LiquidPairState> pairs{{k.first, k.second, 1}, state, &k, 1};
            pass(hosts[q], liquid, heat, p, pairs);
            out[q].maxSubSteps =
                std::max({out[q].maxSubSteps, liquid.statistics().subSteps, heat.subSteps()});
        }
        out[q].scalar.assign(s.size(), std::nan(""));
        for (std::size_t e = 0; e < k.owned; ++e) out[q].scalar[k.global[e]] = k.scalar[e];
        out[q].state.assign(s.first.size(), {});
        out[q].heatRates.assign(s.first.size(), std::nan(""));
        for (std::size_t c = 0; c < k.first.size(); ++c) {
            out[q].state[k.globalPair[c]] = state[c];
            if (!heat.rates().empty()) out[q].heatRates[k.globalPair[c]] = heat.rates()[c];
        }
    };
    std::thread other(run, 1);
    run(0);
    other.join();
    return out;
}

// Whether a pair is listed on rank q.
bool listedOn(const System& s, std::size_t p, int q) {
    return s.owner[s.first[p]] == q || s.owner[s.second[p]] == q;
}

double total(const System& s, const Outcome& o) {
    double sum = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) sum += o.scalar[i];
    for (const auto& h : o.state) sum += h.hasBridge ? h.bridgeVolume : 0.0;
    return sum;
}

// The two-rank run equals the single-host run bit for bit: every owner sees all pairs of its
// particles in the global order, and every ghost value it reads is its owner's, so each film
// adds the same terms in the same order (a host whose lists are in another order, as LAMMPS's
// are, agrees to round-off instead). A pair computed on both ranks ends in the same state on
// both. Liquid is conserved to round-off (1e-13 of the total: 40 steps of sums of ≈ 100 terms).
template <class Model>
void expectSameAsSingleHost(const System& s, const Model& model) {
    auto pass = [&](const auto& host, LiquidTransfer& liquid, HeatTransfer&, TransferParticles p,
                    TransferPairs<LiquidPairState> pairs) {
        liquid.apply(model, host, p, pairs, dt);
    };
    const Outcome one = runSingle(s, pass);
    const auto two = runTwoRanks(s, pass);
    for (std::size_t i = 0; i < s.size(); ++i)
        EXPECT_EQ(two[s.owner[i]].scalar[i], one.scalar[i]) << "film of particle " << i;
    std::size_t straddlingBridges = 0;
    for (std::size_t p = 0; p < s.first.size(); ++p)
        for (int q = 0; q < 2; ++q) {
            if (!listedOn(s, p, q)) continue;
            const LiquidPairState& a = two[q].state[p];
            const LiquidPairState& b = one.state[p];
            EXPECT_EQ(a.hasBridge, b.hasBridge) << "pair " << p << " on rank " << q;
            EXPECT_EQ(a.bridgeVolume, b.bridgeVolume) << "pair " << p << " on rank " << q;
            EXPECT_EQ(a.bridgeRatio, b.bridgeRatio) << "pair " << p << " on rank " << q;
            EXPECT_EQ(a.rateI, b.rateI) << "pair " << p << " on rank " << q;
            EXPECT_EQ(a.rateJ, b.rateJ) << "pair " << p << " on rank " << q;
            EXPECT_EQ(a.transferContact, b.transferContact) << "pair " << p << " on rank " << q;
            straddlingBridges += q == 0 && listedOn(s, p, 1) && a.hasBridge ? 1 : 0;
        }
    EXPECT_EQ(two[0].maxSubSteps, two[1].maxSubSteps);
    EXPECT_EQ(two[0].maxSubSteps, one.maxSubSteps);
    double start = 0.0;
    for (const double l : s.scalar) start += l;
    EXPECT_NEAR(total(s, one), start, 1e-13 * start);
    for (const double l : one.scalar) EXPECT_GE(l, 0.0);
    // The case exercises what it claims to.
    if constexpr (Model::formsBridges) {
        EXPECT_GT(one.totals.formations, 0u);
        EXPECT_GT(straddlingBridges + one.totals.ruptures, 0u);
    }
}

BridgeRules rules(BridgeRules::Lifetime lifetime, BridgeRules::Sharing sharing) {
    BridgeRules b;
    b.lifetime = lifetime;
    b.sharing = sharing;
    return b;
}

TEST(TwoRankHostTest, ModelAEqualsSingleHost) {
    const System s = lattice();
    const ModelA model({lp0, 3e4});
    expectSameAsSingleHost(s, model);
}

TEST(TwoRankHostTest, ModelB1EqualsSingleHost) {
    expectSameAsSingleHost(lattice(), ModelB1({lp0}));
    expectSameAsSingleHost(crowd(), ModelB1({lp0}));
}

TEST(TwoRankHostTest, ModelB2EqualsSingleHost) {
    for (const auto sharing :
         {BridgeRules::Sharing::perBridge, BridgeRules::Sharing::sharedAmongBridges}) {
        const ModelB2 model(
            {.referenceFilm = lp0, .rules = rules(BridgeRules::Lifetime::filmContact, sharing)});
        expectSameAsSingleHost(lattice(), model);
        expectSameAsSingleHost(crowd(), model);
    }
}

TEST(TwoRankHostTest, ModelCEqualsSingleHost) {
    for (const auto lifetime : {BridgeRules::Lifetime::lian, BridgeRules::Lifetime::filmContact})
        for (const auto sharing :
             {BridgeRules::Sharing::perBridge, BridgeRules::Sharing::sharedAmongBridges}) {
            ModelC::Coefficients c{.referenceFilm = lp0, .referenceTime = 2e-5};
            c.rules = rules(lifetime, sharing);
            c.referenceRadius = radius;
            expectSameAsSingleHost(lattice(), ModelC(c));
        }
}

// A rank whose list is in another order (as LAMMPS's is) adds each film's terms in another
// order: the films and bridges agree with the single host to round-off, 1e-12 L_p,0 (40 steps
// of up to ≈ 10 sub-steps, each adding ≈ 10 terms of at most L_p,0 into a film: ≈ 4000
// roundings of 1.1e-16 relative, 4.4e-13 in the worst case; the exchange relaxes differences
// rather than amplifying them). The pairs with a ghost still agree bit for bit across the
// ranks: both compute them from the same owners' values.
TEST(TwoRankHostTest, ModelCInAnotherPairOrderAgreesToRoundOff) {
    ModelC::Coefficients c{.referenceFilm = lp0, .referenceTime = 2e-5};
    c.rules = rules(BridgeRules::Lifetime::lian, BridgeRules::Sharing::sharedAmongBridges);
    c.referenceRadius = radius;
    const ModelC model(c);
    const System s = lattice();
    auto pass = [&](const auto& host, LiquidTransfer& liquid, HeatTransfer&, TransferParticles p,
                    TransferPairs<LiquidPairState> pairs) {
        liquid.apply(model, host, p, pairs, dt);
    };
    const Outcome one = runSingle(s, pass);
    const auto two = runTwoRanks(s, pass, true);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_NEAR(two[s.owner[i]].scalar[i], one.scalar[i], 1e-12 * lp0) << "particle " << i;
        differing += two[s.owner[i]].scalar[i] != one.scalar[i] ? 1 : 0;
    }
    EXPECT_GT(differing, 0u) << "the order changed nothing: the case tests no order";
    for (std::size_t p = 0; p < s.first.size(); ++p) {
        const bool both = listedOn(s, p, 0) && listedOn(s, p, 1);
        const int q = listedOn(s, p, 0) ? 0 : 1;
        EXPECT_EQ(two[q].state[p].hasBridge, one.state[p].hasBridge) << "pair " << p;
        EXPECT_NEAR(two[q].state[p].bridgeVolume, one.state[p].bridgeVolume, 1e-12 * lp0);
        if (both) {
            EXPECT_EQ(two[0].state[p].bridgeVolume, two[1].state[p].bridgeVolume) << p;
            EXPECT_EQ(two[0].state[p].rateI, two[1].state[p].rateI) << p;
        }
    }
    double start = 0.0, end = 0.0;
    for (const double l : s.scalar) start += l;
    for (std::size_t i = 0; i < s.size(); ++i) end += two[s.owner[i]].scalar[i];
    for (std::size_t p = 0; p < s.first.size(); ++p) {
        const auto& h = two[listedOn(s, p, 0) ? 0 : 1].state[p];
        end += h.hasBridge ? h.bridgeVolume : 0.0;
    }
    EXPECT_NEAR(end, start, 1e-13 * start);
}

// The crowd's limit applies (so ModelB2EqualsSingleHost checks that the ghost copy of the
// small sphere on rank 1 takes what its owner allows, not what its two pairs there would): the
// large spheres overlap one another too, and their films are ample for their bridges.
TEST(TwoRankHostTest, CrowdIsLimited) {
    const ModelB2 model({.referenceFilm = lp0});
    auto pass = [&](const auto& host, LiquidTransfer& liquid, HeatTransfer&, TransferParticles p,
                    TransferPairs<LiquidPairState> pairs) {
        liquid.apply(model, host, p, pairs, dt);
    };
    const Outcome one = runSingle(crowd(), pass);
    EXPECT_EQ(one.totals.limitedParticles, 1u);
    EXPECT_EQ(one.totals.formations, 10u);  // the small sphere's 4, and the 6 large pairs
}

TEST(TwoRankHostTest, HeatEqualsSingleHost) {
    System s = lattice();
    for (std::size_t i = 0; i < s.size(); ++i) {
        s.mass.push_back(2500.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(s.r[i], 3));
        s.scalar[i] = s.owner[i] == 0 ? 1.0 : static_cast<double>(i % 3) / 2.0;
    }
    const HeatConduction model({.conductivity = 1e7});
    auto pass = [&](const auto& host, LiquidTransfer&, HeatTransfer& heat, TransferParticles p,
                    TransferPairs<LiquidPairState> pairs) {
        heat.apply(model, host, p, pairs, dt);
    };
    const Outcome one = runSingle(s, pass);
    const auto two = runTwoRanks(s, pass);
    EXPECT_GT(one.maxSubSteps, 1);
    for (std::size_t i = 0; i < s.size(); ++i)
        EXPECT_EQ(two[s.owner[i]].scalar[i], one.scalar[i]) << "theta of particle " << i;
    for (std::size_t p = 0; p < s.first.size(); ++p)
        for (int q = 0; q < 2; ++q)
            if (listedOn(s, p, q)) {
                EXPECT_EQ(two[q].heatRates[p], one.heatRates[p]) << "pair " << p;
            }
    double e0 = 0.0, e1 = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        e0 += s.mass[i] * s.scalar[i];
        e1 += s.mass[i] * one.scalar[i];
    }
    EXPECT_NEAR(e1, e0, 1e-13 * e0);
}

}  // namespace
}  // namespace pendular::transfer
