// Liquid model "none": dry particles, nothing is transferred.
#include "transfer/liquid/NoLiquid.hpp"

namespace pendular::transfer {

NoLiquid NoLiquid::read(const core::Dictionary&, const LiquidContext&) { return NoLiquid{}; }

double NoLiquid::interactionRange(const core::Particles&) const { return 0.0; }

}  // namespace pendular::transfer
