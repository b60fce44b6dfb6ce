// The contact models by the name a case file uses: `contact.model = hertzMindlin`.
#pragma once

#include <string_view>
#include <variant>

#include "contact/ContactContext.hpp"
#include "contact/ContactLaw.hpp"
#include "contact/HertzMindlin.hpp"
#include "contact/LinearSpringDashpot.hpp"
#include "core/ModelRegistry.hpp"

namespace pendular::contact {

/// A variant of contact laws, each checked against the ContactLaw concept (a law that lacks a
/// part fails to compile here, naming it).
template <ContactLaw... Laws>
using ContactLaws = std::variant<Laws...>;

/// One contact model of a run: the registry row. The solver visits it once per step and runs
/// the pair loop as a template over the concrete law (no virtual call per pair;
/// docs/performance.md, "Solver"); everything else asks the law through std::visit. A new law
/// is its own file pair (a class modelling ContactLaw) and its name in this list.
using ContactModel = ContactLaws<LinearSpringDashpot, HertzMindlin>;

/// Whether every alternative of a variant is a contact law.
template <class Model>
inline constexpr bool everyContactLaw = false;
template <class... Laws>
inline constexpr bool everyContactLaw<std::variant<Laws...>> = (ContactLaw<Laws> && ...);
static_assert(everyContactLaw<ContactModel>);

/// The registration table of the contact models (core::ModelRegistry): every run has one, the
/// first (linearSpringDashpot, the study's) is the default.
struct ContactModelKind {
    using Model = ContactModel;
    using Context = ContactContext;
    static constexpr bool optional = false;
    static constexpr std::string_view name = "contact";
    static constexpr std::string_view modelKey = "contact.model";
    /// Keys of the contact models beyond those of ContactContext (which ParticleParameters
    /// reads for every model).
    static constexpr std::string_view keys[] = {"contact.model", "contact.stiffnessRatio"};
};

using ContactModelRegistry = core::ModelRegistry<ContactModelKind>;

/// Duration of a head-on collision of an equal pair at relative speed v by the model's closed
/// form (the law's contactTime: Eqs. 5–6 for the linear spring, any v; Hertz's undamped t_c
/// for hertzMindlin) [s].
template <class Model>
double contactTimeOf(const Model& model, const ContactContext& context, double v) {
    return std::visit([&](const auto& law) { return law.contactTime(context, v); }, model);
}

}  // namespace pendular::contact
