// Tests of measure::Diagnostics on hand-computed examples: kinetic energy with rotation, linear
// and angular momentum, and the elastic energy of the touching listed pairs only (across a
// periodic boundary too).
#include <gtest/gtest.h>

#include <numbers>

#include "contact/LinearSpringDashpot.hpp"
#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "measure/Diagnostics.hpp"
#include "neighbour/VerletList.hpp"

namespace pendular::measure {
namespace {

constexpr double kR = 0.5e-3;  // [m]
constexpr double kDensity = 2000.0;

double sphereMass() { return kDensity * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR; }

/// Two spheres in a box of H = 10 d_p: one moving and spinning, one at rest.
core::Particles twoSpheres() {
    core::Particles p;
    p.add(0, Vec3(1e-3, 2e-3, 3e-3), kR, kDensity);
    p.add(1, Vec3(4e-3, 5e-3, 6e-3), kR, kDensity);
    p.velocity()[0] = Vec3(1.0, -2.0, 0.5);
    p.angularVelocity()[0] = Vec3(0.0, 100.0, -200.0);
    p.velocity()[1] = Vec3(-0.5, 0.0, 0.25);
    return p;
}

TEST(Diagnostics, KineticEnergyCountsTranslationAndRotation) {
    const core::Particles p = twoSpheres();
    const double m = sphereMass(), inertia = 0.4 * m * kR * kR;
    const double expect =
        0.5 * m * (1.0 + 4.0 + 0.25) + 0.5 * inertia * (1e4 + 4e4) + 0.5 * m * (0.25 + 0.0625);
    EXPECT_NEAR(Diagnostics::kineticEnergy(p), expect, 1e-14 * expect);
}

TEST(Diagnostics, LinearAndAngularMomentum) {
    const core::Particles p = twoSpheres();
    const double m = sphereMass(), inertia = 0.4 * m * kR * kR;
    const Vec3 momentum = m * Vec3(0.5, -2.0, 0.75);
    EXPECT_LT((Diagnostics::momentum(p) - momentum).norm(), 1e-14 * momentum.norm());
    const Vec3 l = Vec3(1e-3, 2e-3, 3e-3).cross(m * Vec3(1.0, -2.0, 0.5)) +
                   inertia * Vec3(0.0, 100.0, -200.0) +
                   Vec3(4e-3, 5e-3, 6e-3).cross(m * Vec3(-0.5, 0.0, 0.25));
    EXPECT_LT((Diagnostics::angularMomentum(p) - l).norm(), 1e-13 * l.norm());
}

TEST(Diagnostics, ElasticEnergyOfTheTouchingListedPairs) {
    // Pair (0, 1) overlaps by 2e-5 across the periodic x boundary, pair (2, 3) is listed but
    // 1e-5 apart; springs on both: only the touching pair counts.
    const double h = 10e-3;
    core::Particles p;
    p.add(0, Vec3(0.2e-3, 5e-3, 5e-3), kR, kDensity);
    p.add(1, Vec3(h - 0.78e-3, 5e-3, 5e-3), kR, kDensity);
    p.add(2, Vec3(3e-3, 2e-3, 2e-3), kR, kDensity);
    p.add(3, Vec3(3e-3, 3.01e-3, 2e-3), kR, kDensity);
    const core::LeesEdwardsBox box(h, 0.0);
    neighbour::VerletList list(0.2e-3);
    list.build(p, box, 0.0, 0.0);
    ASSERT_EQ(list.pairCount(), 2u);
    for (auto& hk : list.history()) hk.springT = Vec3(0.0, 1e-6, -2e-6);
    const contact::LinearSpringDashpot model({500.0, 0.9, 0.5, 0.3});
    const double delta = 2.0 * kR - (0.2e-3 + 0.78e-3);
    const double expect = 0.5 * 500.0 * delta * delta + 0.5 * model.kt() * 5e-12;
    EXPECT_NEAR(Diagnostics::elasticEnergy(p, box, list, model), expect, 1e-9 * expect);
    EXPECT_EQ(model.kt(), 250.0);
}

}  // namespace
}  // namespace pendular::measure
