// Linear spring–dashpot contact with a Coulomb-truncated tangential spring (physics.md §1).
#pragma once

#include <cmath>

#include "core/Vector.hpp"

namespace pendular::contact {

/// Geometry of one pair, computed once and handed to the models (conventions.md item 3).
struct ContactGeometry {
    Vec3 normal;          ///< n = (x_i − x_j)/|x_i − x_j|, from j to i
    double distance;      ///< |x_i − x_j| [m]
    double overlap;       ///< δ = r_i + r_j − |x_i − x_j| (Eq. 1) [m]
    Vec3 relativeVelocity;  ///< v_i − v_j (Lees–Edwards image included) [m/s]
};

/// Force on particle i of the pair and the torques on i and j.
struct ContactForce {
    Vec3 force;    ///< on i; j gets −force
    Vec3 torqueI;  ///< τ_i = −(r_i − δ/2) n × f_t
    Vec3 torqueJ;  ///< τ_j = −(r_j − δ/2) n × f_t
    double normalForce;  ///< signed magnitude k_n δ − η_n v_n
};

/// Linear spring–dashpot model of the study (Eqs. 2–4):
///   f_n = (k_n δ − η_n v_n) n,   f_t = −k_t u_t − η_t v_t,   |f_t| ≤ μ |f_n|.
/// Damping per pair: η_n = β_n sqrt(m_eff k_n) with β_n from e_n (Eq. 10), so every pair,
/// equal or not, has the restitution e_n; η_t = β_t sqrt(m_eff k_t) with k_t/k_n = η_t/η_n =
/// stiffnessRatio (design.md `contact.stiffnessRatio`). The normal force is not clipped at zero,
/// so a contact lasts exactly t_c = π/ω (Eqs. 5–7). Sliding (trial |f_t| > μ|f_n|): f_t is
/// scaled to μ|f_n| and the spring set to u_t = −f_t/k_t, so |k_t u_t| = μ|f_n| (Eq. 4).
///
/// Lever arms: f_t acts at the contact point, which lies r_i − δ/2 from x_i and r_j − δ/2 from
/// x_j on the line of centres (as LAMMPS granular does). So τ_i = −(r_i − δ/2) n × f_t,
/// τ_j = −(r_j − δ/2) n × f_t, and the slip is that of the material points there,
/// v_i − v_j − ((r_i − δ/2) w_i + (r_j − δ/2) w_j) × n. physics.md §1 writes the arms as r_i,
/// r_j; they differ by δ/2 (≲ 1 % of r), but with r_i, r_j a pair's forces and torques add
/// −δ n × f_t to the total angular momentum, while with the contact-point arms angular momentum
/// is conserved exactly, and the power of the contact forces is exactly f_t · slip, so sliding
/// can only dissipate.
///
/// Case keys (constant/particleProperties): contact.model = linearSpringDashpot,
/// contact.restitution (0.9), contact.friction (0.1), contact.stiffnessRatio (1).
class LinearSpringDashpot {
public:
    struct Coefficients {
        double kn;            ///< normal stiffness [N/m]
        double restitution;   ///< e_n in (0, 1]
        double stiffnessRatio;  ///< k_t/k_n = η_t/η_n
        double friction;      ///< μ >= 0
    };

    explicit LinearSpringDashpot(const Coefficients& c);

    const Coefficients& coefficients() const { return c_; }
    double kn() const { return c_.kn; }
    double kt() const { return kt_; }
    double friction() const { return c_.friction; }
    /// η_n for a pair of effective mass m_eff (Eq. 10).
    double normalDamping(double effectiveMass) const { return betaN_ * std::sqrt(effectiveMass * c_.kn); }

    /// Contact force for a touching pair (δ > 0). Updates the tangential spring u_t:
    /// rotates it into the tangent plane (keeping its length), adds v_t dt, truncates (Eq. 4).
    /// wi, wj are the angular velocities; the slip is taken at the contact point (see above).
    ContactForce force(const ContactGeometry& g, double ri, double rj, const Vec3& wi,
                       const Vec3& wj, double effectiveMass, double dt, Vec3& springT) const {
        const Vec3& n = g.normal;
        const double armI = ri - 0.5 * g.overlap;
        const double armJ = rj - 0.5 * g.overlap;
        const Vec3 vrel = g.relativeVelocity - (armI * wi + armJ * wj).cross(n);
        const double vn = vrel.dot(n);
        const Vec3 vt = vrel - vn * n;
        const double sqrtMk = std::sqrt(effectiveMass * c_.kn);
        const double etan = betaN_ * sqrtMk;
        const double etat = betaT_ * sqrtMk;
        const double fn = c_.kn * g.overlap - etan * vn;

        // Rotate the spring into the current tangent plane, keeping its length.
        const double len2 = springT.squaredNorm();
        if (len2 > 0.0) {
            springT -= springT.dot(n) * n;
            const double newLen2 = springT.squaredNorm();
            if (newLen2 > 0.0) springT *= std::sqrt(len2 / newLen2);
        }
        springT += vt * dt;

        Vec3 ft = -kt_ * springT - etat * vt;
        const double ftMax = c_.friction * std::abs(fn);
        const double ft2 = ft.squaredNorm();
        if (ft2 > ftMax * ftMax) {
            ft *= ftMax / std::sqrt(ft2);
            springT = -ft / kt_;
        }
        ContactForce out;
        out.force = fn * n + ft;
        const Vec3 nxft = n.cross(ft);
        out.torqueI = -armI * nxft;
        out.torqueJ = -armJ * nxft;
        out.normalForce = fn;
        return out;
    }

private:
    Coefficients c_;
    double kt_;
    double betaN_;
    double betaT_;
};

}  // namespace pendular::contact
