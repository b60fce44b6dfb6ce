// Heat side of a run: conduction model, hot/cold layers, booking, heat flux measurements.
#include "run/HeatTransport.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "measure/TransportMeasurement.hpp"
#include "transfer/SspRk2.hpp"
#include "transfer/heat/HeatModelRegistry.hpp"

namespace pendular::run {

using core::Range;

std::unique_ptr<HeatTransport> HeatTransport::read(const io::CaseDictionary& dict,
                                                   const Context& context) {
    const transfer::HeatContext heatContext{
        .shearRate = context.shearRate, .diameter = context.diameter, .density = context.density};
    auto model = transfer::HeatModelRegistry::create(dict, heatContext);
    double peclet = 0.0;
    if (context.shearRate != 0.0 && dict.contains("heat.Pe"))
        peclet = dict.getReal("heat.Pe", Range::positive());
    // Coefficients of the heat models not chosen may stay (sweeps switch models).
    for (const auto key : transfer::HeatModelRegistry::keys()) dict.markUsed(std::string(key));
    return std::make_unique<HeatTransport>(std::move(model), context, peclet);
}

HeatTransport::HeatTransport(transfer::HeatModel model, const Context& context, double peclet)
    : model_(std::move(model)), context_(context), peclet_(peclet) {
    std::visit(
        [&](const auto& m) {
            if constexpr (requires { m.coefficients().conductivity; }) {
                conductivity_ = m.coefficients().conductivity;
                heatCapacity_ = m.heatCapacity();
                referenceTemperature_ = m.referenceTemperature();
            }
        },
        model_);
}

std::string_view HeatTransport::modelName() const {
    return transfer::HeatModelRegistry::nameOf(model_);
}

void HeatTransport::initialise(solver::DemSolver& dem) {
    const auto& layers = geometry().layers;
    auto& p = dem.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
        p.temperature()[i] = layers.linearProfile(p.position()[i].y(), 1.0);
    layers.applyTemperature(p, heatCapacity_, referenceTemperature_);
    books_ = {.initial =
                  transfer::HeatTransfer::thermalEnergy(p, heatCapacity_, referenceTemperature_)};
}

void HeatTransport::afterStep(solver::DemSolver& dem) {
    const auto near = dem.nearPairs();
    transfer_.apply(model_, dem.particles(), dem.box(), dem.neighbours(), dem.timeStep(),
                    near ? &*near : nullptr);
    // From the next step on the force loop lists the pairs near contact: the pass then need
    // not screen every listed pair again.
    dem.setNearPairsWanted(true);
    const auto b =
        geometry().layers.applyTemperature(dem.particles(), heatCapacity_, referenceTemperature_);
    books_.injected += b.injected;
    books_.removed += b.removed;
    books_.maxBalanceError = std::max(books_.maxBalanceError, balanceError(dem));
}

double HeatTransport::balanceError(const solver::DemSolver& dem) const {
    const double total = transfer::HeatTransfer::thermalEnergy(dem.particles(), heatCapacity_,
                                                               referenceTemperature_);
    return Transport::balanceError(total, std::max(books_.initial + books_.injected, 1e-300));
}

TransportSample HeatTransport::sample(const solver::DemSolver& dem) {
    using measure::TransportMeasurement;
    const Geometry& g = geometry();
    const auto& p = dem.particles();
    const auto rates = transfer_.rates();
    TransportSample t;
    if (rates.size() == dem.neighbours().pairCount())
        t.qCond = TransportMeasurement::conductiveFlux(
            p, dem.box(), dem.neighbours(), g.region, [&](std::size_t k) {
                return std::pair<double, double>{rates[k], -rates[k]};
            });
    const auto content = TransportMeasurement::heatContent(p, heatCapacity_, referenceTemperature_);
    t.qConv = TransportMeasurement::convectiveFlux(p, content, g.region);
    const double gradient = referenceTemperature_ / g.layerDistance;
    const auto profile = TransportMeasurement::profile(p, p.temperature(), dem.box().length(),
                                                       g.profileBins, g.region);
    t.fittedGradient = profile.slope * referenceTemperature_;
    finishSample(t, dem, -conductivity_ * gradient, -conductivity_ * t.fittedGradient);
    t.Zb = 0.0;
    t.balanceRelError = balanceError(dem);
    return t;
}

void HeatTransport::sampleClasses(const solver::DemSolver& dem, measure::SizeClasses& classes,
                                  ClassSample& out) const {
    const auto& p = dem.particles();
    const auto rates = transfer_.rates();
    const bool haveRates = rates.size() == dem.neighbours().pairCount();
    classes.measure(
        p, dem.box(), dem.neighbours(), geometry().region,
        [&](std::size_t k) {
            const double q = haveRates ? rates[k] : 0.0;
            return std::pair<double, double>{q, -q};
        },
        out.base);
    out.contents.resize(1);
    out.contents[0].first = "temperature";
    classes.meanOf(p, geometry().region, p.temperature(), out.contents[0].second);
}

void HeatTransport::checkTimeStep(const io::CaseDictionary& dict, double dt) const {
    // A static bed takes its step from the fastest relaxation of its actual contacts
    // (transferTime): nothing to bound there.
    if (context_.shearRate == 0.0) return;
    const double d = context_.diameter;
    const double mass = context_.density * std::numbers::pi * d * d * d / 6.0;
    double perStep = 0.0, constant = 1.0;
    std::visit(
        [&](const auto& m) {
            if constexpr (requires { m.conductance(d); }) {
                perStep = m.conductance(0.5 * d) / (mass * m.heatCapacity()) * dt;
                constant = m.coefficients().conductanceConstant;
            }
        },
        model_);
    if (perStep <= transfer::SspRk2::maxPairRatePerStep) return;
    const std::string key = constant > 1.0 ? "heat.conductanceConstant" : "heat.Pe";
    dict.reject(key,
                "makes one contact conduct too fast for the time step: C K delta/(m c_p) at "
                "delta = d_p/2 times " +
                    transfer::SspRk2::pairBoundText(dt, perStep));
}

void HeatTransport::describe(RunPlan& plan) const {
    std::visit(
        [&](const auto& m) {
            if constexpr (requires { m.coefficients().conductivity; })
                plan.add("conductivity", m.coefficients().conductivity, "W/(m K)",
                         context_.shearRate == 0.0 ? "K" : "K from Pe, Eq. 34");
        },
        model_);
}

double HeatTransport::transferTime(const solver::DemSolver& bed) const {
    const double d = context_.diameter;
    const double mass = context_.density * std::numbers::pi * d * d * d / 6.0;
    return std::visit(
        [&](const auto& m) -> double {
            if constexpr (requires { m.conductance(d); }) {
                // Fastest relaxation: max_i Σ_j C K δ_ij / (m_i c_p).
                std::vector<double> g(bed.particles().size(), 0.0);
                const auto off = bed.neighbours().offsets();
                const auto nb = bed.neighbours().neighbours();
                const auto& x = bed.particles().position();
                for (std::size_t i = 0; i + 1 < off.size(); ++i)
                    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
                        Vec3 dd = x[i] - x[nb[k]];
                        bed.box().minimumImage(dd);
                        const double delta = d - dd.norm();
                        if (delta > 0.0) {
                            g[i] += m.conductance(delta);
                            g[nb[k]] += m.conductance(delta);
                        }
                    }
                const double gmax = *std::max_element(g.begin(), g.end());
                if (!(gmax > 0.0))
                    throw std::runtime_error("staticBed: no particle touches another");
                return mass * m.heatCapacity() / gmax;
            } else {
                throw std::invalid_argument("heat model " + std::string(modelName()) +
                                            " has no conductance to take a time step from");
            }
        },
        model_);
}

void HeatTransport::addStock(nlohmann::json& books, const solver::DemSolver& dem) const {
    books["total"] = transfer::HeatTransfer::thermalEnergy(dem.particles(), heatCapacity_,
                                                           referenceTemperature_);
}

void HeatTransport::addModelSummary(nlohmann::json& summary) const {
    summary["Pe"] = peclet_;
    summary["conductivity"] = conductivity_;
}

}  // namespace pendular::run
