// Liquid model "A": conduction-like exchange between touching particles (Eq. 11).
#include "transfer/liquid/ModelA.hpp"

#include <stdexcept>

namespace pendular::transfer {

ModelA::ModelA(const Coefficients& c) : c_(c) {
    if (!(c.referenceFilm >= 0.0) || !(c.transferCoefficient > 0.0))
        throw std::invalid_argument("ModelA: need L_p,0 >= 0 and h_c > 0");
}

ModelA ModelA::read(const core::Dictionary& dict, const LiquidContext& context) {
    context.validate();
    Coefficients c;
    c.referenceFilm = context.readReferenceFilm(dict);
    c.transferCoefficient = 1.0 / context.readReferenceTime(dict);  // h_c = γ/Γ = 1/t_ref
    return ModelA(c);
}

double ModelA::interactionRange(const core::Particles&) const { return 0.0; }

double ModelA::chainFlux(double chainLength) const { return 1.0 - 1.0 / chainLength; }

}  // namespace pendular::transfer
