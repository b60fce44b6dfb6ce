// The slab between the boundary layers over which fluxes and coordination are averaged (§6).
#pragma once

namespace pendular::measure {

/// Particles with centres in yLow <= y < yHigh, volume V (H·H·(H − 2ℓ) in a shear box,
/// N_p d_p³ for a static chain, docs/physics.md §6/§8). A pair counts when the midpoint of its
/// centres lies in the slab.
struct AveragingRegion {
    double yLow;
    double yHigh;
    double volume;  ///< [m³]

    bool contains(double y) const { return y >= yLow && y < yHigh; }
};

}  // namespace pendular::measure
