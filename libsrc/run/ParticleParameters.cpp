// Particle and contact inputs of a case and the coefficients derived from them
// (docs/physics.md §1, §7).
#include "run/ParticleParameters.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "contact/ContactParameters.hpp"
#include "io/NumberText.hpp"

namespace pendular::run {

using contact::ContactParameters;
using core::Range;

ParticleParameters ParticleParameters::read(const io::CaseDictionary& dict, Stiffness stiffness,
                                            long defaultStepsPerContactTime,
                                            double defaultCharacteristicVelocity,
                                            const char* velocityKey) {
    ParticleParameters p{};
    p.diameter = dict.getReal("particles.diameter", 1e-3, Range::positive());
    p.density = dict.getReal("particles.density", 1000.0, Range::positive());
    p.restitution = dict.getReal("contact.restitution", 0.9, Range::leftOpen(0.0, 1.0));
    p.friction = dict.getReal("contact.friction", 0.1, Range::nonNegative());
    p.poissonRatio = dict.getReal("contact.poissonRatio", 0.45, Range::rightOpen(0.0, 0.5));
    p.stepsPerContactTime =
        dict.getInt("run.stepsPerContactTime", defaultStepsPerContactTime, Range::atLeast(10));

    checkRestitutionResolved(dict, p.restitution, p.stepsPerContactTime);

    const double meff = 0.5 * p.density * std::numbers::pi * std::pow(p.diameter, 3) / 6.0;
    if (stiffness == Stiffness::fromGammaStar) {
        p.gammaStar = dict.getReal("shear.gammaStar", Range::positive());
        if (p.gammaStar > maxGammaStar) {
            dict.reject("shear.gammaStar",
                        "is beyond what the linear spring-dashpot contact describes: a collision "
                        "at the shear velocity gamma d_p overlaps by about 0.5 gamma* d_p, and "
                        "measured overlaps reach 0.6 d_p at gamma* = 1 and d_p (centres passing) "
                        "near 10 (allowed: 0 < gamma* <= 10; the study's range ends at 1)");
        }
        p.shearRate = dict.getReal("shear.shearRate", 10.0, Range::positive());
        p.kn = ContactParameters::stiffnessFromShearRate(p.density, p.diameter, p.shearRate,
                                                         p.gammaStar);
        p.characteristicVelocity = dict.getReal("contact.characteristicVelocity",
                                                p.shearRate * p.diameter, Range::positive());
    } else {
        p.shearRate = 0.0;
        p.gammaStar = 0.0;
        p.characteristicVelocity = dict.getReal("contact.characteristicVelocity",
                                                defaultCharacteristicVelocity, Range::positive());
        if (dict.contains("contact.stiffness")) {
            p.kn = dict.getReal("contact.stiffness", Range::positive());
            if (dict.contains("contact.youngsModulus")) {
                dict.getReal("contact.youngsModulus", Range::positive());
                dict.reject("contact.youngsModulus",
                            "is given together with contact.stiffness, which would overrule it; "
                            "give only one of the two");
            }
        } else {
            // Eqs. 8–9 solved for k_n with the user's Young's modulus.
            const double y = dict.getReal("contact.youngsModulus", 5e6, Range::positive());
            p.givenYoungsModulus = y;
            const double yeff = y / (2.0 * (1.0 - p.poissonRatio * p.poissonRatio));
            p.kn = std::pow(16.0 / 15.0, 0.8) * std::pow(0.5 * p.diameter, 0.4) *
                   std::pow(yeff, 0.8) * std::pow(meff, 0.2) *
                   std::pow(p.characteristicVelocity, 0.4);
        }
    }
    // Extreme inputs can overflow or underflow what the contact law forms of them (η_n² of
    // k_n m_eff, ω₀² = k_n/m_eff): refuse them here, naming the inputs, before the law does.
    const std::vector<Derived> derived = {{"k_n", p.kn, "N/m"},
                                          {"m_eff", meff, "kg"},
                                          {"k_n/m_eff", p.kn / meff, "1/s^2"},
                                          {"k_n m_eff", p.kn * meff, "kg^2/s^2"}};
    p.checkDerived(dict, derived, stiffness, velocityKey);
    p.effectiveYoungsModulus = ContactParameters::effectiveYoungsModulus(
        p.kn, 0.5 * p.diameter, meff, p.characteristicVelocity);
    p.youngsModulus = ContactParameters::youngsModulus(p.effectiveYoungsModulus, p.poissonRatio);

    const contact::ContactContext context = p.contactContext(p.diameter);
    p.contact = contact::ContactModelRegistry::create(dict, context);
    // The coefficients of the other contact models may stay in the case (sweeps switch
    // contact.model with --set).
    for (const auto key : contact::ContactModelRegistry::keys()) dict.markUsed(std::string(key));
    const contact::ContactCaseParameters law =
        std::visit([&](const auto& m) { return m.caseParameters(context); }, p.contact);
    // (A shear case takes no contact.stiffness for any model: it is an unknown key there,
    // reported with the others.)
    if (!law.takesStiffness && stiffness == Stiffness::fromStiffnessOrModulus &&
        dict.contains("contact.stiffness"))
        dict.reject("contact.stiffness",
                    "is the stiffness of the linear spring; contact.model = " +
                        std::string(contact::ContactModelRegistry::nameOf(p.contact)) +
                        " takes contact.youngsModulus (or shear.gammaStar in a shear case)");
    p.stiffnessRatio = law.stiffnessRatio;
    p.etan = law.normalDamping;
    if (law.effectiveYoungsModulus > 0.0) {
        // Y* and Y of the law itself (Hertz's reduced radius R* = r/2 of an equal pair; the
        // study's Eq. 9 writes r_eff = r there).
        p.effectiveYoungsModulus = law.effectiveYoungsModulus;
        p.youngsModulus =
            2.0 * (1.0 - p.poissonRatio * p.poissonRatio) * law.effectiveYoungsModulus;
    }
    p.contactTime = contact::contactTimeOf(p.contact, context, p.characteristicVelocity);
    p.timeStep = p.contactTime / static_cast<double>(p.stepsPerContactTime);
    p.shortestContactTime = p.contactTime;
    p.checkDerived(dict,
                   {{"Y_eff", p.effectiveYoungsModulus, "Pa"},
                    {"t_c", p.contactTime, "s"},
                    {"dt", p.timeStep, "s"}},
                   stiffness, velocityKey);
    return p;
}

void ParticleParameters::checkDerived(const io::CaseDictionary& dict,
                                      const std::vector<Derived>& derived, Stiffness stiffness,
                                      const char* velocityKey) const {
    std::string bad;
    for (const auto& d : derived)
        if (!std::isnormal(d.value) || d.value < 0.0)
            bad +=
                (bad.empty() ? "" : ", ") + d.name + " = " + io::exactText(d.value) + " " + d.unit;
    if (bad.empty()) return;
    // The inputs the coefficients come from, with a typical value each: the message is
    // anchored on the one furthest from it (in decades), the likely culprit.
    struct Input {
        std::string key;
        double value, typical;
    };
    std::vector<Input> inputs = {{"particles.diameter", diameter, 1e-3},
                                 {"particles.density", density, 1000.0}};
    if (stiffness == Stiffness::fromGammaStar) {
        inputs.push_back({"shear.shearRate", shearRate, 10.0});
        inputs.push_back({"shear.gammaStar", gammaStar, 0.01});
    } else {
        const bool given = dict.contains("contact.characteristicVelocity") || !velocityKey;
        inputs.push_back(
            {given ? "contact.characteristicVelocity" : velocityKey, characteristicVelocity, 1.0});
        if (givenYoungsModulus > 0.0)
            inputs.push_back({"contact.youngsModulus", givenYoungsModulus, 5e6});
        else
            inputs.push_back({"contact.stiffness", kn, 400.0});
    }
    std::string from, worst;
    double furthest = -1.0;
    for (const auto& in : inputs) {
        from += (from.empty() ? "" : ", ") + in.key + " = " + io::exactText(in.value);
        const double decades = std::abs(std::log10(in.value / in.typical));
        if (decades > furthest) furthest = decades, worst = in.key;
    }
    dict.reject(worst, "gives contact coefficients that are not finite positive numbers (" + bad +
                           ", from " + from +
                           "): an overflow or underflow of extreme values (allowed: inputs "
                           "whose k_n, m_eff, k_n/m_eff, k_n m_eff, Y_eff, t_c and dt are "
                           "finite and positive; docs/physics.md section 11)");
}

void ParticleParameters::checkRestitutionResolved(const io::CaseDictionary& dict,
                                                  double restitution, long steps) {
    const double beta = ContactParameters::dampingFactor(restitution);
    const double n = static_cast<double>(steps);
    const double perStep = dampingPerStep(restitution, steps);
    if (perStep <= maxDampingPerStep) return;
    // Smallest e_n resolved at this N_tc: beta/sqrt(1 - beta²/4) = c with c = limit N_tc/pi.
    const double c = maxDampingPerStep * n / std::numbers::pi;
    const double beta2 = c * c / (1.0 + 0.25 * c * c);
    const double minRestitution = std::exp(-std::numbers::pi / std::sqrt(4.0 / beta2 - 1.0));
    const double minSteps = std::ceil(std::numbers::pi * beta /
                                      (maxDampingPerStep * std::sqrt(1.0 - 0.25 * beta * beta)));
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "is not resolved at run.stepsPerContactTime = %ld: one step of the dashpot "
                  "changes the relative velocity by eta_n dt/m_eff = %.3g, and the measured "
                  "restitution misses Eqs. 5-7 by up to that fraction (allowed: eta_n dt/m_eff "
                  "<= %.2g, i.e. e_n >= %.3g at this N_tc, or N_tc >= %.0f for this e_n)",
                  steps, perStep, maxDampingPerStep, minRestitution, minSteps);
    dict.reject("contact.restitution", buf);
}

double ParticleParameters::dampingPerStep(double restitution, long steps) {
    const double beta = ContactParameters::dampingFactor(restitution);
    // η_n Δt/m_eff = β ω₀ Δt with ω₀Δt = π/(N_tc sqrt(1 − β²/4)) (Eqs. 5–6, 10).
    const double s = std::sqrt(std::max(0.0, 1.0 - 0.25 * beta * beta));
    if (!(s > 0.0)) return INFINITY;
    return beta * std::numbers::pi / (static_cast<double>(steps) * s);
}

void ParticleParameters::resolveSmallestSpheres(double smallestDiameter) {
    if (!(smallestDiameter < diameter)) return;
    // The contact law's closed form for an equal pair of the smallest spheres, at v_char.
    const contact::ContactContext smallest = contactContext(smallestDiameter);
    shortestContactTime = contact::contactTimeOf(contact, smallest, characteristicVelocity);
    timeStep = shortestContactTime / static_cast<double>(stepsPerContactTime);
}

contact::ContactContext ParticleParameters::contactContext(double sphereDiameter) const {
    const double meff = 0.5 * density * std::numbers::pi * std::pow(sphereDiameter, 3) / 6.0;
    return {.diameter = sphereDiameter,
            .effectiveMass = meff,
            .restitution = restitution,
            .friction = friction,
            .poissonRatio = poissonRatio,
            .characteristicVelocity = characteristicVelocity,
            .kn = kn,
            .youngsModulus = givenYoungsModulus};
}

double ParticleParameters::mass() const {
    return density * std::numbers::pi * diameter * diameter * diameter / 6.0;
}

std::vector<contact::ContactEntry> ParticleParameters::contactPlanEntries() const {
    return std::visit([&](const auto& m) { return m.planEntries(contactTime); }, contact);
}

contact::CollisionTheory ParticleParameters::collisionTheory(double v) const {
    return std::visit(
        [&](const auto& m) { return m.collision(contactContext(diameter), effectiveMass(), v); },
        contact);
}

nlohmann::json ParticleParameters::toJson() const {
    nlohmann::json j = {{"diameter", diameter},
                        {"density", density},
                        {"restitutionTarget", restitution},
                        {"friction", friction},
                        {"poissonRatio", poissonRatio}};
    j["shearRate"] = shearRate;
    j["gammaStar"] = gammaStar;
    j["kn"] = kn;
    const auto entries = std::visit(
        [&](const auto& m) { return m.summaryEntries(contactContext(diameter)); }, contact);
    for (const auto& e : entries) {
        if (e.text.empty())
            j[e.name] = e.value;
        else
            j[e.name] = e.text;
    }
    j["contactTime"] = contactTime;
    j["stepsPerContactTime"] = stepsPerContactTime;
    j["dt"] = timeStep;
    j["characteristicVelocity"] = characteristicVelocity;
    j["effectiveYoungsModulus"] = effectiveYoungsModulus;
    j["youngsModulus"] = youngsModulus;
    return j;
}

}  // namespace pendular::run
