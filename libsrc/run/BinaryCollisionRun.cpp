// Binary collision of two equal spheres: restitution and contact time against Eqs. 5–7.
#include "run/BinaryCollisionRun.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "contact/ContactParameters.hpp"
#include "io/SummaryWriter.hpp"
#include "run/DivergenceGuard.hpp"
#include "run/LiquidTransport.hpp"
#include "run/ProgressReporter.hpp"
#include "run/ResourceCheck.hpp"
#include "run/RunOutputs.hpp"
#include "run/SeriesLayout.hpp"
#include "solver/DemSolver.hpp"
#include "transfer/liquid/LiquidInventory.hpp"
#include "transfer/liquid/LiquidModelRegistry.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"

namespace pendular::run {

using core::Range;

namespace {

/// What one series row of a collision is taken from: the pair after a step.
struct CollisionSample {
    double time = 0.0;
    double overlap = 0.0;                     ///< δ [m]
    double normalForce = 0.0;                 ///< k_n δ − η_n v_n [N], 0 apart
    double normalVelocity = 0.0;              ///< (v_0 − v_1)·n [m/s]
    double tangentialVelocity = 0.0;          ///< |v_t| of the centres [m/s]
    double bridgeVolumeStar = 0.0;            ///< V_b / L_p,0 (0 dry)
    double film0Star = 0.0, film1Star = 0.0;  ///< films of spheres 0 and 1 / L_p,0 (0 dry)
};

/// The columns of series.csv and series.h5 of a collision with contact time t_c.
SeriesLayout<CollisionSample> collisionSeries(double contactTime) {
    using S = const CollisionSample&;
    SeriesLayout<CollisionSample> l;
    l.add("time", "s", "simulation time", [](S s) { return s.time; });
    l.add("timeOverContactTime", "1", "t / t_c",
          [contactTime](S s) { return s.time / contactTime; });
    l.add("overlap", "m", "overlap delta (Eq. 1)", [](S s) { return s.overlap; });
    l.add("normalForce", "N", "k_n delta - eta_n v_n (Eq. 2)", [](S s) { return s.normalForce; });
    l.add("normalRelativeVelocity", "m/s", "(v_0 - v_1) . n", [](S s) { return s.normalVelocity; });
    l.add("tangentialRelativeVelocity", "m/s", "|v_t| of the centres",
          [](S s) { return s.tangentialVelocity; });
    l.add("bridgeVolumeStar", "1", "bridge volume V_b / L_p,0",
          [](S s) { return s.bridgeVolumeStar; });
    l.add("film0Star", "1", "film of sphere 0 / L_p,0", [](S s) { return s.film0Star; });
    l.add("film1Star", "1", "film of sphere 1 / L_p,0", [](S s) { return s.film1Star; });
    return l;
}

}  // namespace

BinaryCollisionRun::BinaryCollisionRun(const std::filesystem::path& caseDir,
                                       const io::CaseDictionary& dict)
    : caseDir_(caseDir) {
    velocity_ = dict.getReal("collision.velocity", 1.0, Range::positive());
    transverse_ = dict.getReal("collision.transverseVelocity", 0.0, Range::any());
    gap_ = dict.getReal("collision.gap", 0.01, Range::closed(0.0, maxGap));
    film0_ = dict.getReal("collision.film0", 1.0, Range::closed(0.0, maxFilm));
    film1_ = dict.getReal("collision.film1", 1.0, Range::closed(0.0, maxFilm));
    const double impact = std::hypot(velocity_, transverse_);
    params_ = ParticleParameters::read(dict, ParticleParameters::Stiffness::fromStiffnessOrModulus,
                                       64, impact, "collision.velocity");
    const double approach = gap_ * params_.diameter / velocity_;
    endTime_ = dict.getReal("run.endTime", approach + 3.0 * params_.contactTime, Range::positive());
    vtkInterval_ = dict.getReal("write.vtkInterval", 0.0, Range::nonNegative());
    progressInterval_ = dict.getReal("write.progressInterval", 10.0, Range::nonNegative());
    dict.require("liquid.model", "none, A, B1, B2 or C; none collides dry spheres");
    transfer::LiquidContext context{0.0, params_.diameter, 0.5 * params_.diameter,
                                    params_.contactTime};
    liquid_ = transfer::LiquidModelRegistry::create(dict, context);
    for (const auto key : transfer::LiquidModelRegistry::keys()) dict.markUsed(std::string(key));
    bridgeForces_ = BridgeForceInput::read(dict, *liquid_, context);
    LiquidTransport::checkTransferStep(dict, *liquid_, params_.timeStep);
    bridgeForces_.checkResolved(dict,
                                {.timeStep = params_.timeStep,
                                 .stepsPerContactTime = params_.stepsPerContactTime,
                                 .density = params_.density,
                                 .diameter = params_.diameter,
                                 .smallestDiameter = params_.diameter,
                                 .stiffness = params_.kn,
                                 .stiffer = "raise contact.youngsModulus or contact.stiffness"});
    dict.checkKeyTable();
    dict.checkAllUsed({{"heat", "binaryCollision moves no heat"}});
    checkCollision(dict, approach);
    // One series row per step: the outputs must fit on the disk.
    ResourceCheck::checkSteps(dict, endTime_ / params_.timeStep, "run.endTime");
    const double steps = std::ceil(endTime_ / params_.timeStep);
    const auto columns = static_cast<double>(collisionSeries(params_.contactTime).size());
    ResourceCheck::checkOutput(dict, caseDir_, steps * columns * ResourceCheck::bytesPerSeriesCell,
                               "run.endTime",
                               "postProcessing/series.csv and series.h5 (a row per step)");
    inputs_.emplace(dict);
}

double BinaryCollisionRun::contactDuration() const {
    return params_.collisionTheory(velocity_).duration;
}

void BinaryCollisionRun::checkCollision(const io::CaseDictionary& dict, double approach) const {
    const double d = params_.diameter;
    // The largest overlap of the head-on collision without damping (damping only lowers it):
    // the contact law's closed form (v sqrt(m_eff/k_n) for the spring, Hertz's for hertzMindlin).
    const double overlap = params_.collisionTheory(velocity_).maxOverlap;
    if (!(overlap <= maxOverlapFraction * d)) {
        // The likelier culprit: the impact speed, or the stiffness (its key as given), by the
        // decades each moves the overlap from that of the defaults (δ ∝ v^0.8 Y^-0.4 with Y,
        // v k_n^-1/2 with k_n).
        const bool byStiffness = dict.contains("contact.stiffness");
        const std::string stiffnessKey =
            byStiffness ? "contact.stiffness" : "contact.youngsModulus";
        const double soft = byStiffness ? 0.5 * std::log10(400.0 / params_.kn)
                                        : 0.4 * std::log10(5e6 / params_.givenYoungsModulus);
        const double fast = (byStiffness ? 1.0 : 0.8) * std::log10(velocity_);
        char buf[400];
        std::snprintf(
            buf, sizeof buf,
            "makes the spheres overlap by about %.3g d_p at the impact (collision.velocity "
            "= %.3g m/s, k_n = %.3g N/m, %s): beyond %.2g d_p the contact law no longer "
            "describes two spheres, and near 1 d_p their centres pass (allowed: a "
            "largest overlap of at most %.2g d_p)",
            overlap / d, velocity_, params_.kn,
            std::string(contact::ContactModelRegistry::nameOf(params_.contactModel())).c_str(),
            maxOverlapFraction, maxOverlapFraction);
        dict.reject(fast > soft || !std::isfinite(soft) ? "collision.velocity" : stiffnessKey, buf);
    }
    // Without bridge forces nothing slows the approach: the run must last until the surfaces
    // have met and parted. With them a bridge may hold the pair from the moment the films touch
    // (h_i = L_i/(pi d^2)), but nothing slows it before: the run must last until then.
    const double d2 = params_.diameter * params_.diameter;
    const double lp0 = std::visit([](const auto& m) { return m.referenceFilm(); }, *liquid_);
    const double reach = (film0_ + film1_) * lp0 / (std::numbers::pi * d2);
    const bool cohesive = bridgeForces_.pass.active();
    const double needed = cohesive ? std::max(0.0, gap_ * params_.diameter - reach) / velocity_
                                   : approach + contactDuration();
    if (!(endTime_ >= needed)) {
        char buf[320];
        if (cohesive)
            std::snprintf(buf, sizeof buf,
                          "ends before the films of the spheres touch: they meet after %.4g s "
                          "(allowed: run.endTime >= %.4g s)",
                          needed, needed);
        else
            std::snprintf(buf, sizeof buf,
                          "ends before the spheres have met and parted: the gap closes after "
                          "%.4g s and the contact lasts %.4g s (allowed: run.endTime >= %.4g s)",
                          approach, needed - approach, needed);
        dict.reject("run.endTime", buf);
    }
}

RunPlan BinaryCollisionRun::plan() const {
    RunPlan p;
    p.application = "binaryCollision";
    p.model = std::string(transfer::LiquidModelRegistry::nameOf(*liquid_));
    p.add("N", 2.0, "", "spheres");
    p.add("kn", params_.kn, "N/m");
    for (const auto& e : params_.contactPlanEntries()) p.add(e.name, e.value, e.unit, e.note);
    p.add("dt", params_.timeStep, "s", "t_c/N_tc");
    if (const auto* c = std::get_if<transfer::ModelC>(&*liquid_))
        p.add("referenceTime", c->coefficients().referenceTime, "s", "t_ref");
    p.totalSteps = std::ceil(endTime_ / params_.timeStep);
    p.particleSteps = 2.0 * p.totalSteps;
    // A pair costs its per-step overhead and a series row; about 10⁶ particle-steps/s.
    p.particleStepsPerSecond = 1e6;
    return p;
}

void BinaryCollisionRun::execute() {
    const double d = params_.diameter;
    const double r = 0.5 * d;
    const double meffPair = params_.effectiveMass();
    const double h = 20.0 * d;
    core::Particles p;
    const double xc = 0.5 * h;
    // Surfaces gap_ d apart, symmetric about the box centre.
    p.add(0, Vec3(xc - 0.5 * gap_ * d - r, 0.5 * h, 0.5 * h), r, params_.density);
    p.add(1, Vec3(xc + 0.5 * gap_ * d + r, 0.5 * h, 0.5 * h), r, params_.density);
    p.velocity()[0] = Vec3(velocity_, transverse_, 0.0);

    solver::DemSettings settings{params_.timeStep, 0.1 * d, 0};
    const std::string forceKeys = bridgeForces_.forceKeys();
    const DivergenceGuard guard(
        d, (forceKeys.empty() ? "the contact keys (contact.*, collision.velocity)" : forceKeys) +
               ", or run.stepsPerContactTime = " + std::to_string(params_.stepsPerContactTime));
    solver::DemSolver dem(std::move(p), core::LeesEdwardsBox(h, 0.0), params_.contactModel(),
                          settings);
    dem.setBridgeForces(bridgeForces_.pass);
    const double lp0 = std::visit([](const auto& m) { return m.referenceFilm(); }, *liquid_);
    const bool wet = !std::holds_alternative<transfer::NoLiquid>(*liquid_);
    // Sphere 0 (the moving one) and sphere 1 start with film0 and film1 times L_p,0.
    for (std::size_t i = 0; i < 2; ++i)
        dem.particles().liquid()[i] = (dem.particles().id()[i] == 0 ? film0_ : film1_) * lp0;
    transfer::LiquidTransfer transfer;
    auto liquidRange = [&] {
        // A bridge beyond the films' range is a held pair (DemSolver::heldPairs(), kept by the
        // transfer pass): the pair loop applies its forces up to its rupture.
        const double range = transfer::LiquidTransfer::interactionRange(*liquid_, dem.particles());
        if (range > dem.interactionRange()) dem.setInteractionRange(1.25 * range);
    };
    liquidRange();
    dem.computeForces();
    const double liquid0 = transfer::LiquidInventory::of(dem.particles(), dem.neighbours()).total();
    double maxBalance = 0.0, maxBridge = 0.0, ruptureVolume = -1.0, ruptureTime = -1.0;
    bool hadBridge = false;

    auto state = [&](double& overlap, Vec3& n, Vec3& vrel) {
        const auto& q = dem.particles();
        const std::size_t a = q.id()[0] == 0 ? 0 : 1, b = 1 - a;
        Vec3 sep = q.position()[a] - q.position()[b];
        dem.box().minimumImage(sep);
        overlap = q.radius()[a] + q.radius()[b] - sep.norm();
        n = sep.normalized();
        vrel = q.velocity()[a] - q.velocity()[b];
    };

    const auto layout = collisionSeries(params_.contactTime);
    RunOutputs series(caseDir_, layout.columns());
    double overlap, prevOverlap;
    Vec3 n, vrel;
    state(prevOverlap, n, vrel);
    const double vnInitial = vrel.dot(n);
    double tStart = -1.0, tEnd = -1.0, vnBefore = 0.0, vnAfter = 0.0, maxOverlap = 0.0;
    const long long steps = static_cast<long long>(std::ceil(endTime_ / params_.timeStep));
    const long long vtkSteps = ResourceCheck::intervalSteps(vtkInterval_, params_.timeStep);
    if (vtkSteps > 0) series.writeSnapshot(dem, lp0);
    ProgressReporter progress(std::cout, "time", endTime_, progressInterval_, 2);
    for (long long s = 0; s < steps; ++s) {
        const double tPrev = dem.time();
        Vec3 nPrev = n, vPrev = vrel;
        if (wet) liquidRange();
        dem.step();
        guard.afterStep(dem);  // before anything of the step is used or written
        guard.check(dem);
        double bridge = 0.0;
        bool hasBridge = false;
        if (wet) {
            transfer.apply(*liquid_, dem.particles(), dem.box(), dem.neighbours(), params_.timeStep,
                           nullptr, dem.heldPairs());
            for (const auto& h : dem.neighbours().history()) {
                if (h.hasBridge) {
                    hasBridge = true;
                    bridge += h.bridgeVolume;
                }
            }
            const auto inv = transfer::LiquidInventory::of(dem.particles(), dem.neighbours());
            maxBalance = std::max(maxBalance, std::abs(inv.total() - liquid0) / liquid0);
            if (hadBridge && !hasBridge && ruptureTime < 0.0) ruptureTime = dem.time();
            if (hasBridge) ruptureVolume = bridge;
            hadBridge = hadBridge || hasBridge;
            maxBridge = std::max(maxBridge, bridge);
        }
        state(overlap, n, vrel);
        const double vn = vrel.dot(n);
        const double fn = overlap > 0.0
                              ? std::visit(
                                    [&](const auto& model) {
                                        return model.normalForce(overlap, vn, r, r, meffPair);
                                    },
                                    params_.contactModel())
                              : 0.0;
        const auto& q = dem.particles();
        const std::size_t a = q.id()[0] == 0 ? 0 : 1;
        const double scale = wet ? 1.0 / lp0 : 0.0;
        series.writeRow(layout.row({.time = dem.time(),
                                    .overlap = overlap,
                                    .normalForce = fn,
                                    .normalVelocity = vn,
                                    .tangentialVelocity = (vrel - vn * n).norm(),
                                    .bridgeVolumeStar = bridge * scale,
                                    .film0Star = q.liquid()[a] * scale,
                                    .film1Star = q.liquid()[1 - a] * scale}));
        if (vtkSteps > 0 && ((s + 1) % vtkSteps == 0 || s + 1 == steps))
            series.writeSnapshot(dem, lp0);
        maxOverlap = std::max(maxOverlap, overlap);
        // Zero crossings of the overlap, interpolated linearly within the step.
        if (prevOverlap <= 0.0 && overlap > 0.0 && tStart < 0.0) {
            tStart = tPrev + params_.timeStep * (-prevOverlap) / (overlap - prevOverlap);
            vnBefore = vPrev.dot(nPrev);
        }
        if (prevOverlap > 0.0 && overlap <= 0.0 && tStart >= 0.0 && tEnd < 0.0) {
            tEnd = tPrev + params_.timeStep * prevOverlap / (prevOverlap - overlap);
            vnAfter = vn;
        }
        prevOverlap = overlap;
        progress.update(dem.time(), s + 1);
    }
    progress.finish(dem.time(), steps);
    // With bridge forces, spheres that are still held (in contact, or by their bridge) at the
    // end are captured; otherwise they must have met and parted.
    const bool cohesive = bridgeForces_.pass.active();
    bool heldByBridge = false;
    for (const auto& h : dem.neighbours().history()) heldByBridge = heldByBridge || h.hasBridge;
    // (Viscous forces may stop the pair before the surfaces meet.)
    const bool captured = cohesive && (heldByBridge || (tStart >= 0.0 && tEnd < 0.0));
    if (!captured && (tStart < 0.0 || tEnd < 0.0))
        throw std::runtime_error("binaryCollision: the spheres did not " +
                                 std::string(tStart < 0.0 ? "meet" : "separate") +
                                 " before run.endTime; increase run.endTime");
    state(overlap, n, vrel);
    const double vnFinal = vrel.dot(n);

    // Theory of the contact model: Eqs. 5–7 for the linear spring; for hertzMindlin e_n itself
    // and Hertz's t_c at the impact speed, lengthened by the damping (the law's collision theory).
    const double contactTimeTheory = contactDuration();
    const double restitutionTheory = params_.collisionTheory(velocity_).restitution;
    nlohmann::json summary = {
        {"application", "binaryCollision"},
        {"inputs", inputs_->summaryEntries()},
        {"defaultedInputs", inputs_->defaultedKeys()},
        {"unusedInputs", inputs_->unusedKeys()},
        {"parameters", params_.toJson()},
        {"restitutionMeasured", tEnd >= 0.0 ? -vnAfter / vnBefore : 0.0},
        {"restitutionTarget", params_.restitution},
        {"restitutionTheory", restitutionTheory},
        {"contactTimeMeasured", tEnd >= 0.0 ? tEnd - tStart : 0.0},
        {"contactTimeTheory", contactTimeTheory},
        {"maxOverlap", maxOverlap},
        {"maxOverlapOverDiameter", maxOverlap / d},
        {"kn", params_.kn},
        {"etan", params_.etan},
        {"dt", params_.timeStep},
        {"steps", steps},
        {"wallTime", progress.elapsedSeconds()},
        {"particleStepsPerSecond", progress.rate(steps)},
        {"model", std::string(transfer::LiquidModelRegistry::nameOf(*liquid_))}};
    if (cohesive) {
        summary["bridgeForces"] = bridgeForces_.toJson(params_.density, d, 0.0, params_.kn);
        // The outcome with bridge forces: captured, or the speed the pair parts with at the end
        // (after the bridge ruptured): e_eff = −v_n(end)/v_n(before).
        summary["captured"] = captured;
        summary["effectiveRestitution"] = captured ? 0.0 : -vnFinal / vnInitial;
        summary["approachSpeed"] = -vnInitial;
    }
    if (wet) {
        const auto& q = dem.particles();
        const std::size_t a = q.id()[0] == 0 ? 0 : 1;
        summary["referenceFilm"] = lp0;
        if (const auto* c = std::get_if<transfer::ModelC>(&*liquid_)) {
            summary["referenceTime"] = c->coefficients().referenceTime;
            summary["referenceTimeOverContactTime"] =
                c->coefficients().referenceTime / params_.contactTime;
        }
        if (const auto* a = std::get_if<transfer::ModelA>(&*liquid_)) {  // t_ref = 1/h_c
            summary["transferCoefficient"] = a->transferCoefficient();
            summary["referenceTime"] = 1.0 / a->transferCoefficient();
            summary["referenceTimeOverContactTime"] =
                1.0 / (a->transferCoefficient() * params_.contactTime);
        }
        if (const auto rules = transfer::LiquidModelRegistry::bridgeRulesOf(*liquid_)) {
            summary["bridgeLifetime"] = transfer::BridgeRules::name(rules->lifetime);
            summary["mobileSharing"] = transfer::BridgeRules::name(rules->sharing);
            if (!rules->preset.empty()) summary["rules"] = rules->preset;
        }
        summary["maxBridgeVolumeStar"] = maxBridge / lp0;
        summary["bridgeVolumeAtRuptureStar"] = ruptureVolume >= 0.0 ? ruptureVolume / lp0 : 0.0;
        summary["bridgeRuptured"] = ruptureTime >= 0.0;
        summary["ruptureTimeOverContactTime"] =
            ruptureTime >= 0.0 ? (ruptureTime - tStart) / params_.contactTime : 0.0;
        summary["initialFilm0Star"] = film0_;
        summary["initialFilm1Star"] = film1_;
        summary["finalFilm0Star"] = q.liquid()[a] / lp0;
        summary["finalFilm1Star"] = q.liquid()[1 - a] / lp0;
        // What the collision moved into sphere 1 (its film now, less what it started with;
        // liquid still held in a bridge at the end is in neither film).
        summary["movedToSphere1Star"] = q.liquid()[1 - a] / lp0 - film1_;
        summary["liquidBalanceRelError"] = maxBalance;
    }
    io::SummaryWriter::writeJsonAtomically(caseDir_ / "postProcessing" / "summary.json", summary);
    if (captured)
        std::cout << "binaryCollision: captured (the spheres are still held at run.endTime)\n";
    else
        std::cout << "binaryCollision: restitution " << -vnAfter / vnBefore << " (target "
                  << params_.restitution << "), contact time " << tEnd - tStart << " s (theory "
                  << params_.contactTime << " s), max overlap " << maxOverlap / d << " d_p\n";
    if (cohesive && !captured)
        std::cout << "binaryCollision: parted with effective restitution " << -vnFinal / vnInitial
                  << " (bridge forces included)\n";
    std::cout << "results: " << (caseDir_ / "postProcessing").string()
              << "/{summary.json,series.csv}\n";
}

}  // namespace pendular::run
