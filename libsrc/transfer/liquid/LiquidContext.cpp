// What a liquid model needs to know about the run to turn its case keys into coefficients.
#include "transfer/liquid/LiquidContext.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pendular::transfer {

void LiquidContext::validate() const {
    if (!(diameter > 0.0) || !(effectiveRadius > 0.0) || !std::isfinite(shearRate))
        throw std::invalid_argument(
            "LiquidContext: diameter and effective radius must be positive, shear rate finite");
}

double LiquidContext::referenceFilm(double epsilon) const {
    // Eq. 37: L_p,0 = π d_p² h_0, h_0 = ε r_eff.
    return std::numbers::pi * diameter * diameter * epsilon * effectiveRadius;
}

double LiquidContext::readReferenceFilm(const core::Dictionary& dict) const {
    return referenceFilm(dict.getReal("liquid.epsilon", core::Range::leftOpen(0.0, 0.1)));
}

double LiquidContext::readReferenceTime(const core::Dictionary& dict) const {
    const double gamma = std::abs(shearRate);
    if (gamma > 0.0) return dict.getReal("liquid.Gamma", core::Range::positive()) / gamma;
    if (contactTime > 0.0 && !dict.contains("liquid.referenceTime"))
        return dict.getReal("liquid.referenceTimeOverContactTime", core::Range::positive()) *
               contactTime;
    return dict.getReal("liquid.referenceTime", core::Range::positive());
}

}  // namespace pendular::transfer
