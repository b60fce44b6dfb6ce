// Tests of ParticleParameters: the derived coefficients and the bounds beyond single ranges.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "contact/ContactParameters.hpp"
#include "io/CaseDictionary.hpp"
#include "io/InputError.hpp"
#include "run/ParticleParameters.hpp"

namespace pendular::run {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const std::vector<std::string>& overrides,
                    ParticleParameters::Stiffness stiffness, long steps) {
    try {
        const auto dict = io::CaseDictionary::fromOverrides(overrides);
        ParticleParameters::read(dict, stiffness, steps, 1.0);
    } catch (const io::InputError& e) {
        return e.what();
    }
    return "";
}

// η_n Δt/m_eff = β π/(N_tc sqrt(1 − β²/4)) agrees with the coefficients the parameters derive.
TEST(ParticleParametersTest, DampingPerStepFromTheDerivedCoefficients) {
    for (const double e : {0.9, 0.5, 0.2}) {
        for (const long n : {50L, 64L, 200L}) {
            const auto dict = io::CaseDictionary::fromOverrides(
                {"shear.gammaStar=0.01", "contact.restitution=" + std::to_string(e),
                 "run.stepsPerContactTime=" + std::to_string(n)});
            const auto p =
                ParticleParameters::read(dict, ParticleParameters::Stiffness::fromGammaStar, 50);
            EXPECT_NEAR(ParticleParameters::dampingPerStep(e, n),
                        p.etan * p.timeStep / p.effectiveMass(), 1e-12)
                << e << " " << n;
        }
    }
}

TEST(ParticleParametersTest, UnresolvedRestitutionIsRefusedWithTheBounds) {
    // e_n = 1e-5 at N_tc = 64: η_n Δt/m_eff ≈ 0.36.
    const auto message = errorOf({"contact.restitution=1e-5", "contact.stiffness=1000"},
                                 ParticleParameters::Stiffness::fromStiffnessOrModulus, 64);
    EXPECT_THAT(message, HasSubstr("--set: contact.restitution = 1e-05 is not resolved"));
    EXPECT_THAT(message, HasSubstr("run.stepsPerContactTime = 64"));
    EXPECT_THAT(message, HasSubstr("e_n >= 0.0408 at this N_tc, or N_tc >= 231"));
    // The smallest resolved e_n at N_tc = 50 is accepted, a little less is not.
    const double c = ParticleParameters::maxDampingPerStep * 50.0 / std::acos(-1.0);
    const double beta2 = c * c / (1.0 + 0.25 * c * c);
    const double eMin = std::exp(-std::acos(-1.0) / std::sqrt(4.0 / beta2 - 1.0));
    EXPECT_NEAR(ParticleParameters::dampingPerStep(eMin, 50), ParticleParameters::maxDampingPerStep,
                1e-9);
    EXPECT_EQ(
        errorOf({"shear.gammaStar=0.01", "contact.restitution=" + std::to_string(eMin * 1.001)},
                ParticleParameters::Stiffness::fromGammaStar, 50),
        "");
    EXPECT_THAT(
        errorOf({"shear.gammaStar=0.01", "contact.restitution=" + std::to_string(eMin * 0.99)},
                ParticleParameters::Stiffness::fromGammaStar, 50),
        HasSubstr("not resolved"));
    // A tiny e_n (1e-300 once ran with all-zero results; it is now refused by its magnitude) is
    // refused as unresolved.
    EXPECT_THAT(errorOf({"shear.gammaStar=0.01", "contact.restitution=1e-100"},
                        ParticleParameters::Stiffness::fromGammaStar, 50),
                HasSubstr("not resolved"));
}

TEST(ParticleParametersTest, GammaStarBeyondTheContactModelIsRefused) {
    EXPECT_EQ(errorOf({"shear.gammaStar=10", "run.stepsPerContactTime=400"},
                      ParticleParameters::Stiffness::fromGammaStar, 50),
              "");
    const auto message =
        errorOf({"shear.gammaStar=1e10"}, ParticleParameters::Stiffness::fromGammaStar, 50);
    EXPECT_THAT(message, HasSubstr("shear.gammaStar = 1e+10 is beyond"));
    EXPECT_THAT(message, HasSubstr("gamma* <= 10"));
}

TEST(ParticleParametersTest, StiffnessAndYoungsModulusTogetherAreRefused) {
    const auto message = errorOf({"contact.stiffness=1000", "contact.youngsModulus=5e6"},
                                 ParticleParameters::Stiffness::fromStiffnessOrModulus, 64);
    EXPECT_THAT(message, HasSubstr("contact.youngsModulus"));
    EXPECT_THAT(message, HasSubstr("contact.stiffness"));
    EXPECT_EQ(errorOf({"contact.stiffness=1000"},
                      ParticleParameters::Stiffness::fromStiffnessOrModulus, 64),
              "");
}

TEST(ParticleParametersTest, DefaultsAreRecordedAsUsed) {
    const auto dict = io::CaseDictionary::fromOverrides({"shear.gammaStar=0.01"});
    ParticleParameters::read(dict, ParticleParameters::Stiffness::fromGammaStar, 50);
    const auto& used = dict.usedValues();
    ASSERT_TRUE(used.count("contact.restitution"));
    EXPECT_EQ(used.at("contact.restitution").value, "0.9");
    EXPECT_EQ(used.at("contact.restitution").origin, "default");
    EXPECT_EQ(used.at("shear.gammaStar").origin, "--set");
    EXPECT_EQ(used.at("run.stepsPerContactTime").value, "50");
}

// A polydisperse bed steps at t_c/N_tc of its two smallest spheres (docs/physics.md §15): k_n is
// one for all pairs, t_c ∝ √m_eff; that pair then has N_tc steps and η_n Δt/m_eff of Eq. 10.
TEST(ParticleParametersTest, SmallestSpheresSetTheTimeStep) {
    const auto dict = io::CaseDictionary::fromOverrides({"shear.gammaStar=0.01"});
    auto p = ParticleParameters::read(dict, ParticleParameters::Stiffness::fromGammaStar, 50);
    const auto equal = p;
    p.resolveSmallestSpheres(p.diameter);  // no smaller sphere: nothing changes
    EXPECT_EQ(p.timeStep, equal.timeStep);
    EXPECT_EQ(p.shortestContactTime, p.contactTime);
    p.resolveSmallestSpheres(0.5 * p.diameter);
    EXPECT_NEAR(p.shortestContactTime, p.contactTime * std::pow(0.5, 1.5), 1e-15);
    EXPECT_NEAR(p.timeStep, p.shortestContactTime / 50.0, 1e-18);
    EXPECT_EQ(p.contactTime, equal.contactTime);  // reported for the d_p pair
    const double meff = 0.5 * p.mass() / 8.0;
    const double eta = contact::ContactParameters::normalDamping(meff, p.kn, p.restitution);
    EXPECT_NEAR(eta * p.timeStep / meff, ParticleParameters::dampingPerStep(p.restitution, 50),
                1e-12);
    // Hertz at v_char: t_c ∝ (m_eff²/R*)^{1/5} ∝ d.
    const auto hertzDict =
        io::CaseDictionary::fromOverrides({"shear.gammaStar=0.01", "contact.model=hertzMindlin"});
    auto h = ParticleParameters::read(hertzDict, ParticleParameters::Stiffness::fromGammaStar, 50);
    h.resolveSmallestSpheres(0.5 * h.diameter);
    EXPECT_NEAR(h.shortestContactTime, 0.5 * h.contactTime, 1e-12 * h.contactTime);
    EXPECT_NEAR(h.timeStep, h.shortestContactTime / 50.0, 1e-18);
}

}  // namespace
}  // namespace pendular::run
