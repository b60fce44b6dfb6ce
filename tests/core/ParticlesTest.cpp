// Tests of core::Particles: masses and inertia from radius and density, reordering, id look-up.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/Particles.hpp"

namespace pendular::core {
namespace {

constexpr double kRadius = 0.5e-3;
constexpr double kDensity = 1000.0;

double sphereMass(double r, double rho) { return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

TEST(Particles, AddSetsMassInverseMassAndSolidSphereInertia) {
    Particles p;
    EXPECT_EQ(p.add(5, Vec3(1, 2, 3), kRadius, kDensity), 0u);
    EXPECT_EQ(p.add(9, Vec3(4, 5, 6), 2.0 * kRadius, 2.0 * kDensity), 1u);
    ASSERT_EQ(p.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const double r = p.radius()[i], rho = p.density()[i];
        const double m = sphereMass(r, rho);
        EXPECT_NEAR(p.mass()[i], m, 1e-15 * m);
        EXPECT_NEAR(p.inverseMass()[i] * m, 1.0, 1e-15);
        // I = (2/5) m r² (docs/physics.md §1).
        EXPECT_NEAR(p.inverseInertia()[i] * 0.4 * m * r * r, 1.0, 1e-15);
        EXPECT_EQ(p.velocity()[i], Vec3::Zero());
        EXPECT_EQ(p.angularVelocity()[i], Vec3::Zero());
        EXPECT_EQ(p.force()[i], Vec3::Zero());
        EXPECT_EQ(p.torque()[i], Vec3::Zero());
        EXPECT_EQ(p.liquid()[i], 0.0);
        EXPECT_EQ(p.temperature()[i], 0.0);
    }
    EXPECT_EQ(p.id()[1], 9);
    EXPECT_EQ(p.position()[1], Vec3(4, 5, 6));
    EXPECT_EQ(p.maxRadius(), 2.0 * kRadius);
    EXPECT_EQ(p.minRadius(), kRadius);
    const double v =
        4.0 / 3.0 * std::numbers::pi * (std::pow(kRadius, 3) + std::pow(2 * kRadius, 3));
    EXPECT_NEAR(p.solidVolume(), v, 1e-15 * v);
}

TEST(Particles, AddRejectsInvalidInput) {
    Particles p;
    EXPECT_THROW(p.add(0, Vec3::Zero(), 0.0, kDensity), std::invalid_argument);
    EXPECT_THROW(p.add(0, Vec3::Zero(), kRadius, -1.0), std::invalid_argument);
    EXPECT_THROW(p.add(-1, Vec3::Zero(), kRadius, kDensity), std::invalid_argument);
    EXPECT_EQ(p.size(), 0u);
}

TEST(Particles, SetRadiusKeepsDensityAndUpdatesMassAndInertia) {
    Particles p;
    p.add(0, Vec3::Zero(), kRadius, kDensity);
    p.setRadius(0, 3.0 * kRadius);
    const double m = sphereMass(3.0 * kRadius, kDensity);
    EXPECT_EQ(p.density()[0], kDensity);
    EXPECT_NEAR(p.mass()[0], m, 1e-15 * m);
    EXPECT_NEAR(p.inverseMass()[0] * m, 1.0, 1e-15);
    EXPECT_NEAR(p.inverseInertia()[0] * 0.4 * m * 9.0 * kRadius * kRadius, 1.0, 1e-15);
}

TEST(Particles, ReorderPermutesEveryArrayTogether) {
    Particles p;
    const int n = 5;
    for (int k = 0; k < n; ++k) {
        p.add(10 + k, Vec3(k, 0, 0), (1.0 + 0.1 * k) * kRadius, (1.0 + 0.2 * k) * kDensity);
        p.velocity()[k] = Vec3(0, k, 0);
        p.angularVelocity()[k] = Vec3(0, 0, k);
        p.force()[k] = Vec3(k, k, 0);
        p.torque()[k] = Vec3(0, k, k);
        p.liquid()[k] = 100.0 + k;
        p.temperature()[k] = 0.1 * k;
    }
    const Particles before = p;
    const std::vector<std::size_t> order{3, 0, 4, 1, 2};
    p.reorder(order);
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t o = order[k];
        EXPECT_EQ(p.id()[k], before.id()[o]);
        EXPECT_EQ(p.radius()[k], before.radius()[o]);
        EXPECT_EQ(p.density()[k], before.density()[o]);
        EXPECT_EQ(p.mass()[k], before.mass()[o]);
        EXPECT_EQ(p.inverseMass()[k], before.inverseMass()[o]);
        EXPECT_EQ(p.inverseInertia()[k], before.inverseInertia()[o]);
        EXPECT_EQ(p.position()[k], before.position()[o]);
        EXPECT_EQ(p.velocity()[k], before.velocity()[o]);
        EXPECT_EQ(p.angularVelocity()[k], before.angularVelocity()[o]);
        EXPECT_EQ(p.force()[k], before.force()[o]);
        EXPECT_EQ(p.torque()[k], before.torque()[o]);
        EXPECT_EQ(p.liquid()[k], before.liquid()[o]);
        EXPECT_EQ(p.temperature()[k], before.temperature()[o]);
    }
    const std::vector<std::size_t> wrong{0, 1};
    EXPECT_THROW(p.reorder(wrong), std::invalid_argument);
}

TEST(Particles, IndexOfIdFollowsReorderAndMarksMissingIds) {
    Particles p;
    p.add(4, Vec3::Zero(), kRadius, kDensity);
    p.add(0, Vec3::Zero(), kRadius, kDensity);
    p.add(2, Vec3::Zero(), kRadius, kDensity);
    auto index = p.indexOfId();
    ASSERT_EQ(index.size(), 5u);
    EXPECT_EQ(index[4], 0u);
    EXPECT_EQ(index[0], 1u);
    EXPECT_EQ(index[2], 2u);
    EXPECT_EQ(index[1], p.size());  // ids 1 and 3 do not exist
    EXPECT_EQ(index[3], p.size());
    const std::vector<std::size_t> order{2, 0, 1};
    p.reorder(order);
    index = p.indexOfId();
    for (std::size_t k = 0; k < p.size(); ++k)
        EXPECT_EQ(index[static_cast<std::size_t>(p.id()[k])], k);
}

}  // namespace
}  // namespace pendular::core
