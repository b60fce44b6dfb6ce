// Liquid models by the name a case file uses: liquid.model = none | A | B1 | B2 | C.
#include "transfer/liquid/LiquidModelRegistry.hpp"

#include <stdexcept>
#include <type_traits>
#include <variant>

#include "transfer/liquid/BridgeRules.hpp"

namespace pendular::transfer {

namespace {

template <class Model>
LiquidModel make(const core::Dictionary& dict, const LiquidContext& context) {
    return Model::read(dict, context);
}

// One row per model.
constexpr LiquidModelRegistry::Entry table[] = {
    {NoLiquid::typeName, &make<NoLiquid>}, {ModelA::typeName, &make<ModelA>},
    {ModelB1::typeName, &make<ModelB1>},   {ModelB2::typeName, &make<ModelB2>},
    {ModelC::typeName, &make<ModelC>},
};


constexpr std::string_view allKeys[] = {"liquid.model",
                                        "liquid.epsilon",
                                        "liquid.Gamma",
                                        "liquid.referenceTime",
                                        "liquid.referenceTimeOverContactTime",
                                        "liquid.fillingRate",
                                        "liquid.contactAngle",
                                        BridgeRules::lifetimeKey,
                                        BridgeRules::sharingKey};

}  // namespace

std::span<const LiquidModelRegistry::Entry> LiquidModelRegistry::entries() { return table; }

std::span<const std::string_view> LiquidModelRegistry::keys() { return allKeys; }

std::vector<std::string> LiquidModelRegistry::names() {
    std::vector<std::string> out;
    for (const auto& e : table) out.emplace_back(e.name);
    return out;
}

LiquidModel LiquidModelRegistry::create(const core::Dictionary& dict,
                                        const LiquidContext& context) {
    const std::string name = dict.getWord("liquid.model", std::string(NoLiquid::typeName), names());
    return create(name, dict, context);
}

LiquidModel LiquidModelRegistry::create(std::string_view name, const core::Dictionary& dict,
                                        const LiquidContext& context) {
    for (const auto& e : table) {
        if (e.name != name) continue;
        LiquidModel model = e.create(dict, context);
        // The bridge rules of B2 and C may stay in a case whose model has no bridges (sweeps
        // switch liquid.model); a misspelt word is still an error, whatever the model.
        if (!bridgeRulesOf(model) && (dict.contains(std::string(BridgeRules::lifetimeKey)) ||
                         dict.contains(std::string(BridgeRules::sharingKey))))
            (void)BridgeRules::read(dict);
        return model;
    }
    std::string list;
    for (const auto& e : table) list += (list.empty() ? "" : ", ") + std::string(e.name);
    throw std::invalid_argument("unknown liquid model '" + std::string(name) + "' (valid: " + list +
                                ")");
}

std::optional<BridgeRules> LiquidModelRegistry::bridgeRulesOf(const LiquidModel& model) {
    return std::visit(
        [](const auto& m) -> std::optional<BridgeRules> {
            if constexpr (std::decay_t<decltype(m)>::formsBridges) return m.rules();
            else return std::nullopt;
        },
        model);
}

std::string_view LiquidModelRegistry::nameOf(const LiquidModel& model) {
    return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::typeName; }, model);
}

}  // namespace pendular::transfer
