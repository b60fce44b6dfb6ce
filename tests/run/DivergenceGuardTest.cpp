// Tests of DivergenceGuard: what it takes for a diverged state, and what it must not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "contact/LinearSpringDashpot.hpp"
#include "io/Diverged.hpp"
#include "run/DivergenceGuard.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::run {
namespace {

using ::testing::HasSubstr;

constexpr double d = 1e-3, dt = 1e-4, skin = 0.2 * d;

// Two spheres 0.3 d apart (surfaces), the first approaching at `step` diameters per step, in a
// sheared box (the mean flow u(y) = γ (y − H/2) is zero on the box's mid-plane, where they are).
solver::DemSolver approaching(double step) {
    core::Particles p;
    const double h = 10.0 * d;
    p.add(0, Vec3(0.5 * h - 1.15 * d, 0.5 * h, 0.5 * h), 0.5 * d, 1000.0);
    p.add(1, Vec3(0.5 * h + 0.15 * d, 0.5 * h, 0.5 * h), 0.5 * d, 1000.0);
    p.velocity()[0] = Vec3(step * d / dt, 0.0, 0.0);
    const contact::LinearSpringDashpot contact(
        {.kn = 1.0, .restitution = 1.0, .stiffnessRatio = 1.0, .friction = 0.0});
    return solver::DemSolver(std::move(p), core::LeesEdwardsBox(h, 1.0), contact,
                             {.timeStep = dt, .skin = skin, .sortInterval = 0});
}

TEST(DivergenceGuard, AStepLongerThanTheSkinLosesNoContactAndIsNoSign) {
    // Half a diameter in one step, 2.5 skins: after it the spheres overlap by 0.2 d, and the
    // list, tested and rebuilt after the drift, has their pair before the step's forces.
    solver::DemSolver dem = approaching(0.5);
    dem.step();
    const Vec3 f = dem.particles().force()[0];
    EXPECT_LT(f.x(), 0.0) << "the contact of the step was missed";
    const DivergenceGuard guard(d, "the contact keys");
    EXPECT_NO_THROW(guard.check(dem));
}

TEST(DivergenceGuard, AStepLongerThanTheSmallestDiameterIsDivergence) {
    solver::DemSolver dem = approaching(1.5);
    dem.step();
    const DivergenceGuard guard(d, "the contact keys");
    try {
        guard.check(dem);
        ADD_FAILURE() << "no divergence seen";
    } catch (const io::Diverged& e) {
        EXPECT_THAT(e.what(), HasSubstr("particle 0 moved"));
        EXPECT_THAT(e.what(), HasSubstr("more than the smallest diameter (0.001 m)"));
        EXPECT_THAT(e.what(), HasSubstr("likely cause: the contact keys"));
    }
}

}  // namespace
}  // namespace pendular::run
