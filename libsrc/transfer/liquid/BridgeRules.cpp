// How long a liquid bridge lives, and how a particle's mobile liquid is shared among its bridges.
#include "transfer/liquid/BridgeRules.hpp"

namespace pendular::transfer {

namespace {
constexpr std::string_view lifetimeWords[] = {"lian", "filmContact"};
constexpr std::string_view sharingWords[] = {"perBridge", "sharedAmongBridges"};

struct Preset {
    std::string_view name;
    BridgeRules::Lifetime lifetime;
    BridgeRules::Sharing sharing;
};
constexpr Preset presets[] = {
    {"equations", BridgeRules::Lifetime::lian, BridgeRules::Sharing::perBridge},
    {"study2014", BridgeRules::Lifetime::filmContact, BridgeRules::Sharing::sharedAmongBridges}};
}  // namespace

std::vector<std::string> BridgeRules::lifetimeNames() {
    return {std::string(lifetimeWords[0]), std::string(lifetimeWords[1])};
}

std::vector<std::string> BridgeRules::sharingNames() {
    return {std::string(sharingWords[0]), std::string(sharingWords[1])};
}

std::vector<std::string> BridgeRules::presetNames() {
    std::vector<std::string> names;
    for (const auto& p : presets) names.emplace_back(p.name);
    return names;
}

std::string_view BridgeRules::name(Lifetime lifetime) {
    return lifetimeWords[static_cast<std::size_t>(lifetime)];
}

std::string_view BridgeRules::name(Sharing sharing) {
    return sharingWords[static_cast<std::size_t>(sharing)];
}

BridgeRules BridgeRules::read(const core::Dictionary& dict) {
    // Without a preset the individual keys take the defaults (the first preset's rules).
    const Preset* preset = &presets[0];
    const bool named = dict.contains(std::string(presetKey));
    if (named) {
        const std::string word =
            dict.getWord(std::string(presetKey), std::string(presets[0].name), presetNames());
        for (const auto& p : presets)
            if (p.name == word) preset = &p;
    }
    BridgeRules rules;
    const std::string lifetime = dict.getWord(std::string(lifetimeKey),
                                              std::string(name(preset->lifetime)), lifetimeNames());
    rules.lifetime = lifetime == lifetimeWords[1] ? Lifetime::filmContact : Lifetime::lian;
    const std::string sharing =
        dict.getWord(std::string(sharingKey), std::string(name(preset->sharing)), sharingNames());
    rules.sharing = sharing == sharingWords[1] ? Sharing::sharedAmongBridges : Sharing::perBridge;
    if (!named) return rules;
    auto contradiction = [&](std::string_view key, std::string_view presetValue) {
        dict.reject(std::string(key), "contradicts " + std::string(presetKey) + " = " +
                                          std::string(preset->name) + ", which sets " +
                                          std::string(key) + " = " + std::string(presetValue) +
                                          " (give the preset or the individual rules)");
    };
    if (rules.lifetime != preset->lifetime) contradiction(lifetimeKey, name(preset->lifetime));
    if (rules.sharing != preset->sharing) contradiction(sharingKey, name(preset->sharing));
    rules.preset = preset->name;
    return rules;
}

}  // namespace pendular::transfer
