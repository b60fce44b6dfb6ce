// The liquid bridge forces a case asks for, read once and handed to the pair loop.
#include "run/BridgeForceInput.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "cohesion/BridgeForceContext.hpp"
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
