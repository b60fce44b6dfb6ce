// Model C: finite-rate bridge filling against the closed forms of Eqs. 40–41.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "TransferTestSupport.hpp"
#include "transfer/LiquidInventory.hpp"
#include "transfer/LiquidTransfer.hpp"
#include "transfer/ModelC.hpp"

namespace pendular::transfer {
namespace {

using namespace test;

struct FillingCase {
    double fillingRate;
    double stepsPerReferenceTime;
};

void PrintTo(const FillingCase& c, std::ostream* os) {
    *os << "c_f = " << c.fillingRate << ", " << c.stepsPerReferenceTime << " steps per t_ref";
}

class ModelCFilling : public ::testing::TestWithParam<FillingCase> {};

// Two equal particles held in contact, both films L_p,0, V_b,0 = 0 (physics.md §8):
//   V_b* = 2φ/(2+φ) (1 − exp(−c_f (φ+2) T*)),  L* = 1 − φ/(2+φ) (1 − exp(−c_f (φ+2) T*)).
TEST_P(ModelCFilling, FollowsEquations40And41) {
    const auto [cf, steps] = GetParam();
    const double tref = 1e-3;
    const ModelC model({lp0, tref, cf, 0.0});
    PairSystem s(0.5 * dp, 0.5 * dp, -1e-6 * dp);
    s.particles.liquid() = {lp0, lp0};
    s.updateList(model.interactionRange(s.particles));
    LiquidTransfer transfer;
    const double dt = tref / steps;
    const double phi = phiEqual;
    double maxErrV = 0.0, maxErrL = 0.0;
    const int n = static_cast<int>(6 * steps);  // six reference times
    for (int k = 1; k <= n; ++k) {
        transfer.apply(model, s.particles, s.box, s.list, dt);
        const double T = k * dt / tref;
        const double g = 1.0 - std::exp(-cf * (phi + 2.0) * T);
        const double vExact = 2.0 * phi / (2.0 + phi) * g;
        const double lExact = 1.0 - phi / (2.0 + phi) * g;
        ASSERT_TRUE(s.pair().hasBridge);
        const double v = s.pair().bridgeVolume / lp0;
        maxErrV = std::max(maxErrV, std::abs(v - vExact) / vExact);
        for (double L : s.particles.liquid())
            maxErrL = std::max(maxErrL, std::abs(L / lp0 - lExact) / lExact);
    }
    RecordProperty("maxRelativeErrorVb", std::to_string(maxErrV));
    RecordProperty("maxRelativeErrorL", std::to_string(maxErrL));
    std::printf("c_f = %g, %g steps per t_ref: max rel. error V_b %.3e, L %.3e\n", cf, steps,
                maxErrV, maxErrL);
    EXPECT_LT(maxErrV, 1e-3);
    EXPECT_LT(maxErrL, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Rates, ModelCFilling,
                         ::testing::Values(FillingCase{1.0, 100.0}, FillingCase{0.5, 50.0},
                                           FillingCase{2.0, 400.0}),
                         [](const ::testing::TestParamInfo<FillingCase>& info) {
                             const auto& c = info.param;
                             return "cf" + std::to_string(static_cast<int>(10 * c.fillingRate)) +
                                    "tenths_" +
                                    std::to_string(static_cast<int>(c.stepsPerReferenceTime)) +
                                    "stepsPerTref";
                         });

// V_b → V_b,∞ = V_b,B2/(1 + V_b,B2/2), V_b,B2 = φ (units of L_p,0), also at a stiff step.
TEST(ModelC, ReachesEquilibriumBridge) {
    const double phi = phiEqual;
    const double vInf = phi / (1.0 + 0.5 * phi);
    for (double cfdt : {0.01, 1.0, 32.0}) {
        const double tref = 1e-3;
        const ModelC model({lp0, tref, 1.0, 0.0});
        PairSystem s(0.5 * dp, 0.5 * dp, -1e-6 * dp);
        s.particles.liquid() = {lp0, lp0};
        s.updateList(model.interactionRange(s.particles));
        LiquidTransfer transfer;
        const double dt = cfdt * tref;
        const int n = static_cast<int>(std::ceil(30.0 / cfdt));
        for (int k = 0; k < n; ++k) transfer.apply(model, s.particles, s.box, s.list, dt);
        EXPECT_NEAR(s.pair().bridgeVolume / lp0, vInf, 1e-10 * vInf) << "c_f dt/t_ref = " << cfdt;
        EXPECT_NEAR(LiquidInventory::of(s.particles, s.list).total(), 2.0 * lp0, 1e-14 * lp0);
    }
}

// Backflow: a bridge fuller than its equilibrium gives liquid back to the films (Q > 0).
TEST(ModelC, BackflowFromOverfullBridge) {
    const double tref = 1e-3;
    const ModelC model({lp0, tref, 1.0, 0.0});
    PairSystem s(0.5 * dp, 0.5 * dp, -1e-6 * dp);
    s.particles.liquid() = {0.5 * lp0, 0.5 * lp0};
    s.updateList(model.interactionRange(s.particles));
    s.pair().hasBridge = true;
    s.pair().bridgeVolume = lp0;
    LiquidTransfer transfer;
    const double dt = 0.01 * tref;
    transfer.apply(model, s.particles, s.box, s.list, dt);
    EXPECT_GT(s.pair().rateI, 0.0);
    EXPECT_GT(s.pair().rateJ, 0.0);
    EXPECT_LT(s.pair().bridgeVolume, lp0);
    EXPECT_NEAR(s.particles.liquid()[0], 0.5 * lp0 + s.pair().rateI * dt, 1e-15 * lp0);
    EXPECT_NEAR(s.pair().bridgeVolume, lp0 - (s.pair().rateI + s.pair().rateJ) * dt, 1e-15 * lp0);
}

// The rates stored per pair are exactly the volumes moved into each film over the step.
TEST(ModelC, RatesAreVolumesMovedPerStep) {
    const double tref = 1e-3;
    const ModelC model({lp0, tref, 1.0, 0.0});
    PairSystem s(0.5 * dp, 0.4 * dp, -1e-3 * dp);
    s.particles.liquid() = {lp0, 0.2 * lp0};
    s.updateList(model.interactionRange(s.particles));
    LiquidTransfer transfer;
    const double dt = 3.0 * tref;  // stiff: sub-cycled
    for (int k = 0; k < 5; ++k) {
        const auto before = s.particles.liquid();
        const double vb = s.pair().bridgeVolume;
        transfer.apply(model, s.particles, s.box, s.list, dt);
        EXPECT_GT(transfer.statistics().subSteps, 1);
        EXPECT_NEAR(s.particles.liquid()[0] - before[0], s.pair().rateI * dt, 1e-15 * lp0);
        EXPECT_NEAR(s.particles.liquid()[1] - before[1], s.pair().rateJ * dt, 1e-15 * lp0);
        EXPECT_NEAR(s.pair().bridgeVolume - vb, -(s.pair().rateI + s.pair().rateJ) * dt,
                    1e-15 * lp0);
    }
}

TEST(ModelC, RejectsInvalidCoefficients) {
    EXPECT_THROW(ModelC({lp0, 0.0, 1.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(ModelC({lp0, 1.0, 0.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(ModelC({lp0, 1.0, 1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(ModelC({-1.0, 1.0, 1.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace pendular::transfer
