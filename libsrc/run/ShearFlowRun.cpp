// Homogeneous shear flow in a Lees–Edwards box: the shearFlowLiquid and shearFlowHeat solvers.
#include "run/ShearFlowRun.hpp"

#include <omp.h>

#include <cmath>
#include <iostream>
#include <map>
#include <optional>

#include "io/SeriesWriter.hpp"
#include "io/SummaryWriter.hpp"
#include "io/Interrupted.hpp"
#include "run/RunOutputs.hpp"
#include "run/StateCheckpoint.hpp"
#include "run/StopRequest.hpp"
#include "measure/BlockAverage.hpp"
#include "measure/StressTensor.hpp"
#include "run/ProgressReporter.hpp"
#include "run/ShearSetup.hpp"
#include "transfer/HeatModelRegistry.hpp"
#include "transfer/LiquidModelRegistry.hpp"

namespace pendular::run {

using core::Range;

ShearFlowRun::ShearFlowRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict,
                           Transport transport, bool restart)
    : caseDir_(caseDir), transport_(transport), restart_(restart) {
    params_ = ParticleParameters::read(dict, ParticleParameters::Stiffness::fromGammaStar, 50);
    volumeFraction_ = dict.getReal("particles.volumeFraction", Range::open(0.0, 0.7));
    boxLength_ = dict.getReal("particles.boxLength", 15.0, Range::atLeast(4.0));
    endStrain_ = dict.getReal("run.endStrain", Range::positive());
    averageFrom_ = dict.getReal("run.averageFromStrain", 0.5 * endStrain_,
                                {0.0, true, endStrain_, false});
    seed_ = dict.getInt("run.seed", 1, Range::nonNegative());
    threads_ = dict.getInt("run.threads", 1, Range::atLeast(1));
    skin_ = dict.getReal("run.neighbourSkin", 0.2, Range::open(0.0, 1.0));
    innerSkin_ = dict.getReal("run.innerSkin", ShearSetup::defaultInnerSkin,
                              {0.0, true, skin_, false});
    seriesInterval_ = dict.getReal("write.seriesInterval", 0.01, Range::positive());
    vtkInterval_ = dict.getReal("write.vtkInterval", 0.0, Range::nonNegative());
    checkpointInterval_ = dict.getReal("write.checkpointInterval", 0.0, Range::nonNegative());
    progressInterval_ = dict.getReal("write.progressInterval", 10.0, Range::nonNegative());
    bins_ = dict.getInt("write.profileBins", 15, Range::atLeast(3));
    const Range layerRange{0.0, false, 0.5 * boxLength_ - 0.5, false};
    if (transport_ == Transport::liquid) {
        transfer::LiquidContext context{params_.shearRate, params_.diameter, 0.5 * params_.diameter};
        liquid_ = transfer::LiquidModelRegistry::create(dict, context);
        layerThickness_ = dict.getReal("liquid.layerThickness", 1.0, layerRange);
        if (dict.contains("liquid.Gamma")) gamma_ = dict.getReal("liquid.Gamma", Range::positive());
        if (dict.contains("liquid.epsilon"))
            epsilon_ = dict.getReal("liquid.epsilon", Range::positive());
    } else {
        transfer::HeatContext context{params_.shearRate, params_.diameter, params_.density};
        heat_ = transfer::HeatModelRegistry::create(dict, context);
        layerThickness_ = dict.getReal("heat.layerThickness", 1.0, layerRange);
        if (dict.contains("heat.Pe")) peclet_ = dict.getReal("heat.Pe", Range::positive());
    }
    // Coefficients of the models not chosen may stay in the case (sweeps switch models).
    for (const auto key : transfer::LiquidModelRegistry::keys()) dict.markUsed(std::string(key));
    for (const auto key : transfer::HeatModelRegistry::keys()) dict.markUsed(std::string(key));
    inputs_ = dict.entries();
    dict.checkAllUsed();
}

std::string ShearFlowRun::appName() const {
    return transport_ == Transport::liquid ? "shearFlowLiquid" : "shearFlowHeat";
}

std::vector<RunOutputs::Column> ShearFlowRun::columns() const {
    const bool wet = transport_ == Transport::liquid;
    const std::string q = wet ? "m/s" : "W/m^2";
    const std::string what = wet ? "liquid" : "heat";
    return {{"time", "s", "simulation time"},
            {"strain", "1", "shear strain gamma t"},
            {"qcondX", q, "conductive " + what + " flux, x (Eq. 31)"},
            {"qcondY", q, "conductive " + what + " flux, y (Eq. 31)"},
            {"qcondZ", q, "conductive " + what + " flux, z (Eq. 31)"},
            {"qconvX", q, "convective " + what + " flux, x"},
            {"qconvY", q, "convective " + what + " flux, y"},
            {"qconvZ", q, "convective " + what + " flux, z"},
            {"qcondStar", "1", "scaled conductive flux, imposed gradient (Eq. 32 / 30)"},
            {"qconvStar", "1", "scaled convective flux, imposed gradient (Eq. 32 / 30)"},
            {"qcondStarFitted", "1", "scaled conductive flux, fitted gradient"},
            {"qconvStarFitted", "1", "scaled convective flux, fitted gradient"},
            {"fittedGradient", wet ? "m^3/m" : "K/m", "gradient of the binned mean profile"},
            {"Zc", "1", "contact coordination number in the region (Eq. 33)"},
            {"Zb", "1", "bridge coordination number in the region (Eq. 33)"},
            {"pcStar", "1", "contact pressure p_c d_p/k_n (Eq. 28)"},
            {"pkStar", "1", "kinetic pressure d_p/k_n"},
            {"sigmaxyStar", "1", "shear stress sigma_xy d_p/k_n (Eq. 27)"},
            {"granularTemperatureStar", "1", "granular temperature T/(gamma d_p)^2"},
            {wet ? "liquidBalanceRelError" : "heatBalanceRelError", "1",
             "relative error of the " + what + " balance"},
            {"maxOverlapOverDiameter", "1", "largest overlap / d_p"}};
}

void ShearFlowRun::execute() {
    omp_set_num_threads(static_cast<int>(threads_));
    StopRequest::install();
    const double d = params_.diameter;
    const double gamma = params_.shearRate;
    const std::filesystem::path checkpointPath = caseDir_ / "checkpoint" / "state.h5";

    // Everything is read (and a bad checkpoint refused) before any file is written.
    ShearSetup setup{volumeFraction_, boxLength_, static_cast<std::uint64_t>(seed_), skin_,
                     static_cast<int>(threads_), innerSkin_};
    std::optional<io::CheckpointFile> checkpoint;
    if (restart_) checkpoint = io::CheckpointFile::open(checkpointPath);
    std::cout << appName() << ": ";
    solver::DemSolver dem =
        checkpoint ? StateCheckpoint::loadSolver(*checkpoint, params_.contactModel(), gamma,
                                                 setup.settings(params_))
                   : setup.build(params_, &std::cout);
    if (checkpoint)
        std::cout << "restart from " << checkpointPath.string() << " at strain " << dem.strain()
                  << " (step " << dem.stepCount() << ")" << std::endl;
    const std::size_t n = dem.particles().size();
    const double h = dem.box().length();
    const double ell = layerThickness_ * d;
    const boundary::FixedLayers layers(ell, h - ell);
    const measure::AveragingRegion region{ell, h - ell, h * h * (h - 2.0 * ell)};

    std::unique_ptr<LiquidTransport> liquid;
    std::unique_ptr<HeatTransport> heat;
    std::string modelName;
    if (liquid_) {
        modelName = std::string(transfer::LiquidModelRegistry::nameOf(*liquid_));
        const double lp0 = std::visit([](const auto& m) { return m.referenceFilm(); }, *liquid_);
        liquid = std::make_unique<LiquidTransport>(
            *liquid_, LiquidTransport::Settings{layers, region, lp0 / (h - 2.0 * ell), gamma, d,
                                                static_cast<std::size_t>(bins_)});
        if (checkpoint) liquid->restoreBooks(StateCheckpoint::loadBooks(*checkpoint, "liquid"));
        else liquid->initialise(dem);
    } else {
        modelName = std::string(transfer::HeatModelRegistry::nameOf(*heat_));
        heat = std::make_unique<HeatTransport>(
            *heat_, HeatTransport::Settings{layers, region, h - 2.0 * ell,
                                            static_cast<std::size_t>(bins_)});
        if (checkpoint) heat->restoreBooks(StateCheckpoint::loadBooks(*checkpoint, "heat"));
        else heat->initialise(dem);
    }
    std::map<std::string, measure::BlockAverage> avg;
    if (checkpoint) avg = StateCheckpoint::loadAverages(*checkpoint);
    RunOutputs out = checkpoint ? RunOutputs(caseDir_, columns(), *checkpoint)
                                : RunOutputs(caseDir_, columns());

    const double strainPerStep = gamma * params_.timeStep;
    auto stepsOf = [&](double interval) {
        return interval > 0.0 ? std::max<long long>(
                                    1, static_cast<long long>(std::llround(interval / strainPerStep)))
                              : 0;
    };
    const auto totalSteps = static_cast<long long>(std::ceil(endStrain_ / strainPerStep - 1e-9));
    const long long seriesSteps = stepsOf(seriesInterval_);
    const long long vtkSteps = stepsOf(vtkInterval_);
    const long long checkpointSteps = stepsOf(checkpointInterval_);
    const double scale = d / params_.kn;
    const double lp0 = liquid ? liquid->referenceFilm() : 0.0;

    auto writeCheckpoint = [&] {
        io::CheckpointWriter w(checkpointPath);
        w.putStringAttribute("application", appName());
        StateCheckpoint::saveSolver(w, dem);
        if (liquid) StateCheckpoint::saveBooks(w, "liquid", liquid->runningBooks());
        else StateCheckpoint::saveBooks(w, "heat", heat->runningBooks());
        StateCheckpoint::saveAverages(w, avg);
        out.save(w);
        w.commit();
    };

    if (!checkpoint && vtkSteps > 0) out.writeSnapshot(dem, lp0);
    ProgressReporter progress(std::cout, "strain", endStrain_, progressInterval_, n);
    for (long long s = dem.stepCount() + 1; s <= totalSteps; ++s) {
        const bool sample = s % seriesSteps == 0 || s == totalSteps;
        if (sample) dem.requestStatistics();
        if (liquid) liquid->beforeStep(dem);
        dem.step();
        if (liquid) liquid->afterStep(dem);
        else heat->afterStep(dem);
        progress.update(dem.strain(), s);
        if (vtkSteps > 0 && (s % vtkSteps == 0 || s == totalSteps)) out.writeSnapshot(dem, lp0);
        if (sample) {
            const auto& st = dem.statistics();
            const auto stress =
                measure::StressTensor::compute(dem.particles(), dem.box(), st.virial);
            const TransportSample t = liquid ? liquid->sample(dem) : heat->sample(dem);
            const double pc = stress.contactPressure() * scale;
            const double sxy = stress.total()(0, 1) * scale;
            const double temp = stress.granularTemperature / (gamma * gamma * d * d);
            out.writeRow({dem.time(), dem.strain(), t.qCond.x(), t.qCond.y(), t.qCond.z(),
                          t.qConv.x(), t.qConv.y(), t.qConv.z(), t.qCondStar, t.qConvStar,
                          t.qCondStarFitted, t.qConvStarFitted, t.fittedGradient, t.Zc, t.Zb, pc,
                          stress.kineticPressure() * scale, sxy, temp, t.balanceRelError,
                          st.maxOverlap / d});
            if (dem.strain() >= averageFrom_ - 1e-12) {
                avg["qcondStar"].add(t.qCondStar);
                avg["qconvStar"].add(t.qConvStar);
                avg["qcondStarFitted"].add(t.qCondStarFitted);
                avg["qconvStarFitted"].add(t.qConvStarFitted);
                avg["Zc"].add(t.Zc);
                avg["Zb"].add(t.Zb);
                avg["pcStar"].add(pc);
                avg["sigmaxyStar"].add(sxy);
                avg["granularTemperature"].add(temp);
            }
        }
        if ((checkpointSteps > 0 && s % checkpointSteps == 0) || s == totalSteps) writeCheckpoint();
        if (StopRequest::requested() && s < totalSteps) {
            writeCheckpoint();
            throw io::Interrupted("stopped by signal " + std::to_string(StopRequest::signal()) +
                                      " at strain " + std::to_string(dem.strain()) +
                                      "; checkpoint written to " + checkpointPath.string() +
                                      " (continue with --restart)",
                                  StopRequest::signal());
        }
    }
    progress.finish(dem.strain(), totalSteps);

    nlohmann::json summary = {{"application", appName()},
                              {"model", modelName},
                              {"inputs", inputs_},
                              {"parameters", params_.toJson()},
                              {"N", n},
                              {"phi", volumeFraction_},
                              {"boxLengthOverDiameter", h / d},
                              {"layerThicknessOverDiameter", layerThickness_},
                              {"gammaStar", params_.gammaStar},
                              {"endStrain", dem.strain()},
                              {"averageFromStrain", averageFrom_},
                              {"samples", avg["Zc"].count()},
                              {"steps", totalSteps},
                              {"threads", threads_},
                              {"neighbourBuilds", dem.neighbours().buildCount()},
                              {"wallTime", progress.elapsedSeconds()},
                              {"particleStepsPerSecond", progress.rate(totalSteps)}};
    for (auto& [key, a] : avg) {
        summary[key] = a.mean();
        summary[key + "Error"] = a.error();
    }
    if (liquid) {
        summary["Gamma"] = gamma_;
        summary["epsilon"] = epsilon_;
        summary["referenceFilm"] = liquid->referenceFilm();
        summary["liquidBalanceRelError"] = liquid->maxBalanceError();
        summary["liquid"] = liquid->books(dem);
        if (const auto rules = transfer::LiquidModelRegistry::bridgeRulesOf(*liquid_)) {
            summary["bridgeLifetime"] = transfer::BridgeRules::name(rules->lifetime);
            summary["mobileSharing"] = transfer::BridgeRules::name(rules->sharing);
        }
    } else {
        summary["Pe"] = peclet_;
        summary["conductivity"] = heat->conductivity();
        summary["heatBalanceRelError"] = heat->maxBalanceError();
        summary["heat"] = heat->books(dem);
    }
    io::SummaryWriter::writeJsonAtomically(caseDir_ / "postProcessing" / "summary.json", summary);
    std::cout << appName() << " (" << modelName << "): q*_cond = " << avg["qcondStar"].mean()
              << " ± " << avg["qcondStar"].error() << ", q*_conv = " << avg["qconvStar"].mean()
              << " ± " << avg["qconvStar"].error() << ", Z_c = " << avg["Zc"].mean()
              << ", Z_b = " << avg["Zb"].mean() << ", p_c* = " << avg["pcStar"].mean()
              << "\nresults: " << (caseDir_ / "postProcessing").string()
              << "/{summary.json,series.csv}\n";
}

}  // namespace pendular::run
