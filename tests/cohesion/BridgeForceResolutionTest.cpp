// BridgeForceResolution against the force laws themselves: its viscous bound is the largest
// dashpot of the Pitois kernel, its capillary scale the contact force of a small bridge.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cohesion/BridgeForceResolution.hpp"
#include "cohesion/PitoisViscous.hpp"
#include "cohesion/RabinovichCapillary.hpp"
#include "cohesion/WillettCapillary.hpp"

namespace pendular::cohesion {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double d = 1e-3, rho = 1000.0, dt = 3.2e-5;

TEST(BridgeForceResolution, TheViscousBoundIsTheLargestDashpotOfThePitoisForce) {
    const double mu = 0.01, cmin = 1e-3;
    const PitoisViscous law({.viscosity = mu, .minSeparation = cmin});
    const double r = 0.5 * d, meff = rho * pi * d * d * d / 12.0;
    const double bridge = 1e3 * r * r * r;  // X → 1
    double largest = 0.0;
    for (double s = -0.1 * r; s < 0.1 * r; s += 1e-4 * r) {
        const double c = -law.force(s, 1.0, bridge, r, r);  // the dashpot at v_n = 1 m/s
        largest = std::max(largest, c * dt / meff);
    }
    const double bound = BridgeForceResolution::viscousPerStep(mu, cmin, rho, d, dt);
    EXPECT_LE(largest, bound * (1.0 + 1e-12));
    EXPECT_GT(largest, bound * (1.0 - 1e-3));
    // 9 μ Δt/(c_min ρ d²): 2.88 at this case, the shear case of issue 23 that diverged.
    EXPECT_NEAR(bound, 2.88, 1e-12);
    // A pair of smaller spheres is worse by (d/d_small)².
    EXPECT_NEAR(BridgeForceResolution::viscousPerStep(mu, cmin, rho, 0.5 * d, dt), 4.0 * bound,
                1e-12);
}

TEST(BridgeForceResolution, TheCapillaryBoundIsTheContactForceOverTheSpring) {
    const double sigma = 0.01, kn = 1.0, r = 0.5 * d;
    const double overlap = BridgeForceResolution::capillaryOverlap(sigma, r, kn, d);
    EXPECT_NEAR(overlap, pi * sigma / kn, 1e-15);  // F_cap/(k_n d) = π σ/k_n
    // The laws' contact force of a small bridge at θ = 0 is F_cap = 2π σ r_eff.
    const double small = 1e-4 * r * r * r;
    const WillettCapillary willett({sigma, 0.0});
    const RabinovichCapillary rabinovich({sigma, 0.0});
    EXPECT_NEAR(willett.force(0.0, small, r, r) / (kn * d), overlap, 0.05 * overlap);
    EXPECT_NEAR(rabinovich.force(0.0, small, r, r) / (kn * d), overlap, 0.05 * overlap);
}

}  // namespace
}  // namespace pendular::cohesion
