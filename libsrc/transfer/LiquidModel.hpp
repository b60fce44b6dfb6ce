// The closed set of liquid models, chosen once per run and dispatched once per step.
#pragma once

#include <variant>

#include "transfer/ModelA.hpp"
#include "transfer/ModelB1.hpp"
#include "transfer/ModelB2.hpp"
#include "transfer/ModelC.hpp"
#include "transfer/NoLiquid.hpp"

namespace pendular::transfer {

/// One of the liquid models of physics.md §4. The transfer pass visits it once per step and
/// runs a pair loop compiled for the concrete model (design.md "Models plug in by name"); a new
/// model adds one alternative here and one row in LiquidModelRegistry.
using LiquidModel = std::variant<NoLiquid, ModelA, ModelB1, ModelB2, ModelC>;

}  // namespace pendular::transfer
