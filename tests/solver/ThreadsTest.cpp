// Tests of the OpenMP paths: from one state, one step with 1 and with 2 threads gives the same
// forces, torques and transfer rates (liquid model C, heat conduction) to round-off; a run is
// bit-identical to itself for a fixed thread count; long-run averages agree within their
// errors; a solver continues bit-identically from an exported and re-imported state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "contact/ContactParameters.hpp"
#include "measure/BlockAverage.hpp"
#include "solver/DemSolver.hpp"
#include "transfer/heat/HeatConduction.hpp"
#include "transfer/heat/HeatTransfer.hpp"
#include "transfer/liquid/LiquidBridge.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"
#include "transfer/liquid/ModelA.hpp"
#include "transfer/liquid/ModelB1.hpp"
#include "transfer/liquid/ModelB2.hpp"
#include "transfer/liquid/ModelC.hpp"

namespace pendular::solver {
namespace {

// These tests choose their thread counts themselves: the threads2 registration of this binary
// (tests/solver/CMakeLists.txt) skips them.
#define SKIP_IN_THREADS2_RUN()                                                           \
    do {                                                                                 \
        const char* t = std::getenv("PENDULAR_TEST_THREADS");                            \
        if (t && std::atoi(t) != 1) GTEST_SKIP() << "thread counts are set by the test"; \
    } while (0)

constexpr double kD = 1e-3;
constexpr double kR = 0.5 * kD;
constexpr double kDensity = 1000.0;
constexpr double kGamma = 10.0;  // shear rate [1/s]

/// φ = 0.6 in a Lees–Edwards box of H = 8 d (587 spheres on a jittered bcc lattice of 7³
/// cells), γ = 10 1/s, γ* = 0.15, e_n = 0.9, μ = 0.3, Δt = t_c/50, sorting every 5 builds.
/// With prefetch, the pair loop prefetches although the bed is small.
DemSolver shearBed(int threads, bool prefetch = false) {
    const double h = 8.0 * kD;
    const int cells = 7;
    const double a = h / cells;
    std::vector<Vec3> sites;
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j)
            for (int k = 0; k < cells; ++k) {
                sites.emplace_back((i + 0.25) * a, (j + 0.25) * a, (k + 0.25) * a);
                sites.emplace_back((i + 0.75) * a, (j + 0.75) * a, (k + 0.75) * a);
            }
    const auto n = static_cast<std::size_t>(
        std::lround(0.6 * h * h * h / (std::numbers::pi / 6.0 * kD * kD * kD)));
    std::mt19937_64 rng(5);
    std::shuffle(sites.begin(), sites.end(), rng);
    std::uniform_real_distribution<double> jitter(-0.02 * kD, 0.02 * kD);
    std::normal_distribution<double> thermal(0.0, 0.5 * kGamma * kD);
    core::Particles p;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 x = sites[i] + Vec3(jitter(rng), jitter(rng), jitter(rng));
        p.add(static_cast<std::int64_t>(i), x, kR, kDensity);
        p.velocity()[i] =
            Vec3(kGamma * (x.y() - 0.5 * h) + thermal(rng), thermal(rng), thermal(rng));
    }
    const double kn =
        contact::ContactParameters::stiffnessFromShearRate(kDensity, kD, kGamma, 0.15);
    const contact::LinearSpringDashpot model({kn, 0.9, 1.0, 0.3});
    const double meff = 0.5 * p.mass()[0];
    const double tc = contact::ContactParameters::contactTime(meff, kn, model.normalDamping(meff));
    DemSettings settings{tc / 50.0, 0.2 * kD, 5, threads, 32};
    EXPECT_GT(settings.minParticlesToPrefetch, n);  // the bed is small enough not to prefetch
    if (prefetch) settings.minParticlesToPrefetch = 0;
    DemSolver s(std::move(p), core::LeesEdwardsBox(h, kGamma), model, settings);
    s.computeForces();
    return s;
}

/// Liquid model C at Γ = 1e-2 (t_ref = Γ/γ), ε = 1e-3.
transfer::ModelC liquidModel() {
    const double lp0 = 0.5 * std::numbers::pi * 1e-3 * kD * kD * kD;
    return transfer::ModelC({lp0, 1e-2 / kGamma});
}

/// The bed sheared for 400 steps with 1 thread, wetted with model C from the start (films on a
/// linear profile in y, bridges formed and filling), temperatures on a linear profile.
DemSolver preparedBed(transfer::LiquidTransfer& transfer) {
    DemSolver s = shearBed(1);
    const transfer::ModelC model = liquidModel();
    auto& p = s.particles();
    const double h = s.box().length();
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.liquid()[i] = model.referenceFilm() * p.position()[i].y() / h;
        p.temperature()[i] = p.position()[i].y() / h;
    }
    for (int k = 0; k < 400; ++k) {
        s.setInteractionRange(std::max(s.interactionRange(), 1.25 * model.interactionRange(p)));
        s.step();
        transfer.apply(model, s.particles(), s.box(), s.neighbours(), s.timeStep());
    }
    return s;
}

/// Values by particle id.
std::vector<Vec3> byId(const DemSolver& s, const std::vector<Vec3>& a) {
    std::vector<Vec3> out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        out[static_cast<std::size_t>(s.particles().id()[i])] = a[i];
    return out;
}

double largestNorm(const std::vector<Vec3>& a) {
    double m = 0.0;
    for (const Vec3& v : a) m = std::max(m, v.norm());
    return m;
}

TEST(Threads, OneStepGivesTheSameForcesAndTransferRatesWithOneAndTwoThreads) {
    SKIP_IN_THREADS2_RUN();
    transfer::LiquidTransfer prep;
    const DemSolver base = preparedBed(prep);
    std::size_t bridges = 0;
    for (const auto& h : base.neighbours().history()) bridges += h.hasBridge ? 1 : 0;
    ASSERT_GT(bridges, 100u);

    DemSolver one = base, two = base;
    one.setThreads(1);
    two.setThreads(2);
    ASSERT_EQ(two.threadCount(), 2);
    one.step();
    two.step();
    ASSERT_EQ(one.particles().id(), two.particles().id());  // same sorting and list
    ASSERT_EQ(one.neighbours().pairCount(), two.neighbours().pairCount());

    const auto f1 = byId(one, one.particles().force()), f2 = byId(two, two.particles().force());
    const auto t1 = byId(one, one.particles().torque()), t2 = byId(two, two.particles().torque());
    const double fScale = largestNorm(f1), tScale = largestNorm(t1);
    ASSERT_GT(fScale, 0.0);
    double worstF = 0.0, worstT = 0.0;
    for (std::size_t id = 0; id < f1.size(); ++id) {
        worstF = std::max(worstF, (f1[id] - f2[id]).norm() / fScale);
        worstT = std::max(worstT, (t1[id] - t2[id]).norm() / tScale);
    }
    EXPECT_LT(worstF, 1e-13);
    EXPECT_LT(worstT, 1e-13);
    // Positions moved with the forces of the previous step, which were the same: identical.
    EXPECT_EQ(0, std::memcmp(one.particles().position().data(), two.particles().position().data(),
                             sizeof(Vec3) * one.particles().size()));

    // Liquid (model C) and heat on the two states: the transfer passes gather per particle, so
    // they give the same result for any thread count; the inputs differ only by the velocities'
    // round-off, and the positions (which the passes use) are identical.
    const transfer::ModelC model = liquidModel();
    transfer::LiquidTransfer l1, l2;
    l2.setMinPairsPerThread(1);  // the parallel classification even for this small bed
    l1.apply(model, one.particles(), one.box(), one.neighbours(), one.timeStep());
    l2.apply(model, two.particles(), two.box(), two.neighbours(), two.timeStep());
    EXPECT_GT(l1.statistics().activePairs, 100u);
    EXPECT_EQ(l1.statistics().activePairs, l2.statistics().activePairs);
    EXPECT_EQ(l1.statistics().formations + l1.statistics().ruptures,
              l2.statistics().formations + l2.statistics().ruptures);
    EXPECT_EQ(one.particles().liquid(), two.particles().liquid());
    const auto h1 = one.neighbours().history(), h2 = two.neighbours().history();
    double rateScale = 0.0;
    for (const auto& h : h1) rateScale = std::max(rateScale, std::abs(h.rateI));
    ASSERT_GT(rateScale, 0.0);
    for (std::size_t k = 0; k < h1.size(); ++k) {
        ASSERT_EQ(h1[k].rateI, h2[k].rateI) << "pair " << k;
        ASSERT_EQ(h1[k].rateJ, h2[k].rateJ) << "pair " << k;
        ASSERT_EQ(h1[k].bridgeVolume, h2[k].bridgeVolume) << "pair " << k;
        ASSERT_EQ(h1[k].hasBridge, h2[k].hasBridge) << "pair " << k;
        // The springs went through the batch kernel in the same order: same to round-off.
        ASSERT_LE((h1[k].springT - h2[k].springT).norm(), 1e-12 * kD) << "pair " << k;
    }

    const transfer::HeatConduction heatModel({0.1, 1.0, 1000.0, 1.0});
    transfer::HeatTransfer q1, q2;
    q2.setMinPairsPerThread(1);
    q1.apply(heatModel, one.particles(), one.box(), one.neighbours(), one.timeStep());
    q2.apply(heatModel, two.particles(), two.box(), two.neighbours(), two.timeStep());
    EXPECT_EQ(one.particles().temperature(), two.particles().temperature());
    ASSERT_EQ(q1.rates().size(), q2.rates().size());
    for (std::size_t k = 0; k < q1.rates().size(); ++k) ASSERT_EQ(q1.rates()[k], q2.rates()[k]);
    std::printf(
        "[ info     ] %zu particles, %zu bridges, %zu exchanging pairs: max force "
        "difference %.1e, torque %.1e of the largest\n",
        one.particles().size(), bridges, l1.statistics().activePairs, worstF, worstT);
}

TEST(Threads, LiquidPassOnNearPairsEqualsScreeningEveryPair) {
    SKIP_IN_THREADS2_RUN();
    // The transfer pass given the force loop's near pairs (plus the pairs it tracks) must give
    // bit for bit what it gives screening every listed pair, through formations, ruptures and
    // list rebuilds, on 1 and on 2 threads (each against a solver on as many threads: forces,
    // hence positions, differ between thread counts by round-off). So must the pass that keeps
    // the solver's held pairs (DemSolver::heldPairs()) and takes the near pairs, which then
    // include every bridge stretched beyond the range, as its only candidates, with their
    // distances.
    transfer::LiquidTransfer prep;
    const DemSolver base = preparedBed(prep);
    using Rules = transfer::BridgeRules;
    // The default rules, and both other ones (the pairs tracked differ with filmContact).
    for (const Rules rules :
         {Rules{}, Rules{Rules::Lifetime::filmContact, Rules::Sharing::sharedAmongBridges, {}}}) {
        auto c = liquidModel().coefficients();
        c.rules = rules;
        const transfer::ModelC model(c);
        for (const int threads : {1, 2}) {
            DemSolver all = base, near = base, held = base;
            for (DemSolver* s : {&all, &near, &held}) s->setThreads(threads);
            ASSERT_EQ(near.threadCount(), threads);
            // And screening only the inner pairs (DemSettings::innerSkin), which must not change a
            // thing either.
            for (DemSolver* s : {&near, &held}) {
                s->setNearPairsWanted(true);
                s->setInnerSkin(0.02 * kD);
            }
            transfer::LiquidTransfer tAll, tNear, tHeld;
            // The parallel classification even for this small bed.
            for (auto* t : {&tAll, &tNear, &tHeld}) t->setMinPairsPerThread(1);
            std::size_t formations = 0, ruptures = 0, screenedAll = 0, screenedNear = 0;
            std::size_t heldBeyond = 0;  // near pairs of `held` beyond the range (held only)
            const std::size_t builds0 = all.neighbours().buildCount();
            for (int k = 0; k < 300; ++k) {
                for (DemSolver* s : {&all, &near, &held}) {
                    s->setInteractionRange(std::max(s->interactionRange(),
                                                    1.25 * model.interactionRange(s->particles())));
                    s->step();
                }
                EXPECT_FALSE(all.nearPairs().has_value());
                const auto np = near.nearPairs();
                ASSERT_TRUE(np.has_value()) << "step " << k;
                const auto hp = held.nearPairs();
                ASSERT_TRUE(hp.has_value()) << "step " << k;
                ASSERT_EQ(hp->distance2.size(), hp->slots.size());
                {
                    const auto& x = held.particles().position();
                    const auto& r = held.particles().radius();
                    const auto rows = held.neighbours().pairRows();
                    const auto nb = held.neighbours().neighbours();
                    for (std::size_t c = 0; c < hp->slots.size(); ++c) {
                        const std::uint32_t q = hp->slots[c];
                        // The distances are those the transfer pass would compute (to round-off
                        // here: this file is not built with the library's -march=native, whose
                        // fused multiply-adds round differently; the bit-for-bit check is that
                        // of the results below).
                        const double d2 = held.box().squaredDistance(x[rows[q]], x[nb[q]]);
                        ASSERT_NEAR(hp->distance2[c], d2, 1e-14 * d2);
                        const double reach = r[rows[q]] + r[nb[q]] + hp->range;
                        heldBeyond += hp->distance2[c] > reach * reach * (1.0 + 1e-9) ? 1 : 0;
                    }
                }
                tAll.apply(model, all.particles(), all.box(), all.neighbours(), all.timeStep());
                tNear.apply(model, near.particles(), near.box(), near.neighbours(), near.timeStep(),
                            &*np);
                tHeld.apply(model, held.particles(), held.box(), held.neighbours(), held.timeStep(),
                            &*hp, held.heldPairs());
                // The held path's candidates are exactly the near pairs.
                ASSERT_EQ(tHeld.statistics().screenedPairs, hp->slots.size());
                ASSERT_EQ(all.particles().liquid(), held.particles().liquid()) << "step " << k;
                formations += tAll.statistics().formations;
                ruptures += tAll.statistics().ruptures;
                screenedAll += tAll.statistics().screenedPairs;
                screenedNear += tNear.statistics().screenedPairs;
                ASSERT_EQ(all.particles().liquid(), near.particles().liquid()) << "step " << k;
            }
            EXPECT_GT(formations, 50u);
            EXPECT_GT(ruptures, 50u);
            EXPECT_GT(all.neighbours().buildCount(), builds0 + 2);
            EXPECT_GT(near.innerSelectionCount(), near.neighbours().buildCount() - builds0 + 5);
            // The near path was taken (a dense bed has bridges on most listed pairs).
            EXPECT_LT(screenedNear, screenedAll * 4 / 5);
            // lian keeps bridges stretched beyond the films' range: the held path found them.
            if (rules.lifetime == Rules::Lifetime::lian) {
                EXPECT_GT(heldBeyond, 1000u);
            }
            for (const DemSolver* other : {&near, &held}) {
                const auto ha = all.neighbours().history();
                const auto hn = other->neighbours().history();
                ASSERT_EQ(ha.size(), hn.size());
                for (std::size_t k = 0; k < ha.size(); ++k) {
                    ASSERT_EQ(ha[k].rateI, hn[k].rateI) << "pair " << k;
                    ASSERT_EQ(ha[k].rateJ, hn[k].rateJ) << "pair " << k;
                    ASSERT_EQ(ha[k].bridgeVolume, hn[k].bridgeVolume) << "pair " << k;
                    ASSERT_EQ(ha[k].hasBridge, hn[k].hasBridge) << "pair " << k;
                    ASSERT_EQ(ha[k].transferContact, hn[k].transferContact) << "pair " << k;
                }
            }
            std::printf(
                "[ info     ] %s, %s, %d thread(s): %zu formations, %zu ruptures; screened %.1f %% "
                "of the pairs; %zu held pairs beyond the range\n",
                std::string(Rules::name(rules.lifetime)).c_str(),
                std::string(Rules::name(rules.sharing)).c_str(), threads, formations, ruptures,
                100.0 * static_cast<double>(screenedNear) / static_cast<double>(screenedAll),
                heldBeyond);
        }
    }
}

TEST(Threads, HeldPathEqualsScreeningEveryPairForModelsABAndB) {
    SKIP_IN_THREADS2_RUN();
    // Models A, B1 and B2 on the held path (the near pairs alone, with the solver's held pairs)
    // give bit for bit what screening every listed pair gives. B1 has no range: the pairs that
    // just stopped touching, whose exchange it makes, are found only as held pairs (contacts of
    // the last transfer step).
    transfer::LiquidTransfer prep;
    const DemSolver base = preparedBed(prep);
    const double lp0 = liquidModel().referenceFilm();
    auto check = [&](const auto& model, const char* name) {
        for (const int threads : {1, 2}) {
            DemSolver all = base, held = base;
            for (DemSolver* s : {&all, &held}) s->setThreads(threads);
            held.setNearPairsWanted(true);
            held.setInnerSkin(0.02 * kD);
            transfer::LiquidTransfer tAll, tHeld;
            tAll.setMinPairsPerThread(1);
            tHeld.setMinPairsPerThread(1);
            std::size_t events = 0, heldBeyond = 0;
            for (int k = 0; k < 200; ++k) {
                for (DemSolver* s : {&all, &held}) {
                    s->setInteractionRange(std::max(s->interactionRange(),
                                                    1.25 * model.interactionRange(s->particles())));
                    s->step();
                }
                const auto hp = held.nearPairs();
                ASSERT_TRUE(hp.has_value()) << name << " step " << k;
                const auto& r = held.particles().radius();
                const auto rows = held.neighbours().pairRows();
                const auto nb = held.neighbours().neighbours();
                for (std::size_t c = 0; c < hp->slots.size(); ++c) {
                    const double reach = r[rows[hp->slots[c]]] + r[nb[hp->slots[c]]] + hp->range;
                    heldBeyond += hp->distance2[c] > reach * reach * (1.0 + 1e-9) ? 1 : 0;
                }
                tAll.apply(model, all.particles(), all.box(), all.neighbours(), all.timeStep());
                tHeld.apply(model, held.particles(), held.box(), held.neighbours(), held.timeStep(),
                            &*hp, held.heldPairs());
                ASSERT_EQ(tHeld.statistics().screenedPairs, hp->slots.size());
                events += tAll.statistics().exchanges + tAll.statistics().formations +
                          tAll.statistics().ruptures;
                ASSERT_EQ(all.particles().liquid(), held.particles().liquid())
                    << name << " step " << k;
            }
            const auto ha = all.neighbours().history(), hh = held.neighbours().history();
            ASSERT_EQ(ha.size(), hh.size());
            for (std::size_t k = 0; k < ha.size(); ++k) {
                ASSERT_EQ(ha[k].rateI, hh[k].rateI) << name << " pair " << k;
                ASSERT_EQ(ha[k].rateJ, hh[k].rateJ) << name << " pair " << k;
                ASSERT_EQ(ha[k].bridgeVolume, hh[k].bridgeVolume) << name << " pair " << k;
                ASSERT_EQ(ha[k].transferContact, hh[k].transferContact) << name << " pair " << k;
            }
            std::printf(
                "[ info     ] %s, %d thread(s): %zu events, %zu held pairs beyond the range\n",
                name, threads, events, heldBeyond);
            if (std::string(name) != "A") {
                EXPECT_GT(events, 100u) << name;
            }
            // B1: the pairs that separated in a step are beyond its zero range.
            if (std::string(name) == "B1") {
                EXPECT_GT(heldBeyond, 100u);
            }
        }
    };
    check(transfer::ModelA({lp0, 10.0 * kGamma}), "A");
    check(transfer::ModelB1({lp0}), "B1");
    check(transfer::ModelB2({lp0}), "B2");
}

TEST(Threads, HeatPassOnNearPairsEqualsScreeningEveryPair) {
    SKIP_IN_THREADS2_RUN();
    // Heat conduction given the force loop's near pairs (range 0: the contacts) gives bit for
    // bit what it gives screening every listed pair, on 1 and on 2 threads.
    transfer::LiquidTransfer prep;
    const DemSolver base = preparedBed(prep);
    const transfer::HeatConduction model({0.1, 1.0, 1000.0, 1.0});
    for (const int threads : {1, 2}) {
        DemSolver all = base, near = base;
        for (DemSolver* s : {&all, &near}) {
            s->setThreads(threads);
            s->setInteractionRange(0.0);
        }
        near.setNearPairsWanted(true);
        transfer::HeatTransfer tAll, tNear;
        tAll.setMinPairsPerThread(1);
        tNear.setMinPairsPerThread(1);
        std::size_t rated = 0;
        for (int k = 0; k < 200; ++k) {
            for (DemSolver* s : {&all, &near}) s->step();
            const auto np = near.nearPairs();
            ASSERT_TRUE(np.has_value()) << "step " << k;
            ASSERT_LT(np->slots.size(), near.neighbours().pairCount());
            tAll.apply(model, all.particles(), all.box(), all.neighbours(), all.timeStep());
            tNear.apply(model, near.particles(), near.box(), near.neighbours(), near.timeStep(),
                        &*np);
            ASSERT_EQ(all.particles().temperature(), near.particles().temperature()) << k;
            ASSERT_TRUE(std::equal(tAll.rates().begin(), tAll.rates().end(), tNear.rates().begin(),
                                   tNear.rates().end()))
                << "step " << k;
            for (const double q : tAll.rates()) rated += q != 0.0 ? 1 : 0;
        }
        EXPECT_GT(rated, 1000u) << threads << " thread(s)";
    }
}

/// The particles of a and b (ids, positions, velocities, spins, forces) are equal bit for bit.
void expectBitIdentical(const DemSolver& a, const DemSolver& b) {
    const std::size_t n = a.particles().size();
    ASSERT_EQ(a.particles().id(), b.particles().id());
    EXPECT_EQ(0, std::memcmp(a.particles().position().data(), b.particles().position().data(),
                             sizeof(Vec3) * n));
    EXPECT_EQ(0, std::memcmp(a.particles().velocity().data(), b.particles().velocity().data(),
                             sizeof(Vec3) * n));
    EXPECT_EQ(0, std::memcmp(a.particles().angularVelocity().data(),
                             b.particles().angularVelocity().data(), sizeof(Vec3) * n));
    EXPECT_EQ(0, std::memcmp(a.particles().force().data(), b.particles().force().data(),
                             sizeof(Vec3) * n));
}

TEST(Threads, RunIsBitIdenticalToItselfForAFixedThreadCount) {
    SKIP_IN_THREADS2_RUN();
    for (const int threads : {1, 2}) {
        DemSolver a = shearBed(threads), b = shearBed(threads);
        for (int k = 0; k < 600; ++k) {
            a.step();
            b.step();
        }
        EXPECT_GT(a.neighbours().buildCount(), 5u);  // rebuilt and reordered on the way
        expectBitIdentical(a, b);
    }
}

TEST(Threads, PrefetchingDoesNotChangeARun) {
    SKIP_IN_THREADS2_RUN();
    // Large systems prefetch in the pair loop (DemSettings::minParticlesToPrefetch); the
    // results must be those of the loop without, bit for bit.
    for (const int threads : {1, 2}) {
        DemSolver a = shearBed(threads), b = shearBed(threads, true);
        for (int k = 0; k < 600; ++k) {
            a.step();
            b.step();
        }
        EXPECT_GT(a.neighbours().buildCount(), 5u);
        expectBitIdentical(a, b);
    }
}

TEST(Threads, InnerListDoesNotChangeARun) {
    SKIP_IN_THREADS2_RUN();
    // Screening only the listed pairs within the inner skin (selected again whenever particles
    // may have moved half of it, DemSettings::innerSkin) must give the run that screens every
    // listed pair, bit for bit: the same contacts in the same order, each row's forces summed
    // in list order whatever the batches. Also with prefetching, and with an inner skin so thin
    // that the pairs are selected again at nearly every step.
    for (const int threads : {1, 2}) {
        DemSolver a = shearBed(threads), b = shearBed(threads), c = shearBed(threads, true),
                  d = shearBed(threads);
        b.setInnerSkin(0.02 * kD);
        c.setInnerSkin(0.05 * kD);
        d.setInnerSkin(0.002 * kD);
        for (int k = 0; k < 600; ++k)
            for (DemSolver* s : {&a, &b, &c, &d}) s->step();
        EXPECT_GT(a.neighbours().buildCount(), 5u);
        EXPECT_EQ(a.innerSelectionCount(), 0u);
        // Selected between the list's builds, and more often for a thinner skin.
        EXPECT_GT(c.innerSelectionCount(), c.neighbours().buildCount() + 10);
        EXPECT_GT(b.innerSelectionCount(), c.innerSelectionCount());
        EXPECT_GT(d.innerSelectionCount(), 300u);
        for (const DemSolver* s : {&b, &c, &d}) expectBitIdentical(a, *s);
    }
}

TEST(Threads, LongRunAveragesAgreeWithOneAndTwoThreads) {
    SKIP_IN_THREADS2_RUN();
    // Trajectories separate after a few hundred steps (round-off grows chaotically), so only
    // statistics can agree: the contact pressure Σ r·f/(3V) and the coordination number.
    struct Averages {
        measure::BlockAverage pressure, coordination;
    };
    auto run = [](int threads) {
        DemSolver s = shearBed(threads);
        Averages out;
        const double volume = std::pow(s.box().length(), 3);
        for (int k = 0; k < 8000; ++k) {
            const bool sample = k >= 1000 && k % 10 == 0;
            if (sample) s.requestStatistics();
            s.step();
            if (!sample) continue;
            const auto& st = s.statistics();
            out.pressure.add(st.virial.trace() / (3.0 * volume));
            out.coordination.add(2.0 * static_cast<double>(st.contacts) /
                                 static_cast<double>(s.particles().size()));
        }
        return out;
    };
    const Averages one = run(1), two = run(2);
    for (const auto& [name, a, b] :
         {std::tuple{"pressure", &one.pressure, &two.pressure},
          std::tuple{"coordination", &one.coordination, &two.coordination}}) {
        const double diff = a->mean() - b->mean();
        const double err = std::hypot(a->error(), b->error());
        std::printf("[ info     ] %s: 1 thread %.5g +- %.2g, 2 threads %.5g +- %.2g\n", name,
                    a->mean(), a->error(), b->mean(), b->error());
        EXPECT_GT(err, 0.0);
        EXPECT_LT(std::abs(diff), 4.0 * err) << name;
    }
}

TEST(Threads, SolverContinuesBitIdenticallyFromAnExportedState) {
    SKIP_IN_THREADS2_RUN();
    // What a checkpoint holds (DemSolver class comment): particles, box offset, time, steps,
    // interaction range, frozen state, statistics and the Verlet list state.
    for (const int threads : {1, 2}) {
        DemSolver a = shearBed(threads);
        for (int k = 0; k < 300; ++k) a.step();
        core::Particles copy = a.particles();
        DemSolver b(std::move(copy), core::LeesEdwardsBox(a.box().length(), a.box().shearRate()),
                    a.contactModel(),
                    DemSettings{.timeStep = a.timeStep(),
                                .skin = 0.2 * kD,
                                .sortInterval = 5,
                                .threads = threads,
                                .minParticlesPerThread = 32});
        b.box().setOffset(a.box().offset());
        b.neighbours().importState(a.neighbours().exportState());
        b.setTime(a.time());
        b.setStepCount(a.stepCount());
        b.setInteractionRange(a.interactionRange());
        b.setFrozenState(a.frozenState());
        b.setStatistics(a.statistics());
        for (int k = 0; k < 300; ++k) {
            a.step();
            b.step();
        }
        expectBitIdentical(a, b);
        EXPECT_EQ(a.neighbours().buildCount(), b.neighbours().buildCount());
        EXPECT_EQ(a.stepCount(), b.stepCount());
    }
}

}  // namespace
}  // namespace pendular::solver
