// Tests of the stress tensor (Eq. 27): contact virial and kinetic part with fluctuating velocity.
#include <gtest/gtest.h>

#include "measure/StressTensor.hpp"

using namespace pendular;

TEST(StressTensor, KineticPartUsesFluctuationAboutTheShearFlow) {
    core::Particles p;
    const double h = 10.0, gamma = 2.0;
    core::LeesEdwardsBox box(h, gamma);
    p.add(0, Vec3(1, 2, 3), 0.5, 1000.0);
    p.add(1, Vec3(4, 7, 5), 0.5, 1000.0);
    // Particle 0 moves exactly with the flow; particle 1 has a fluctuation (0.1, −0.2, 0.3).
    p.velocity()[0] = Vec3(box.meanVelocity(2.0), 0, 0);
    p.velocity()[1] = Vec3(box.meanVelocity(7.0) + 0.1, -0.2, 0.3);
    const auto s = measure::StressTensor::compute(p, box, Mat3::Zero());
    const Vec3 vf(0.1, -0.2, 0.3);
    const Mat3 expected = p.mass()[1] * vf * vf.transpose() / box.volume();
    EXPECT_TRUE(s.kinetic.isApprox(expected, 1e-12));
    EXPECT_NEAR(s.granularTemperature, vf.squaredNorm() / 6.0, 1e-15);
    EXPECT_EQ(s.contactPressure(), 0.0);
}

TEST(StressTensor, ContactPressureOfACompressedPair) {
    // Two spheres pushed together along x with force F: virial r_ij ⊗ f_ij = (−d)(−F) > 0 on xx.
    core::Particles p;
    core::LeesEdwardsBox box(10.0, 0.0);
    const double d = 0.9, f = 3.0;
    Mat3 virial = Mat3::Zero();
    virial(0, 0) = d * f;  // r_ij = +d e_x, f on i = +F e_x (repulsive)
    const auto s = measure::StressTensor::compute(p, box, virial);
    EXPECT_NEAR(s.contactPressure(), d * f / 3.0 / 1000.0, 1e-15);
    EXPECT_GT(s.contactPressure(), 0.0);
}
