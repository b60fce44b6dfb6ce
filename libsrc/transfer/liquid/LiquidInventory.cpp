// Bookkeeping of the liquid in a system: films plus bridges (docs/physics.md §4 liquid balance).
#include "transfer/liquid/LiquidInventory.hpp"

#include <algorithm>
#include <cmath>

#include "core/CompensatedSum.hpp"

namespace pendular::transfer {

LiquidInventory LiquidInventory::of(const core::Particles& particles,
                                    const neighbour::VerletList& list) {
    LiquidInventory inv;
    core::CompensatedSum film, bridge;
    const auto& L = particles.liquid();
    for (std::size_t i = 0; i < L.size(); ++i) {
        film.add(L[i]);
        inv.minFilm = i == 0 ? L[i] : std::min(inv.minFilm, L[i]);
    }
    for (const auto& h : list.history()) {
        if (!h.hasBridge) continue;
        bridge.add(h.bridgeVolume);
        inv.minBridge = inv.bridges == 0 ? h.bridgeVolume : std::min(inv.minBridge, h.bridgeVolume);
        ++inv.bridges;
    }
    inv.film = film.value();
    inv.bridge = bridge.value();
    return inv;
}

}  // namespace pendular::transfer
