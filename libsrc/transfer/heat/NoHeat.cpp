// Heat model "none": temperatures are not transported.
#include "transfer/heat/NoHeat.hpp"

namespace pendular::transfer {

NoHeat NoHeat::read(const core::Dictionary&, const HeatContext&) { return NoHeat{}; }

}  // namespace pendular::transfer
