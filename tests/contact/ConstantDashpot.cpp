// A test-only third contact law: a linear spring with one dashpot for every pair, no friction.
#include "contact/ConstantDashpot.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pendular::contact::test {

ConstantDashpot::ConstantDashpot(double kn, double normalDamping) : kn_(kn), etan_(normalDamping) {
    if (!(kn > 0.0)) throw std::invalid_argument("ConstantDashpot: k_n must be positive");
    if (!(normalDamping >= 0.0))
        throw std::invalid_argument("ConstantDashpot: eta_n must be non-negative");
}

ConstantDashpot ConstantDashpot::read(const core::Dictionary& dict, const ContactContext& context) {
    return ConstantDashpot(context.kn,
                           dict.getReal("contact.normalDamping", 0.0, core::Range::nonNegative()));
}

double ConstantDashpot::frequency(double m) const {
    return std::sqrt(kn_ / m - etan_ * etan_ / (4.0 * m * m));
}

double ConstantDashpot::contactTime(const ContactContext& context, double) const {
    return std::numbers::pi / frequency(context.effectiveMass);
}

CollisionTheory ConstantDashpot::collision(const ContactContext&, double m, double v) const {
    const double omega = frequency(m);
    return {.restitution = std::exp(-std::numbers::pi * etan_ / (2.0 * m * omega)),
            .duration = std::numbers::pi / omega,
            .maxOverlap = v * std::sqrt(m / kn_)};
}

std::vector<ContactEntry> ConstantDashpot::planEntries(double contactTime) const {
    return {ContactEntry::number("contactTime", contactTime, "s", "t_c of the d_p pair")};
}

std::vector<ContactEntry> ConstantDashpot::summaryEntries(const ContactContext&) const {
    return {ContactEntry::word("contactModel", std::string(typeName)),
            ContactEntry::number("etan", etan_)};
}

ContactCaseParameters ConstantDashpot::caseParameters(const ContactContext&) const {
    return {.stiffnessRatio = 0.0,
            .normalDamping = etan_,
            .effectiveYoungsModulus = 0.0,
            .takesStiffness = true};
}

}  // namespace pendular::contact::test
