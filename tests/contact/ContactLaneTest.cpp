// Tests of contact::ContactLane: the pair geometry in components (normal and overlap, Eq. 1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "contact/ContactLane.hpp"

namespace pendular::contact {
namespace {

TEST(ContactLane, GeometryIsTheUnitNormalFromJToIAndTheOverlap) {
    // d = (3, 4, 12) * 1e-5: |d| = 13e-5 exactly representable in the ratios n = d/13e-5.
    const double dx = 3e-5, dy = 4e-5, dz = 12e-5;
    const ContactLane::Geometry g =
        ContactLane::geometry(dx, dy, dz, dx * dx + dy * dy + dz * dz, 1.4e-4);
    EXPECT_NEAR(g.nx, 3.0 / 13.0, 1e-16);
    EXPECT_NEAR(g.ny, 4.0 / 13.0, 1e-16);
    EXPECT_NEAR(g.nz, 12.0 / 13.0, 1e-16);
    EXPECT_NEAR(g.overlap, 1.4e-4 - 1.3e-4, 1e-20);
}

TEST(ContactLane, GeometryOfRandomPairs) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1e-3, 1e-3);
    for (int k = 0; k < 1000; ++k) {
        const double dx = u(rng), dy = u(rng), dz = u(rng);
        const double r2 = dx * dx + dy * dy + dz * dz, sum = 1e-3;
        const ContactLane::Geometry g = ContactLane::geometry(dx, dy, dz, r2, sum);
        const double dist = std::sqrt(r2);
        ASSERT_NEAR(std::hypot(g.nx, g.ny, g.nz), 1.0, 1e-15);
        ASSERT_EQ(g.overlap, sum - dist);
        ASSERT_EQ(g.nx, dx / dist);  // the operations of ContactGeometry as the tests build it
        ASSERT_EQ(g.ny, dy / dist);
        ASSERT_EQ(g.nz, dz / dist);
    }
}

}  // namespace
}  // namespace pendular::contact
