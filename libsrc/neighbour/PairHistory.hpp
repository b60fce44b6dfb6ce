// State a pair carries from step to step (tangential spring, contact flag, liquid bridge).
#pragma once

#include "core/Vector.hpp"

namespace pendular::neighbour {

/// Per-pair history, stored in an array aligned with the Verlet list and carried to the new
/// list at every rebuild by particle id.
struct PairHistory {
    /// Tangential spring u_t [m] (Eq. 3), kept in the current tangent plane.
    Vec3 springT = Vec3::Zero();
    /// Liquid bridge volume V_b [m^3] (Eqs. 14–23); meaningful only when hasBridge.
    double bridgeVolume = 0.0;
    /// Share n of the bridge that goes back to the lower-index particle of the pair at rupture
    /// (Eqs. 12, 16); stored at formation (docs/physics.md §4 Decision for unequal spheres).
    double bridgeRatio = 0.5;
    /// Liquid rates Q_i, Q_j [m^3/s] into the lower- and higher-index particle of the pair in
    /// the last step: volume actually moved divided by Δt (docs/physics.md §4, §6).
    double rateI = 0.0;
    double rateJ = 0.0;
    /// Surfaces touched (δ > 0) at the last force evaluation (owned by the contact loop).
    bool touched = false;
    /// Surfaces touched at the previous liquid-transfer step (owned by the transfer pass;
    /// model B1 exchanges when this was true and the surfaces no longer touch).
    bool transferContact = false;
    /// A liquid bridge exists.
    bool hasBridge = false;

    /// Whether the liquid transfer pass must look at this pair at its next step whatever its
    /// distance: it holds a bridge, or its surfaces touched at the last transfer step.
    bool carriesTransferState() const { return hasBridge || transferContact; }

    /// Whether this history must survive a rebuild (anything not at its default).
    bool carriesState() const {
        return touched || transferContact || hasBridge || springT.x() != 0.0 ||
               springT.y() != 0.0 || springT.z() != 0.0;
    }
};

}  // namespace pendular::neighbour
