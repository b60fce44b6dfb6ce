// Tests of the flux, coordination and profile measurements (Eqs. 29–33).
#include <gtest/gtest.h>

#include <utility>

#include "measure/TransportMeasurement.hpp"

using namespace pendular;

namespace {
// Three spheres stacked along y, touching; a fourth far away.
struct Stack {
    core::Particles p;
    core::LeesEdwardsBox box{10.0, 0.0};
    neighbour::VerletList list{0.1};
    Stack() {
        p.add(0, Vec3(5, 3.0, 5), 0.5, 1.0);
        p.add(1, Vec3(5, 3.99, 5), 0.5, 1.0);
        p.add(2, Vec3(5, 4.98, 5), 0.5, 1.0);
        p.add(3, Vec3(1, 8.5, 1), 0.5, 1.0);
        list.build(p, box, 0.0, 0.0);
        for (auto& h : list.history()) h.touched = true;
    }
};
}  // namespace

TEST(TransportMeasurement, ConductiveFluxOfOnePair) {
    Stack s;
    const measure::AveragingRegion region{0.0, 10.0, 1000.0};
    ASSERT_EQ(s.list.pairCount(), 2u);
    // Pair (0,1): Q_0 = +q (into the lower particle), Q_1 = −q: liquid flows down,
    // q_y = (1/V) ½ (q − (−q)) (y_0 − y_1) = −q Δy / V.
    const double q = 2.0;
    const auto flux = measure::TransportMeasurement::conductiveFlux(
        s.p, s.box, s.list, region, [&](std::size_t k) {
            return s.list.neighbours()[k] == 1 && s.list.offsets()[1] > k
                       ? std::pair<double, double>{q, -q}
                       : std::pair<double, double>{0.0, 0.0};
        });
    EXPECT_NEAR(flux.y(), -q * 0.99 / 1000.0, 1e-15);
    EXPECT_NEAR(flux.x(), 0.0, 1e-15);
}

TEST(TransportMeasurement, RegionSelectsPairsByMidpoint) {
    Stack s;
    // Midpoints at y = 3.495 and 4.485; only the second lies in [4, 6).
    const measure::AveragingRegion region{4.0, 6.0, 200.0};
    const auto z = measure::TransportMeasurement::coordination(s.p, s.box, s.list, region);
    EXPECT_EQ(z.particles, 1u);  // only particle 2 (y = 4.98) has its centre in the slab
    EXPECT_DOUBLE_EQ(z.contacts, 2.0);
    EXPECT_DOUBLE_EQ(z.bridges, 0.0);
}

TEST(TransportMeasurement, ConvectiveFluxAndProfileSlope) {
    core::Particles p;
    for (int k = 0; k < 10; ++k) {
        p.add(k, Vec3(0.5, k + 0.5, 0.5), 0.4, 1.0);
        p.velocity()[k] = Vec3(0, 0.1 * k, 0);
        p.liquid()[k] = 2.0 * (k + 0.5);  // L(y) = 2 y
    }
    const measure::AveragingRegion region{1.0, 9.0, 8.0};
    const auto q = measure::TransportMeasurement::convectiveFlux(p, p.liquid(), region);
    double expected = 0.0;
    for (int k = 1; k < 9; ++k) expected += 2.0 * (k + 0.5) * 0.1 * k;
    EXPECT_NEAR(q.y(), expected / 8.0, 1e-12);
    const auto pr = measure::TransportMeasurement::profile(p, p.liquid(), 10.0, 10, region);
    EXPECT_NEAR(pr.slope, 2.0, 1e-12);
    EXPECT_NEAR(pr.mean[3], 7.0, 1e-12);
}
