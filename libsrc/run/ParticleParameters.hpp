// Particle and contact inputs of a case and the coefficients derived from them
// (docs/physics.md §1, §7).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "contact/ContactModelRegistry.hpp"
#include "io/CaseDictionary.hpp"

namespace pendular::run {

/// The keys of constant/particleProperties shared by every solver, and what follows from them:
/// k_n = ρ_p d_p³ (γ/γ*)² (Eq. 26), η_n from e_n (Eq. 10), t_c (Eqs. 5–6), Δt = t_c/N_tc, and
/// Y_eff for v_char (Eqs. 8–9). Equal spheres of diameter d_p: m_eff = m/2, r_eff = d_p/2.
///
/// Keys: particles.diameter d_p [m] (1e-3), particles.density ρ_p [kg/m³] (1000),
/// contact.model (linearSpringDashpot | hertzMindlin, contact::ContactModelRegistry),
/// contact.restitution e_n (0.9, (0, 1]), contact.friction
/// μ (0.1, >= 0), contact.poissonRatio ν (0.45, [0, 0.5)), contact.stiffnessRatio k_t/k_n (1),
/// contact.characteristicVelocity v_char [m/s] for the reported Y_eff (default γ d_p, or the
/// impact velocity of a collision); the stiffness from one of shear.gammaStar (with
/// shear.shearRate γ [1/s], 10), contact.stiffness k_n [N/m] or contact.youngsModulus Y [Pa]
/// (which of them a solver accepts is its choice); run.stepsPerContactTime N_tc (integer >= 10,
/// so that Δt <= t_c/10). Combinations that pass these ranges but make no sense are refused as
/// well: γ* > maxGammaStar, an e_n that N_tc does not resolve (maxDampingPerStep), and
/// contact.stiffness given together with contact.youngsModulus.
struct ParticleParameters {
    double diameter;
    double density;
    double restitution;
    double friction;
    double poissonRatio;
    double stiffnessRatio;  ///< k_t/k_n of the linear spring (0 for hertzMindlin)
    double shearRate;       ///< γ [1/s]; 0 when the case has no shear
    double gammaStar;       ///< γ* (Eq. 26) of k_n at γ (0 when γ = 0)
    /// The linear stiffness of the case [N/m] (Eq. 26 from γ*, contact.stiffness, or Eqs. 8–9):
    /// the linear spring's k_n; for hertzMindlin the stiffness whose largest overlap at v_char
    /// the Hertz law matches, and the scale of p_c* = p_c d_p/k_n.
    double kn;
    double etan;  ///< η_n of an equal pair [kg/s] (linear spring; 0 for hertzMindlin)
    /// t_c [s] of two spheres of diameter d_p: Eqs. 5–6 for the linear spring, Hertz's undamped
    /// closed form at v_char for hertzMindlin (damping lengthens a Hertz contact, so Δt =
    /// t_c/N_tc errs on the safe side).
    double contactTime;
    long stepsPerContactTime;
    double timeStep;  ///< Δt = t_c/N_tc [s] (of the shortest contact, see below)
    /// t_c [s] of the shortest contact of the bed: contactTime for equal spheres, that of two
    /// spheres of the smallest diameter in a polydisperse bed (resolveSmallestSpheres).
    double shortestContactTime;
    double characteristicVelocity;  ///< v_char [m/s]
    /// Y_eff [Pa]: of k_n at v_char by Eqs. 8–9 for the linear spring; the Y* of the law for
    /// hertzMindlin.
    double effectiveYoungsModulus;
    double youngsModulus;             ///< Y = 2(1 − ν²) Y_eff [Pa]
    double givenYoungsModulus = 0.0;  ///< contact.youngsModulus as given, 0 if not read [Pa]
    /// The contact model (contact.model, ContactModelRegistry).
    contact::ContactModel contact = contact::LinearSpringDashpot({1.0, 1.0, 1.0, 0.0});

    enum class Stiffness { fromGammaStar, fromStiffnessOrModulus };

    /// Reads and validates the keys; throws io::InputError naming file, key, value and range.
    /// defaultStepsPerContactTime is 50 for shear flows (Table 5) and 64 for collisions (Table 2).
    /// velocityKey names, for messages, the key the default v_char comes from (a collision's
    /// collision.velocity).
    static ParticleParameters read(const io::CaseDictionary& dict, Stiffness stiffness,
                                   long defaultStepsPerContactTime,
                                   double defaultCharacteristicVelocity = 0.0,
                                   const char* velocityKey = nullptr);

    /// Largest γ* accepted: beyond it the overlaps of a collision at the shear velocity reach
    /// the particle size and the spring–dashpot derivation (Eqs. 8–10, 26) no longer holds.
    static constexpr double maxGammaStar = 10.0;
    /// Largest η_n Δt/m_eff accepted. A step of the dashpot changes the relative velocity by
    /// this fraction, and the restitution of a discrete collision misses Eq. 7 by up to as much
    /// (the tensile dashpot force acts for part of the step after the overlap ends; measured
    /// with binaryCollision: worst case over the contact phase 2.9 % at e_n = 0.5, N_tc = 50,
    /// where η_n Δt/m_eff = 0.028). 0.1 resolves e_n >= 0.082 at N_tc = 50, >= 0.041 at 64.
    static constexpr double maxDampingPerStep = 0.1;
    /// η_n Δt/m_eff for e_n at N_tc steps per contact time (independent of k_n and m).
    static double dampingPerStep(double restitution, long stepsPerContactTime);
    /// Throws io::InputError naming contact.restitution if e_n is not resolved at N_tc.
    static void checkRestitutionResolved(const io::CaseDictionary& dict, double restitution,
                                         long stepsPerContactTime);

    /// A polydisperse bed whose smallest diameter is d_min (docs/physics.md §15): the pair of
    /// two smallest spheres has the shortest contact (linear spring: k_n one for all pairs, t_c ∝
    /// √m_eff ∝ d^{3/2}, Eqs. 5–6, 10; hertzMindlin at v_char: t_c ∝ (m_eff²/R*)^{1/5} ∝ d), so
    /// Δt = its t_c/N_tc (contact::contactTimeOf) and every contact gets at least N_tc steps.
    /// contactTime, η_n and Y_eff stay those of the d_p pair. No change for d_min >= d_p.
    void resolveSmallestSpheres(double smallestDiameter);
    /// What a contact model's factory and closed forms are told about an equal pair of spheres
    /// of this diameter (the case's e_n, μ, ν, v_char, k_n and given Y).
    contact::ContactContext contactContext(double sphereDiameter) const;

    /// A coefficient derived from the inputs, for checkDerived.
    struct Derived {
        std::string name;
        double value;
        std::string unit;
    };
    /// Throws io::InputError unless every derived value is a finite, positive normal number,
    /// naming them and the inputs they come from (this object's, as read so far), anchored on
    /// the input furthest from its typical value (extreme inputs overflow or underflow k_n,
    /// m_eff and what the contact law forms of them, e.g. η_n² of k_n m_eff).
    void checkDerived(const io::CaseDictionary& dict, const std::vector<Derived>& derived,
                      Stiffness stiffness, const char* velocityKey) const;

    double mass() const;
    double effectiveMass() const { return 0.5 * mass(); }
    const contact::ContactModel& contactModel() const { return contact; }
    /// The contact law's lines of the dry-run plan (its t_c and what else it reports).
    std::vector<contact::ContactEntry> contactPlanEntries() const;
    /// The contact law's closed-form head-on collision of two d_p spheres at relative speed v.
    contact::CollisionTheory collisionTheory(double v) const;
    /// Inputs and derived coefficients for summary.json.
    nlohmann::json toJson() const;
};

}  // namespace pendular::run
