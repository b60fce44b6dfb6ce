// The closed set of heat models, chosen once per run and dispatched once per step.
#pragma once

#include <variant>

#include "transfer/heat/HeatConduction.hpp"
#include "transfer/heat/NoHeat.hpp"

namespace pendular::transfer {

/// One of the heat models of docs/physics.md §5; HeatTransfer visits it once per step. A new model
/// adds one alternative here, which is also its row in HeatModelRegistry (ModelRegistry builds
/// its table from this list; a key the model reads goes into HeatModelKind::keys).
using HeatModel = std::variant<NoHeat, HeatConduction>;

}  // namespace pendular::transfer
