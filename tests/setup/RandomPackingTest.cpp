// Tests of setup::RandomPacking: exact volume fraction, equal radii, overlap bound, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "setup/RandomPacking.hpp"

namespace pendular::setup {
namespace {

constexpr double diameter = 1e-3;  // d_p [m]
constexpr double density = 1000.0;

RandomPackingSettings settingsFor(double phi, double boxInDiameters = 15.0,
                                  std::uint64_t seed = 1) {
    RandomPackingSettings s{.volumeFraction = phi, .diameter = diameter, .density = density};
    s.boxLengthInDiameters = boxInDiameters;
    s.seed = seed;
    return s;
}

/// One packing per φ at the default box, shared by the tests (each costs up to ~2 s).
const RandomPackingResult& packing(double phi) {
    static std::map<double, RandomPackingResult> cache;
    auto it = cache.find(phi);
    if (it == cache.end()) it = cache.emplace(phi, RandomPacking::generate(settingsFor(phi))).first;
    return it->second;
}

/// Largest overlap over all pairs, by an O(N²) loop with its own minimum image (independent of
/// core::LeesEdwardsBox and the Verlet list).
double bruteForceMaxOverlap(const core::Particles& p, double h) {
    const auto& x = p.position();
    const auto& r = p.radius();
    double worst = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            double d2 = 0.0;
            for (int k = 0; k < 3; ++k) {
                double dk = x[i][k] - x[j][k];
                dk -= h * std::round(dk / h);
                d2 += dk * dk;
            }
            worst = std::max(worst, r[i] + r[j] - std::sqrt(d2));
        }
    }
    return worst;
}

class RandomPackingAtPhi : public ::testing::TestWithParam<double> {};

TEST_P(RandomPackingAtPhi, VolumeFractionIsExact) {
    const double phi = GetParam();
    const auto& res = packing(phi);
    const double h = res.boxLength;
    const double fromRadii = res.particles.solidVolume() / (h * h * h);
    EXPECT_NEAR(fromRadii / phi, 1.0, 1e-12);
    EXPECT_NEAR(res.volumeFraction / phi, 1.0, 1e-12);
    const double n = static_cast<double>(res.particles.size());
    EXPECT_NEAR(n * std::numbers::pi / 6.0 * diameter * diameter * diameter / (h * h * h) / phi,
                1.0, 1e-12);
    // N from the nominal box H0 = 15 d; H moves only by the rounding of N.
    EXPECT_EQ(n, std::round(phi * 15.0 * 15.0 * 15.0 / (std::numbers::pi / 6.0)));
    EXPECT_NEAR(h / diameter, 15.0, 15.0 / (3.0 * n));
}

TEST_P(RandomPackingAtPhi, AllRadiiAreHalfTheDiameter) {
    const auto& p = packing(GetParam()).particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_EQ(p.radius()[i], 0.5 * diameter) << "particle " << i;
        ASSERT_EQ(p.density()[i], density);
    }
    EXPECT_EQ(p.maxRadius(), p.minRadius());
}

TEST_P(RandomPackingAtPhi, LargestOverlapIsBelowTheBound) {
    const auto& res = packing(GetParam());
    const double worst = bruteForceMaxOverlap(res.particles, res.boxLength);
    EXPECT_LT(worst, 0.05 * diameter);
    // The reported value is the same quantity (up to the scaling from units of d).
    EXPECT_NEAR(res.maxOverlap, std::max(worst, 0.0), 1e-12 * diameter);
    EXPECT_GT(res.iterations, 0);
}

TEST_P(RandomPackingAtPhi, ParticlesAreInsideTheBoxAtRestWithIdsInOrder) {
    const auto& res = packing(GetParam());
    const auto& p = res.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_EQ(p.id()[i], static_cast<std::int64_t>(i));
        for (int k = 0; k < 3; ++k) {
            ASSERT_GE(p.position()[i][k], 0.0);
            ASSERT_LT(p.position()[i][k], res.boxLength);
        }
        ASSERT_TRUE(p.velocity()[i].isZero(0.0));
        ASSERT_TRUE(p.angularVelocity()[i].isZero(0.0));
    }
}

TEST_P(RandomPackingAtPhi, SameSeedGivesTheSamePacking) {
    // A smaller box keeps the test quick; the algorithm is the same.
    const auto s = settingsFor(GetParam(), 8.0, 42);
    const auto a = RandomPacking::generate(s);
    const auto b = RandomPacking::generate(s);
    ASSERT_EQ(a.particles.size(), b.particles.size());
    EXPECT_EQ(a.boxLength, b.boxLength);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.maxOverlap, b.maxOverlap);
    for (std::size_t i = 0; i < a.particles.size(); ++i)
        ASSERT_EQ(a.particles.position()[i], b.particles.position()[i]) << "particle " << i;
    EXPECT_LT(bruteForceMaxOverlap(a.particles, a.boxLength), 0.05 * diameter);

    auto other = s;
    other.seed = 43;
    const auto c = RandomPacking::generate(other);
    EXPECT_NE(a.particles.position()[0], c.particles.position()[0]);
}

INSTANTIATE_TEST_SUITE_P(TargetVolumeFractions, RandomPackingAtPhi,
                         ::testing::Values(0.30, 0.50, 0.64));

TEST(RandomPacking, RefusesVolumeFractionsOutsideTheRange) {
    for (double phi : {0.0, -0.1, 0.7, 0.75, std::numeric_limits<double>::quiet_NaN()})
        EXPECT_THROW(RandomPacking::generate(settingsFor(phi)), std::invalid_argument) << phi;
}

TEST(RandomPacking, RefusesInvalidSettings) {
    auto s = settingsFor(0.3, 8.0);
    s.diameter = 0.0;
    EXPECT_THROW(RandomPacking::generate(s), std::invalid_argument);
    s = settingsFor(0.3, 8.0);
    s.density = -1.0;
    EXPECT_THROW(RandomPacking::generate(s), std::invalid_argument);
    s = settingsFor(0.3, 2.0);
    EXPECT_THROW(RandomPacking::generate(s), std::invalid_argument);
    s = settingsFor(0.3, 8.0);
    s.maxOverlapFraction = 0.0;
    EXPECT_THROW(RandomPacking::generate(s), std::invalid_argument);
}

TEST(RandomPacking, ThrowsWhenTheOverlapBoundCannotBeMet) {
    // Far above jamming the overlaps of a balanced packing are a few per cent of d.
    auto s = settingsFor(0.69, 6.0);
    s.maxOverlapFraction = 0.01;
    EXPECT_THROW(RandomPacking::generate(s), std::runtime_error);
}

TEST(RandomPacking, DilutePackingHasNoSignificantOverlap) {
    const auto res = RandomPacking::generate(settingsFor(0.05, 10.0));
    EXPECT_LT(bruteForceMaxOverlap(res.particles, res.boxLength), 1e-4 * diameter);
    EXPECT_NEAR(res.particles.solidVolume() / std::pow(res.boxLength, 3) / 0.05, 1.0, 1e-12);
}

}  // namespace
}  // namespace pendular::setup
