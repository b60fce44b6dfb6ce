// Homogeneous shear flow in a Lees–Edwards box: the shearFlowLiquid solver (dry form so far).
#include "run/ShearFlowRun.hpp"

#include <omp.h>

#include <cmath>
#include <iostream>

#include "io/SeriesWriter.hpp"
#include "io/SummaryWriter.hpp"
#include "measure/StressTensor.hpp"
#include "run/ProgressReporter.hpp"
#include "run/ShearSetup.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::run {

using core::Range;

ShearFlowRun::ShearFlowRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict)
    : caseDir_(caseDir) {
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
    progressInterval_ = dict.getReal("write.progressInterval", 10.0, Range::nonNegative());
    dict.getWord("liquid.model", "none", {"none"});
    inputs_ = dict.entries();
    dict.checkAllUsed();
}

void ShearFlowRun::execute() {
    omp_set_num_threads(static_cast<int>(threads_));
    const double d = params_.diameter;
    const double gamma = params_.shearRate;

    ShearSetup setup{volumeFraction_, boxLength_, static_cast<std::uint64_t>(seed_), skin_};
    std::cout << "shearFlowLiquid: ";
    solver::DemSolver dem = setup.build(params_, &std::cout);
    const std::size_t n = dem.particles().size();

    const double strainPerStep = gamma * params_.timeStep;
    const auto totalSteps = static_cast<long long>(std::ceil(endStrain_ / strainPerStep - 1e-9));
    const auto seriesSteps =
        std::max<long long>(1, static_cast<long long>(std::llround(seriesInterval_ / strainPerStep)));

    io::SeriesWriter series(caseDir_ / "postProcessing" / "series.csv",
                            {"time", "strain", "pcStar", "pkStar", "sigmaxyStar",
                             "sigmaxyContactStar", "Zc", "granularTemperatureStar",
                             "maxOverlapOverDiameter"});
    std::map<std::string, measure::BlockAverage> avg;
    const double scale = d / params_.kn;
    ProgressReporter progress(std::cout, "strain", endStrain_, progressInterval_, n);

    for (long long s = 1; s <= totalSteps; ++s) {
        const bool sample = s % seriesSteps == 0 || s == totalSteps;
        if (sample) dem.requestStatistics();
        dem.step();
        progress.update(dem.strain(), s);
        if (!sample) continue;
        const auto& st = dem.statistics();
        const auto stress = measure::StressTensor::compute(dem.particles(), dem.box(), st.virial);
        const double row[] = {dem.time(),
                              dem.strain(),
                              stress.contactPressure() * scale,
                              stress.kineticPressure() * scale,
                              stress.total()(0, 1) * scale,
                              stress.contact(0, 1) * scale,
                              2.0 * static_cast<double>(st.contacts) / static_cast<double>(n),
                              stress.granularTemperature / (gamma * gamma * d * d),
                              st.maxOverlap / d};
        series.writeRow(std::vector<double>(std::begin(row), std::end(row)));
        if (dem.strain() >= averageFrom_ - 1e-12) {
            avg["pcStar"].add(row[2]);
            avg["pkStar"].add(row[3]);
            avg["sigmaxyStar"].add(row[4]);
            avg["Zc"].add(row[6]);
            avg["granularTemperature"].add(row[7]);
        }
    }
    progress.finish(dem.strain(), totalSteps);

    nlohmann::json summary = {{"application", "shearFlowLiquid"},
                              {"model", "none"},
                              {"inputs", inputs_},
                              {"parameters", params_.toJson()},
                              {"N", n},
                              {"phi", volumeFraction_},
                              {"boxLengthOverDiameter", dem.box().length() / d},
                              {"gammaStar", params_.gammaStar},
                              {"endStrain", dem.strain()},
                              {"averageFromStrain", averageFrom_},
                              {"samples", avg["pcStar"].count()},
                              {"steps", totalSteps},
                              {"neighbourBuilds", dem.neighbours().buildCount()},
                              {"wallTime", progress.elapsedSeconds()},
                              {"particleStepsPerSecond", progress.rate(totalSteps)}};
    for (auto& [key, a] : avg) {
        summary[key] = a.mean();
        summary[key + "Error"] = a.error();
    }
    io::SummaryWriter::writeJsonAtomically(caseDir_ / "postProcessing" / "summary.json", summary);
    std::cout << "shearFlowLiquid: p_c* = " << avg["pcStar"].mean() << " ± " << avg["pcStar"].error()
              << ", Z_c = " << avg["Zc"].mean() << ", T* = " << avg["granularTemperature"].mean()
              << "\nresults: " << (caseDir_ / "postProcessing").string()
              << "/{summary.json,series.csv}\n";
}

}  // namespace pendular::run
