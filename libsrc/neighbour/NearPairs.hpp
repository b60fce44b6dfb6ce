// Listed pairs within a distance of contact, as found by a pass that already screened them.
#pragma once

#include <cstdint>
#include <span>

namespace pendular::neighbour {

/// Slots k (ascending) of the pairs of a VerletList whose surface separation s_c = |x_i − x_j|
/// − r_i − r_j is at most range [m], and possibly some within a relative 1e-9 of it (a superset
/// within round-off): every other listed pair is farther apart. Valid for the list revision
/// and positions it was found for (solver::DemSolver::nearPairs()).
struct NearPairs {
    std::span<const std::uint32_t> slots;
    double range = 0.0;
};

}  // namespace pendular::neighbour
