// Heat model "conduction": heat flows through contacts in proportion to the overlap (Eqs. 24–25).
#include "transfer/heat/HeatConduction.hpp"

#include <stdexcept>

namespace pendular::transfer {

HeatConduction::HeatConduction(const Coefficients& c)
    : c_(c), ck_(c.conductanceConstant * c.conductivity) {
    if (!(c.conductivity > 0.0) || !(c.conductanceConstant > 0.0) || !(c.heatCapacity > 0.0) ||
        !(c.referenceTemperature > 0.0))
        throw std::invalid_argument("HeatConduction: all coefficients must be positive");
}

HeatConduction HeatConduction::read(const core::Dictionary& dict, const HeatContext& context) {
    context.validate();
    Coefficients c;
    c.conductanceConstant = dict.getReal("heat.conductanceConstant", 1.0, core::Range::positive());
    c.heatCapacity = dict.getReal("heat.heatCapacity", 1000.0, core::Range::positive());
    c.referenceTemperature =
        dict.getReal("heat.referenceTemperature", 1.0, core::Range::positive());
    c.conductivity = context.readConductivity(dict, c.heatCapacity);
    return HeatConduction(c);
}

}  // namespace pendular::transfer
