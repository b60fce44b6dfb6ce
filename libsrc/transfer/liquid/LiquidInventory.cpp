// Bookkeeping of the liquid in a system: films plus bridges (docs/physics.md §4 liquid balance).
#include "transfer/liquid/LiquidInventory.hpp"

#include <algorithm>
#include <cmath>

namespace pendular::transfer {

namespace {
// Neumaier's compensated sum.
struct CompensatedSum {
    double sum = 0.0, carry = 0.0;
    void add(double v) {
        const double t = sum + v;
        if (std::abs(sum) >= std::abs(v))
            carry += (sum - t) + v;
        else
            carry += (v - t) + sum;
        sum = t;
    }
    double value() const { return sum + carry; }
};
}  // namespace

LiquidInventory LiquidInventory::of(const core::Particles& particles,
                                    const neighbour::VerletList& list) {
    LiquidInventory inv;
    CompensatedSum film, bridge;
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
