// The transported scalars a run can carry, by the name of their case section: liquid, heat.
#include "run/TransportRegistry.hpp"

#include <stdexcept>

#include "run/HeatTransport.hpp"
#include "run/LiquidTransport.hpp"
#include "transfer/heat/HeatModelRegistry.hpp"
#include "transfer/liquid/LiquidModelRegistry.hpp"

namespace pendular::run {

namespace {

// One row per transported scalar.
const TransportRegistry::Entry table[] = {
    {LiquidTransport::kind, transfer::LiquidModelKind::modelKey,
     &transfer::LiquidModelRegistry::names, "shearFlowLiquid", &LiquidTransport::read},
    {HeatTransport::kind, transfer::HeatModelKind::modelKey, &transfer::HeatModelRegistry::names,
     "shearFlowHeat", &HeatTransport::read},
};

}  // namespace

std::span<const TransportRegistry::Entry> TransportRegistry::entries() { return table; }

const TransportRegistry::Entry& TransportRegistry::find(std::string_view name) {
    std::string list;
    for (const auto& e : table) {
        if (e.name == name) return e;
        list += (list.empty() ? "" : ", ") + std::string(e.name);
    }
    throw std::invalid_argument("unknown transported quantity '" + std::string(name) +
                                "' (valid: " + list + ")");
}

std::string TransportRegistry::modelList(const Entry& entry) {
    const auto names = entry.modelNames();
    std::string list;
    for (std::size_t k = 0; k < names.size(); ++k)
        list += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
    return list;
}

}  // namespace pendular::run
