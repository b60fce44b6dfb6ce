// Liquid models by the name a case file uses: liquid.model = none | A | B1 | B2 | C.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/Dictionary.hpp"
#include "transfer/liquid/BridgeRules.hpp"
#include "transfer/liquid/LiquidContext.hpp"
#include "transfer/liquid/LiquidModel.hpp"

namespace pendular::transfer {

/// Explicit table {name, factory} of the liquid models (conventions.md item 2: no macros, no
/// self-registering statics). Each factory reads and validates its model's own coefficients
/// from the dictionary, given the run's LiquidContext; see the model classes for their keys.
///
/// Case key (constant/transferProperties): liquid.model, one of names() (none). An unknown
/// name is rejected by the dictionary's getWord, whose message lists every valid name.
class LiquidModelRegistry {
public:
    using Factory = LiquidModel (*)(const core::Dictionary&, const LiquidContext&);
    struct Entry {
        std::string_view name;
        Factory create;
    };

    /// The registration table, in the order names() lists it.
    static std::span<const Entry> entries();
    /// Every registered name.
    static std::vector<std::string> names();
    /// Reads liquid.model and builds that model from the dictionary.
    static LiquidModel create(const core::Dictionary& dict, const LiquidContext& context);
    /// Builds a model by name; throws std::invalid_argument (listing the names) if unknown.
    static LiquidModel create(std::string_view name, const core::Dictionary& dict,
                              const LiquidContext& context);
    /// Every key that some registered model reads. A case may keep the coefficients of other
    /// models beside the chosen one (sweeps switch models with --set), so these keys are
    /// known even when the chosen model does not read them; a test keeps this list complete.
    /// (liquid.bridgeLifetime and liquid.mobileSharing, used only by B2 and C, are validated
    /// by create() for every model: BridgeRules.)
    static std::span<const std::string_view> keys();

    /// The registered name of a model.
    static std::string_view nameOf(const LiquidModel& model);
    /// The bridge rules of a model with bridges (B2, C); empty for none, A, B1.
    static std::optional<BridgeRules> bridgeRulesOf(const LiquidModel& model);
};

}  // namespace pendular::transfer
