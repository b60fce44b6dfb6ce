// Frozen beds (ordered chain or random dense packing) with wet/dry or hot/cold ends: staticBed.
#include "run/StaticBedRun.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>

#include "contact/LinearSpringDashpot.hpp"
#include "io/SeriesWriter.hpp"
#include "io/SummaryWriter.hpp"
#include "measure/BlockAverage.hpp"
#include "run/HeatTransport.hpp"
#include "run/LiquidTransport.hpp"
#include "run/CostModel.hpp"
#include "run/ProgressReporter.hpp"
#include "run/ResourceCheck.hpp"
#include "run/RunOutputs.hpp"
#include "setup/OrderedChain.hpp"
#include "setup/RandomPacking.hpp"
#include "solver/DemSolver.hpp"
#include "transfer/heat/HeatModelRegistry.hpp"
#include "transfer/liquid/LiquidModelRegistry.hpp"

namespace pendular::run {

using core::Range;

StaticBedRun::StaticBedRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict)
    : caseDir_(caseDir), dict_(&dict) {
    bedType_ = dict.getWord("bed.type", "random", {"random", "chain"});
    chainLength_ = dict.getInt("bed.chainLength", 20, Range::atLeast(2));
    diameter_ = dict.getReal("particles.diameter", 1e-3, Range::positive());
    density_ = dict.getReal("particles.density", 1000.0, Range::positive());
    if (bedType_ == "random") {
        volumeFraction_ = dict.getReal("particles.volumeFraction", 0.64, Range::open(0.0, 0.7));
        boxLength_ = dict.getReal("particles.boxLength", 15.0, Range::atLeast(4.0));
    } else {
        volumeFraction_ = 0.0;
        boxLength_ = 0.0;
    }
    seed_ = dict.getInt("run.seed", 1, Range::nonNegative());
    threads_ = dict.getInt("run.threads", 1, Range::atLeast(1));
    stepsPerTransfer_ = dict.getReal("run.stepsPerTransferTime", 50.0, Range::atLeast(1.0));
    if (dict.contains("run.endTime")) endTime_ = dict.getReal("run.endTime", Range::positive());
    endTransferTimes_ = dict.getReal("run.endTransferTimes", 1000.0, Range::positive());
    if (endTime_ && dict.contains("run.endTransferTimes")) {
        dict.reject("run.endTransferTimes",
                    "is given together with run.endTime, which would overrule it; give only "
                    "one of the two");
    }
    if (dict.contains("run.averageFromTime"))
        averageFrom_ = dict.getReal("run.averageFromTime", Range::nonNegative());
    if (dict.contains("write.seriesInterval"))
        seriesInterval_ = dict.getReal("write.seriesInterval", Range::positive());
    progressInterval_ = dict.getReal("write.progressInterval", 10.0, Range::nonNegative());
    vtkInterval_ = dict.getReal("write.vtkInterval", 0.0, Range::nonNegative());
    bins_ = dict.getInt("write.profileBins", 15, Range::atLeast(3));

    if (!dict.contains("liquid.model") && !dict.contains("heat.model")) {
        dict.require("liquid.model", "or heat.model: the model that moves liquid (A, B1, B2, C) "
                                     "or heat (conduction) through the bed");
    }
    const std::string liquidName =
        dict.getWord("liquid.model", "none", transfer::LiquidModelRegistry::names());
    const std::string heatName =
        dict.getWord("heat.model", "none", transfer::HeatModelRegistry::names());
    if ((liquidName == "none") == (heatName == "none"))
        throw io::InputError(
            "constant/transferProperties: staticBed needs exactly one of liquid.model and "
            "heat.model other than none (got liquid.model = " +
            liquidName + ", heat.model = " + heatName + ")");
    const Range layerRange{0.0, false, 0.5 * std::max(boxLength_, 2.0) - 0.5, false};
    if (liquidName != "none") {
        transfer::LiquidContext context{0.0, diameter_, 0.5 * diameter_};
        liquid_ = transfer::LiquidModelRegistry::create(dict, context);
        referenceTime_ = dict.getReal("liquid.referenceTime", Range::positive());
        if (dict.contains("liquid.epsilon"))
            epsilon_ = dict.getReal("liquid.epsilon", Range::positive());
        layerThickness_ =
            bedType_ == "random" ? dict.getReal("liquid.layerThickness", 1.0, layerRange) : 0.0;
    } else {
        transfer::HeatContext context{0.0, diameter_, density_};
        heat_ = transfer::HeatModelRegistry::create(dict, context);
        layerThickness_ =
            bedType_ == "random" ? dict.getReal("heat.layerThickness", 1.0, layerRange) : 0.0;
    }
    // Coefficients of the models not chosen may stay in the case (sweeps switch models); the
    // other transport's section may hold only its model, none.
    std::map<std::string, std::string> otherSection;
    if (liquid_) {
        for (const auto key : transfer::LiquidModelRegistry::keys()) dict.markUsed(std::string(key));
        otherSection["heat"] = "this bed moves liquid; [heat] keys apply with heat.model = conduction";
    } else {
        for (const auto key : transfer::HeatModelRegistry::keys()) dict.markUsed(std::string(key));
        otherSection["liquid"] = "this bed conducts heat; [liquid] keys apply with a liquid.model";
    }
    dict.checkAllUsed(otherSection);
    const double particles =
        bedType_ == "chain" ? static_cast<double>(chainLength_)
                            : setup::RandomPacking::particleCount(volumeFraction_, boxLength_);
    ResourceCheck::checkParticles(dict, particles,
                                  bedType_ == "chain" ? "bed.chainLength" : "particles.boxLength");
    if (bedType_ == "random") {
        const double h = boxLength_;
        const double region = particles * std::max(0.0, h - 2.0 * layerThickness_) / h;
        if (static_cast<double>(bins_) > region) {
            dict.reject("write.profileBins",
                        "is more than the " + std::to_string(static_cast<long long>(region)) +
                            " particles of the averaging region (allowed: at most one bin per "
                            "particle of the region)");
        }
    }
    inputs_.emplace(dict);
}

void StaticBedRun::prepare() {
    if (bed_) return;
    const double d = diameter_;
    core::Particles particles;
    double h;
    std::optional<boundary::FixedLayers> layers;
    std::optional<measure::AveragingRegion> region;
    double distance;  // between the held values
    if (bedType_ == "chain") {
        auto chain =
            setup::OrderedChain::generate(static_cast<std::size_t>(chainLength_), d, density_);
        h = chain.boxLength;
        const double y0 = chain.particles.position()[0].y();
        const double y1 = y0 + static_cast<double>(chainLength_ - 1) * chain.spacing;
        layers.emplace(y0 + 0.5 * d, y1 - 0.5 * d, false);
        region = measure::AveragingRegion{y0 - 0.5 * d, y1 + 0.5 * d,
                                          static_cast<double>(chainLength_) * d * d * d};
        distance = y1 - y0;
        particles = std::move(chain.particles);
        std::cout << "staticBed: chain of " << chainLength_ << " particles\n";
    } else {
        setup::RandomPackingSettings ps{
            volumeFraction_, d, boxLength_, density_, static_cast<std::uint64_t>(seed_), 0.05};
        std::cout << "staticBed: packing phi = " << volumeFraction_ << " ..." << std::flush;
        auto packing = setup::RandomPacking::generate(ps);
        h = packing.boxLength;
        std::cout << " N = " << packing.particles.size() << ", max overlap "
                  << packing.maxOverlap / d << " d_p\n";
        const double ell = layerThickness_ * d;
        layers.emplace(ell, h - ell);
        region = measure::AveragingRegion{ell, h - ell, h * h * (h - 2.0 * ell)};
        distance = h - 2.0 * ell;
        particles = std::move(packing.particles);
    }
    const std::size_t n = particles.size();

    // The bed is frozen: the contact model only decides who touches (δ > 0).
    const double mass = density_ * std::numbers::pi * d * d * d / 6.0;
    contact::LinearSpringDashpot contact({1.0, 1.0, 1.0, 0.0});
    double timeScale = referenceTime_;
    double rateScale = 0.0;
    if (liquid_) {
        if (const auto* a = std::get_if<transfer::ModelA>(&*liquid_))
            rateScale = a->transferCoefficient();
        else
            rateScale = 1.0 / referenceTime_;
    }
    solver::DemSolver probe(particles, core::LeesEdwardsBox(h, 0.0), contact, {1.0, 0.2 * d, 0});
    probe.setFrozen(true);
    probe.step();
    if (heat_) {
        // Fastest relaxation: max_i Σ_j C K δ_ij / (m_i c_p).
        const auto& c = std::get<transfer::HeatConduction>(*heat_);
        std::vector<double> g(n, 0.0);
        const auto off = probe.neighbours().offsets();
        const auto nb = probe.neighbours().neighbours();
        const auto& x = probe.particles().position();
        for (std::size_t i = 0; i + 1 < off.size(); ++i)
            for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
                Vec3 dd = x[i] - x[nb[k]];
                probe.box().minimumImage(dd);
                const double delta = d - dd.norm();
                if (delta > 0.0) {
                    g[i] += c.conductance(delta);
                    g[nb[k]] += c.conductance(delta);
                }
            }
        const double gmax = *std::max_element(g.begin(), g.end());
        if (!(gmax > 0.0)) throw std::runtime_error("staticBed: no particle touches another");
        timeScale = mass * c.heatCapacity() / gmax;
    }
    const double dt = timeScale / stepsPerTransfer_;
    const double endTime = endTime_.value_or(endTransferTimes_ * timeScale);
    const double averageFrom = averageFrom_.value_or(0.8 * endTime);
    const double seriesInterval = seriesInterval_.value_or(endTime / 200.0);
    const auto totalSteps = static_cast<long long>(std::ceil(endTime / dt - 1e-9));
    const auto seriesSteps =
        std::max<long long>(1, static_cast<long long>(std::llround(seriesInterval / dt)));
    const long long vtkSteps =
        vtkInterval_ > 0.0
            ? std::max<long long>(1, static_cast<long long>(std::llround(vtkInterval_ / dt)))
            : 0;
    // Outputs within the free disk space (12 series columns).
    const double rows = static_cast<double>(totalSteps) / static_cast<double>(seriesSteps) + 2.0;
    ResourceCheck::checkOutput(*dict_, caseDir_, rows * 12.0 * ResourceCheck::bytesPerSeriesCell,
                               seriesInterval_ ? "write.seriesInterval"
                                               : (endTime_ ? "run.endTime" : "run.endTransferTimes"),
                               "postProcessing/series.csv and series.h5");
    if (vtkSteps > 0) {
        const double frames = static_cast<double>(totalSteps) / static_cast<double>(vtkSteps) + 2.0;
        ResourceCheck::checkOutput(
            *dict_, caseDir_,
            frames * static_cast<double>(n) * ResourceCheck::bytesPerSnapshotParticle,
            "write.vtkInterval", "VTK snapshots");
    }
    bed_.emplace(Bed{probe.particles(), h, *layers, *region, distance, rateScale, dt, endTime,
                     averageFrom, seriesInterval, totalSteps, seriesSteps, vtkSteps});
}

RunPlan StaticBedRun::plan() {
    prepare();
    RunPlan p;
    p.application = "staticBed";
    p.model = liquid_ ? std::string(transfer::LiquidModelRegistry::nameOf(*liquid_))
                      : std::string(transfer::HeatModelRegistry::nameOf(*heat_));
    const double n = static_cast<double>(bed_->particles.size());
    p.add("N", n, "", bedType_ == "chain" ? "chain" : "random packing");
    if (liquid_) {
        if (const auto* a = std::get_if<transfer::ModelA>(&*liquid_))
            p.add("transferCoefficient", a->transferCoefficient(), "1/s", "h_c");
        p.add("referenceTime", referenceTime_, "s", "t_ref (liquid.referenceTime)");
    } else {
        p.add("conductivity", std::get<transfer::HeatConduction>(*heat_).coefficients().conductivity,
              "W/(m K)", "K");
    }
    p.add("dt", bed_->dt, "s", "transfer time / run.stepsPerTransferTime");
    p.add("endTime", bed_->endTime, "s");
    p.totalSteps = static_cast<double>(bed_->totalSteps);
    p.particleSteps = p.totalSteps * n;
    p.particleStepsPerSecond =
        CostModel::particleStepsPerSecond(bedType_ == "chain" ? 0.3 : volumeFraction_, p.model,
                                          static_cast<int>(threads_), true);
    return p;
}

void StaticBedRun::execute() {
    prepare();
    const double d = diameter_;
    Bed& bed = *bed_;
    const std::size_t n = bed.particles.size();
    const double h = bed.boxLength;
    const double dt = bed.dt;
    const double endTime = bed.endTime;
    const double averageFrom = bed.averageFrom;
    const double rateScale = bed.rateScale;
    const double distance = bed.distance;
    const auto totalSteps = bed.totalSteps;
    const auto seriesSteps = bed.seriesSteps;
    const auto vtkSteps = bed.vtkSteps;
    const std::optional<boundary::FixedLayers> layers = bed.layers;
    const std::optional<measure::AveragingRegion> region = bed.region;
    const contact::LinearSpringDashpot contact({1.0, 1.0, 1.0, 0.0});
    const std::string modelName = liquid_
                                      ? std::string(transfer::LiquidModelRegistry::nameOf(*liquid_))
                                      : std::string(transfer::HeatModelRegistry::nameOf(*heat_));

    solver::DemSolver dem(std::move(bed.particles), core::LeesEdwardsBox(h, 0.0), contact,
                          {dt, 0.2 * d, 0, static_cast<int>(threads_)});
    dem.setFrozen(true);

    std::unique_ptr<LiquidTransport> liquid;
    std::unique_ptr<HeatTransport> heat;
    if (liquid_) {
        const double lp0 = std::visit([](const auto& m) { return m.referenceFilm(); }, *liquid_);
        liquid = std::make_unique<LiquidTransport>(
            *liquid_, LiquidTransport::Settings{*layers, *region, lp0 / distance, rateScale, d,
                                                static_cast<std::size_t>(bins_)});
        liquid->initialise(dem);
    } else {
        heat = std::make_unique<HeatTransport>(
            *heat_,
            HeatTransport::Settings{*layers, *region, distance, static_cast<std::size_t>(bins_)});
        heat->initialise(dem);
    }

    const std::string balanceKey = liquid ? "liquidBalanceRelError" : "heatBalanceRelError";
    const std::string q = liquid ? "m/s" : "W/m^2";
    RunOutputs out(caseDir_,
                   {{"time", "s", "simulation time"},
                    {"qcondX", q, "conductive flux, x (Eq. 31)"},
                    {"qcondY", q, "conductive flux, y (Eq. 31)"},
                    {"qcondZ", q, "conductive flux, z (Eq. 31)"},
                    {"qconvY", q, "convective flux, y"},
                    {"qcondStar", "1", "scaled conductive flux (Eqs. 43-44 / 30)"},
                    {"qconvStar", "1", "scaled convective flux (Eqs. 43-44 / 30)"},
                    {"qcondStarFitted", "1", "scaled conductive flux, fitted gradient"},
                    {"fittedGradient", liquid ? "m^3/m" : "K/m", "gradient of the binned profile"},
                    {"Zc", "1", "contact coordination number (Eq. 33)"},
                    {"Zb", "1", "bridge coordination number (Eq. 33)"},
                    {balanceKey, "1", "relative balance error"}});
    std::map<std::string, measure::BlockAverage> avg;
    ProgressReporter progress(std::cout, "time", endTime, progressInterval_, n);
    const double lp0 = liquid ? liquid->referenceFilm() : 0.0;
    if (vtkSteps > 0) out.writeSnapshot(dem, lp0);
    for (long long s = 1; s <= totalSteps; ++s) {
        if (liquid) liquid->beforeStep(dem);
        dem.step();
        if (liquid)
            liquid->afterStep(dem);
        else
            heat->afterStep(dem);
        progress.update(dem.time(), s);
        if (vtkSteps > 0 && (s % vtkSteps == 0 || s == totalSteps)) out.writeSnapshot(dem, lp0);
        if (s % seriesSteps != 0 && s != totalSteps) continue;
        const TransportSample t = liquid ? liquid->sample(dem) : heat->sample(dem);
        out.writeRow({dem.time(), t.qCond.x(), t.qCond.y(), t.qCond.z(), t.qConv.y(), t.qCondStar,
                      t.qConvStar, t.qCondStarFitted, t.fittedGradient, t.Zc, t.Zb,
                      t.balanceRelError});
        if (dem.time() >= averageFrom - 1e-12 * endTime) {
            avg["qcondStar"].add(t.qCondStar);
            avg["qconvStar"].add(t.qConvStar);
            avg["qcondStarFitted"].add(t.qCondStarFitted);
            avg["Zc"].add(t.Zc);
            avg["Zb"].add(t.Zb);
        }
    }
    progress.finish(dem.time(), totalSteps);

    nlohmann::json summary = {{"application", "staticBed"},
                              {"bed", bedType_},
                              {"model", modelName},
                              {"inputs", inputs_->summaryEntries()},
                              {"defaultedInputs", inputs_->defaultedKeys()},
                              {"unusedInputs", inputs_->unusedKeys()},
                              {"N", n},
                              {"threads", threads_},
                              {"phi", bedType_ == "random" ? volumeFraction_ : 0.0},
                              {"gammaStar", 0.0},
                              {"pcStar", 0.0},
                              {"dt", dt},
                              {"endTime", dem.time()},
                              {"averageFromTime", averageFrom},
                              {"steps", totalSteps},
                              {"particleSteps", static_cast<double>(totalSteps) * static_cast<double>(n)},
                              {"samples", avg["Zc"].count()},
                              {"wallTime", progress.elapsedSeconds()},
                              {"particleStepsPerSecond", progress.rate(totalSteps)}};
    for (auto& [key, a] : avg) {
        summary[key] = a.mean();
        summary[key + "Error"] = a.error();
    }
    if (liquid) {
        summary["Gamma"] = 0.0;
        summary["epsilon"] = epsilon_;
        summary["referenceTime"] = referenceTime_;
        summary["referenceFilm"] = liquid->referenceFilm();
        summary["liquidBalanceRelError"] = liquid->maxBalanceError();
        summary["liquid"] = liquid->books(dem);
        if (const auto rules = transfer::LiquidModelRegistry::bridgeRulesOf(*liquid_)) {
            summary["bridgeLifetime"] = transfer::BridgeRules::name(rules->lifetime);
            summary["mobileSharing"] = transfer::BridgeRules::name(rules->sharing);
        }
        if (bedType_ == "chain") {
            // Closed forms of physics.md §8 (Eqs. 45, 47) for comparison.
            const double np = static_cast<double>(chainLength_);
            const double phiMobile = 1.0 - std::sqrt(3.0) / 2.0;
            if (modelName == "A") summary["qcondStarTheory"] = 1.0 - 1.0 / np;
            if (modelName == "C") {
                const auto& c = std::get<transfer::ModelC>(*liquid_);
                summary["qcondStarTheory"] =
                    (1.0 - 1.0 / np) * c.coefficients().fillingRate * phiMobile / 2.0;
            }
            if (modelName == "B1" || modelName == "B2") summary["qcondStarTheory"] = 0.0;
        }
    } else {
        summary["Pe"] = 0.0;
        summary["conductivity"] = heat->conductivity();
        summary["heatBalanceRelError"] = heat->maxBalanceError();
        summary["heat"] = heat->books(dem);
    }
    io::SummaryWriter::writeJsonAtomically(caseDir_ / "postProcessing" / "summary.json", summary);
    std::cout << "staticBed (" << bedType_ << ", " << modelName
              << "): q*_cond = " << avg["qcondStar"].mean() << " ± " << avg["qcondStar"].error()
              << ", Z_c = " << avg["Zc"].mean() << ", Z_b = " << avg["Zb"].mean();
    if (summary.contains("qcondStarTheory"))
        std::cout << " (closed form q* = " << summary["qcondStarTheory"].get<double>() << ")";
    std::cout << "\nresults: " << (caseDir_ / "postProcessing").string()
              << "/{summary.json,series.csv}\n";
}

}  // namespace pendular::run
