// A straight chain of equal touching spheres along y (the static-chain test of docs/physics.md §8).
#pragma once

#include <cstddef>
#include <optional>

#include "core/Particles.hpp"

namespace pendular::setup {

/// What OrderedChain::generate built.
struct OrderedChainResult {
    core::Particles particles;  ///< ids 0..N_p−1 in order along +y (id 0 lowest), at rest
    double boxLength;           ///< edge H [m] of the periodic cube holding the chain
    double spacing;             ///< centre spacing s [m]
};

/// N_p equal spheres of diameter d_p on a straight line along y with centre spacing s, by
/// default s = d_p (1 − 10⁻⁶) so that every neighbour pair overlaps by δ = 10⁻⁶ d_p and is in
/// contact (docs/physics.md §8, "static ordered chain"). SI units.
///
/// Guarantees: the chain is centred in the cube, x = z = H/2, y_k = H/2 + (k − (N_p−1)/2) s for
/// id k, so index = id; the box edge is H = max((N_p + 3) d_p, (N_p − 1) s + 4 d_p), leaving a
/// gap of at least 3 d_p between the chain's ends through the periodic boundary, so the only
/// contacts are the N_p − 1 neighbour pairs (requires s > d_p/2 so next-nearest neighbours do
/// not touch; s < d_p for contact). Radius d_p/2, velocities, liquid and temperature zero.
/// Invalid arguments throw std::invalid_argument.
class OrderedChain {
public:
    /// s / d_p of the study's chain (docs/physics.md §8).
    static constexpr double defaultSpacingFactor = 1.0 - 1e-6;

    /// count = N_p >= 1; spacing s [m] in (d_p/2, ∞), default d_p · defaultSpacingFactor.
    static OrderedChainResult generate(std::size_t count, double diameter, double density,
                                       std::optional<double> spacing = std::nullopt);
};

}  // namespace pendular::setup
