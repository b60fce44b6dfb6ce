// What a heat model needs to know about the run to turn its case keys into coefficients.
#include "transfer/heat/HeatContext.hpp"

#include <cmath>
#include <stdexcept>

namespace pendular::transfer {

void HeatContext::validate() const {
    if (!(diameter > 0.0) || !(density > 0.0) || !std::isfinite(shearRate))
        throw std::invalid_argument(
            "HeatContext: diameter and density must be positive, shear rate finite");
}

double HeatContext::conductivityOfPeclet(double peclet, double heatCapacity) const {
    const double radius = 0.5 * diameter;
    return std::abs(shearRate) * radius * radius * density * heatCapacity / peclet;  // Eq. 34
}

double HeatContext::readConductivity(const core::Dictionary& dict, double heatCapacity) const {
    if (std::abs(shearRate) > 0.0)
        return conductivityOfPeclet(dict.getReal("heat.Pe", core::Range::positive()), heatCapacity);
    return dict.getReal("heat.conductivity", core::Range::positive());
}

}  // namespace pendular::transfer
