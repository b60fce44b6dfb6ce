// Linear spring–dashpot contact with a Coulomb-truncated tangential spring (physics.md §1).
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

}  // namespace pendular::contact
