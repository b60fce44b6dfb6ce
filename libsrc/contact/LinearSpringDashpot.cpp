// Linear spring–dashpot contact with a Coulomb-truncated tangential spring (docs/physics.md §1).
#include "contact/LinearSpringDashpot.hpp"

#include <stdexcept>

#include "contact/ContactParameters.hpp"

namespace pendular::contact {

LinearSpringDashpot::LinearSpringDashpot(const Coefficients& c) : c_(c) {
    if (!(c.kn > 0.0)) throw std::invalid_argument("LinearSpringDashpot: k_n must be positive");
    if (!(c.stiffnessRatio > 0.0))
        throw std::invalid_argument("LinearSpringDashpot: stiffness ratio must be positive");
    if (!(c.friction >= 0.0))
        throw std::invalid_argument("LinearSpringDashpot: friction must be non-negative");
    kt_ = c.stiffnessRatio * c.kn;
    betaN_ = ContactParameters::dampingFactor(c.restitution);
    // η_t = ratio η_n and k_t = ratio k_n: η_t = ratio β_n sqrt(m k_n).
    betaT_ = c.stiffnessRatio * betaN_;
}

// Out of line: compiled with the library's instruction set (FMA with -march=native), like
// ContactBatch's lanes, whatever the caller's flags.
ContactForce LinearSpringDashpot::force(const ContactGeometry& g, double ri, double rj,
                                        const Vec3& wi, const Vec3& wj, double effectiveMass,
                                        double dt, Vec3& springT) const {
    const ContactLane::Geometry geometry{g.normal.x(), g.normal.y(), g.normal.z(), g.overlap};
    const ContactLane::Motion motion{g.relativeVelocity.x(),
                                     g.relativeVelocity.y(),
                                     g.relativeVelocity.z(),
                                     wi.x(),
                                     wi.y(),
                                     wi.z(),
                                     wj.x(),
                                     wj.y(),
                                     wj.z(),
                                     ri,
                                     rj,
                                     effectiveMass};
    ContactLane::Spring spring{springT.x(), springT.y(), springT.z()};
    const ContactLane::Force f = kernel()(geometry, motion, dt, spring);
    springT = Vec3(spring.ux, spring.uy, spring.uz);
    ContactForce out;
    out.force = Vec3(f.fx, f.fy, f.fz);
    out.torqueI = Vec3(f.tix, f.tiy, f.tiz);
    out.torqueJ = Vec3(f.tjx, f.tjy, f.tjz);
    out.normalForce = f.normalForce;
    return out;
}

}  // namespace pendular::contact
