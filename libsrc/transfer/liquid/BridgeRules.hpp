// How long a liquid bridge lives, and how a particle's mobile liquid is shared among its bridges.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/Dictionary.hpp"

namespace pendular::transfer {

/// Two rules of the bridge models B2 and C that the study's equations leave open, chosen once
/// per run: how long a bridge lives (liquid.bridgeLifetime: `lian`, rupture beyond
/// max(s_r(V_b), h_i + h_j), Eq. 17; or `filmContact`, while the films touch) and how a
/// particle's mobile liquid is shared (liquid.mobileSharing: `perBridge`, Eqs. 13 and 19–20 as
/// written; or `sharedAmongBridges`, L_i φ_mobile,i / n_b,i), or both by the preset liquid.rules
/// (`equations`, the defaults; `study2014`). What each means and gives: docs/bridgeRules.md.
/// Each model instance holds its rules; the transfer pass turns them into compile-time constants
/// of its loops, so a rule costs nothing in the pairs it does not concern. Models without
/// bridges (none, A, B1) ignore them, but their values are validated for every model.
struct BridgeRules {
    enum class Lifetime : std::uint8_t { lian, filmContact };
    enum class Sharing : std::uint8_t { perBridge, sharedAmongBridges };

    Lifetime lifetime = Lifetime::lian;
    Sharing sharing = Sharing::perBridge;
    /// The liquid.rules preset the rules came from; empty when the case did not name one.
    std::string_view preset;

    static constexpr std::string_view lifetimeKey = "liquid.bridgeLifetime";
    static constexpr std::string_view sharingKey = "liquid.mobileSharing";
    static constexpr std::string_view presetKey = "liquid.rules";

    /// The words of the case keys, default first.
    static std::vector<std::string> lifetimeNames();
    static std::vector<std::string> sharingNames();
    static std::vector<std::string> presetNames();
    static std::string_view name(Lifetime lifetime);
    static std::string_view name(Sharing sharing);

    /// Reads liquid.rules (optional) and liquid.bridgeLifetime (lian, or the preset's) and
    /// liquid.mobileSharing (perBridge, or the preset's); an unknown word is rejected by the
    /// dictionary's getWord, whose message lists the valid ones, and an individual rule that
    /// contradicts the preset by the dictionary's reject.
    static BridgeRules read(const core::Dictionary& dict);

    bool operator==(const BridgeRules&) const = default;
};

}  // namespace pendular::transfer
