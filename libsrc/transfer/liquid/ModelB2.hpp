// Liquid model "B2": bridge filled instantly at film contact, emptied at rupture (Eqs. 14–18).
#pragma once

#include <span>
#include <string_view>

#include "core/Dictionary.hpp"
#include "core/Particles.hpp"
#include "transfer/liquid/BridgeRules.hpp"
#include "transfer/liquid/LiquidBridge.hpp"
#include "transfer/liquid/LiquidContext.hpp"

namespace pendular::transfer {

/// Liquid model `B2` (Eqs. 14–18):
///  - formation, at the first step at which the films touch (s_c <= h_i + h_j, Eq. 18): the
///    bridge takes V_b = V_b,i + V_b,j, V_b,i = L_i φ_mobile,i / 2 (Eqs. 13, 22), from the films
///    and stores the redistribution ratio n_i (LiquidBridge); V_b then stays unchanged. With
///    liquid.mobileSharing = sharedAmongBridges, V_b,i = L_i φ_mobile,i / (2 n_b,i), n_b,i the
///    bridges i holds after the step's events (BridgeRules);
///  - rupture (BridgeRules::Lifetime): `lian`, at the first step with s_c > max(s_r(V_b),
///    h_i + h_j), s_r = (1 + θ_c/2) V_b^{1/3} (Eq. 17 and the Decision of docs/physics.md §4);
///    `filmContact`, at the first step with s_c > h_i + h_j. Then n_i V_b goes to i,
///    (1 − n_i) V_b to j (Eq. 16).
/// Volumes in m³, lengths in m. Interaction range: 2 max_i h_i (where films can first touch);
/// bridged pairs are kept by the neighbour list until they rupture (with `filmContact` none
/// reaches beyond that range).
///
/// Case keys (constant/transferProperties):
///  - liquid.model = B2
///  - liquid.epsilon ε, required, 0 < ε <= 0.1: L_p,0 = (π/2) ε d_p³ (Eq. 37)
///  - liquid.contactAngle θ_c [rad], 0 <= θ_c <= π/2 (0) (Eq. 17; only with `lian`)
///  - liquid.bridgeLifetime = lian | filmContact (lian), liquid.mobileSharing = perBridge |
///    sharedAmongBridges (perBridge): BridgeRules
class ModelB2 {
public:
    static constexpr std::string_view typeName = "B2";
    static constexpr bool continuous = false;
    static constexpr bool formsBridges = true;
    static constexpr bool exchangesAtSeparation = false;

    struct Coefficients {
        double referenceFilm;       ///< L_p,0 [m³] (Eq. 37)
        double contactAngle = 0.0;  ///< θ_c [rad] (Eq. 17)
        BridgeRules rules{};        ///< lifetime and sharing (defaults: lian, perBridge)
    };

    /// Throws std::invalid_argument unless L_p,0 >= 0 and 0 <= θ_c <= π/2.
    explicit ModelB2(const Coefficients& c);
    /// Factory of the registry: reads the keys above.
    static ModelB2 read(const core::Dictionary& dict, const LiquidContext& context);

    const Coefficients& coefficients() const { return c_; }
    double referenceFilm() const { return c_.referenceFilm; }
    const BridgeRules& rules() const { return c_.rules; }
    /// 2 max_i h_i [m]: surface separation up to which films can touch and bridges form.
    double interactionRange(const core::Particles& particles) const;
    /// The same over a host's films [m³] and radii [m] (LiquidTransfer::interactionRange).
    double interactionRange(std::span<const double> films, std::span<const double> radii) const;
    /// q* of the steady flux through a static ordered chain (docs/physics.md §8): exactly 0,
    /// as nothing in the chain ever separates.
    double chainFlux(double) const { return 0.0; }

    /// s_r(V_b) [m] (Eq. 17).
    double ruptureDistance(double bridgeVolume) const {
        return LiquidBridge::ruptureDistance(bridgeVolume, c_.contactAngle);
    }

private:
    Coefficients c_;
};

}  // namespace pendular::transfer
