// Liquid side of a run: transfer model, wet/dry layers, booking, flux measurements.
#include "run/LiquidTransport.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "cohesion/CapillaryModelRegistry.hpp"
#include "cohesion/ViscousModelRegistry.hpp"
#include "measure/TransportMeasurement.hpp"
#include "transfer/SspRk2.hpp"
#include "transfer/liquid/LiquidInventory.hpp"
#include "transfer/liquid/LiquidModelRegistry.hpp"

namespace pendular::run {

using core::Range;

std::unique_ptr<LiquidTransport> LiquidTransport::read(const io::CaseDictionary& dict,
                                                       const Context& context) {
    const transfer::LiquidContext liquidContext{.shearRate = context.shearRate,
                                                .diameter = context.diameter,
                                                .effectiveRadius = 0.5 * context.diameter};
    auto model = transfer::LiquidModelRegistry::create(dict, liquidContext);
    double referenceTime = 0.0, gamma = 0.0, epsilon = 0.0;
    if (context.shearRate == 0.0) {
        referenceTime = dict.getReal("liquid.referenceTime", Range::positive());
    } else if (dict.contains("liquid.Gamma")) {
        gamma = dict.getReal("liquid.Gamma", Range::positive());
    }
    if (dict.contains("liquid.epsilon"))
        epsilon = dict.getReal("liquid.epsilon", Range::leftOpen(0.0, 0.1));
    // Coefficients of the liquid models not chosen may stay (sweeps switch models).
    for (const auto key : transfer::LiquidModelRegistry::keys()) dict.markUsed(std::string(key));
    auto bridgeForces = BridgeForceInput::read(dict, model, liquidContext);
    return std::make_unique<LiquidTransport>(std::move(model), context, referenceTime, gamma,
                                             epsilon, std::move(bridgeForces));
}

LiquidTransport::LiquidTransport(transfer::LiquidModel model, const Context& context,
                                 double referenceTime, double gamma, double epsilon,
                                 BridgeForceInput bridgeForces)
    : model_(std::move(model)),
      context_(context),
      bridgeForces_(std::move(bridgeForces)),
      referenceTime_(referenceTime),
      gamma_(gamma),
      epsilon_(epsilon) {
    referenceFilm_ = std::visit([](const auto& m) { return m.referenceFilm(); }, model_);
    rateScale_ = frozen() ? 1.0 / referenceTime_ : context_.shearRate;
}

std::string_view LiquidTransport::modelName() const {
    return transfer::LiquidModelRegistry::nameOf(model_);
}

void LiquidTransport::initialise(solver::DemSolver& dem) {
    const auto& layers = geometry().layers;
    auto& p = dem.particles();
    const auto held = heldFilm();
    for (std::size_t i = 0; i < p.size(); ++i)
        p.liquid()[i] = layers.linearProfile(p.position()[i].y(), held.of(p.radius()[i]));
    for (auto& h : dem.neighbours().history()) {
        h.hasBridge = false;
        h.bridgeVolume = 0.0;
    }
    beforeStep(dem);
    dem.updateNeighbours();
    // No bridges yet; the profile already satisfies the layers: nothing to book before the
    // start.
    const auto b = layers.applyLiquid(p, dem.neighbours(), held, {});
    (void)b;
    books_ = {.initial = transfer::LiquidInventory::of(p, dem.neighbours()).total()};
}

void LiquidTransport::beforeStep(solver::DemSolver& dem) {
    // Round the film range up so the list is not rebuilt every time a film grows a little.
    // Bridges stretched beyond it are held pairs (DemSolver::heldPairs(), kept by the transfer
    // pass): the pair loop screens them and lists them among its near pairs, for their forces
    // and for the transfer pass's rupture test.
    const double range = transfer::LiquidTransfer::interactionRange(model_, dem.particles());
    if (range > dem.interactionRange()) dem.setInteractionRange(1.25 * range);
    // The force loop lists the pairs within that range and the held ones, with their
    // distances: the transfer pass looks at those only.
    dem.setNearPairsWanted(true);
    // The bridges' forces act in the same pair loop (a frozen bed does not move).
    if (!frozen() && bridgeForces_.pass.active() && !dem.bridgeForces().active())
        dem.setBridgeForces(bridgeForces_.pass);
}

void LiquidTransport::afterStep(solver::DemSolver& dem) {
    const auto near = dem.nearPairs();
    transfer_.apply(model_, dem.particles(), dem.box(), dem.neighbours(), dem.timeStep(),
                    near ? &*near : nullptr, dem.heldPairs());
    const auto b = geometry().layers.applyLiquid(dem.particles(), dem.neighbours(), heldFilm(),
                                                 transfer_.trackedPairs());
    books_.injected += b.injected;
    books_.removed += b.removed;
}

double LiquidTransport::balanceError(const solver::DemSolver& dem) const {
    const auto inv = transfer::LiquidInventory::of(dem.particles(), dem.neighbours());
    if (inv.minFilm < 0.0 || inv.minBridge < 0.0)
        throw std::runtime_error("liquid transfer produced a negative volume (film " +
                                 std::to_string(inv.minFilm) + ", bridge " +
                                 std::to_string(inv.minBridge) + " m^3)");
    return Transport::balanceError(
        inv.total(), std::max({books_.initial + books_.injected, referenceFilm_, 1e-300}));
}

TransportSample LiquidTransport::sample(const solver::DemSolver& dem) {
    using measure::TransportMeasurement;
    const Geometry& g = geometry();
    const auto& p = dem.particles();
    const auto hist = dem.neighbours().history();
    TransportSample t;
    t.qCond = TransportMeasurement::conductiveFlux(
        p, dem.box(), dem.neighbours(), g.region, [&](std::size_t k) {
            return std::pair<double, double>{hist[k].rateI, hist[k].rateJ};
        });
    t.qConv = TransportMeasurement::convectiveFlux(p, p.liquid(), g.region);
    const double d = context_.diameter;
    // No liquid (model none): nothing to scale with, the fluxes are zero. The imposed gradient
    // is that of the mean held film (L_p,0 itself for equal spheres).
    const double meanHeld = referenceFilm_ * meanHeldFilmRatio(p);
    const double scale = -rateScale_ * (meanHeld / g.layerDistance) / d;
    const auto profile =
        TransportMeasurement::profile(p, p.liquid(), dem.box().length(), g.profileBins, g.region);
    t.fittedGradient = profile.slope;
    finishSample(t, dem, scale, -rateScale_ * profile.slope / d);
    t.balanceRelError = balanceError(dem);
    books_.maxBalanceError = std::max(books_.maxBalanceError, t.balanceRelError);
    return t;
}

double LiquidTransport::meanHeldFilmRatio(const core::Particles& p) const {
    // Sums of (r_i/r_ref)², so that equal spheres of r_ref give N/N = 1 exactly.
    const double rref = 0.5 * context_.diameter;
    double sum = 0.0;
    for (const double r : p.radius()) {
        const double s = r / rref;
        sum += s * s;
    }
    return p.size() > 0 ? sum / static_cast<double>(p.size()) : 1.0;
}

void LiquidTransport::sampleClasses(const solver::DemSolver& dem, measure::SizeClasses& classes,
                                    ClassSample& out) const {
    const auto& p = dem.particles();
    const auto hist = dem.neighbours().history();
    const auto& region = geometry().region;
    classes.measure(
        p, dem.box(), dem.neighbours(), region,
        [&](std::size_t k) {
            return std::pair<double, double>{hist[k].rateI, hist[k].rateJ};
        },
        out.base);
    out.contents.resize(2);
    out.contents[0].first = "liquid";
    out.contents[1].first = "filmThickness";
    const auto held = heldFilm();
    const double l0 = referenceFilm_ > 0.0 ? referenceFilm_ : 1.0;  // no liquid: zeros
    classValues_.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) classValues_[i] = p.liquid()[i] / l0;
    classes.meanOf(p, region, classValues_, out.contents[0].second);
    for (std::size_t i = 0; i < p.size(); ++i)
        classValues_[i] = referenceFilm_ > 0.0 ? p.liquid()[i] / held.of(p.radius()[i]) : 0.0;
    classes.meanOf(p, region, classValues_, out.contents[1].second);
}

void LiquidTransport::describe(RunPlan& plan) const {
    if (bridgeForces()) {
        if (const auto bo = bridgeForces_.cohesionOverInertia(context_.density, context_.diameter,
                                                              context_.shearRate))
            plan.add("cohesionOverInertia", *bo, "",
                     "F_cap/(rho_p d_p^4 gamma^2), liquid.bridgeForce = " +
                         std::string(cohesion::CapillaryModelRegistry::nameOf(
                             bridgeForces_.pass.capillary())));
        if (const auto& mu = bridgeForces_.parameters.viscosity())
            plan.add("viscosity", mu->value, "Pa s",
                     "mu_l, liquid.viscousForce = " +
                         std::string(
                             cohesion::ViscousModelRegistry::nameOf(bridgeForces_.pass.viscous())) +
                         (mu->derived ? " (from Eq. 21)" : ""));
    }
    std::visit(
        [&](const auto& m) {
            if constexpr (requires { m.transferCoefficient(); })
                plan.add("transferCoefficient", m.transferCoefficient(), "1/s",
                         frozen() ? "h_c" : "h_c = gamma/Gamma");
            if (frozen())
                plan.add("referenceTime", referenceTime_, "s", "t_ref (liquid.referenceTime)");
            else if constexpr (requires { m.coefficients().referenceTime; })
                plan.add("referenceTime", m.coefficients().referenceTime, "s",
                         "t_ref = Gamma/gamma");
        },
        model_);
}

void LiquidTransport::checkTimeStep(const io::CaseDictionary& dict, double dt) const {
    checkTransferStep(dict, model_, dt);
}

void LiquidTransport::checkTransferStep(const io::CaseDictionary& dict,
                                        const transfer::LiquidModel& model, double dt) {
    double rate = 0.0;  // of the fastest pair [1/s]; 0: no continuous exchange
    double fillingRate = 1.0;
    std::string what;
    std::visit(
        [&](const auto& m) {
            if constexpr (requires { m.rateConstant(); }) {
                rate = 2.0 * m.rateConstant();
                fillingRate = m.coefficients().fillingRate;
                what = "2 c_f/t_ref, the rate a bridge of model C empties at";
            } else if constexpr (requires { m.transferCoefficient(); }) {
                rate = m.transferCoefficient();
                what = "h_c, the transfer coefficient of model A";
            }
        },
        model);
    const double perStep = rate * dt;
    if (perStep <= transfer::SspRk2::maxPairRatePerStep) return;
    std::string key = "liquid.Gamma";
    if (fillingRate > 1.0)
        key = "liquid.fillingRate";
    else if (dict.contains("liquid.referenceTime"))
        key = "liquid.referenceTime";
    else if (dict.contains("liquid.referenceTimeOverContactTime"))
        key = "liquid.referenceTimeOverContactTime";
    dict.reject(key, "makes one pair exchange too fast for the time step: " + what + " times " +
                         transfer::SspRk2::pairBoundText(dt, perStep) + "; " +
                         (key == "liquid.fillingRate" ? "lower " : "raise ") + key);
}

double LiquidTransport::transferTime(const solver::DemSolver&) const { return referenceTime_; }

std::optional<double> LiquidTransport::chainFlux(double chainLength) const {
    return std::visit(
        [&](const auto& m) -> std::optional<double> {
            if constexpr (requires { m.chainFlux(chainLength); })
                return m.chainFlux(chainLength);
            else
                return std::nullopt;
        },
        model_);
}

void LiquidTransport::addStock(nlohmann::json& books, const solver::DemSolver& dem) const {
    const auto inv = transfer::LiquidInventory::of(dem.particles(), dem.neighbours());
    books["films"] = inv.film;
    books["bridges"] = inv.bridge;
    books["bridgeCount"] = inv.bridges;
    books["minFilm"] = inv.minFilm;
    books["minBridge"] = inv.minBridge;
}

void LiquidTransport::addModelSummary(nlohmann::json& summary) const {
    summary["Gamma"] = gamma_;
    summary["epsilon"] = epsilon_;
    summary["referenceFilm"] = referenceFilm_;
    if (frozen()) summary["referenceTime"] = referenceTime_;
    if (bridgeForces())  // a frozen bed reads the laws but applies no force
        summary["bridgeForces"] = bridgeForces_.toJson(context_.density, context_.diameter,
                                                       context_.shearRate, context_.stiffness);
    if (const auto rules = transfer::LiquidModelRegistry::bridgeRulesOf(model_)) {
        summary["bridgeLifetime"] = transfer::BridgeRules::name(rules->lifetime);
        summary["mobileSharing"] = transfer::BridgeRules::name(rules->sharing);
        if (!rules->preset.empty()) summary["rules"] = rules->preset;
    }
}

}  // namespace pendular::run
