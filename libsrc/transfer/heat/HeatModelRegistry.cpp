// Heat models by the name a case file uses: heat.model = none | conduction.
#include "transfer/heat/HeatModelRegistry.hpp"

#include <stdexcept>

namespace pendular::transfer {

namespace {

template <class Model>
HeatModel make(const core::Dictionary& dict, const HeatContext& context) {
    return Model::read(dict, context);
}

// One row per model.
constexpr HeatModelRegistry::Entry table[] = {
    {NoHeat::typeName, &make<NoHeat>},
    {HeatConduction::typeName, &make<HeatConduction>},
};


constexpr std::string_view allKeys[] = {"heat.model", "heat.Pe", "heat.conductivity", "heat.conductanceConstant", "heat.heatCapacity", "heat.referenceTemperature"};

}  // namespace

std::span<const HeatModelRegistry::Entry> HeatModelRegistry::entries() { return table; }

std::span<const std::string_view> HeatModelRegistry::keys() { return allKeys; }

std::vector<std::string> HeatModelRegistry::names() {
    std::vector<std::string> out;
    for (const auto& e : table) out.emplace_back(e.name);
    return out;
}

HeatModel HeatModelRegistry::create(const core::Dictionary& dict, const HeatContext& context) {
    const std::string name = dict.getWord("heat.model", std::string(NoHeat::typeName), names());
    return create(name, dict, context);
}

HeatModel HeatModelRegistry::create(std::string_view name, const core::Dictionary& dict,
                                    const HeatContext& context) {
    for (const auto& e : table)
        if (e.name == name) return e.create(dict, context);
    std::string list;
    for (const auto& e : table) list += (list.empty() ? "" : ", ") + std::string(e.name);
    throw std::invalid_argument("unknown heat model '" + std::string(name) + "' (valid: " + list +
                                ")");
}

std::string_view HeatModelRegistry::nameOf(const HeatModel& model) {
    return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::typeName; }, model);
}

}  // namespace pendular::transfer
