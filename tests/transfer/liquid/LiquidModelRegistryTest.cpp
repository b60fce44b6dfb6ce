// The liquid model registry: every name constructs, coefficients come from the case keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "support/MapDictionary.hpp"
#include "transfer/liquid/LiquidModelRegistry.hpp"

namespace pendular::transfer {
namespace {

using test::MapDictionary;

const LiquidContext sheared{10.0, 1e-3, 0.5e-3};
const LiquidContext staticBed{0.0, 1e-3, 0.5e-3};

TEST(LiquidModelRegistry, ListsEveryModel) {
    EXPECT_EQ(LiquidModelRegistry::names(),
              (std::vector<std::string>{"none", "A", "B1", "B2", "C"}));
}

TEST(LiquidModelRegistry, EveryNameConstructs) {
    for (const auto& name : LiquidModelRegistry::names()) {
        MapDictionary d{
            {"liquid.model", name}, {"liquid.epsilon", "1e-3"}, {"liquid.Gamma", "0.1"}};
        const LiquidModel m = LiquidModelRegistry::create(d, sheared);
        EXPECT_EQ(LiquidModelRegistry::nameOf(m), name);
    }
}

TEST(LiquidModelRegistry, DefaultIsNone) {
    MapDictionary d;
    EXPECT_TRUE(std::holds_alternative<NoLiquid>(LiquidModelRegistry::create(d, sheared)));
}

TEST(LiquidModelRegistry, UnknownNameIsRejectedWithTheValidNames) {
    MapDictionary d{{"liquid.model", "D"}};
    try {
        LiquidModelRegistry::create(d, sheared);
        FAIL() << "accepted an unknown model";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        for (const auto& name : LiquidModelRegistry::names())
            EXPECT_NE(what.find(name), std::string::npos) << what;
        EXPECT_NE(what.find("liquid.model"), std::string::npos) << what;
    }
    EXPECT_THROW(LiquidModelRegistry::create("D", d, sheared), std::invalid_argument);
}

TEST(LiquidModelRegistry, DerivesCoefficientsFromGammaAndEpsilon) {
    const double lp0 = 0.5 * std::numbers::pi * 1e-3 * 1e-9;  // (π/2) ε d_p³ (Eq. 37)
    MapDictionary d{{"liquid.model", "A"}, {"liquid.epsilon", "1e-3"}, {"liquid.Gamma", "0.1"}};
    const auto a = std::get<ModelA>(LiquidModelRegistry::create(d, sheared));
    EXPECT_NEAR(a.referenceFilm(), lp0, 1e-15 * lp0);
    EXPECT_NEAR(a.transferCoefficient(), 10.0 / 0.1, 1e-12);  // h_c = γ/Γ
    d.set("liquid.model", "C");
    d.set("liquid.fillingRate", "2");
    d.set("liquid.contactAngle", "0.3");
    const auto c = std::get<ModelC>(LiquidModelRegistry::create(d, sheared));
    EXPECT_NEAR(c.coefficients().referenceTime, 0.1 / 10.0, 1e-15);  // t_ref = Γ/γ (Eq. 36)
    EXPECT_EQ(c.coefficients().fillingRate, 2.0);
    EXPECT_EQ(c.coefficients().contactAngle, 0.3);
    EXPECT_NEAR(c.rateConstant(), 2.0 / 0.01, 1e-10);
    d.set("liquid.model", "B2");
    EXPECT_EQ(
        std::get<ModelB2>(LiquidModelRegistry::create(d, sheared)).coefficients().contactAngle,
        0.3);
}

TEST(LiquidModelRegistry, DefaultsOfOptionalKeys) {
    MapDictionary d{{"liquid.model", "C"}, {"liquid.epsilon", "1e-3"}, {"liquid.Gamma", "1"}};
    const auto c = std::get<ModelC>(LiquidModelRegistry::create(d, sheared));
    EXPECT_EQ(c.coefficients().fillingRate, 1.0);
    EXPECT_EQ(c.coefficients().contactAngle, 0.0);
    EXPECT_TRUE(d.readKeys().count("liquid.fillingRate"));
    EXPECT_TRUE(d.readKeys().count("liquid.contactAngle"));
}

TEST(LiquidModelRegistry, CollisionReadsReferenceTimeInContactTimes) {
    const LiquidContext collision{0.0, 1e-3, 0.5e-3, 2e-4};
    MapDictionary d{{"liquid.model", "C"},
                    {"liquid.epsilon", "1e-3"},
                    {"liquid.referenceTimeOverContactTime", "6.25"}};
    const auto m = std::get<ModelC>(LiquidModelRegistry::create(d, collision));
    EXPECT_DOUBLE_EQ(m.coefficients().referenceTime, 6.25 * 2e-4);
}

TEST(LiquidModelRegistry, StaticBedReadsReferenceTime) {
    MapDictionary d{{"liquid.model", "A"}, {"liquid.epsilon", "1e-3"}, {"liquid.Gamma", "0.1"}};
    EXPECT_THROW(LiquidModelRegistry::create(d, staticBed), std::invalid_argument);  // required
    d.set("liquid.referenceTime", "0.02");
    const auto a = std::get<ModelA>(LiquidModelRegistry::create(d, staticBed));
    EXPECT_NEAR(a.transferCoefficient(), 50.0, 1e-12);
    d.set("liquid.model", "C");
    EXPECT_EQ(
        std::get<ModelC>(LiquidModelRegistry::create(d, staticBed)).coefficients().referenceTime,
        0.02);
    d.set("liquid.model", "B1");
    EXPECT_NO_THROW(LiquidModelRegistry::create(d, staticBed));
}

TEST(LiquidModelRegistry, ValidatesKeys) {
    MapDictionary missing{{"liquid.model", "B1"}};
    EXPECT_THROW(LiquidModelRegistry::create(missing, sheared), std::invalid_argument);  // ε
    MapDictionary noGamma{{"liquid.model", "C"}, {"liquid.epsilon", "1e-3"}};
    EXPECT_THROW(LiquidModelRegistry::create(noGamma, sheared), std::invalid_argument);
    for (const auto& [key, value] :
         std::vector<std::pair<std::string, std::string>>{{"liquid.epsilon", "0.2"},
                                                          {"liquid.epsilon", "0"},
                                                          {"liquid.Gamma", "-1"},
                                                          {"liquid.fillingRate", "0"},
                                                          {"liquid.contactAngle", "2"}}) {
        MapDictionary d{{"liquid.model", "C"}, {"liquid.epsilon", "1e-3"}, {"liquid.Gamma", "1"}};
        d.set(key, value);
        EXPECT_THROW(LiquidModelRegistry::create(d, sheared), std::invalid_argument) << key;
    }
    MapDictionary none{{"liquid.model", "none"}};
    EXPECT_NO_THROW(LiquidModelRegistry::create(none, sheared));  // needs no ε
    EXPECT_TRUE(none.readKeys().count("liquid.model"));
    EXPECT_EQ(none.readKeys().size(), 1u);
}

TEST(LiquidModelRegistry, KeysListsEveryKeyAModelReads) {
    const auto keys = LiquidModelRegistry::keys();
    const LiquidContext collision{0.0, 1e-3, 0.5e-3, 1e-4};
    for (const auto* context : {&sheared, &staticBed, &collision}) {
        for (const auto& name : LiquidModelRegistry::names()) {
            MapDictionary d{{"liquid.model", name},
                            {"liquid.epsilon", "1e-3"},
                            {"liquid.Gamma", "0.1"},
                            {"liquid.fillingRate", "1.5"},
                            {"liquid.contactAngle", "0.1"}};
            if (context == &collision)
                d.set("liquid.referenceTimeOverContactTime", "6.25");
            else
                d.set("liquid.referenceTime", "1e-3");
            LiquidModelRegistry::create(d, *context);
            for (const auto& k : d.readKeys())
                EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end())
                    << name << " reads " << k << ", which LiquidModelRegistry::keys() misses";
        }
    }
}

}  // namespace
}  // namespace pendular::transfer
