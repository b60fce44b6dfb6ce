// State a pair carries from step to step (tangential spring, contact flag, liquid bridge).
#pragma once

#include "core/Vector.hpp"

namespace pendular::neighbour {

/// Per-pair history, stored in an array aligned with the Verlet list and carried to the new
/// list at every rebuild by particle id (design.md "Per-pair state").
struct PairHistory {
    /// Tangential spring u_t [m] (Eq. 3), kept in the current tangent plane.
    Vec3 springT = Vec3::Zero();
    /// Liquid bridge volume V_b [m^3] (Eqs. 14–23); meaningful only when hasBridge.
    double bridgeVolume = 0.0;
    /// Share n of the bridge that goes back to the lower-index particle of the pair at rupture
    /// (Eqs. 12, 16); stored at formation (physics.md §4 Decision for unequal spheres).
    double bridgeRatio = 0.5;
    /// Surfaces touched (δ > 0) at the end of the previous step.
    bool touched = false;
    /// A liquid bridge exists.
    bool hasBridge = false;

    /// Whether this history must survive a rebuild (anything not at its default).
    bool carriesState() const { return touched || hasBridge || !springT.isZero(0.0); }
};

}  // namespace pendular::neighbour
