// A test-only third contact law: a linear spring with one dashpot for every pair, no friction.
#pragma once

#include <string_view>
#include <vector>

#include "contact/ContactContext.hpp"
#include "contact/ContactLane.hpp"
#include "contact/ContactLaw.hpp"
#include "core/Dictionary.hpp"
#include "core/Vector.hpp"

namespace pendular::contact::test {

/// f_n = k_n δ − η_n v_n with a constant η_n (`contact.normalDamping` [kg/s], 0 by default)
/// and no tangential force. Unlike LinearSpringDashpot, whose η_n grows with sqrt(m_eff) so
/// that every pair has the restitution e_n, a pair of effective mass m here has
/// ω = sqrt(k_n/m − η_n²/(4 m²)), t_c = π/ω and e = exp(−π η_n/(2 m ω)) (Eqs. 5–7): a heavier
/// pair bounces more. It keeps no per-pair history. It exists to prove that a law is its own
/// file pair plus one row of a ContactLaws list (tests/contact/ThirdContactLawTest.cpp).
class ConstantDashpot {
public:
    static constexpr std::string_view typeName = "constantDashpot";
    static constexpr ContactHistory history{.tangentialSprings = 0};

    ConstantDashpot(double kn, double normalDamping);
    /// k_n from the context, η_n from contact.normalDamping (>= 0).
    static ConstantDashpot read(const core::Dictionary& dict, const ContactContext& context);

    struct Kernel {
        double kn;    ///< k_n [N/m]
        double etan;  ///< η_n [kg/s]

        [[gnu::always_inline]] inline ContactLane::Force operator()(const ContactLane::Geometry& g,
                                                                    const ContactLane::Motion& m,
                                                                    double /*dt*/,
                                                                    ContactLane::Spring&) const {
            const ContactLane::Slip v = ContactLane::slip(g, m);
            const double fn = kn * g.overlap - etan * v.vn;
            return {fn * g.nx, fn * g.ny, fn * g.nz, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, fn};
        }
    };
    Kernel kernel() const { return {kn_, etan_}; }

    /// ω of a pair of effective mass m [1/s].
    double frequency(double effectiveMass) const;
    /// t_c = π/ω of the equal pair [s].
    double contactTime(const ContactContext& context, double v) const;
    /// Eqs. 5–7 with the colliding pair's m_eff.
    CollisionTheory collision(const ContactContext& context, double effectiveMass, double v) const;
    std::vector<ContactEntry> planEntries(double contactTime) const;
    std::vector<ContactEntry> summaryEntries(const ContactContext& context) const;
    ContactCaseParameters caseParameters(const ContactContext& context) const;
    double normalForce(double overlap, double vn, double, double, double) const {
        return kn_ * overlap - etan_ * vn;
    }
    double elasticEnergy(double overlap, const Vec3&, double, double) const {
        return 0.5 * kn_ * overlap * overlap;
    }

private:
    double kn_;
    double etan_;
};

}  // namespace pendular::contact::test
