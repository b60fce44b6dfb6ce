// Film and bridge geometry: Eqs. 13, 17, 22 and the redistribution ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/TransferTestSupport.hpp"
#include "transfer/liquid/LiquidBridge.hpp"

namespace pendular::transfer {
namespace {

TEST(LiquidBridge, MobileFractionOfEqualSpheres) {
    EXPECT_NEAR(LiquidBridge::mobileFraction(1.0, 1.0), 1.0 - std::sqrt(3.0) / 2.0, 1e-15);
    EXPECT_NEAR(LiquidBridge::mobileFraction(1.0, 1.0), 0.134, 1e-3);
}

TEST(LiquidBridge, MobileFractionIsTwiceTheTangentConeCap) {
    // sin α = r_j/(r_i + r_j); cap fraction (1 − cos α)/2 = φ/2.
    const double ri = 0.7, rj = 0.2;
    const double alpha = std::asin(rj / (ri + rj));
    EXPECT_NEAR(LiquidBridge::mobileFraction(ri, rj), 1.0 - std::cos(alpha), 1e-15);
    EXPECT_LT(LiquidBridge::mobileFraction(ri, rj), LiquidBridge::mobileFraction(rj, ri));
}

TEST(LiquidBridge, ContributionAndFilmThickness) {
    EXPECT_DOUBLE_EQ(LiquidBridge::contribution(2.0, 0.1), 0.1);  // L φ / 2 (Eq. 13)
    EXPECT_NEAR(LiquidBridge::filmThickness(test::lp0, 0.5 * test::dp), test::h0, 1e-15 * test::h0);
}

TEST(LiquidBridge, RedistributionRatio) {
    EXPECT_DOUBLE_EQ(LiquidBridge::redistributionRatio(0.3, 0.3), 0.5);
    const double ri = 0.5, rj = 0.2;
    const double n = LiquidBridge::redistributionRatio(ri, rj);
    EXPECT_NEAR(n + LiquidBridge::redistributionRatio(rj, ri), 1.0, 1e-15);
    // V_b,i/(V_b,i + V_b,j) for films of equal thickness, L ∝ r².
    const double vbi = LiquidBridge::contribution(ri * ri, LiquidBridge::mobileFraction(ri, rj));
    const double vbj = LiquidBridge::contribution(rj * rj, LiquidBridge::mobileFraction(rj, ri));
    EXPECT_NEAR(n, vbi / (vbi + vbj), 1e-15);
    // The smaller sphere gives a larger part of its surface: r_j² φ_j > r_i² φ_i here.
    EXPECT_LT(n, 0.5);
}

TEST(LiquidBridge, RuptureDistance) {
    // s_r = (1 + θ_c/2) V_b^{1/3} (Eq. 17).
    EXPECT_NEAR(LiquidBridge::ruptureDistance(8e-9, 0.0), 2e-3, 1e-15);
    EXPECT_NEAR(LiquidBridge::ruptureDistance(8e-9, std::numbers::pi / 2),
                2e-3 * (1 + std::numbers::pi / 4), 1e-15);
    EXPECT_EQ(LiquidBridge::ruptureDistance(0.0, 0.0), 0.0);
}

}  // namespace
}  // namespace pendular::transfer
