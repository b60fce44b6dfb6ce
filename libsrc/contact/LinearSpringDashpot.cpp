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

LinearSpringDashpot LinearSpringDashpot::read(const core::Dictionary& dict,
                                              const ContactContext& context) {
    const double ratio = dict.getReal("contact.stiffnessRatio", 1.0, core::Range::positive());
    return LinearSpringDashpot({.kn = context.kn,
                                .restitution = context.restitution,
                                .stiffnessRatio = ratio,
                                .friction = context.friction});
}

double LinearSpringDashpot::contactTime(const ContactContext& context, double /*v*/) const {
    const double meff = context.effectiveMass;
    return ContactParameters::contactTime(meff, c_.kn, normalDamping(meff));
}

CollisionTheory LinearSpringDashpot::collision(const ContactContext& context, double effectiveMass,
                                               double v) const {
    return {.restitution = ContactParameters::restitution(effectiveMass, c_.kn,
                                                          normalDamping(context.effectiveMass)),
            .duration = contactTime(context, v),
            .maxOverlap = v * std::sqrt(effectiveMass / c_.kn)};
}

std::vector<ContactEntry> LinearSpringDashpot::planEntries(double contactTime) const {
    return {ContactEntry::number("contactTime", contactTime, "s", "t_c, Eqs. 5-6")};
}

std::vector<ContactEntry> LinearSpringDashpot::summaryEntries(const ContactContext& context) const {
    const double ratio = c_.stiffnessRatio;
    const double etan = normalDamping(context.effectiveMass);
    return {ContactEntry::number("stiffnessRatio", ratio), ContactEntry::number("etan", etan),
            ContactEntry::number("kt", c_.kn * ratio), ContactEntry::number("etat", etan * ratio)};
}

ContactCaseParameters LinearSpringDashpot::caseParameters(const ContactContext& context) const {
    return {.stiffnessRatio = c_.stiffnessRatio,
            .normalDamping = normalDamping(context.effectiveMass),
            .effectiveYoungsModulus = 0.0,
            .takesStiffness = true};
}

// Out of line: compiled with the library's instruction set (FMA with -march=native), like
// ContactBatch's lanes, whatever the caller's flags.
ContactForce LinearSpringDashpot::force(const ContactGeometry& g, double ri, double rj,
                                        const Vec3& wi, const Vec3& wj, double effectiveMass,
                                        double dt, Vec3& springT) const {
    return contactForceOf(kernel(), g, ri, rj, wi, wj, effectiveMass, dt, springT);
}

}  // namespace pendular::contact
