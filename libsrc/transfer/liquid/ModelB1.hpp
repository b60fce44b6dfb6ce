// Liquid model "B1": instantaneous redistribution when a contact ends (Eqs. 12–13).
#pragma once

#include <span>
#include <string_view>

#include "core/Dictionary.hpp"
#include "core/Particles.hpp"
#include "transfer/liquid/LiquidContext.hpp"

namespace pendular::transfer {

/// Liquid model `B1` (Eqs. 12–13): nothing is exchanged during a contact. At the first step at
/// which a pair that touched at the previous transfer step no longer touches (δ <= 0), the
/// films are redistributed through a virtual bridge of the mobile liquid,
///   V_b,i = L_i φ_mobile,i / 2 (Eqs. 13, 22),
///   L_i ← L_i − V_b,i + n_i (V_b,i + V_b,j),  L_j ← L_j − V_b,j + (1 − n_i)(V_b,i + V_b,j),
/// with n_i the geometric redistribution ratio of LiquidBridge (0.5 for equal spheres). Volumes
/// in m³. Interaction range 0: only pairs that were in contact exchange.
///
/// Case keys (constant/transferProperties):
///  - liquid.model = B1
///  - liquid.epsilon ε, required, 0 < ε <= 0.1: L_p,0 = (π/2) ε d_p³ (Eq. 37)
class ModelB1 {
public:
    static constexpr std::string_view typeName = "B1";
    static constexpr bool continuous = false;
    static constexpr bool formsBridges = false;
    static constexpr bool exchangesAtSeparation = true;

    struct Coefficients {
        double referenceFilm;  ///< L_p,0 [m³] (Eq. 37)
    };

    /// Throws std::invalid_argument unless L_p,0 >= 0.
    explicit ModelB1(const Coefficients& c);
    /// Factory of the registry: reads the keys above.
    static ModelB1 read(const core::Dictionary& dict, const LiquidContext& context);

    const Coefficients& coefficients() const { return c_; }
    double referenceFilm() const { return c_.referenceFilm; }
    /// Only pairs in contact exchange: 0.
    double interactionRange(const core::Particles& particles) const;
    /// The same over a host's films and radii (LiquidTransfer::interactionRange with a host).
    double interactionRange(std::span<const double>, std::span<const double>) const { return 0.0; }
    /// q* of the steady flux through a static ordered chain (docs/physics.md §8): exactly 0,
    /// as nothing in the chain ever separates.
    double chainFlux(double) const { return 0.0; }

private:
    Coefficients c_;
};

}  // namespace pendular::transfer
