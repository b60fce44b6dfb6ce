// Geometry of films and pendular bridges between two wetted spheres (Eqs. 13, 17, 22).
#include "transfer/liquid/LiquidBridge.hpp"

#include <algorithm>

namespace pendular::transfer {

double LiquidBridge::maxFilmThickness(std::span<const double> films,
                                      std::span<const double> radii) {
    double h = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i)
        h = std::max(h, filmThickness(films[i], radii[i]));
    return h;
}

}  // namespace pendular::transfer
