// A third contact law that only the tests know (ConstantDashpot): it passes the ContactLaw
// concept, is registered by one row of its own ContactLaws list, and runs through the solver's
// pair loop (solver::BasicDemSolver over that list), where two head-on collisions give the
// restitution and contact time of its closed form, not those of the registered laws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "contact/ConstantDashpot.hpp"
#include "contact/ContactModelRegistry.hpp"
#include "core/ModelRegistry.hpp"
#include "solver/ContactBatchImpl.hpp"
#include "solver/DemSolverImpl.hpp"
#include "support/MapDictionary.hpp"

namespace pendular::contact {
namespace {

using test::ConstantDashpot;
using transfer::test::MapDictionary;

/// The registered laws and the third one: its registry row.
using ThreeLaws = ContactLaws<LinearSpringDashpot, HertzMindlin, ConstantDashpot>;
static_assert(ContactLaw<ConstantDashpot>);
static_assert(!ContactLaw<ConstantDashpot::Kernel>);  // a kernel alone is not a law
static_assert(everyContactLaw<ThreeLaws>);

struct ThreeLawsKind {
    using Model = ThreeLaws;
    using Context = ContactContext;
    static constexpr bool optional = false;
    static constexpr std::string_view name = "contact";
    static constexpr std::string_view modelKey = "contact.model";
    static constexpr std::string_view keys[] = {"contact.model", "contact.stiffnessRatio",
                                                "contact.normalDamping"};
};
using ThreeLawsRegistry = core::ModelRegistry<ThreeLawsKind>;

constexpr double kR = 0.5e-3;        // radius of the small sphere [m]
constexpr double kDensity = 1000.0;  // [kg/m³]
constexpr double kKn = 400.0;        // [N/m]
constexpr double kEtan = 4.0e-3;     // [kg/s]: e = 0.54 for the equal pair

double massOf(double r) { return kDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

ContactContext context() {
    return {.diameter = 2.0 * kR,
            .effectiveMass = 0.5 * massOf(kR),
            .restitution = 0.9,
            .friction = 0.1,
            .poissonRatio = 0.3,
            .characteristicVelocity = 1.0,
            .kn = kKn,
            .youngsModulus = 0.0};
}

ThreeLaws registered() {
    const MapDictionary d{{"contact.model", "constantDashpot"},
                          {"contact.normalDamping", std::to_string(kEtan)}};
    return ThreeLawsRegistry::create(d, context());
}

TEST(ThirdContactLaw, IsRegisteredByItsRow) {
    EXPECT_EQ(ThreeLawsRegistry::names(),
              (std::vector<std::string>{"linearSpringDashpot", "hertzMindlin", "constantDashpot"}));
    const ThreeLaws model = registered();
    EXPECT_EQ(ThreeLawsRegistry::nameOf(model), "constantDashpot");
    // What the runs ask of a law, through std::visit.
    const double m = context().effectiveMass;
    const double omega = std::sqrt(kKn / m - kEtan * kEtan / (4.0 * m * m));
    EXPECT_NEAR(contactTimeOf(model, context(), 1.0), std::numbers::pi / omega,
                1e-12 * std::numbers::pi / omega);
    const auto entries =
        std::visit([](const auto& l) { return l.summaryEntries(context()); }, model);
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].text, "constantDashpot");
    EXPECT_EQ(entries[1].value, std::stod(std::to_string(kEtan)));
}

/// A head-on collision of spheres of radii kR and r1 at 1 m/s through the solver, with the law
/// as the registry built it; returns the measured restitution and contact time.
struct Measured {
    double restitution, duration, meff;
};

Measured collide(const ThreeLaws& model, double r1, double dt) {
    const double h = 40.0 * kR;
    const double v = 1.0;
    const Vec3 centre(0.5 * h, 0.5 * h, 0.5 * h);
    core::Particles p;
    p.add(0, centre - Vec3(kR + r1 + 10.37 * dt * v, 0, 0), kR, kDensity);
    p.add(1, centre, r1, kDensity);
    p.velocity()[0] = Vec3(v, 0.0, 0.0);
    solver::BasicDemSolver<ThreeLaws> s(
        std::move(p), core::LeesEdwardsBox(h, 0.0), model,
        solver::DemSettings{.timeStep = dt, .skin = 0.2 * kR, .minParticlesPerThread = 1});
    auto at = [&](std::int64_t id) {
        const auto& ids = s.particles().id();
        return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
    };
    auto overlap = [&] {
        const auto& x = s.particles().position();
        return kR + r1 - (x[at(0)] - x[at(1)]).norm();
    };
    double previous = overlap(), tStart = -1.0, tEnd = -1.0;
    for (int n = 0; n < 100000 && tEnd < 0.0; ++n) {
        s.step();
        const double now = overlap();
        const double t = s.time();
        if (tStart < 0.0 && now > 0.0) tStart = t - dt * now / (now - previous);
        if (tStart >= 0.0 && previous > 0.0 && now <= 0.0)
            tEnd = t - dt + dt * previous / (previous - now);
        previous = now;
    }
    s.step();
    const auto& u = s.particles().velocity();
    const double m0 = massOf(kR), m1 = massOf(r1);
    return {.restitution = -(u[at(0)].x() - u[at(1)].x()) / v,
            .duration = tEnd - tStart,
            .meff = m0 * m1 / (m0 + m1)};
}

TEST(ThirdContactLaw, RunsThroughTheSolverWithItsOwnRestitution) {
    const ThreeLaws model = registered();
    const auto& law = std::get<ConstantDashpot>(model);
    const double dt = contactTimeOf(model, context(), 1.0) / 64.0;
    // The equal pair, and a pair twice as large in one sphere: m_eff 16/9 times larger, so the
    // same dashpot damps it less (LinearSpringDashpot would give both the same e_n).
    const Measured equal = collide(model, kR, dt);
    const Measured unequal = collide(model, 2.0 * kR, dt);
    for (const Measured& m : {equal, unequal}) {
        const CollisionTheory theory = law.collision(context(), m.meff, 1.0);
        std::printf(
            "[ info     ] m_eff %.4g kg: restitution %.6f (theory %.6f), contact time "
            "%.6g s (theory %.6g s)\n",
            m.meff, m.restitution, theory.restitution, m.duration, theory.duration);
        // 1 %, as the head-on collisions of the registered laws (tests/solver): the error of
        // the discrete contact, 0.1 % to 0.6 % here at 64 to 84 steps per contact.
        EXPECT_NEAR(m.restitution / theory.restitution, 1.0, 1e-2);
        EXPECT_NEAR(m.duration / theory.duration, 1.0, 1e-2);
    }
    // The two closed forms differ far beyond that (0.535 and 0.628).
    EXPECT_GT(law.collision(context(), unequal.meff, 1.0).restitution -
                  law.collision(context(), equal.meff, 1.0).restitution,
              0.05);
    EXPECT_GT(unequal.restitution - equal.restitution, 0.05);
}

}  // namespace
}  // namespace pendular::contact
