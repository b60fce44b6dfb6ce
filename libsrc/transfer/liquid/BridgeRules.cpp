// How long a liquid bridge lives, and how a particle's mobile liquid is shared among its bridges.
#include "transfer/liquid/BridgeRules.hpp"

namespace pendular::transfer {

namespace {
constexpr std::string_view lifetimeWords[] = {"lian", "filmContact"};
constexpr std::string_view sharingWords[] = {"perBridge", "sharedAmongBridges"};
}  // namespace

std::vector<std::string> BridgeRules::lifetimeNames() {
    return {std::string(lifetimeWords[0]), std::string(lifetimeWords[1])};
}

std::vector<std::string> BridgeRules::sharingNames() {
    return {std::string(sharingWords[0]), std::string(sharingWords[1])};
}

std::string_view BridgeRules::name(Lifetime lifetime) {
    return lifetimeWords[static_cast<std::size_t>(lifetime)];
}

std::string_view BridgeRules::name(Sharing sharing) {
    return sharingWords[static_cast<std::size_t>(sharing)];
}

BridgeRules BridgeRules::read(const core::Dictionary& dict) {
    BridgeRules rules;
    const std::string lifetime =
        dict.getWord(std::string(lifetimeKey), std::string(lifetimeWords[0]), lifetimeNames());
    rules.lifetime = lifetime == lifetimeWords[1] ? Lifetime::filmContact : Lifetime::lian;
    const std::string sharing =
        dict.getWord(std::string(sharingKey), std::string(sharingWords[0]), sharingNames());
    rules.sharing = sharing == sharingWords[1] ? Sharing::sharedAmongBridges : Sharing::perBridge;
    return rules;
}

}  // namespace pendular::transfer
