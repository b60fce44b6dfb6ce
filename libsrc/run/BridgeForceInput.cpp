// The liquid bridge forces a case asks for, read once and handed to the pair loop.
#include "run/BridgeForceInput.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

#include "cohesion/BridgeForceContext.hpp"
#include "cohesion/BridgeForceResolution.hpp"
#include "cohesion/CapillaryModelRegistry.hpp"
#include "cohesion/CohesionNumbers.hpp"
#include "cohesion/ViscousModelRegistry.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"

namespace pendular::run {

BridgeForceInput BridgeForceInput::read(const io::CaseDictionary& dict,
                                        const transfer::LiquidModel& model,
                                        const transfer::LiquidContext& context) {
    const auto bridgeContext = cohesion::BridgeForceContext::of(model, context);
    BridgeForceInput in;
    in.parameters = cohesion::BridgeForceParameters::read(dict, bridgeContext);
    const auto capillary = cohesion::CapillaryModelRegistry::create(dict, in.parameters);
    const auto viscous = cohesion::ViscousModelRegistry::create(dict, in.parameters);
    in.pass = solver::BridgePass(capillary, viscous);
    // The keys of the laws not chosen may stay (sweeps switch laws with --set).
    for (const auto key : cohesion::CapillaryModelRegistry::keys()) dict.markUsed(std::string(key));
    for (const auto key : cohesion::ViscousModelRegistry::keys()) dict.markUsed(std::string(key));
    return in;
}

std::optional<double> BridgeForceInput::cohesionOverInertia(double density, double diameter,
                                                            double shearRate) const {
    if (capillaryScale() <= 0.0 || !(shearRate > 0.0)) return std::nullopt;
    return cohesion::CohesionNumbers::overInertia(parameters.requireSurfaceTension(),
                                                  parameters.effectiveRadius(), density, diameter,
                                                  shearRate);
}

double BridgeForceInput::capillaryScale() const {
    if (std::holds_alternative<cohesion::NoCapillaryForce>(pass.capillary())) return 0.0;
    return cohesion::CohesionNumbers::capillaryForce(parameters.requireSurfaceTension(),
                                                     parameters.effectiveRadius());
}

namespace {

/// The key a bound refuses: the property's own, or the other one's when Eq. 21 derived it
/// (with what it derived, for the message).
std::pair<std::string, std::string> boundKey(const cohesion::BridgeForceParameters::Property& p,
                                             std::string_view key, std::string_view otherKey,
                                             const char* unit) {
    if (!p.derived) return {std::string(key), ""};
    char buf[160];
    std::snprintf(buf, sizeof buf, "derives %s = %.4g %s by Eq. 21, which ",
                  std::string(key).c_str(), p.value, unit);
    return {std::string(otherKey), buf};
}

}  // namespace

void BridgeForceInput::checkResolved(const io::CaseDictionary& dict, const Step& step) const {
    using cohesion::BridgeForceParameters;
    using cohesion::BridgeForceResolution;
    const auto sigmaKey = BridgeForceParameters::surfaceTensionKey;
    const auto muKey = BridgeForceParameters::viscosityKey;
    if (const auto* pitois = std::get_if<cohesion::PitoisViscous>(&pass.viscous())) {
        const double mu = parameters.requireViscosity();
        const double cmin = pitois->coefficients().minSeparation;
        const double d = step.smallestDiameter;
        const double perStep =
            BridgeForceResolution::viscousPerStep(mu, cmin, step.density, d, step.timeStep);
        const double limit = BridgeForceResolution::maxViscousPerStep;
        if (perStep > limit) {
            const auto [key, derived] = boundKey(*parameters.viscosity(), muKey, sigmaKey, "Pa s");
            const double n = static_cast<double>(step.stepsPerContactTime);
            char buf[900];
            std::snprintf(
                buf, sizeof buf,
                "%sis not resolved at run.stepsPerContactTime = %ld: the Pitois force "
                "(liquid.viscousForce = pitois) is a dashpot 6 pi mu_l R*^2/s, largest at s_min = "
                "liquid.viscousMinSeparation r_eff = %.3g r_eff, and one step changes the "
                "relative velocity of two spheres of %.4g m by 9 mu_l dt/(c_min rho_p d^2) = "
                "%.3g (allowed: <= %.2g, as for the contact's dashpot: mu_l <= %.3g Pa s at "
                "this step, or run.stepsPerContactTime >= %.0f, or liquid.viscousMinSeparation "
                ">= %.3g; viscous capture itself needs no large mu_l, only a resolved one)",
                derived.c_str(), step.stepsPerContactTime, cmin, d, perStep, limit,
                mu * limit / perStep, std::ceil(n * perStep / limit), cmin * perStep / limit);
            dict.reject(key, buf);
        }
    }
    if (capillaryScale() > 0.0) {
        const double sigma = parameters.requireSurfaceTension();
        const double overlap = BridgeForceResolution::capillaryOverlap(
            sigma, parameters.effectiveRadius(), step.stiffness, step.diameter);
        const double limit = BridgeForceResolution::maxCapillaryOverlap;
        if (overlap > limit) {
            const auto [key, derived] =
                boundKey(*parameters.surfaceTension(), sigmaKey, muKey, "N/m");
            char buf[700];
            std::snprintf(
                buf, sizeof buf,
                "%spulls spheres deeper into contact than the contact resolves: the contact "
                "spring balances a bridge's force F_cap = 2 pi sigma_l r_eff at the overlap "
                "F_cap/(k_n d_p) = %.3g d_p at k_n = %.4g N/m (allowed: <= %.2g d_p: sigma_l <= "
                "%.3g N/m at this k_n, or a stiffer contact: %s)",
                derived.c_str(), overlap, step.stiffness, limit, sigma * limit / overlap,
                step.stiffer);
            dict.reject(key, buf);
        }
    }
}

std::string BridgeForceInput::forceKeys() const {
    std::string keys;
    char buf[200];
    if (const auto* pitois = std::get_if<cohesion::PitoisViscous>(&pass.viscous())) {
        std::snprintf(buf, sizeof buf,
                      "liquid.viscosity = %.4g Pa s%s and liquid.viscousMinSeparation = %.4g of "
                      "liquid.viscousForce = pitois",
                      parameters.requireViscosity(),
                      parameters.viscosity()->derived ? " (derived by Eq. 21)" : "",
                      pitois->coefficients().minSeparation);
        keys = buf;
    }
    if (capillaryScale() > 0.0) {
        std::snprintf(
            buf, sizeof buf, "liquid.surfaceTension = %.4g N/m%s of liquid.bridgeForce = %s",
            parameters.requireSurfaceTension(),
            parameters.surfaceTension()->derived ? " (derived by Eq. 21)" : "",
            std::string(cohesion::CapillaryModelRegistry::nameOf(pass.capillary())).c_str());
        keys += (keys.empty() ? "" : ", ") + std::string(buf);
    }
    return keys;
}

nlohmann::json BridgeForceInput::toJson(double density, double diameter, double shearRate,
                                        double kn) const {
    nlohmann::json j = {{"bridgeForce", cohesion::CapillaryModelRegistry::nameOf(pass.capillary())},
                        {"viscousForce", cohesion::ViscousModelRegistry::nameOf(pass.viscous())}};
    if (const auto& s = parameters.surfaceTension()) {
        j["surfaceTension"] = s->value;
        j["surfaceTensionDerived"] = s->derived;
    }
    if (const auto& m = parameters.viscosity()) {
        j["viscosity"] = m->value;
        j["viscosityDerived"] = m->derived;
    }
    const double fcap = capillaryScale();
    if (fcap > 0.0) {
        j["capillaryForceScale"] = fcap;
        if (const auto bo = cohesionOverInertia(density, diameter, shearRate))
            j["cohesionOverInertia"] = *bo;
        if (kn > 0.0)
            j["cohesionOverStiffness"] = cohesion::CohesionNumbers::overStiffness(
                parameters.requireSurfaceTension(), parameters.effectiveRadius(), kn, diameter);
    }
    return j;
}

}  // namespace pendular::run
