// Liquid models by the name a case file uses: liquid.model = none | A | B1 | B2 | C.
#include "transfer/liquid/LiquidModelRegistry.hpp"

#include <type_traits>
#include <variant>

namespace pendular::transfer {

void LiquidModelKind::checkUnread(const LiquidModel& model, const core::Dictionary& dict) {
    if (!LiquidModelRegistry::bridgeRulesOf(model) &&
        (dict.contains(std::string(BridgeRules::lifetimeKey)) ||
         dict.contains(std::string(BridgeRules::sharingKey)) ||
         dict.contains(std::string(BridgeRules::presetKey))))
        (void)BridgeRules::read(dict);
}

std::optional<BridgeRules> LiquidModelRegistry::bridgeRulesOf(const LiquidModel& model) {
    return std::visit(
        [](const auto& m) -> std::optional<BridgeRules> {
            if constexpr (std::decay_t<decltype(m)>::formsBridges)
                return m.rules();
            else
                return std::nullopt;
        },
        model);
}

}  // namespace pendular::transfer
