// Liquid model "B1": instantaneous redistribution when a contact ends (Eqs. 12–13).
#include "transfer/liquid/ModelB1.hpp"

#include <stdexcept>

namespace pendular::transfer {

ModelB1::ModelB1(const Coefficients& c) : c_(c) {
    if (!(c.referenceFilm >= 0.0)) throw std::invalid_argument("ModelB1: need L_p,0 >= 0");
}

ModelB1 ModelB1::read(const core::Dictionary& dict, const LiquidContext& context) {
    context.validate();
    return ModelB1(Coefficients{context.readReferenceFilm(dict)});
}

double ModelB1::interactionRange(const core::Particles&) const { return 0.0; }

}  // namespace pendular::transfer
