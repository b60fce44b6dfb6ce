// Liquid model "C": bridges that fill at a finite rate, with backflow (Eqs. 19–23).
#include "transfer/liquid/ModelC.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pendular::transfer {

ModelC::ModelC(const Coefficients& c) : c_(c), k_(c.fillingRate / c.referenceTime) {
    if (!(c.referenceFilm >= 0.0) || !(c.referenceTime > 0.0) || !(c.fillingRate > 0.0) ||
        !(c.contactAngle >= 0.0 && c.contactAngle <= 0.5 * std::numbers::pi) ||
        (c.referenceRadius && !(*c.referenceRadius > 0.0)))
        throw std::invalid_argument(
            "ModelC: need L_p,0 >= 0, t_ref > 0, c_f > 0, 0 <= contact angle <= pi/2 and a "
            "positive reference radius");
}

ModelC ModelC::read(const core::Dictionary& dict, const LiquidContext& context) {
    context.validate();
    Coefficients c;
    c.referenceFilm = context.readReferenceFilm(dict);
    c.referenceTime = context.readReferenceTime(dict);
    c.fillingRate = dict.getReal("liquid.fillingRate", 1.0, core::Range::positive());
    c.contactAngle =
        dict.getReal("liquid.contactAngle", 0.0, core::Range::closed(0.0, 0.5 * std::numbers::pi));
    c.rules = BridgeRules::read(dict);
    c.referenceRadius = context.effectiveRadius;
    return ModelC(c);
}

double ModelC::interactionRange(const core::Particles& particles) const {
    return interactionRange(particles.liquid(), particles.radius());
}

double ModelC::interactionRange(std::span<const double> films,
                                std::span<const double> radii) const {
    return 2.0 * LiquidBridge::maxFilmThickness(films, radii);
}

double ModelC::chainFlux(double chainLength) const {
    // Mobile fraction of a film between two touching equal spheres.
    const double phiMobile = 1.0 - std::sqrt(3.0) / 2.0;
    return (1.0 - 1.0 / chainLength) * c_.fillingRate * phiMobile / 2.0;
}

}  // namespace pendular::transfer
