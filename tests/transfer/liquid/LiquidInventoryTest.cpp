// Liquid bookkeeping: films plus bridges.
#include <gtest/gtest.h>

#include "support/TransferTestSupport.hpp"
#include "transfer/liquid/LiquidInventory.hpp"

namespace pendular::transfer {
namespace {

using namespace test;

TEST(LiquidInventory, CountsFilmsAndBridges) {
    PairSystem s(0.5 * dp, 0.5 * dp, -1e-4 * dp);
    s.particles.liquid() = {2.0, 3.0};
    s.updateList(0.0);
    auto inv = LiquidInventory::of(s.particles, s.list);
    EXPECT_EQ(inv.film, 5.0);
    EXPECT_EQ(inv.bridge, 0.0);
    EXPECT_EQ(inv.bridges, 0u);
    EXPECT_EQ(inv.minFilm, 2.0);
    s.pair().bridgeVolume = 7.0;  // ignored without hasBridge
    EXPECT_EQ(LiquidInventory::of(s.particles, s.list).total(), 5.0);
    s.pair().hasBridge = true;
    inv = LiquidInventory::of(s.particles, s.list);
    EXPECT_EQ(inv.total(), 12.0);
    EXPECT_EQ(inv.bridges, 1u);
    EXPECT_EQ(inv.minBridge, 7.0);
}

TEST(LiquidInventory, SumIsCompensated) {
    core::Particles p;
    for (int i = 0; i < 1000; ++i)
        p.add(i, 0.05 * Vec3(i % 10, (i / 10) % 10, i / 100) + Vec3::Constant(0.025), 0.01, rho);
    p.liquid()[0] = 1.0;
    for (int i = 1; i < 1000; ++i) p.liquid()[i] = 1e-17;
    neighbour::VerletList list(0.01);
    core::LeesEdwardsBox box(0.5, 0.0);
    list.build(p, box, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(LiquidInventory::of(p, list).film, 1.0 + 999e-17);
    double naive = 0.0;
    for (double L : p.liquid()) naive += L;
    EXPECT_EQ(naive, 1.0);
}

}  // namespace
}  // namespace pendular::transfer
