// Geometry of films and pendular bridges between two wetted spheres (Eqs. 13, 17, 22).
#include "transfer/liquid/LiquidBridge.hpp"

#include <algorithm>

namespace pendular::transfer {

double LiquidBridge::maxFilmThickness(const core::Particles& particles) {
    const auto& film = particles.liquid();
    const auto& r = particles.radius();
    double h = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i)
        h = std::max(h, filmThickness(film[i], r[i]));
    return h;
}

}  // namespace pendular::transfer
