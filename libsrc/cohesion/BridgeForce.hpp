// The force of one liquid bridge on its pair: the capillary and the viscous law together.
#pragma once

#include <variant>

#include "cohesion/BridgeLane.hpp"
#include "cohesion/CapillaryModel.hpp"
#include "cohesion/ViscousModel.hpp"

namespace pendular::cohesion {

/// The magnitudes of the two laws on one bridged pair (BridgeLane: separation, V_b, radii,
/// normal relative velocity): F_cap >= 0 attracts, F_visc resists the normal relative motion.
/// The force on i is normal() n, n the unit vector from j to i; on j the opposite; no torque
/// (docs/physics.md §14). solver::BridgePass adds it in pendular's pair loop; another host (a
/// LAMMPS style) evaluates the same with its own arrays: the kernels once per loop and of() per
/// pair, or the variants' of() for a single pair.
struct BridgeForce {
    double capillary = 0.0;  ///< F_cap [N], >= 0
    double viscous = 0.0;    ///< F_visc [N], of the sign of −v_n

    /// F_visc − F_cap [N]: the component along n of the force on i.
    double normal() const { return viscous - capillary; }
    /// Whether either law exerts a force.
    bool acts() const { return capillary != 0.0 || viscous != 0.0; }

    /// Both laws' kernels (e.g. WillettCapillary::kernel(), PitoisViscous::kernel()) on a pair.
    template <class CapillaryKernel, class ViscousKernel>
    [[gnu::always_inline]] static inline BridgeForce of(const CapillaryKernel& capillaryLaw,
                                                        const ViscousKernel& viscousLaw,
                                                        const BridgeLane& pair) {
        return {capillaryLaw(pair), viscousLaw(pair)};
    }
    /// The run's laws as the registries give them (one std::visit per call).
    static BridgeForce of(const CapillaryModel& capillaryLaw, const ViscousModel& viscousLaw,
                          const BridgeLane& pair) {
        return std::visit(
            [&](const auto& c, const auto& v) { return of(c.kernel(), v.kernel(), pair); },
            capillaryLaw, viscousLaw);
    }
};

}  // namespace pendular::cohesion
