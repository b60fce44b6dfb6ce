// What every contact law provides: the concept that the registry asserts for each of its models.
#pragma once

#include <concepts>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "contact/ContactContext.hpp"
#include "contact/ContactLane.hpp"
#include "core/Dictionary.hpp"
#include "core/Vector.hpp"

namespace pendular::contact {

/// One entry a law adds to a report: the dry-run plan (name, value, unit, note) or summary.json's
/// parameters (name and value, or name and text when `text` is not empty).
struct ContactEntry {
    std::string name;
    double value = 0.0;
    std::string unit;
    std::string note;
    std::string text;

    /// A number, with its unit and note for the plan.
    static ContactEntry number(std::string name, double value, std::string unit = "",
                               std::string note = "") {
        return {std::move(name), value, std::move(unit), std::move(note), ""};
    }
    /// A word (summary.json).
    static ContactEntry word(std::string name, std::string text) {
        return {std::move(name), 0.0, "", "", std::move(text)};
    }
};

/// The closed-form head-on collision of an equal pair at relative speed v, which
/// binaryCollision reports beside what it measures (docs/physics.md §1, §8).
struct CollisionTheory {
    double restitution;  ///< e_n the law gives
    double duration;     ///< contact time [s]
    double maxOverlap;   ///< largest overlap without damping [m] (damping only lowers it)
};

/// What a law sets among the case's derived parameters (run::ParticleParameters).
struct ContactCaseParameters {
    /// k_t/k_n = η_t/η_n of a linear law; 0 when the law has no such constant.
    double stiffnessRatio = 0.0;
    /// η_n of the equal pair [kg/s]; 0 when the law's damping is not a constant.
    double normalDamping = 0.0;
    /// The law's own Y* [Pa]; 0 to keep the Y_eff that Eqs. 8–9 give for k_n.
    double effectiveYoungsModulus = 0.0;
    /// Whether the law takes the linear stiffness contact.stiffness.
    bool takesStiffness = true;
};

/// The per-pair history a law keeps (neighbour::PairHistory holds it, reorders and checkpoints
/// it): the number of tangential springs u_t, 0 or 1.
struct ContactHistory {
    int tangentialSprings = 1;
};

/// The kernel of a law on one pair in components (ContactLane): force and torques of a
/// touching pair, updating the spring. The solver runs it in SIMD lanes (solver::ContactBatch).
template <class K>
concept ContactKernel = std::copy_constructible<K> &&
    requires(const K& k, const ContactLane::Geometry& g, const ContactLane::Motion& m, double dt,
             ContactLane::Spring& s) {
    { k(g, m, dt, s) } -> std::same_as<ContactLane::Force>;
};

/// A contact law: one class, registered by one row of contact::ContactModel. `context` is the
/// case's equal pair (ContactContext), v a relative speed [m/s].
///  - typeName, the word of `contact.model`; read(dict, context), its factory (ModelRegistry);
///  - kernel(), the pair loop's form; history, the per-pair state it needs;
///  - contactTime(context, v): t_c of the equal pair, from which Δt = t_c/N_tc;
///  - collision(context, m_eff, v): the closed-form head-on collision (binaryCollision's
///    theory), m_eff being the colliding pair's effective mass as the run computes it;
///  - planEntries(t_c): the dry-run plan's lines on the law; summaryEntries(context):
///    summary.json's; caseParameters(context): what it sets of the case's parameters;
///  - normalForce(δ, v_n, r_i, r_j, m_eff) and elasticEnergy(δ, u_t, r_i, r_j), for reports.
template <class L>
concept ContactLaw = requires(const L& law, const core::Dictionary& dict,
                              const ContactContext& context, double x, const Vec3& u) {
    { L::typeName } -> std::convertible_to<std::string_view>;
    { L::read(dict, context) } -> std::same_as<L>;
    { law.kernel() } -> ContactKernel;
    { L::history } -> std::convertible_to<ContactHistory>;
    { law.contactTime(context, x) } -> std::same_as<double>;
    { law.collision(context, x, x) } -> std::same_as<CollisionTheory>;
    { law.planEntries(x) } -> std::same_as<std::vector<ContactEntry>>;
    { law.summaryEntries(context) } -> std::same_as<std::vector<ContactEntry>>;
    { law.caseParameters(context) } -> std::same_as<ContactCaseParameters>;
    { law.normalForce(x, x, x, x, x) } -> std::same_as<double>;
    { law.elasticEnergy(x, u, x, x) } -> std::same_as<double>;
}
&&(L::history.tangentialSprings == 0 || L::history.tangentialSprings == 1);

}  // namespace pendular::contact
