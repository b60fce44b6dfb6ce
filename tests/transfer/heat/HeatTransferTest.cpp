// Heat conduction through contacts (Eqs. 24–25): two-particle decay, energy balance, stiffness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/TransferTestSupport.hpp"
#include "transfer/heat/HeatTransfer.hpp"

namespace pendular::transfer {
namespace {

using namespace test;

// θ_i − θ_j decays as exp(−2 C K δ t/(m c_p)) for equal masses.
TEST(HeatTransfer, TwoTouchingParticlesDecayExponentially) {
    const double overlap = 1e-3 * dp;
    const double cp = 1000.0, C = 0.7, tref = 300.0;
    PairSystem s(0.5 * dp, 0.5 * dp, -overlap);
    const double m = s.particles.mass()[0];
    const double dt = 1e-5;
    // K so that 2 C K δ dt/(m c_p) = 0.01.
    const double K = 0.01 * m * cp / (2.0 * C * overlap * dt);
    const HeatConduction model({K, C, cp, tref});
    s.particles.temperature() = {1.0, 0.0};
    s.updateList(0.0);
    HeatTransfer heat;
    const double e0 = HeatTransfer::thermalEnergy(s.particles, cp, tref);
    double maxErr = 0.0, maxEnergyErr = 0.0;
    for (int k = 1; k <= 500; ++k) {  // to 2 C K δ t/(m c_p) = 5
        const auto before = s.particles.temperature();
        heat.apply(model, s.particles, s.box, s.list, dt);
        const auto& th = s.particles.temperature();
        const double exact = std::exp(-2.0 * C * K * overlap * k * dt / (m * cp));
        maxErr = std::max(maxErr, std::abs((th[0] - th[1]) - exact) / exact);
        maxEnergyErr = std::max(
            maxEnergyErr, std::abs(HeatTransfer::thermalEnergy(s.particles, cp, tref) - e0) / e0);
        // The rate is the energy actually moved over the step.
        ASSERT_EQ(heat.rates().size(), 1u);
        EXPECT_NEAR(m * cp * tref * (th[0] - before[0]), heat.rates()[0] * dt,
                    1e-12 * m * cp * tref);
    }
    std::printf("heat pair: max rel. error of θ_i − θ_j %.3e, energy %.3e\n", maxErr, maxEnergyErr);
    EXPECT_LT(maxErr, 1e-4);
    EXPECT_LT(maxEnergyErr, 1e-14);
    EXPECT_NEAR(s.particles.temperature()[0] + s.particles.temperature()[1], 1.0, 1e-14);
}

// Unequal masses: the difference decays with C K δ (1/m_i + 1/m_j)/c_p; the mean weighted by
// mass is conserved.
TEST(HeatTransfer, UnequalMassesConserveEnergy) {
    const double overlap = 1e-3 * dp, cp = 800.0;
    PairSystem s(0.5 * dp, 0.3 * dp, -overlap);
    const double mi = s.particles.mass()[0], mj = s.particles.mass()[1];
    const double dt = 1e-5;
    const double K = 0.005 * mi * mj * cp / ((mi + mj) * overlap * dt);
    const HeatConduction model({K, 1.0, cp, 1.0});
    s.particles.temperature() = {0.0, 1.0};
    s.updateList(0.0);
    HeatTransfer heat;
    for (int k = 1; k <= 400; ++k) heat.apply(model, s.particles, s.box, s.list, dt);
    const auto& th = s.particles.temperature();
    const double rate = K * overlap * (1.0 / mi + 1.0 / mj) / cp;
    EXPECT_NEAR(th[1] - th[0], std::exp(-rate * 400 * dt), 1e-4 * std::exp(-rate * 400 * dt));
    EXPECT_NEAR(mi * th[0] + mj * th[1], mj, 1e-14 * mj);
}

TEST(HeatTransfer, NoFlowWithoutContact) {
    PairSystem s(0.5 * dp, 0.5 * dp, 1e-9 * dp);
    s.particles.temperature() = {1.0, 0.0};
    s.updateList(0.0);
    HeatTransfer heat;
    heat.apply(HeatConduction({1.0, 1.0, 1000.0, 1.0}), s.particles, s.box, s.list, 1e-5);
    EXPECT_EQ(s.particles.temperature()[0], 1.0);
    EXPECT_EQ(heat.subSteps(), 0);
    heat.apply(HeatModel{NoHeat{}}, s.particles, s.box, s.list, 1e-5);
    EXPECT_EQ(heat.rates()[0], 0.0);
}

// A dense packing with a stiff conductance: bounded temperatures, exact energy balance.
TEST(HeatTransfer, StiffDensePackingStaysBoundedAndConserves) {
    auto p = fccBlock(4, 0.98, 0.01, 0.1, 3);
    core::LeesEdwardsBox box(fccBoxLength(4, 0.98), 0.0);
    neighbour::VerletList list(0.1 * dp);
    list.build(p, box, 0.0, 0.0);
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (auto& t : p.temperature()) t = u(rng);
    const double cp = 1000.0, dt = 1e-5;
    const double mMin = *std::min_element(p.mass().begin(), p.mass().end());
    const double K = 32.0 * mMin * cp / (0.02 * dp * dt);  // C K δ dt/(m c_p) ≈ 32 per contact
    const HeatConduction model({K, 1.0, cp, 1.0});
    const double e0 = HeatTransfer::thermalEnergy(p, cp, 1.0);
    HeatTransfer heat;
    for (int k = 0; k < 10; ++k) {
        heat.apply(HeatModel{model}, p, box, list, dt);
        EXPECT_GT(heat.subSteps(), 100);
        const auto& th = p.temperature();
        EXPECT_GE(*std::min_element(th.begin(), th.end()), 0.0);
        EXPECT_LE(*std::max_element(th.begin(), th.end()), 1.0);
        EXPECT_NEAR(HeatTransfer::thermalEnergy(p, cp, 1.0), e0, 1e-13 * e0);
        EXPECT_EQ(heat.rates().size(), list.pairCount());
    }
}

}  // namespace
}  // namespace pendular::transfer
