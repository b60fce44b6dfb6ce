// Homogeneous shear flow in a Lees–Edwards box: the shearFlowLiquid and shearFlowHeat solvers.
#include "run/ShearFlowRun.hpp"

#include <omp.h>

#include <cmath>
#include <iostream>
#include <map>

#include "io/SeriesWriter.hpp"
#include "io/SummaryWriter.hpp"
#include "io/VtkWriter.hpp"
#include "measure/BlockAverage.hpp"
#include "measure/StressTensor.hpp"
#include "run/ProgressReporter.hpp"
#include "run/ShearSetup.hpp"
#include "transfer/HeatModelRegistry.hpp"
#include "transfer/LiquidModelRegistry.hpp"

namespace pendular::run {

using core::Range;

ShearFlowRun::ShearFlowRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict,
                           Transport transport)
    : caseDir_(caseDir), transport_(transport) {
    params_ = ParticleParameters::read(dict, ParticleParameters::Stiffness::fromGammaStar, 50);
    volumeFraction_ = dict.getReal("particles.volumeFraction", Range::open(0.0, 0.7));
    boxLength_ = dict.getReal("particles.boxLength", 15.0, Range::atLeast(4.0));
    endStrain_ = dict.getReal("run.endStrain", Range::positive());
    averageFrom_ = dict.getReal("run.averageFromStrain", 0.5 * endStrain_,
                                {0.0, true, endStrain_, false});
    seed_ = dict.getInt("run.seed", 1, Range::nonNegative());
    threads_ = dict.getInt("run.threads", 1, Range::atLeast(1));
    skin_ = dict.getReal("run.neighbourSkin", 0.2, Range::open(0.0, 1.0));
    seriesInterval_ = dict.getReal("write.seriesInterval", 0.01, Range::positive());
    vtkInterval_ = dict.getReal("write.vtkInterval", 0.0, Range::nonNegative());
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

void ShearFlowRun::execute() {
    omp_set_num_threads(static_cast<int>(threads_));
    const double d = params_.diameter;
    const double gamma = params_.shearRate;

    ShearSetup setup{volumeFraction_, boxLength_, static_cast<std::uint64_t>(seed_), skin_};
    std::cout << appName() << ": ";
    solver::DemSolver dem = setup.build(params_, &std::cout);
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
        liquid->initialise(dem);
    } else {
        modelName = std::string(transfer::HeatModelRegistry::nameOf(*heat_));
        heat = std::make_unique<HeatTransport>(
            *heat_, HeatTransport::Settings{layers, region, h - 2.0 * ell,
                                            static_cast<std::size_t>(bins_)});
        heat->initialise(dem);
    }

    const double strainPerStep = gamma * params_.timeStep;
    const auto totalSteps = static_cast<long long>(std::ceil(endStrain_ / strainPerStep - 1e-9));
    const auto seriesSteps = std::max<long long>(
        1, static_cast<long long>(std::llround(seriesInterval_ / strainPerStep)));

    const std::string balanceKey = liquid ? "liquidBalanceRelError" : "heatBalanceRelError";
    io::SeriesWriter series(
        caseDir_ / "postProcessing" / "series.csv",
        {"time", "strain", "qcondX", "qcondY", "qcondZ", "qconvX", "qconvY", "qconvZ", "qcondStar",
         "qconvStar", "qcondStarFitted", "qconvStarFitted", "fittedGradient", "Zc", "Zb", "pcStar",
         "pkStar", "sigmaxyStar", "granularTemperatureStar", balanceKey, "maxOverlapOverDiameter"});
    std::map<std::string, measure::BlockAverage> avg;
    const double scale = d / params_.kn;
    ProgressReporter progress(std::cout, "strain", endStrain_, progressInterval_, n);
    const double lp0 = liquid ? liquid->referenceFilm() : 0.0;
    io::VtkWriter vtk(caseDir_ / "VTK");
    int vtkIndex = 0;
    const long long vtkSteps =
        vtkInterval_ > 0.0
            ? std::max<long long>(1, static_cast<long long>(std::llround(vtkInterval_ / strainPerStep)))
            : 0;
    if (vtkSteps > 0)
        vtk.writeSnapshot(vtkIndex++, dem.time(), dem.particles(), dem.box(), dem.neighbours(), lp0);

    for (long long s = 1; s <= totalSteps; ++s) {
        const bool sample = s % seriesSteps == 0 || s == totalSteps;
        if (sample) dem.requestStatistics();
        if (liquid) liquid->beforeStep(dem);
        dem.step();
        if (liquid) liquid->afterStep(dem);
        else heat->afterStep(dem);
        progress.update(dem.strain(), s);
        if (vtkSteps > 0 && (s % vtkSteps == 0 || s == totalSteps))
            vtk.writeSnapshot(vtkIndex++, dem.time(), dem.particles(), dem.box(), dem.neighbours(),
                              lp0);
        if (!sample) continue;
        const auto& st = dem.statistics();
        const auto stress = measure::StressTensor::compute(dem.particles(), dem.box(), st.virial);
        const TransportSample t = liquid ? liquid->sample(dem) : heat->sample(dem);
        const double pc = stress.contactPressure() * scale;
        const double sxy = stress.total()(0, 1) * scale;
        const double temp = stress.granularTemperature / (gamma * gamma * d * d);
        series.writeRow({dem.time(), dem.strain(), t.qCond.x(), t.qCond.y(), t.qCond.z(),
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
