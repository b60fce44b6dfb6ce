// The heat model registry: every name constructs, K from the Peclet number (Eq. 34).
#include <gtest/gtest.h>

#include <algorithm>

#include "support/MapDictionary.hpp"
#include "transfer/heat/HeatModelRegistry.hpp"

namespace pendular::transfer {
namespace {

using test::MapDictionary;

const HeatContext sheared{10.0, 1e-3, 1000.0};

TEST(HeatModelRegistry, ListsEveryModel) {
    EXPECT_EQ(HeatModelRegistry::names(), (std::vector<std::string>{"none", "conduction"}));
}

TEST(HeatModelRegistry, EveryNameConstructs) {
    for (const auto& name : HeatModelRegistry::names()) {
        MapDictionary d{{"heat.model", name}, {"heat.Pe", "0.01"}};
        EXPECT_EQ(HeatModelRegistry::nameOf(HeatModelRegistry::create(d, sheared)), name);
    }
    MapDictionary d;
    EXPECT_TRUE(std::holds_alternative<NoHeat>(HeatModelRegistry::create(d, sheared)));
}

TEST(HeatModelRegistry, UnknownNameIsRejectedWithTheValidNames) {
    MapDictionary d{{"heat.model", "radiation"}};
    try {
        HeatModelRegistry::create(d, sheared);
        FAIL() << "accepted an unknown model";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        for (const auto& name : HeatModelRegistry::names())
            EXPECT_NE(what.find(name), std::string::npos) << what;
    }
    EXPECT_THROW(HeatModelRegistry::create("radiation", d, sheared), std::invalid_argument);
}

TEST(HeatModelRegistry, ConductivityFromPeclet) {
    // Pe = γ (d_p/2)² ρ_p c_p / K (Eq. 34).
    MapDictionary d{{"heat.model", "conduction"}, {"heat.Pe", "0.01"}};
    auto h = std::get<HeatConduction>(HeatModelRegistry::create(d, sheared));
    EXPECT_NEAR(h.coefficients().conductivity, 10.0 * 0.25e-6 * 1000.0 * 1000.0 / 0.01, 1e-9);
    EXPECT_EQ(h.coefficients().conductanceConstant, 1.0);
    EXPECT_EQ(h.heatCapacity(), 1000.0);
    EXPECT_EQ(h.referenceTemperature(), 1.0);
    d.set("heat.heatCapacity", "500");
    d.set("heat.conductanceConstant", "2");
    d.set("heat.referenceTemperature", "300");
    h = std::get<HeatConduction>(HeatModelRegistry::create(d, sheared));
    EXPECT_NEAR(h.coefficients().conductivity, 10.0 * 0.25e-6 * 1000.0 * 500.0 / 0.01, 1e-9);
    EXPECT_NEAR(h.conductance(1e-6), 2.0 * h.coefficients().conductivity * 1e-6, 1e-18);
    EXPECT_EQ(h.referenceTemperature(), 300.0);
}

TEST(HeatModelRegistry, StaticBedReadsConductivity) {
    const HeatContext staticBed{0.0, 1e-3, 1000.0};
    MapDictionary d{{"heat.model", "conduction"}, {"heat.Pe", "0.01"}};
    EXPECT_THROW(HeatModelRegistry::create(d, staticBed), std::invalid_argument);
    d.set("heat.conductivity", "0.25");
    EXPECT_EQ(std::get<HeatConduction>(HeatModelRegistry::create(d, staticBed))
                  .coefficients()
                  .conductivity,
              0.25);
}

TEST(HeatModelRegistry, ValidatesKeys) {
    MapDictionary noPe{{"heat.model", "conduction"}};
    EXPECT_THROW(HeatModelRegistry::create(noPe, sheared), std::invalid_argument);
    MapDictionary bad{
        {"heat.model", "conduction"}, {"heat.Pe", "0.01"}, {"heat.heatCapacity", "0"}};
    EXPECT_THROW(HeatModelRegistry::create(bad, sheared), std::invalid_argument);
}

TEST(HeatModelRegistry, KeysListsEveryKeyAModelReads) {
    const auto keys = HeatModelRegistry::keys();
    const HeatContext frozen{0.0, 1e-3, 1000.0};
    for (const auto* context : {&sheared, &frozen}) {
        for (const auto& name : HeatModelRegistry::names()) {
            MapDictionary d{{"heat.model", name},         {"heat.Pe", "0.01"},
                            {"heat.conductivity", "2"},   {"heat.conductanceConstant", "1"},
                            {"heat.heatCapacity", "800"}, {"heat.referenceTemperature", "2"}};
            HeatModelRegistry::create(d, *context);
            for (const auto& k : d.readKeys())
                EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end())
                    << name << " reads " << k << ", which HeatModelRegistry::keys() misses";
        }
    }
}

}  // namespace
}  // namespace pendular::transfer
