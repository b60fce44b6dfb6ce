// Liquid model "none": dry particles, nothing is transferred.
#pragma once

#include <span>
#include <string_view>

#include "core/Dictionary.hpp"
#include "core/Particles.hpp"
#include "transfer/liquid/LiquidContext.hpp"

namespace pendular::transfer {

/// Liquid model `none`: the particles carry no liquid and the transfer pass only clears the
/// pair rates. The `none` entry of the liquid kind, so callers never
/// test for a missing model.
///
/// Case keys (constant/transferProperties): liquid.model = none (the default); no coefficients.
class NoLiquid {
public:
    static constexpr std::string_view typeName = "none";
    static constexpr bool continuous = false;
    static constexpr bool formsBridges = false;
    static constexpr bool exchangesAtSeparation = false;

    /// No coefficients.
    struct Coefficients {};

    NoLiquid() = default;
    explicit NoLiquid(const Coefficients& c) : c_(c) {}
    /// Factory of the registry; reads nothing.
    static NoLiquid read(const core::Dictionary& dict, const LiquidContext& context);

    const Coefficients& coefficients() const { return c_; }
    /// L_p,0 [m³]: no liquid.
    double referenceFilm() const { return 0.0; }
    /// Nothing interacts beyond contact.
    double interactionRange(const core::Particles& particles) const;
    /// The same over a host's films and radii (LiquidTransfer::interactionRange with a host).
    double interactionRange(std::span<const double>, std::span<const double>) const { return 0.0; }

private:
    Coefficients c_;
};

}  // namespace pendular::transfer
