// Model A: exchange between touching particles against the exact two-particle solution (Eq. 11).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/TransferTestSupport.hpp"
#include "transfer/liquid/LiquidInventory.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"
#include "transfer/liquid/ModelA.hpp"

namespace pendular::transfer {
namespace {

using namespace test;

// d(L_i − L_j)/dt = −2 h_c (L_i − L_j): L_i − L_j = (L_i − L_j)(0) exp(−2 h_c t).
TEST(ModelA, PairFollowsExactSolution) {
    for (double hcdt : {0.005, 0.01}) {
        const double hc = 1e3;
        const ModelA model({lp0, hc});
        PairSystem s(0.5 * dp, 0.5 * dp, -1e-4 * dp);
        s.particles.liquid() = {lp0, 0.1 * lp0};
        s.updateList(model.interactionRange(s.particles));
        LiquidTransfer transfer;
        const double dt = hcdt / hc;
        const double diff0 = 0.9 * lp0;
        double maxErr = 0.0;
        const int n = static_cast<int>(std::round(3.0 / hcdt));  // to h_c t = 3
        for (int k = 1; k <= n; ++k) {
            transfer.apply(model, s.particles, s.box, s.list, dt);
            const double exact = diff0 * std::exp(-2.0 * hc * k * dt);
            const double diff = s.particles.liquid()[0] - s.particles.liquid()[1];
            maxErr = std::max(maxErr, std::abs(diff - exact) / exact);
            ASSERT_NEAR(s.particles.liquid()[0] + s.particles.liquid()[1], 1.1 * lp0, 1e-15 * lp0);
        }
        std::printf("h_c dt = %g: max rel. error of L_i - L_j %.3e\n", hcdt, maxErr);
        // Heun: relative error ≈ (2 h_c t)(2 h_c Δt)²/6.
        EXPECT_LT(maxErr, 1.2 * 6.0 * std::pow(2.0 * hcdt, 2) / 6.0);
        EXPECT_LT(maxErr, 1e-3);
        EXPECT_NEAR(s.pair().rateI + s.pair().rateJ, 0.0, 1e-12 * lp0 / dt);
    }
}

TEST(ModelA, NothingMovesWithoutContact) {
    const ModelA model({lp0, 1e3});
    PairSystem s(0.5 * dp, 0.5 * dp, 1e-9 * dp);  // films touch, surfaces do not
    s.particles.liquid() = {lp0, 0.0};
    s.updateList(model.interactionRange(s.particles));
    LiquidTransfer transfer;
    transfer.apply(model, s.particles, s.box, s.list, 1e-4);
    EXPECT_EQ(s.particles.liquid()[0], lp0);
    EXPECT_EQ(transfer.statistics().activePairs, 0u);
    EXPECT_FALSE(s.pair().transferContact);
    EXPECT_EQ(model.interactionRange(s.particles), 0.0);
}

// Stiff step on a pair: sub-cycled, bounded, and the exact equilibrium.
TEST(ModelA, StiffPairStaysBoundedAndEquilibrates) {
    const double hc = 1e3;
    const ModelA model({lp0, hc});
    PairSystem s(0.5 * dp, 0.5 * dp, -1e-4 * dp);
    s.particles.liquid() = {lp0, 0.0};
    s.updateList(0.0);
    LiquidTransfer transfer;
    const double dt = 32.0 / hc;
    for (int k = 0; k < 3; ++k) {
        transfer.apply(model, s.particles, s.box, s.list, dt);
        EXPECT_EQ(transfer.statistics().subSteps, 64);
        for (double L : s.particles.liquid()) {
            EXPECT_GE(L, 0.0);
            EXPECT_LE(L, lp0);
        }
    }
    EXPECT_NEAR(s.particles.liquid()[0], 0.5 * lp0, 1e-14 * lp0);
    EXPECT_NEAR(s.particles.liquid()[1], 0.5 * lp0, 1e-14 * lp0);
}

}  // namespace
}  // namespace pendular::transfer
