// The transported scalars a run can carry, by the name of their case section: liquid, heat.
#include "run/TransportRegistry.hpp"

#include <stdexcept>

#include "run/HeatTransport.hpp"
#include "run/LiquidTransport.hpp"
#include "transfer/heat/HeatModelRegistry.hpp"
#include "transfer/liquid/LiquidModelRegistry.hpp"

namespace pendular::run {

namespace {

/// The factory of the registry for a Transport class T with a static read().
template <class T>
std::unique_ptr<Transport> readAs(const io::CaseDictionary& dict,
                                  const Transport::Context& context) {
    return T::read(dict, context);
}

// One row per transported scalar.
const TransportRegistry::Entry table[] = {
    {.name = LiquidTransport::kind,
     .modelKey = transfer::LiquidModelKind::modelKey,
     .modelNames = &transfer::LiquidModelRegistry::names,
     .shearApplication = "shearFlowLiquid",
     .read = &readAs<LiquidTransport>},
    {.name = HeatTransport::kind,
     .modelKey = transfer::HeatModelKind::modelKey,
     .modelNames = &transfer::HeatModelRegistry::names,
     .shearApplication = "shearFlowHeat",
     .read = &readAs<HeatTransport>},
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

std::string TransportRegistry::modelList(const Entry& entry, bool withNone) {
    auto names = entry.modelNames();
    if (!withNone && !names.empty()) names.erase(names.begin());
    std::string list;
    for (std::size_t k = 0; k < names.size(); ++k)
        list += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
    return list;
}

}  // namespace pendular::run
