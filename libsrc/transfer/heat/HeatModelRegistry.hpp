// Heat models by the name a case file uses: heat.model = none | conduction.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/Dictionary.hpp"
#include "transfer/heat/HeatContext.hpp"
#include "transfer/heat/HeatModel.hpp"

namespace pendular::transfer {

/// Explicit table {name, factory} of the heat models; each factory reads and validates its
/// model's own coefficients (see the model classes for their keys).
///
/// Case key (constant/transferProperties): heat.model, one of names() (none). An unknown name
/// is rejected by the dictionary's getWord, whose message lists every valid name.
class HeatModelRegistry {
public:
    using Factory = HeatModel (*)(const core::Dictionary&, const HeatContext&);
    struct Entry {
        std::string_view name;
        Factory create;
    };

    /// The registration table, in the order names() lists it.
    static std::span<const Entry> entries();
    /// Every registered name.
    static std::vector<std::string> names();
    /// Reads heat.model and builds that model from the dictionary.
    static HeatModel create(const core::Dictionary& dict, const HeatContext& context);
    /// Builds a model by name; throws std::invalid_argument (listing the names) if unknown.
    static HeatModel create(std::string_view name, const core::Dictionary& dict,
                            const HeatContext& context);
    /// Every key that some registered model reads. A case may keep the coefficients of other
    /// models beside the chosen one (sweeps switch models with --set), so these keys are
    /// known even when the chosen model does not read them; a test keeps this list complete.
    static std::span<const std::string_view> keys();

    /// The registered name of a model.
    static std::string_view nameOf(const HeatModel& model);
};

}  // namespace pendular::transfer
