// Liquid models by the name a case file uses: liquid.model = none | A | B1 | B2 | C.
#pragma once

#include <optional>
#include <string_view>

#include "core/Dictionary.hpp"
#include "core/ModelRegistry.hpp"
#include "transfer/liquid/BridgeRules.hpp"
#include "transfer/liquid/LiquidContext.hpp"
#include "transfer/liquid/LiquidModel.hpp"

namespace pendular::transfer {

/// The liquid kind of ModelRegistry: the models of LiquidModel, built from the case keys given
/// the run's LiquidContext (see the model classes for their keys).
struct LiquidModelKind {
    using Model = LiquidModel;
    using Context = LiquidContext;
    static constexpr std::string_view name = "liquid";
    static constexpr std::string_view modelKey = "liquid.model";
    /// Every key some liquid model reads. (liquid.rules, liquid.bridgeLifetime and
    /// liquid.mobileSharing, used only by B2 and C, are validated for every model: checkUnread.)
    static constexpr std::string_view keys[] = {"liquid.model",
                                                "liquid.epsilon",
                                                "liquid.Gamma",
                                                "liquid.referenceTime",
                                                "liquid.referenceTimeOverContactTime",
                                                "liquid.fillingRate",
                                                "liquid.contactAngle",
                                                BridgeRules::lifetimeKey,
                                                BridgeRules::sharingKey,
                                                BridgeRules::presetKey};

    /// The bridge rules of B2 and C may stay in a case whose model has no bridges (sweeps switch
    /// liquid.model); a misspelt word is still an error, whatever the model.
    static void checkUnread(const LiquidModel& model, const core::Dictionary& dict);
};

/// Liquid models by name (case key liquid.model, default none), and the bridge rules of a model.
class LiquidModelRegistry : public core::ModelRegistry<LiquidModelKind> {
public:
    /// The bridge rules of a model with bridges (B2, C); empty for none, A, B1.
    static std::optional<BridgeRules> bridgeRulesOf(const LiquidModel& model);
};

}  // namespace pendular::transfer
