// One sample of the transport measurements of a liquid or heat run (docs/physics.md §6).
#pragma once

#include "core/Vector.hpp"

namespace pendular::run {

/// Fluxes, their scaled y components and the coordination numbers at one output step.
/// Liquid: q in m³/(m² s) = m/s; heat: W/m². Scaled fluxes q* = q_y / (−rate ∇_y c), with the
/// imposed gradient or the gradient fitted to the binned mean profile (docs/physics.md §6).
struct TransportSample {
    Vec3 qCond = Vec3::Zero();
    Vec3 qConv = Vec3::Zero();
    double qCondStar = 0.0;
    double qConvStar = 0.0;
    double qCondStarFitted = 0.0;
    double qConvStarFitted = 0.0;
    double fittedGradient = 0.0;  ///< ∇_y of the binned mean profile [content/m]
    double Zc = 0.0;
    double Zb = 0.0;
    double balanceRelError = 0.0;  ///< |total − (initial + injected − removed)| / scale
};

}  // namespace pendular::run
