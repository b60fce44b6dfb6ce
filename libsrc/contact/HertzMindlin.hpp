// Hertz normal and Mindlin–Deresiewicz tangential contact with Tsuji damping (docs/physics.md §1).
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

/// Hertz–Mindlin contact of elastic spheres as LIGGGHTS's `model hertz` / `tangential history`
/// defines it (docs/physics.md §1, "Hertz–Mindlin"), per pair of radii r_i, r_j:
///   R* = r_i r_j/(r_i + r_j), a = sqrt(R* δ), S_n = 2 Y* a, S_t = 8 G* a,
///   f_n = (2/3) S_n δ − η_n v_n      (Hertz 1882: (4/3) Y* sqrt(R*) δ^{3/2}),
///   f_t = −S_t u_t − η_t v_t, |f_t| <= μ|f_n|   (Mindlin & Deresiewicz 1953, no-slip stiffness),
///   η_{n,t} = 2 sqrt(5/6) β sqrt(S_{n,t} m_eff), β = −ln e_n / sqrt(ln² e_n + π²)
/// (Tsuji, Tanaka & Ishida 1992: damping ∝ δ^{1/4}, so that the restitution does not depend
/// on the impact speed). With the normal force not clipped at zero, as in the linear model,
/// the restitution of a head-on collision is e_n exactly (checked by integration, tests/contact
/// and the binaryCollision/hertz tutorial). The tangential spring, its rotation, the Coulomb
/// cut and the lever arms are those of LinearSpringDashpot (ContactLane::tangential), with the
/// tangential stiffness S_t of the current overlap.
///
/// Y* = Y/(2(1 − ν²)) and G* = Y/(4(2 − ν)(1 + ν)) for spheres of one material (Young's
/// modulus Y, Poisson's ratio ν).
///
/// Case keys (constant/particleProperties): contact.model = hertzMindlin, contact.youngsModulus
/// Y or, in a shear case, the Y that gives the same largest overlap at v_char as the linear
/// spring of shear.gammaStar (ParticleParameters), contact.poissonRatio (0.45),
/// contact.restitution (0.9), contact.friction (0.1).
class HertzMindlin {
public:
    static constexpr std::string_view typeName = "hertzMindlin";
    /// The tangential spring u_t per pair.
    static constexpr ContactHistory history{.tangentialSprings = 1};

    struct Coefficients {
        double effectiveYoungsModulus;  ///< Y* [Pa]
        double effectiveShearModulus;   ///< G* [Pa]
        double restitution;             ///< e_n in (0, 1]
        double friction;                ///< μ >= 0
    };

    explicit HertzMindlin(const Coefficients& c);
    /// The model of a case (ContactModelRegistry): Y from contact.youngsModulus, or else the Y*
    /// whose largest overlap at v_char matches the context's linear k_n (effectiveYoungsModulusOf
    /// for an equal pair); ν, e_n and μ from the context.
    static HertzMindlin read(const core::Dictionary& dict, const ContactContext& context);
    /// The coefficients of spheres of one material: Y* = Y/(2(1 − ν²)),
    /// G* = Y/(4(2 − ν)(1 + ν)).
    static Coefficients ofMaterial(double youngsModulus, double poissonRatio, double restitution,
                                   double friction);

    const Coefficients& coefficients() const { return c_; }
    double friction() const { return c_.friction; }

    /// The law on one pair in components (see ContactLane and LinearSpringDashpot::Kernel).
    struct Kernel {
        double ystar;     ///< Y* [Pa]
        double gstar;     ///< G* [Pa]
        double damping;   ///< 2 sqrt(5/6) β
        double friction;  ///< μ

        [[gnu::always_inline]] inline ContactLane::Force operator()(const ContactLane::Geometry& g,
                                                                    const ContactLane::Motion& m,
                                                                    double dt,
                                                                    ContactLane::Spring& s) const {
            const ContactLane::Slip v = ContactLane::slip(g, m);
            const double rstar = m.ri * m.rj / (m.ri + m.rj);
            const double a = std::sqrt(rstar * g.overlap);
            const double sn = 2.0 * ystar * a;
            const double st = 8.0 * gstar * a;
            const double etan = damping * std::sqrt(sn * m.meff);
            const double etat = damping * std::sqrt(st * m.meff);
            const double fn = (2.0 / 3.0) * sn * g.overlap - etan * v.vn;
            return ContactLane::tangential(g, v, fn, st, etat, friction, dt, s);
        }
    };

    Kernel kernel() const {
        return {c_.effectiveYoungsModulus, c_.effectiveShearModulus, damping_, c_.friction};
    }

    /// Contact force for a touching pair (δ > 0): the kernel on one pair; updates u_t.
    ContactForce force(const ContactGeometry& g, double ri, double rj, const Vec3& wi,
                       const Vec3& wj, double effectiveMass, double dt, Vec3& springT) const;

    /// Hertz's undamped t_c of the equal pair at relative speed v [s] (contactTime below).
    double contactTime(const ContactContext& context, double v) const;
    /// e_n itself, Hertz's t_c at v lengthened by the damping (dampedCollision), and the
    /// undamped largest overlap (maxOverlap).
    CollisionTheory collision(const ContactContext& context, double effectiveMass, double v) const;
    /// The plan's Y* and t_c.
    std::vector<ContactEntry> planEntries(double contactTime) const;
    /// The model's name, G* and the damping factor 2 sqrt(5/6) β.
    std::vector<ContactEntry> summaryEntries(const ContactContext& context) const;
    /// The law's Y*; it takes no linear stiffness.
    ContactCaseParameters caseParameters(const ContactContext& context) const;

    /// Elastic energy of a touching pair, (8/15) Y* sqrt(R*) δ^{5/2} + ½ S_t |u_t|² [J] (the
    /// tangential part with the stiffness of the current overlap).
    double elasticEnergy(double overlap, const Vec3& springT, double ri, double rj) const;

    /// R* = r_i r_j/(r_i + r_j) [m].
    static double reducedRadius(double ri, double rj) { return ri * rj / (ri + rj); }
    /// Largest overlap of an undamped head-on collision at relative speed v:
    /// δ_max = (15 m_eff v² / (16 Y* sqrt(R*)))^{2/5} [m].
    static double maxOverlap(double effectiveMass, double reducedRadius, double ystar, double v);
    /// Duration of an undamped head-on collision, t_c = c δ_max / v with
    /// c = (4/5) sqrt(π) Γ(2/5)/Γ(9/10) = 2.9432 [s] (Hertz's closed form).
    static double contactTime(double effectiveMass, double reducedRadius, double ystar, double v);
    /// Y* of the Hertz contact whose largest overlap at speed v equals that of a linear spring
    /// k_n (δ_max = v sqrt(m_eff/k_n)): Y* = (15/16) k_n^{5/4} / (sqrt(R*) m_eff^{1/4} v^{1/2}).
    static double effectiveYoungsModulusOf(double kn, double effectiveMass, double reducedRadius,
                                           double v);
    /// Duration of a damped head-on collision relative to the undamped contactTime(), and its
    /// restitution, from the law in units of δ_max and δ_max/v: x'' = −(5/4) x^{3/2} −
    /// c sqrt(15/8) x^{1/4} x', x(0) = 0, x'(0) = 1, until x = 0 again (c = dampingFactor; RK4
    /// with 2·10⁵ steps per unit, relative error < 10⁻⁶). Both are independent of the speed.
    struct DampedCollision {
        double durationFactor;  ///< t_c(e_n)/t_c(1)
        double restitution;     ///< −x'(end)
    };
    static DampedCollision dampedCollision(double restitution);
    /// Normal force f_n = (4/3) Y* sqrt(R*) δ^{3/2} − η_n v_n of a touching pair [N] (reports).
    double normalForce(double overlap, double vn, double ri, double rj, double effectiveMass) const;

    /// 2 sqrt(5/6) β with β = −ln e / sqrt(ln² e + π²) (0 for e = 1).
    static double dampingFactor(double restitution);

private:
    Coefficients c_;
    double damping_;
};

}  // namespace pendular::contact
