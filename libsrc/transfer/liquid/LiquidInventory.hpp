// Bookkeeping of the liquid in a system: films plus bridges (docs/physics.md §4 liquid balance).
#pragma once

#include <cstddef>

#include "core/Particles.hpp"
#include "neighbour/VerletList.hpp"

namespace pendular::transfer {

/// Total liquid volume [m³] held by the films (Particles::liquid()) and by the bridges of the
/// neighbour list (PairHistory::bridgeVolume where hasBridge), for the liquid balance
/// "films + bridges = initial + injected − removed" of docs/physics.md §4. Sums are compensated
/// (Neumaier), so the balance can be checked to round-off of the individual volumes.
struct LiquidInventory {
    double film = 0.0;        ///< Σ_i L_i [m³]
    double bridge = 0.0;      ///< Σ_bridges V_b [m³]
    std::size_t bridges = 0;  ///< number of bridges
    double minFilm = 0.0;     ///< smallest film [m³] (0 for no particles)
    double minBridge = 0.0;   ///< smallest bridge volume [m³] (0 for no bridges)

    double total() const { return film + bridge; }

    /// Takes stock of the particles' films and the list's bridges.
    static LiquidInventory of(const core::Particles& particles, const neighbour::VerletList& list);
};

}  // namespace pendular::transfer
