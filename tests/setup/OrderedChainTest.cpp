// Tests of setup::OrderedChain: spacing, contacts only between neighbours, box size.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "setup/OrderedChain.hpp"

namespace pendular::setup {
namespace {

constexpr double diameter = 1e-3;  // d_p [m]
constexpr double density = 2500.0;

/// Overlap d − |x_i − x_j| of a pair by the minimum image in a cube of edge h.
double overlap(const core::Particles& p, std::size_t i, std::size_t j, double h) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        double dk = p.position()[i][k] - p.position()[j][k];
        dk -= h * std::round(dk / h);
        d2 += dk * dk;
    }
    return p.radius()[i] + p.radius()[j] - std::sqrt(d2);
}

TEST(OrderedChain, DefaultSpacingIsTheStudysChain) {
    const std::size_t np = 10;
    const auto res = OrderedChain::generate(np, diameter, density);
    EXPECT_EQ(res.spacing, diameter * (1.0 - 1e-6));
    EXPECT_EQ(OrderedChain::defaultSpacingFactor, 1.0 - 1e-6);
    ASSERT_EQ(res.particles.size(), np);
    const auto& x = res.particles.position();
    const double h = res.boxLength;
    for (std::size_t k = 0; k < np; ++k) {
        EXPECT_EQ(res.particles.id()[k], static_cast<std::int64_t>(k));
        EXPECT_EQ(res.particles.radius()[k], 0.5 * diameter);
        EXPECT_EQ(res.particles.density()[k], density);
        EXPECT_TRUE(res.particles.velocity()[k].isZero(0.0));
        EXPECT_DOUBLE_EQ(x[k].x(), 0.5 * h);
        EXPECT_DOUBLE_EQ(x[k].z(), 0.5 * h);
        if (k + 1 < np) {
            EXPECT_NEAR(x[k + 1].y() - x[k].y(), res.spacing, 1e-12 * diameter);
        }
    }
    // Centred in y.
    EXPECT_NEAR(0.5 * (x.front().y() + x.back().y()), 0.5 * h, 1e-12 * diameter);
}

TEST(OrderedChain, BoxLeavesTheEndsApartThroughThePeriodicBoundary) {
    for (std::size_t np : {1u, 2u, 5u, 20u}) {
        const auto res = OrderedChain::generate(np, diameter, density);
        EXPECT_GE(res.boxLength, (static_cast<double>(np) + 3.0) * diameter * (1.0 - 1e-15));
        EXPECT_NEAR(res.boxLength, (static_cast<double>(np) + 3.0) * diameter, 1e-15);
        for (const auto& xi : res.particles.position())
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(xi[k], 0.0);
                EXPECT_LT(xi[k], res.boxLength);
            }
    }
}

TEST(OrderedChain, EveryNeighbourPairTouchesAndNoOtherPairDoes) {
    const std::size_t np = 12;
    const auto res = OrderedChain::generate(np, diameter, density);
    for (std::size_t i = 0; i < np; ++i) {
        for (std::size_t j = i + 1; j < np; ++j) {
            const double delta = overlap(res.particles, i, j, res.boxLength);
            if (j == i + 1) {
                EXPECT_GT(delta, 0.0) << i << "-" << j;
                EXPECT_NEAR(delta, 1e-6 * diameter, 1e-12 * diameter);
            } else {
                EXPECT_LT(delta, -0.5 * diameter) << i << "-" << j;
            }
        }
    }
}

TEST(OrderedChain, CustomSpacing) {
    const std::size_t np = 6;
    const auto touching = OrderedChain::generate(np, diameter, density, 0.9 * diameter);
    EXPECT_EQ(touching.spacing, 0.9 * diameter);
    EXPECT_NEAR(overlap(touching.particles, 2, 3, touching.boxLength), 0.1 * diameter,
                1e-12 * diameter);
    EXPECT_LT(overlap(touching.particles, 2, 4, touching.boxLength), 0.0);

    // A spread chain gets a box that still leaves 3 d between the ends.
    const auto spread = OrderedChain::generate(np, diameter, density, 2.0 * diameter);
    EXPECT_NEAR(spread.boxLength, 5.0 * 2.0 * diameter + 4.0 * diameter, 1e-15);
    for (std::size_t i = 0; i < np; ++i)
        for (std::size_t j = i + 1; j < np; ++j)
            EXPECT_LT(overlap(spread.particles, i, j, spread.boxLength), 0.0);
}

TEST(OrderedChain, RefusesInvalidArguments) {
    EXPECT_THROW(OrderedChain::generate(0, diameter, density), std::invalid_argument);
    EXPECT_THROW(OrderedChain::generate(3, 0.0, density), std::invalid_argument);
    EXPECT_THROW(OrderedChain::generate(3, diameter, 0.0), std::invalid_argument);
    EXPECT_THROW(OrderedChain::generate(3, diameter, density, 0.5 * diameter),
                 std::invalid_argument);
    EXPECT_THROW(OrderedChain::generate(3, diameter, density, -diameter), std::invalid_argument);
}

}  // namespace
}  // namespace pendular::setup
