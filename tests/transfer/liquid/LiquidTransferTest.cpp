// The liquid transfer pass: rupture timing, stiff dense packings, pair-order independence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>
#include <tuple>
#include <type_traits>

#include "support/TransferTestSupport.hpp"
#include "transfer/liquid/LiquidInventory.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"

namespace pendular::transfer {
namespace {

using namespace test;

// ---- Rupture ---------------------------------------------------------------------------------

struct RuptureOutcome {
    double separation = 0.0;       // s_c at the rupture step
    double ruptureDistance = 0.0;  // s_r(V_b) at the start of that step
    double filmReach = 0.0;        // h_i + h_j at the start of that step
    int steps = 0;
};

// Pulls a bridged pair apart by ds per step; at every step the bridge must survive exactly when
// s_c <= max(s_r(V_b), h_i + h_j) (lian) or s_c <= h_i + h_j (filmContact) of the state at the
// start of the step.
template <class Model>
RuptureOutcome pullApart(const Model& model, PairSystem& s, double ds, double dt) {
    LiquidTransfer transfer;
    RuptureOutcome out;
    double sep = s.separation();
    for (int k = 0; k < 100000; ++k) {
        const double ri = s.particles.radius()[0], rj = s.particles.radius()[1];
        const double sr = model.ruptureDistance(s.pair().bridgeVolume);
        const double reach = LiquidBridge::filmThickness(s.particles.liquid()[0], ri) +
                             LiquidBridge::filmThickness(s.particles.liquid()[1], rj);
        const double vb = s.pair().bridgeVolume;
        const double l0 = s.particles.liquid()[0];
        sep += ds;
        s.setSeparation(sep);
        s.updateList(model.interactionRange(s.particles));
        transfer.apply(model, s.particles, s.box, s.list, dt);
        const bool filmContact = model.rules().lifetime == BridgeRules::Lifetime::filmContact;
        const double threshold = filmContact ? reach : std::max(sr, reach);
        if (!s.pair().hasBridge) {
            EXPECT_GT(s.separation(), threshold);
            EXPECT_NEAR(s.particles.liquid()[0], l0 + s.pair().rateI * dt, 1e-15 * lp0);
            EXPECT_NEAR(s.pair().rateI * dt, 0.5 * vb, 1e-15 * lp0);  // equal spheres, n = 0.5
            out = {s.separation(), sr, reach, k + 1};
            return out;
        }
        EXPECT_LE(s.separation(), threshold) << "bridge survived beyond its rupture distance";
    }
    ADD_FAILURE() << "bridge never ruptured";
    return out;
}

TEST(Rupture, B2BridgeBreaksAtRuptureDistance) {
    for (double theta : {0.0, 0.5 * std::numbers::pi}) {
        const ModelB2 model({lp0, theta});
        PairSystem s(0.5 * dp, 0.5 * dp, -1e-4 * dp);
        s.particles.liquid() = {lp0, lp0};
        s.updateList(model.interactionRange(s.particles));
        LiquidTransfer transfer;
        transfer.apply(model, s.particles, s.box, s.list, 1e-5);
        ASSERT_TRUE(s.pair().hasBridge);
        const double sr = model.ruptureDistance(phiEqual * lp0);
        const auto r = pullApart(model, s, sr / 97.0, 1e-5);
        EXPECT_GT(r.ruptureDistance, r.filmReach);  // s_r governs here
        EXPECT_NEAR(r.separation, sr, sr / 97.0 + 1e-4 * dp);
        EXPECT_NEAR(s.particles.liquid()[0], lp0, 1e-15 * lp0);
    }
}

// A model-C bridge still nearly empty is held by the film reach h_i + h_j (Decision of §4),
// not by its tiny s_r.
TEST(Rupture, TinyModelCBridgeIsHeldByTheFilms) {
    const double dt = 1e-5;
    const ModelC model({lp0, 1e3, 1.0, 0.0});  // t_ref = 1e3 s: V_b grows very slowly
    PairSystem s(0.5 * dp, 0.5 * dp, 0.5 * h0);
    s.particles.liquid() = {lp0, lp0};
    s.updateList(model.interactionRange(s.particles));
    LiquidTransfer transfer;
    transfer.apply(model, s.particles, s.box, s.list, dt);
    ASSERT_TRUE(s.pair().hasBridge);
    const auto r = pullApart(model, s, 2.0 * h0 / 53.0, dt);
    EXPECT_LT(r.ruptureDistance, r.filmReach);
    EXPECT_GE(r.steps, 39);
}

TEST(Rupture, FilledModelCBridgeBreaksAtRuptureDistance) {
    const double dt = 1e-5;
    const ModelC model({lp0, 1e-4, 1.0, 0.0});
    PairSystem s(0.5 * dp, 0.5 * dp, -1e-4 * dp);
    s.particles.liquid() = {lp0, lp0};
    s.updateList(model.interactionRange(s.particles));
    LiquidTransfer transfer;
    for (int k = 0; k < 200; ++k) transfer.apply(model, s.particles, s.box, s.list, dt);
    const double vb = s.pair().bridgeVolume;
    EXPECT_NEAR(vb / lp0, phiEqual / (1 + 0.5 * phiEqual), 1e-9);
    const auto r = pullApart(model, s, model.ruptureDistance(vb) / 89.0, dt);
    EXPECT_GT(r.ruptureDistance, r.filmReach);
}

// filmContact: the same bridges rupture at the first step at which the films no longer touch,
// far before s_r.
TEST(Rupture, FilmContactB2BridgeBreaksWhenTheFilmsSeparate) {
    const ModelB2 model({lp0, 0.0, {BridgeRules::Lifetime::filmContact}});
    PairSystem s(0.5 * dp, 0.5 * dp, -1e-4 * dp);
    s.particles.liquid() = {lp0, lp0};
    s.updateList(model.interactionRange(s.particles));
    LiquidTransfer transfer;
    transfer.apply(model, s.particles, s.box, s.list, 1e-5);
    ASSERT_TRUE(s.pair().hasBridge);
    // The films after formation: L_p,0 (1 − φ/2) each.
    const double reach = 2.0 * h0 * (1.0 - 0.5 * phiEqual);
    const double ds = reach / 97.0;
    const auto r = pullApart(model, s, ds, 1e-5);
    EXPECT_NEAR(r.filmReach, reach, 1e-12 * reach);
    EXPECT_GT(r.separation, reach);
    EXPECT_LE(r.separation, reach + ds * (1.0 + 1e-9));
    EXPECT_GT(r.ruptureDistance, 10.0 * r.filmReach);  // lian would have held it
    EXPECT_NEAR(s.particles.liquid()[0], lp0, 1e-15 * lp0);
}

TEST(Rupture, FilmContactFilledModelCBridgeBreaksWhenTheFilmsSeparate) {
    const double dt = 1e-5;
    const ModelC model({lp0, 1e-4, 1.0, 0.0, {BridgeRules::Lifetime::filmContact}});
    PairSystem s(0.5 * dp, 0.5 * dp, -1e-4 * dp);
    s.particles.liquid() = {lp0, lp0};
    s.updateList(model.interactionRange(s.particles));
    LiquidTransfer transfer;
    for (int k = 0; k < 200; ++k) transfer.apply(model, s.particles, s.box, s.list, dt);
    const double vb = s.pair().bridgeVolume;
    EXPECT_NEAR(vb / lp0, phiEqual / (1 + 0.5 * phiEqual), 1e-9);
    // Films at equilibrium: L_p,0 (1 − V_b,∞/2) each.
    const double reach = 2.0 * h0 * (1.0 - 0.5 * vb / lp0);
    const double ds = reach / 89.0;
    const auto r = pullApart(model, s, ds, dt);
    EXPECT_GT(r.separation, r.filmReach);
    EXPECT_LE(r.separation, r.filmReach + ds * (1.0 + 1e-9));
    EXPECT_NEAR(r.filmReach, reach, 1e-6 * reach);
    EXPECT_GT(r.ruptureDistance, 10.0 * r.filmReach);
}

// A dry pair's zero-volume bridge lives exactly while the surfaces touch, under either rule.
TEST(Rupture, DryPairBridgeLivesWhileInContactUnderBothRules) {
    for (const auto lifetime : {BridgeRules::Lifetime::lian, BridgeRules::Lifetime::filmContact}) {
        const ModelC model({lp0, 1e-4, 1.0, 0.0, {lifetime}});
        PairSystem s(0.5 * dp, 0.5 * dp, 1e-5 * dp);
        s.particles.liquid() = {0.0, 0.0};
        LiquidTransfer transfer;
        for (int k = 0; k < 40; ++k) {
            const double sep = (k < 20 ? 1e-5 - 1e-6 * k : -1.9e-5 + 1e-6 * (k - 20)) * dp;
            s.setSeparation(sep);
            s.updateList(model.interactionRange(s.particles));
            transfer.apply(model, s.particles, s.box, s.list, 1e-5);
            EXPECT_EQ(s.pair().hasBridge, s.separation() <= 0.0)
                << BridgeRules::name(lifetime) << ", s_c = " << s.separation();
            EXPECT_EQ(s.pair().bridgeVolume, 0.0);
        }
    }
}

// ---- Stiff transfer in a dense packing (docs/physics.md §4 "Stiffness") ---------------------

struct Packing {
    core::Particles particles;
    core::LeesEdwardsBox box;
    neighbour::VerletList list;
    Packing(double polydispersity, std::uint32_t seed)
        : particles(fccBlock(4, 0.98, 0.01, polydispersity, seed)),
          box(fccBoxLength(4, 0.98), 0.0),
          list(0.1 * dp) {
        randomFilms(particles, seed + 1);
    }
};

template <class Model>
void runStiff(const Model& model, double polydispersity, double dt, bool boundedAbove,
              int expectedMinSubSteps) {
    Packing pk(polydispersity, 7);
    pk.list.build(pk.particles, pk.box, 0.0, model.interactionRange(pk.particles));
    const int z = maxContacts(pk.particles, pk.box, pk.list);
    EXPECT_GE(z, 6);
    EXPECT_LE(z, 12);
    const auto& L = pk.particles.liquid();
    const double maxL0 = *std::max_element(L.begin(), L.end());
    const double minL0 = *std::min_element(L.begin(), L.end());
    const double total0 = LiquidInventory::of(pk.particles, pk.list).total();
    LiquidTransfer transfer;
    double worst = 0.0;
    for (int step = 0; step < 10; ++step) {
        transfer.apply(model, pk.particles, pk.box, pk.list, dt);
        EXPECT_GE(transfer.statistics().subSteps, expectedMinSubSteps);
        const auto inv = LiquidInventory::of(pk.particles, pk.list);
        const double err = std::abs(inv.total() - total0) / total0;
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-12) << "step " << step;
        EXPECT_GE(inv.minFilm, 0.0);
        EXPECT_GE(inv.minBridge, 0.0);
        if (boundedAbove) {
            EXPECT_LE(*std::max_element(L.begin(), L.end()), maxL0 * (1 + 1e-14));
            if (!Model::formsBridges) {
                EXPECT_GE(*std::min_element(L.begin(), L.end()), minL0 * (1 - 1e-14));
            }
        }
    }
    std::printf("%s, Z_max = %d, %d sub-steps: worst relative liquid balance error %.2e\n",
                std::string(Model::typeName).c_str(), z, transfer.statistics().subSteps, worst);
}

TEST(StiffTransfer, ModelADenseFccConservesAndStaysBounded) {
    const double dt = 1e-5;
    const ModelA model({lp0, 32.0 / dt});  // h_c Δt = 32
    runStiff(model, 0.0, dt, true, 32 * 6 * 2);
}

TEST(StiffTransfer, ModelCDenseFccConservesAndStaysBounded) {
    const double dt = 1e-5;
    const ModelC model({lp0, dt / 32.0, 1.0, 0.0});  // c_f Δt / t_ref = 32
    runStiff(model, 0.0, dt, true, 128);
}

TEST(StiffTransfer, PolydisperseDensePackingConserves) {
    const double dt = 1e-5;
    runStiff(ModelA({lp0, 32.0 / dt}), 0.1, dt, true, 1);
    runStiff(ModelC({lp0, dt / 32.0, 1.0, 0.0}), 0.1, dt, false, 1);
}

// Sharing the mobile liquid among a particle's bridges: λ_max = 2 c_f/t_ref (LiquidTransfer),
// so 2·32/0.5 = 128 sub-steps; conserved and non-negative, equal and unequal spheres, with
// either lifetime rule.
TEST(StiffTransfer, SharedMobileLiquidConservesAndStaysNonNegative) {
    const double dt = 1e-5;
    for (const auto lifetime : {BridgeRules::Lifetime::lian, BridgeRules::Lifetime::filmContact}) {
        const BridgeRules rules{lifetime, BridgeRules::Sharing::sharedAmongBridges};
        runStiff(ModelC({lp0, dt / 32.0, 1.0, 0.0, rules}), 0.0, dt, false, 128);
        runStiff(ModelC({lp0, dt / 32.0, 1.0, 0.0, rules}), 0.1, dt, false, 128);
        runStiff(ModelB2({lp0, 0.0, rules}), 0.1, dt, false, 0);
    }
}

// ---- Pair-order independence -------------------------------------------------------------

struct ClusterResult {
    std::vector<double> film;                      // by original particle number
    std::map<std::pair<int, int>, double> bridge;  // by original numbers (lo, hi)
    std::size_t events = 0;
};

// A polydisperse cluster, first compressed, then expanded step by step so that contacts end and
// bridges rupture. Particles are stored in `order` (index k holds original order[k]), with ids
// relabelled to k when asked; at reorderAt they are shuffled again (ids kept) and the list is
// rebuilt, carrying the pair history by id.
template <class Model>
ClusterResult runCluster(const Model& model, const std::vector<std::size_t>& order, bool relabel,
                         int reorderAt, double dt) {
    const core::Particles base = [] {
        auto p = fccBlock(3, 0.99, 0.02, 0.1, 11, 5 * dp);
        randomFilms(p, 12);
        return p;
    }();
    const std::size_t n = base.size();
    core::Particles p;
    std::vector<std::size_t> originalOfId(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t o = order[k];
        const std::int64_t id =
            relabel ? static_cast<std::int64_t>(k) : static_cast<std::int64_t>(o);
        p.add(id, base.position()[o], base.radius()[o], rho);
        p.liquid()[k] = base.liquid()[o];
        originalOfId[static_cast<std::size_t>(id)] = o;
    }
    core::LeesEdwardsBox box(20 * dp, 0.0);
    neighbour::VerletList list(0.1 * dp);
    const Vec3 centre = Vec3::Constant(5 * dp + 1.5 * 0.99 * dp * std::sqrt(2.0));
    LiquidTransfer transfer;
    ClusterResult out;
    for (int step = 0; step < 80; ++step) {
        if (step > 0)
            for (auto& x : p.position()) x = centre + (1.0 + 2e-3) * (x - centre);
        if (step == reorderAt) {
            std::vector<std::size_t> shuffle(n);
            std::iota(shuffle.begin(), shuffle.end(), 0);
            std::shuffle(shuffle.begin(), shuffle.end(), std::mt19937_64(99));
            p.reorder(shuffle);
        }
        const double range = model.interactionRange(p);
        if (list.empty() || step == reorderAt || list.needsRebuild(p, box, 0.0, range))
            list.build(p, box, 0.0, range);
        transfer.apply(model, p, box, list, dt);
        const auto& st = transfer.statistics();
        out.events += st.exchanges + st.formations + st.ruptures;
    }
    out.film.assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k)
        out.film[originalOfId[static_cast<std::size_t>(p.id()[k])]] = p.liquid()[k];
    const auto off = list.offsets();
    const auto nb = list.neighbours();
    for (std::size_t i = 0; i < n; ++i)
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
            const auto& h = list.history()[k];
            if (!h.hasBridge) continue;
            const int a = static_cast<int>(originalOfId[static_cast<std::size_t>(p.id()[i])]);
            const int b = static_cast<int>(originalOfId[static_cast<std::size_t>(p.id()[nb[k]])]);
            out.bridge[{std::min(a, b), std::max(a, b)}] = h.bridgeVolume;
        }
    return out;
}

template <class Model>
void expectOrderIndependent(const Model& model, double dt) {
    const std::size_t n = 108;
    std::vector<std::size_t> identity(n), shuffled(n), reversed(n);
    std::iota(identity.begin(), identity.end(), 0);
    shuffled = identity;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(5));
    std::reverse_copy(identity.begin(), identity.end(), reversed.begin());
    const auto ref = runCluster(model, identity, false, -1, dt);
    if constexpr (!std::is_same_v<Model, ModelA>) {
        EXPECT_GT(ref.events, 0u);
    }
    double worst = 0.0;
    for (const auto& [order, relabel, reorderAt] :
         {std::tuple{shuffled, true, -1}, std::tuple{reversed, true, 30},
          std::tuple{identity, false, 30}, std::tuple{shuffled, false, 45}}) {
        const auto other = runCluster(model, order, relabel, reorderAt, dt);
        EXPECT_EQ(other.events, ref.events);
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_NEAR(other.film[i], ref.film[i], 1e-13 * lp0) << "particle " << i;
            worst = std::max(worst, std::abs(other.film[i] - ref.film[i]) / lp0);
        }
        ASSERT_EQ(other.bridge.size(), ref.bridge.size());
        for (const auto& [key, v] : ref.bridge) {
            ASSERT_TRUE(other.bridge.count(key));
            EXPECT_NEAR(other.bridge.at(key), v, 1e-13 * lp0);
        }
    }
    std::printf("%s: %zu events, largest film difference between orderings %.2e L_p,0\n",
                std::string(Model::typeName).c_str(), ref.events, worst);
}

TEST(PairOrder, ModelAIndependentOfOrdering) { expectOrderIndependent(ModelA({lp0, 2e4}), 1e-5); }
TEST(PairOrder, ModelB1IndependentOfOrdering) { expectOrderIndependent(ModelB1({lp0}), 1e-5); }
TEST(PairOrder, ModelB2IndependentOfOrdering) { expectOrderIndependent(ModelB2({lp0, 0.0}), 1e-5); }
TEST(PairOrder, ModelCIndependentOfOrdering) {
    expectOrderIndependent(ModelC({lp0, 2e-5, 1.0, 0.0}), 1e-5);
}
TEST(PairOrder, BridgeRulesIndependentOfOrdering) {
    for (const auto lifetime : {BridgeRules::Lifetime::lian, BridgeRules::Lifetime::filmContact})
        for (const auto sharing :
             {BridgeRules::Sharing::perBridge, BridgeRules::Sharing::sharedAmongBridges}) {
            if (lifetime == BridgeRules::Lifetime::lian &&
                sharing == BridgeRules::Sharing::perBridge)
                continue;  // the tests above
            expectOrderIndependent(ModelB2({lp0, 0.0, {lifetime, sharing}}), 1e-5);
            expectOrderIndependent(ModelC({lp0, 2e-5, 1.0, 0.0, {lifetime, sharing}}), 1e-5);
        }
}

// ---- Dispatch and bookkeeping ------------------------------------------------------------

TEST(LiquidTransfer, VariantDispatchMatchesConcreteModel) {
    const ModelC c({lp0, 1e-4, 1.0, 0.0});
    const LiquidModel v = c;
    PairSystem a(0.5 * dp, 0.4 * dp, -1e-4 * dp), b(0.5 * dp, 0.4 * dp, -1e-4 * dp);
    a.particles.liquid() = b.particles.liquid() = {lp0, 0.3 * lp0};
    a.updateList(c.interactionRange(a.particles));
    b.updateList(LiquidTransfer::interactionRange(v, b.particles));
    LiquidTransfer ta, tb;
    for (int k = 0; k < 5; ++k) {
        ta.apply(c, a.particles, a.box, a.list, 1e-5);
        tb.apply(v, b.particles, b.box, b.list, 1e-5);
    }
    EXPECT_EQ(a.particles.liquid(), b.particles.liquid());
    EXPECT_EQ(a.pair().bridgeVolume, b.pair().bridgeVolume);
}

TEST(LiquidTransfer, NoLiquidClearsRatesOnly) {
    PairSystem s(0.5 * dp, 0.5 * dp, -1e-4 * dp);
    s.particles.liquid() = {lp0, 0.0};
    s.updateList(0.0);
    s.pair().rateI = 3.0;
    LiquidTransfer t;
    t.apply(LiquidModel{NoLiquid{}}, s.particles, s.box, s.list, 1e-5);
    EXPECT_EQ(s.pair().rateI, 0.0);
    EXPECT_EQ(s.particles.liquid()[0], lp0);
    EXPECT_EQ(LiquidTransfer::interactionRange(NoLiquid{}, s.particles), 0.0);
}

TEST(LiquidTransfer, InteractionRangeIsTwiceTheThickestFilm) {
    PairSystem s(0.5 * dp, 0.25 * dp, 1.0 * dp);
    s.particles.liquid() = {lp0, lp0};  // thicker on the smaller sphere: 4 h_0
    EXPECT_NEAR(ModelB2({lp0, 0.0}).interactionRange(s.particles), 8.0 * h0, 1e-12 * h0);
    EXPECT_NEAR(ModelC({lp0, 1.0, 1.0, 0.0}).interactionRange(s.particles), 8.0 * h0, 1e-12 * h0);
    EXPECT_EQ(ModelA({lp0, 1.0}).interactionRange(s.particles), 0.0);
    EXPECT_EQ(ModelB1({lp0}).interactionRange(s.particles), 0.0);
}

TEST(LiquidTransfer, RejectsBadInput) {
    PairSystem s(0.5 * dp, 0.5 * dp, -1e-4 * dp);
    LiquidTransfer t;
    const ModelA a({lp0, 1.0});
    EXPECT_THROW(t.apply(a, s.particles, s.box, s.list, 1e-5), std::logic_error);  // no list
    s.updateList(0.0);
    EXPECT_THROW(t.apply(a, s.particles, s.box, s.list, 0.0), std::invalid_argument);
    const ModelA absurd({lp0, 1e12});
    EXPECT_THROW(t.apply(absurd, s.particles, s.box, s.list, 1.0), std::runtime_error);
}

}  // namespace
}  // namespace pendular::transfer
