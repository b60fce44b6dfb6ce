// Model B1: films are redistributed once, at the first step after a contact ends (Eqs. 12–13).
#include <gtest/gtest.h>

#include "support/TransferTestSupport.hpp"
#include "transfer/liquid/LiquidInventory.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"
#include "transfer/liquid/ModelB1.hpp"

namespace pendular::transfer {
namespace {

using namespace test;

void expectB1Cycle(double ri, double rj, double li, double lj) {
    const ModelB1 model({lp0});
    PairSystem s(ri, rj, 0.05 * dp);
    s.particles.liquid() = {li, lj};
    LiquidTransfer transfer;
    const double dt = 1e-5;
    // Approach into contact and stay: nothing moves.
    for (int k = 0; k <= 20; ++k) {
        s.setSeparation(0.05 * dp * (1.0 - k / 10.0));  // ends at −0.05 d_p overlap
        s.updateList(model.interactionRange(s.particles));
        transfer.apply(model, s.particles, s.box, s.list, dt);
        EXPECT_EQ(s.particles.liquid()[0], li);
        EXPECT_EQ(s.particles.liquid()[1], lj);
        EXPECT_EQ(s.pair().rateI, 0.0);
        EXPECT_EQ(s.pair().transferContact, s.separation() < 0.0);
    }
    // First step without contact: one exchange through a bridge of the mobile liquid.
    s.setSeparation(1e-9 * dp);
    s.updateList(model.interactionRange(s.particles));
    transfer.apply(model, s.particles, s.box, s.list, dt);
    EXPECT_EQ(transfer.statistics().exchanges, 1u);
    const double vbi = 0.5 * li * LiquidBridge::mobileFraction(ri, rj);
    const double vbj = 0.5 * lj * LiquidBridge::mobileFraction(rj, ri);
    const double n = LiquidBridge::redistributionRatio(ri, rj);
    const double liNew = li - vbi + n * (vbi + vbj);
    const double ljNew = lj - vbj + (1.0 - n) * (vbi + vbj);
    EXPECT_NEAR(s.particles.liquid()[0], liNew, 1e-15 * lp0);
    EXPECT_NEAR(s.particles.liquid()[1], ljNew, 1e-15 * lp0);
    EXPECT_NEAR(s.pair().rateI * dt, liNew - li, 1e-15 * lp0);
    EXPECT_NEAR(s.pair().rateJ * dt, ljNew - lj, 1e-15 * lp0);
    EXPECT_FALSE(s.pair().hasBridge);
    // Later steps apart: nothing more.
    for (int k = 0; k < 5; ++k) {
        s.setSeparation((k + 1) * 0.01 * dp);
        s.updateList(model.interactionRange(s.particles));
        transfer.apply(model, s.particles, s.box, s.list, dt);
        EXPECT_EQ(transfer.statistics().exchanges, 0u);
        EXPECT_NEAR(s.particles.liquid()[0], liNew, 1e-15 * lp0);
    }
    EXPECT_NEAR(LiquidInventory::of(s.particles, s.list).total(), li + lj, 1e-15 * lp0);
}

TEST(ModelB1, EqualSpheresExchangeOnlyAtSeparation) {
    // n = 0.5: L_i ← L_i + φ (L_j − L_i)/4.
    expectB1Cycle(0.5 * dp, 0.5 * dp, lp0, 0.2 * lp0);
    const double li = lp0, lj = 0.2 * lp0;
    EXPECT_NEAR(li - 0.5 * li * phiEqual + 0.25 * phiEqual * (li + lj),
                li + 0.25 * phiEqual * (lj - li), 1e-15 * lp0);
}

TEST(ModelB1, UnequalSpheresExchangeWithGeometricRatio) {
    expectB1Cycle(0.5 * dp, 0.35 * dp, 0.3 * lp0, lp0);
}

TEST(ModelB1, NoExchangeWithoutPreviousContact) {
    const ModelB1 model({lp0});
    PairSystem s(0.5 * dp, 0.5 * dp, 1e-4 * dp);
    s.particles.liquid() = {lp0, 0.0};
    s.updateList(0.0);
    LiquidTransfer transfer;
    for (int k = 0; k < 3; ++k) transfer.apply(model, s.particles, s.box, s.list, 1e-5);
    EXPECT_EQ(s.particles.liquid()[0], lp0);
    EXPECT_EQ(s.particles.liquid()[1], 0.0);
}

}  // namespace
}  // namespace pendular::transfer
