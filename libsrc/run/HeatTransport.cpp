// Heat side of a run: conduction model, hot/cold layers, booking, heat flux measurements.
#include "run/HeatTransport.hpp"

#include <cmath>

#include "measure/TransportMeasurement.hpp"

namespace pendular::run {

HeatTransport::HeatTransport(transfer::HeatModel model, const Settings& settings)
    : model_(std::move(model)), s_(settings) {
    if (const auto* c = std::get_if<transfer::HeatConduction>(&model_)) {
        conductivity_ = c->coefficients().conductivity;
        heatCapacity_ = c->heatCapacity();
        referenceTemperature_ = c->referenceTemperature();
    }
}

void HeatTransport::initialise(solver::DemSolver& dem) {
    auto& p = dem.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
        p.temperature()[i] = s_.layers.linearProfile(p.position()[i].y(), 1.0);
    s_.layers.applyTemperature(p, heatCapacity_, referenceTemperature_);
    initial_ = transfer::HeatTransfer::thermalEnergy(p, heatCapacity_, referenceTemperature_);
    injected_ = removed_ = maxBalanceError_ = 0.0;
}

void HeatTransport::afterStep(solver::DemSolver& dem) {
    const auto near = dem.nearPairs();
    transfer_.apply(model_, dem.particles(), dem.box(), dem.neighbours(), dem.timeStep(),
                    near ? &*near : nullptr);
    // From the next step on the force loop lists the pairs near contact: the pass then need
    // not screen every listed pair again.
    dem.setNearPairsWanted(true);
    const auto b = s_.layers.applyTemperature(dem.particles(), heatCapacity_, referenceTemperature_);
    injected_ += b.injected;
    removed_ += b.removed;
    maxBalanceError_ = std::max(maxBalanceError_, balanceError(dem));
}

double HeatTransport::balanceError(const solver::DemSolver& dem) const {
    const double total =
        transfer::HeatTransfer::thermalEnergy(dem.particles(), heatCapacity_, referenceTemperature_);
    const double expected = initial_ + injected_ - removed_;
    const double scale = std::max(initial_ + injected_, 1e-300);
    return std::abs(total - expected) / scale;
}

TransportSample HeatTransport::sample(const solver::DemSolver& dem) const {
    using measure::TransportMeasurement;
    const auto& p = dem.particles();
    const auto rates = transfer_.rates();
    TransportSample t;
    if (rates.size() == dem.neighbours().pairCount())
        t.qCond = TransportMeasurement::conductiveFlux(p, dem.box(), dem.neighbours(), s_.region,
                                                       [&](std::size_t k) {
                                                           return std::pair<double, double>{
                                                               rates[k], -rates[k]};
                                                       });
    const auto content = TransportMeasurement::heatContent(p, heatCapacity_, referenceTemperature_);
    t.qConv = TransportMeasurement::convectiveFlux(p, content, s_.region);
    const double gradient = referenceTemperature_ / s_.layerDistance;
    const double scale = -conductivity_ * gradient;
    t.qCondStar = scale != 0.0 ? t.qCond.y() / scale : 0.0;
    t.qConvStar = scale != 0.0 ? t.qConv.y() / scale : 0.0;
    const auto profile = TransportMeasurement::profile(p, p.temperature(), dem.box().length(),
                                                       s_.profileBins, s_.region);
    t.fittedGradient = profile.slope * referenceTemperature_;
    const double fitted = -conductivity_ * t.fittedGradient;
    t.qCondStarFitted = fitted != 0.0 ? t.qCond.y() / fitted : 0.0;
    t.qConvStarFitted = fitted != 0.0 ? t.qConv.y() / fitted : 0.0;
    const auto z = TransportMeasurement::coordination(p, dem.box(), dem.neighbours(), s_.region);
    t.Zc = z.contacts;
    t.Zb = 0.0;
    t.balanceRelError = balanceError(dem);
    return t;
}

nlohmann::json HeatTransport::books(const solver::DemSolver& dem) const {
    return {{"initial", initial_},
            {"injected", injected_},
            {"removed", removed_},
            {"total", transfer::HeatTransfer::thermalEnergy(dem.particles(), heatCapacity_,
                                                           referenceTemperature_)},
            {"maxRelError", maxBalanceError_}};
}

}  // namespace pendular::run
