// Particle and contact inputs of a case and the coefficients derived from them (physics.md §1, §7).
#include "run/ParticleParameters.hpp"

#include <cmath>
#include <numbers>

#include "contact/ContactParameters.hpp"

namespace pendular::run {

using contact::ContactParameters;
using core::Range;

ParticleParameters ParticleParameters::read(const io::CaseDictionary& dict, Stiffness stiffness,
                                            long defaultStepsPerContactTime,
                                            double defaultCharacteristicVelocity) {
    ParticleParameters p{};
    p.diameter = dict.getReal("particles.diameter", 1e-3, Range::positive());
    p.density = dict.getReal("particles.density", 1000.0, Range::positive());
    dict.getWord("contact.model", "linearSpringDashpot", {"linearSpringDashpot"});
    p.restitution = dict.getReal("contact.restitution", 0.9, Range::leftOpen(0.0, 1.0));
    p.friction = dict.getReal("contact.friction", 0.1, Range::nonNegative());
    p.poissonRatio = dict.getReal("contact.poissonRatio", 0.45, {0.0, true, 0.5, false});
    p.stiffnessRatio = dict.getReal("contact.stiffnessRatio", 1.0, Range::positive());
    p.stepsPerContactTime =
        dict.getInt("run.stepsPerContactTime", defaultStepsPerContactTime, Range::atLeast(10));

    const double meff = 0.5 * p.density * std::numbers::pi * std::pow(p.diameter, 3) / 6.0;
    if (stiffness == Stiffness::fromGammaStar) {
        p.gammaStar = dict.getReal("shear.gammaStar", Range::positive());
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
            dict.markUsed("contact.youngsModulus");
        } else {
            // Eqs. 8–9 solved for k_n with the user's Young's modulus.
            const double y = dict.getReal("contact.youngsModulus", 5e6, Range::positive());
            const double yeff = y / (2.0 * (1.0 - p.poissonRatio * p.poissonRatio));
            p.kn = std::pow(16.0 / 15.0, 0.8) * std::pow(0.5 * p.diameter, 0.4) *
                   std::pow(yeff, 0.8) * std::pow(meff, 0.2) *
                   std::pow(p.characteristicVelocity, 0.4);
        }
    }
    p.etan = ContactParameters::normalDamping(meff, p.kn, p.restitution);
    p.contactTime = ContactParameters::contactTime(meff, p.kn, p.etan);
    p.timeStep = p.contactTime / static_cast<double>(p.stepsPerContactTime);
    p.effectiveYoungsModulus = ContactParameters::effectiveYoungsModulus(
        p.kn, 0.5 * p.diameter, meff, p.characteristicVelocity);
    p.youngsModulus = ContactParameters::youngsModulus(p.effectiveYoungsModulus, p.poissonRatio);
    return p;
}

double ParticleParameters::mass() const {
    return density * std::numbers::pi * diameter * diameter * diameter / 6.0;
}

contact::LinearSpringDashpot ParticleParameters::contactModel() const {
    return contact::LinearSpringDashpot({kn, restitution, stiffnessRatio, friction});
}

nlohmann::json ParticleParameters::toJson() const {
    return {{"diameter", diameter},
            {"density", density},
            {"restitutionTarget", restitution},
            {"friction", friction},
            {"poissonRatio", poissonRatio},
            {"stiffnessRatio", stiffnessRatio},
            {"shearRate", shearRate},
            {"gammaStar", gammaStar},
            {"kn", kn},
            {"etan", etan},
            {"kt", kn * stiffnessRatio},
            {"etat", etan * stiffnessRatio},
            {"contactTime", contactTime},
            {"stepsPerContactTime", stepsPerContactTime},
            {"dt", timeStep},
            {"characteristicVelocity", characteristicVelocity},
            {"effectiveYoungsModulus", effectiveYoungsModulus},
            {"youngsModulus", youngsModulus}};
}

}  // namespace pendular::run
