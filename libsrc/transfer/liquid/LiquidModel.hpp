// The closed set of liquid models, chosen once per run and dispatched once per step.
#pragma once

#include <variant>

#include "transfer/liquid/ModelA.hpp"
#include "transfer/liquid/ModelB1.hpp"
#include "transfer/liquid/ModelB2.hpp"
#include "transfer/liquid/ModelC.hpp"
#include "transfer/liquid/NoLiquid.hpp"

namespace pendular::transfer {

/// One of the liquid models of docs/physics.md §4. The transfer pass visits it once per step and
/// runs a pair loop compiled for the concrete model; a new
/// model adds one alternative here, which is also its row in LiquidModelRegistry (ModelRegistry
/// builds its table from this list; a key the model reads goes into LiquidModelKind::keys).
using LiquidModel = std::variant<NoLiquid, ModelA, ModelB1, ModelB2, ModelC>;

}  // namespace pendular::transfer
