// Linear spring–dashpot contact with a Coulomb-truncated tangential spring (docs/physics.md §1).
#pragma once

#include <cmath>
#include <string_view>
#include <vector>

#include "contact/ContactContext.hpp"
#include "contact/ContactLane.hpp"
#include "contact/ContactLaw.hpp"
#include "contact/PairContact.hpp"
#include "core/Dictionary.hpp"
#include "core/Vector.hpp"

namespace pendular::contact {

/// Linear spring–dashpot model of the study (Eqs. 2–4):
///   f_n = (k_n δ − η_n v_n) n,   f_t = −k_t u_t − η_t v_t,   |f_t| ≤ μ |f_n|.
/// Damping per pair: η_n = β_n sqrt(m_eff k_n) with β_n from e_n (Eq. 10), so every pair,
/// equal or not, has the restitution e_n; η_t = β_t sqrt(m_eff k_t) with k_t/k_n = η_t/η_n =
/// stiffnessRatio (`contact.stiffnessRatio`, docs/cases.md). The normal force is not clipped at
/// zero, so a contact lasts exactly t_c = π/ω (Eqs. 5–7). Sliding (trial |f_t| > μ|f_n|): f_t is
/// scaled to μ|f_n| and the spring set to u_t = −f_t/k_t, so |k_t u_t| = μ|f_n| (Eq. 4).
///
/// Lever arms: f_t acts at the contact point, which lies r_i − δ/2 from x_i and r_j − δ/2 from
/// x_j on the line of centres (as LAMMPS granular does). So τ_i = −(r_i − δ/2) n × f_t,
/// τ_j = −(r_j − δ/2) n × f_t, and the slip is that of the material points there,
/// v_i − v_j − ((r_i − δ/2) w_i + (r_j − δ/2) w_j) × n. docs/physics.md §1 writes the arms as r_i,
/// r_j; they differ by δ/2 (≲ 1 % of r), but with r_i, r_j a pair's forces and torques add
/// −δ n × f_t to the total angular momentum, while with the contact-point arms angular momentum
/// is conserved exactly, and the power of the contact forces is exactly f_t · slip, so sliding
/// can only dissipate.
///
/// Case keys (constant/particleProperties): contact.model = linearSpringDashpot,
/// contact.restitution (0.9), contact.friction (0.1), contact.stiffnessRatio (1).
class LinearSpringDashpot {
public:
    static constexpr std::string_view typeName = "linearSpringDashpot";
    /// The tangential spring u_t per pair.
    static constexpr ContactHistory history{.tangentialSprings = 1};
    struct Coefficients {
        double kn;              ///< normal stiffness [N/m]
        double restitution;     ///< e_n in (0, 1]
        double stiffnessRatio;  ///< k_t/k_n = η_t/η_n
        double friction;        ///< μ >= 0
    };

    explicit LinearSpringDashpot(const Coefficients& c);
    /// The model of a case (ContactModelRegistry): k_n, e_n and μ from the context, and
    /// contact.stiffnessRatio k_t/k_n (1, > 0).
    static LinearSpringDashpot read(const core::Dictionary& dict, const ContactContext& context);

    const Coefficients& coefficients() const { return c_; }
    double kn() const { return c_.kn; }
    double kt() const { return kt_; }
    double friction() const { return c_.friction; }
    /// η_n for a pair of effective mass m_eff (Eq. 10).
    double normalDamping(double effectiveMass) const {
        return betaN_ * std::sqrt(effectiveMass * c_.kn);
    }

    /// The law on one pair in components (see ContactLane): the one place its equations are
    /// written. force() runs it on one pair, solver::ContactBatch on SIMD lanes (the pair
    /// loop's form). The rotation of the spring and the Coulomb cut are selects, not branches,
    /// so that the lanes need no branch per pair. The two forms agree to round-off, not bit for
    /// bit: where a select meets an addition, the compiler may contract a multiplication into
    /// an FMA on one side of a scalar branch and not in the lanes (ContactBatchTest).
    struct Kernel {
        double kn;        ///< k_n [N/m]
        double kt;        ///< k_t [N/m]
        double betaN;     ///< η_n = β_n sqrt(m_eff k_n) (Eq. 10)
        double betaT;     ///< η_t = β_t sqrt(m_eff k_n), β_t = (k_t/k_n) β_n
        double friction;  ///< μ

        /// Force and torques of a touching pair (δ > 0); updates the tangential spring u_t:
        /// rotates it into the tangent plane (keeping its length), adds v_t dt, truncates
        /// (Eqs. 2–4). The slip is taken at the contact point (see the class comment).
        [[gnu::always_inline]] inline ContactLane::Force operator()(const ContactLane::Geometry& g,
                                                                    const ContactLane::Motion& m,
                                                                    double dt,
                                                                    ContactLane::Spring& s) const {
            const ContactLane::Slip v = ContactLane::slip(g, m);
            const double sqrtMk = std::sqrt(m.meff * kn);
            const double etan = betaN * sqrtMk;
            const double etat = betaT * sqrtMk;
            const double fn = kn * g.overlap - etan * v.vn;  // Eq. 2
            return ContactLane::tangential(g, v, fn, kt, etat, friction, dt, s);
        }
    };

    /// The kernel with this model's coefficients.
    Kernel kernel() const { return {c_.kn, kt_, betaN_, betaT_, c_.friction}; }

    /// Contact force for a touching pair (δ > 0): the kernel on one pair. Updates the
    /// tangential spring u_t (see Kernel). wi, wj are the angular velocities.
    ContactForce force(const ContactGeometry& g, double ri, double rj, const Vec3& wi,
                       const Vec3& wj, double effectiveMass, double dt, Vec3& springT) const;

    /// Normal force f_n = k_n δ − η_n v_n of a touching pair [N] (reports; the radii play no
    /// part).
    double normalForce(double overlap, double vn, double /*ri*/, double /*rj*/,
                       double effectiveMass) const {
        return c_.kn * overlap - normalDamping(effectiveMass) * vn;
    }

    /// t_c = π/ω of the equal pair (Eqs. 5–6), whatever the speed [s].
    double contactTime(const ContactContext& context, double v) const;
    /// Eqs. 5–7 with η_n of the case's equal pair; the largest overlap v sqrt(m_eff/k_n).
    CollisionTheory collision(const ContactContext& context, double effectiveMass, double v) const;
    /// The plan's t_c.
    std::vector<ContactEntry> planEntries(double contactTime) const;
    /// k_t/k_n, η_n, k_t and η_t of the equal pair.
    std::vector<ContactEntry> summaryEntries(const ContactContext& context) const;
    /// k_t/k_n and η_n of the equal pair.
    ContactCaseParameters caseParameters(const ContactContext& context) const;

    /// Elastic energy stored in a touching pair's springs, ½ k_n δ² + ½ k_t |u_t|² [J] (the
    /// radii, which the Hertz law needs, play no part).
    double elasticEnergy(double overlap, const Vec3& springT, double /*ri*/ = 0.0,
                         double /*rj*/ = 0.0) const {
        return 0.5 * c_.kn * overlap * overlap + 0.5 * kt_ * springT.squaredNorm();
    }

private:
    Coefficients c_;
    double kt_;
    double betaN_;
    double betaT_;
};

}  // namespace pendular::contact
