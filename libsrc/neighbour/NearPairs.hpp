// Listed pairs within a distance of contact, as found by a pass that already screened them.
#pragma once

#include <cstdint>
#include <span>

namespace pendular::neighbour {

/// Slots k (ascending) of the pairs of a VerletList whose surface separation s_c = |x_i − x_j|
/// − r_i − r_j is at most range [m], and possibly some within a relative 1e-9 of it (a superset
/// within round-off): every other listed pair is farther apart. With includesHeld, also every
/// pair that was held (solver::DemSolver::heldPairs()), however far apart. distance2 (when not
/// empty) holds |x_i − x_j|² of each slot (minimum image, as core::LeesEdwardsBox computes it).
/// Valid for the list revision and positions it was found for (solver::DemSolver::nearPairs()).
struct NearPairs {
    std::span<const std::uint32_t> slots;
    double range = 0.0;
    std::span<const double> distance2 = {};
    bool includesHeld = false;
};

}  // namespace pendular::neighbour
