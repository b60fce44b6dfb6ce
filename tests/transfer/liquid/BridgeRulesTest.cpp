// The bridge rules of B2 and C: their case keys, defaults, validation, and which models read them.
#include <gtest/gtest.h>

#include <algorithm>

#include "support/MapDictionary.hpp"
#include "transfer/liquid/BridgeRules.hpp"
#include "transfer/liquid/LiquidModelRegistry.hpp"

namespace pendular::transfer {
namespace {

using test::MapDictionary;

const LiquidContext sheared{10.0, 1e-3, 0.5e-3};

TEST(BridgeRules, DefaultsAreLianAndPerBridge) {
    MapDictionary d;
    const BridgeRules r = BridgeRules::read(d);
    EXPECT_EQ(r.lifetime, BridgeRules::Lifetime::lian);
    EXPECT_EQ(r.sharing, BridgeRules::Sharing::perBridge);
    EXPECT_EQ(r, BridgeRules{});
    EXPECT_TRUE(d.readKeys().count("liquid.bridgeLifetime"));
    EXPECT_TRUE(d.readKeys().count("liquid.mobileSharing"));
}

TEST(BridgeRules, ReadsEveryWordAndNamesItBack) {
    for (const auto& lifetime : BridgeRules::lifetimeNames()) {
        for (const auto& sharing : BridgeRules::sharingNames()) {
            MapDictionary d{{"liquid.bridgeLifetime", lifetime}, {"liquid.mobileSharing", sharing}};
            const BridgeRules r = BridgeRules::read(d);
            EXPECT_EQ(BridgeRules::name(r.lifetime), lifetime);
            EXPECT_EQ(BridgeRules::name(r.sharing), sharing);
        }
    }
    EXPECT_EQ(BridgeRules::lifetimeNames(), (std::vector<std::string>{"lian", "filmContact"}));
    EXPECT_EQ(BridgeRules::sharingNames(),
              (std::vector<std::string>{"perBridge", "sharedAmongBridges"}));
}

TEST(BridgeRules, UnknownWordIsRejectedWithTheValidWords) {
    MapDictionary d{{"liquid.bridgeLifetime", "filmcontact"}};
    try {
        BridgeRules::read(d);
        FAIL() << "accepted a misspelt rule";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("lian"), std::string::npos) << what;
        EXPECT_NE(what.find("filmContact"), std::string::npos) << what;
    }
    MapDictionary s{{"liquid.mobileSharing", "shared"}};
    EXPECT_THROW(BridgeRules::read(s), std::invalid_argument);
}

TEST(BridgeRules, BridgeModelsReadThem) {
    for (const char* name : {"B2", "C"}) {
        MapDictionary d{{"liquid.model", name},
                        {"liquid.epsilon", "1e-3"},
                        {"liquid.Gamma", "0.1"},
                        {"liquid.bridgeLifetime", "filmContact"},
                        {"liquid.mobileSharing", "sharedAmongBridges"}};
        const LiquidModel m = LiquidModelRegistry::create(d, sheared);
        ASSERT_TRUE(LiquidModelRegistry::bridgeRulesOf(m).has_value()) << name;
        const BridgeRules r = *LiquidModelRegistry::bridgeRulesOf(m);
        EXPECT_EQ(r.lifetime, BridgeRules::Lifetime::filmContact) << name;
        EXPECT_EQ(r.sharing, BridgeRules::Sharing::sharedAmongBridges) << name;
    }
}

// Models without bridges accept the keys (a case may keep the coefficients of the models it
// does not use) but still reject a misspelt word.
TEST(BridgeRules, ModelsWithoutBridgesAcceptButValidateThem) {
    for (const char* name : {"none", "A", "B1"}) {
        MapDictionary d{{"liquid.model", name},
                        {"liquid.epsilon", "1e-3"},
                        {"liquid.Gamma", "0.1"},
                        {"liquid.bridgeLifetime", "filmContact"}};
        EXPECT_FALSE(LiquidModelRegistry::bridgeRulesOf(LiquidModelRegistry::create(d, sheared)))
            << name;
        EXPECT_TRUE(d.readKeys().count("liquid.bridgeLifetime")) << name;
        d.set("liquid.mobileSharing", "sharedAmongBridge");
        EXPECT_THROW(LiquidModelRegistry::create(d, sheared), std::invalid_argument) << name;
    }
    const auto keys = LiquidModelRegistry::keys();
    for (const char* k : {"liquid.bridgeLifetime", "liquid.mobileSharing"})
        EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
}

TEST(BridgeRules, PresetsSetBothRules) {
    EXPECT_EQ(BridgeRules::presetNames(), (std::vector<std::string>{"equations", "study2014"}));
    MapDictionary study{{"liquid.rules", "study2014"}};
    const BridgeRules s = BridgeRules::read(study);
    EXPECT_EQ(s.lifetime, BridgeRules::Lifetime::filmContact);
    EXPECT_EQ(s.sharing, BridgeRules::Sharing::sharedAmongBridges);
    EXPECT_EQ(s.preset, "study2014");
    MapDictionary equations{{"liquid.rules", "equations"}};
    const BridgeRules e = BridgeRules::read(equations);
    EXPECT_EQ(e.lifetime, BridgeRules::Lifetime::lian);
    EXPECT_EQ(e.sharing, BridgeRules::Sharing::perBridge);
    EXPECT_EQ(e.preset, "equations");
    MapDictionary none;
    EXPECT_TRUE(BridgeRules::read(none).preset.empty());
}

TEST(BridgeRules, IndividualRuleBesideAPresetMustAgree) {
    MapDictionary agree{{"liquid.rules", "study2014"}, {"liquid.bridgeLifetime", "filmContact"}};
    EXPECT_EQ(BridgeRules::read(agree).sharing, BridgeRules::Sharing::sharedAmongBridges);
    for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
             {"liquid.bridgeLifetime", "lian"}, {"liquid.mobileSharing", "perBridge"}}) {
        MapDictionary d{{"liquid.rules", "study2014"}, {key, value}};
        try {
            BridgeRules::read(d);
            FAIL() << "accepted " << key << " = " << value << " beside study2014";
        } catch (const std::invalid_argument& err) {
            const std::string what = err.what();
            EXPECT_NE(what.find(key), std::string::npos) << what;
            EXPECT_NE(what.find("liquid.rules = study2014"), std::string::npos) << what;
        }
    }
    MapDictionary misspelt{{"liquid.rules", "study"}};
    EXPECT_THROW(BridgeRules::read(misspelt), std::invalid_argument);
    const auto keys = LiquidModelRegistry::keys();
    EXPECT_NE(std::find(keys.begin(), keys.end(), "liquid.rules"), keys.end());
}

}  // namespace
}  // namespace pendular::transfer
