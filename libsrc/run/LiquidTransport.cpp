// Liquid side of a run: transfer model, wet/dry layers, booking, flux measurements.
#include "run/LiquidTransport.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "measure/TransportMeasurement.hpp"
#include "transfer/liquid/LiquidInventory.hpp"

namespace pendular::run {

LiquidTransport::LiquidTransport(transfer::LiquidModel model, const Settings& settings)
    : model_(std::move(model)), s_(settings) {
    referenceFilm_ = std::visit([](const auto& m) { return m.referenceFilm(); }, model_);
}

void LiquidTransport::initialise(solver::DemSolver& dem) {
    auto& p = dem.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
        p.liquid()[i] = s_.layers.linearProfile(p.position()[i].y(), referenceFilm_);
    for (auto& h : dem.neighbours().history()) {
        h.hasBridge = false;
        h.bridgeVolume = 0.0;
    }
    beforeStep(dem);
    dem.updateNeighbours();
    // No bridges yet; the profile already satisfies the layers: nothing to book before the
    // start.
    const auto b = s_.layers.applyLiquid(p, dem.neighbours(), referenceFilm_, {});
    (void)b;
    initial_ = transfer::LiquidInventory::of(p, dem.neighbours()).total();
    injected_ = removed_ = maxBalanceError_ = 0.0;
}

void LiquidTransport::beforeStep(solver::DemSolver& dem) const {
    // Round the film range up so the list is not rebuilt every time a film grows a little.
    const double range = transfer::LiquidTransfer::interactionRange(model_, dem.particles());
    if (range > dem.interactionRange()) dem.setInteractionRange(1.25 * range);
    // The force loop lists the pairs within that range: the transfer pass screens only those
    // and the pairs that hold a bridge.
    dem.setNearPairsWanted(true);
}

void LiquidTransport::afterStep(solver::DemSolver& dem) {
    const auto near = dem.nearPairs();
    transfer_.apply(model_, dem.particles(), dem.box(), dem.neighbours(), dem.timeStep(),
                    near ? &*near : nullptr);
    const auto b = s_.layers.applyLiquid(dem.particles(), dem.neighbours(), referenceFilm_,
                                         transfer_.trackedPairs());
    injected_ += b.injected;
    removed_ += b.removed;
}

double LiquidTransport::balanceError(const solver::DemSolver& dem) const {
    const auto inv = transfer::LiquidInventory::of(dem.particles(), dem.neighbours());
    if (inv.minFilm < 0.0 || inv.minBridge < 0.0)
        throw std::runtime_error("liquid transfer produced a negative volume (film " +
                                 std::to_string(inv.minFilm) + ", bridge " +
                                 std::to_string(inv.minBridge) + " m^3)");
    const double expected = initial_ + injected_ - removed_;
    const double scale = std::max({initial_ + injected_, referenceFilm_, 1e-300});
    return std::abs(inv.total() - expected) / scale;
}

TransportSample LiquidTransport::sample(const solver::DemSolver& dem) {
    using measure::TransportMeasurement;
    const auto& p = dem.particles();
    const auto& list = dem.neighbours();
    const auto hist = list.history();
    TransportSample t;
    t.qCond =
        TransportMeasurement::conductiveFlux(p, dem.box(), list, s_.region, [&](std::size_t k) {
            return std::pair<double, double>{hist[k].rateI, hist[k].rateJ};
        });
    t.qConv = TransportMeasurement::convectiveFlux(p, p.liquid(), s_.region);
    const double scale = -s_.rateScale * s_.imposedGradient / s_.diameter;
    // No liquid (model none): nothing to scale with, the fluxes are zero.
    t.qCondStar = scale != 0.0 ? t.qCond.y() / scale : 0.0;
    t.qConvStar = scale != 0.0 ? t.qConv.y() / scale : 0.0;
    const auto profile =
        TransportMeasurement::profile(p, p.liquid(), dem.box().length(), s_.profileBins, s_.region);
    t.fittedGradient = profile.slope;
    const double fitted = -s_.rateScale * profile.slope / s_.diameter;
    t.qCondStarFitted = fitted != 0.0 ? t.qCond.y() / fitted : 0.0;
    t.qConvStarFitted = fitted != 0.0 ? t.qConv.y() / fitted : 0.0;
    const auto z = TransportMeasurement::coordination(p, dem.box(), list, s_.region);
    t.Zc = z.contacts;
    t.Zb = z.bridges;
    t.balanceRelError = balanceError(dem);
    maxBalanceError_ = std::max(maxBalanceError_, t.balanceRelError);
    return t;
}

nlohmann::json LiquidTransport::books(const solver::DemSolver& dem) const {
    const auto inv = transfer::LiquidInventory::of(dem.particles(), dem.neighbours());
    return {
        {"initial", initial_},    {"injected", injected_},      {"removed", removed_},
        {"films", inv.film},      {"bridges", inv.bridge},      {"bridgeCount", inv.bridges},
        {"minFilm", inv.minFilm}, {"minBridge", inv.minBridge}, {"maxRelError", maxBalanceError_}};
}

}  // namespace pendular::run
