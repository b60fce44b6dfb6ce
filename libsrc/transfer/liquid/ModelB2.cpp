// Liquid model "B2": bridge filled instantly at film contact, emptied at rupture (Eqs. 14–18).
#include "transfer/liquid/ModelB2.hpp"

#include <numbers>
#include <stdexcept>

namespace pendular::transfer {

ModelB2::ModelB2(const Coefficients& c) : c_(c) {
    if (!(c.referenceFilm >= 0.0) ||
        !(c.contactAngle >= 0.0 && c.contactAngle <= 0.5 * std::numbers::pi))
        throw std::invalid_argument("ModelB2: need L_p,0 >= 0 and 0 <= contact angle <= pi/2");
}

ModelB2 ModelB2::read(const core::Dictionary& dict, const LiquidContext& context) {
    context.validate();
    Coefficients c;
    c.referenceFilm = context.readReferenceFilm(dict);
    c.contactAngle =
        dict.getReal("liquid.contactAngle", 0.0, core::Range::closed(0.0, 0.5 * std::numbers::pi));
    c.rules = BridgeRules::read(dict);
    return ModelB2(c);
}

double ModelB2::interactionRange(const core::Particles& particles) const {
    return interactionRange(particles.liquid(), particles.radius());
}

double ModelB2::interactionRange(std::span<const double> films,
                                 std::span<const double> radii) const {
    return 2.0 * LiquidBridge::maxFilmThickness(films, radii);
}

}  // namespace pendular::transfer
