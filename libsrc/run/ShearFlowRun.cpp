// Homogeneous shear flow in a Lees–Edwards box: the shearFlowLiquid and shearFlowHeat solvers.
#include "run/ShearFlowRun.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

#include "measure/BlockAverage.hpp"
#include "measure/StressTensor.hpp"
#include "run/CheckpointPolicy.hpp"
#include "run/CostModel.hpp"
#include "run/DivergenceGuard.hpp"
#include "run/ResourceCheck.hpp"
#include "run/RunKeys.hpp"
#include "run/RunLoop.hpp"
#include "run/RunOutputs.hpp"
#include "run/RunSummary.hpp"
#include "run/SeriesColumns.hpp"
#include "run/SeriesRecorder.hpp"
#include "run/ShearSetup.hpp"
#include "run/SizeDistributionInput.hpp"
#include "run/StateCheckpoint.hpp"
#include "run/SteadyStateMonitor.hpp"
#include "run/StopRequest.hpp"
#include "setup/RandomPacking.hpp"

namespace pendular::run {

using core::Range;

namespace {

/// Average key of a per-class value: sizeClass<k>.<name>.
std::string classKey(std::size_t k, const std::string& name) {
    return "sizeClass" + std::to_string(k) + "." + name;
}
/// Average key of the flux of a class pairing: sizeClassFlux<a>-<b>.
std::string pairingKey(std::size_t a, std::size_t b) {
    return "sizeClassFlux" + std::to_string(a) + "-" + std::to_string(b);
}

/// Adds one per-class sample to the averages (docs/physics.md §15).
void addClassSample(std::map<std::string, measure::BlockAverage>& avg,
                    const measure::SizeClasses& classes, const Transport::ClassSample& c) {
    const auto& b = c.base;
    double total = 0.0;
    for (const double n : b.particles) total += n;
    for (std::size_t k = 0; k < classes.count(); ++k) {
        avg[classKey(k, "numberFraction")].add(total > 0.0 ? b.particles[k] / total : 0.0);
        avg[classKey(k, "Zc")].add(b.contacts[k]);
        avg[classKey(k, "Zb")].add(b.bridges[k]);
        for (const auto& [name, values] : c.contents) avg[classKey(k, name)].add(values[k]);
    }
    for (std::size_t a = 0; a < classes.count(); ++a)
        for (std::size_t q = a; q < classes.count(); ++q)
            avg[pairingKey(a, q)].add(b.flux[classes.pairing(a, q)]);
}

/// summary.json's `sizeClasses` block: per class its bounds and averaged values with errors,
/// per pairing the share of the conductive flux (mean q_cond,ab over Σ of the means = mean
/// q_cond,y; its error is that of the numerator). A class that no sphere of the bed belongs to
/// (a discrete fraction too small for the box) is marked `"particles": 0` with null values,
/// and so are its pairings: it was not measured, its zeros are no result.
nlohmann::json classSummary(std::map<std::string, measure::BlockAverage>& avg,
                            const measure::SizeClasses& classes,
                            const setup::SizeDistribution& sizes, const core::Particles& bed) {
    std::vector<std::size_t> members(classes.count(), 0);
    for (const double r : bed.radius()) ++members[classes.classOf(2.0 * r)];
    const auto empty = [&](std::size_t k) { return members[k] == 0; };
    using Kind = setup::SizeDistribution::Kind;
    nlohmann::json out = {{"count", classes.count()},
                          {"spacing", sizes.kind() == Kind::discrete    ? "discrete"
                                      : sizes.kind() == Kind::lognormal ? "logarithmic"
                                                                        : "linear"}};
    nlohmann::json list = nlohmann::json::array();
    const std::string prefix = "sizeClass";
    for (std::size_t k = 0; k < classes.count(); ++k) {
        nlohmann::json c = {{"lowerDiameter", classes.lower(k)},
                            {"upperDiameter", classes.upper(k)}};
        const std::string head = prefix + std::to_string(k) + ".";
        if (empty(k)) c["particles"] = 0;
        for (auto& [key, a] : avg) {
            if (!key.starts_with(head)) continue;
            const std::string name = key.substr(head.size());
            c[name] = empty(k) ? nlohmann::json() : nlohmann::json(a.mean());
            c[name + "Error"] = empty(k) ? nlohmann::json() : nlohmann::json(a.error());
        }
        list.push_back(c);
    }
    out["classes"] = list;
    double total = 0.0;
    for (std::size_t a = 0; a < classes.count(); ++a)
        for (std::size_t b = a; b < classes.count(); ++b) total += avg[pairingKey(a, b)].mean();
    nlohmann::json pairs = nlohmann::json::array();
    for (std::size_t a = 0; a < classes.count(); ++a)
        for (std::size_t b = a; b < classes.count(); ++b) {
            auto& q = avg[pairingKey(a, b)];
            if (empty(a) || empty(b)) {
                pairs.push_back({{"classes", {a, b}},
                                 {"qcondY", nullptr},
                                 {"qcondYError", nullptr},
                                 {"qcondShare", nullptr},
                                 {"qcondShareError", nullptr}});
                continue;
            }
            pairs.push_back(
                {{"classes", {a, b}},
                 {"qcondY", q.mean()},
                 {"qcondYError", q.error()},
                 {"qcondShare", total != 0.0 ? q.mean() / total : 0.0},
                 {"qcondShareError", total != 0.0 ? q.error() / std::abs(total) : 0.0}});
        }
    out["pairings"] = pairs;
    return out;
}

}  // namespace

ShearFlowRun::ShearFlowRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict,
                           std::string_view transport, bool restart)
    : caseDir_(caseDir), kind_(&TransportRegistry::find(transport)), restart_(restart) {
    params_ = ParticleParameters::read(dict, ParticleParameters::Stiffness::fromGammaStar, 50);
    volumeFraction_ = dict.getReal("particles.volumeFraction", Range::open(0.0, 0.7));
    boxLength_ = dict.getReal("particles.boxLength", 15.0, Range::atLeast(4.0));
    sizes_ = SizeDistributionInput::read(dict, params_.diameter);
    if (!sizes_->isMono()) {
        const double largest = sizes_->maxDiameter() / params_.diameter;
        if (boxLength_ < 4.0 * largest) {
            char buf[240];
            std::snprintf(buf, sizeof buf,
                          "is too small for the largest sphere of particles.sizeDistribution "
                          "(d_max = %.4g d_p): pairs must lie within half the box for the "
                          "minimum image (allowed: at least 4 d_max/d_p = %.4g)",
                          largest, 4.0 * largest);
            dict.reject("particles.boxLength", buf);
        }
        params_.resolveSmallestSpheres(sizes_->minDiameter());
    }
    using Kind = setup::SizeDistribution::Kind;
    if (sizes_->kind() == Kind::uniform || sizes_->kind() == Kind::lognormal) {
        const long bins = dict.getInt("write.sizeClasses", 4, Range::closed(1.0, 100.0));
        classes_ = measure::SizeClasses::of(*sizes_, static_cast<std::size_t>(bins));
    } else {
        if (dict.contains("write.sizeClasses")) {
            dict.getInt("write.sizeClasses", 4, Range::closed(1.0, 100.0));
            dict.reject("write.sizeClasses",
                        sizes_->isMono()
                            ? "applies to a polydisperse bed (particles.sizeDistribution = "
                              "uniform or lognormal)"
                            : "applies to uniform and lognormal beds; a discrete bed has one "
                              "class per diameter");
        }
        if (!sizes_->isMono()) classes_ = measure::SizeClasses::of(*sizes_, 0);
    }
    dict.require("run.endStrain", "a strain > 0, or auto: until the averages are steady");
    steady_ = dict.getString("run.endStrain", "") == "auto";
    if (steady_) {
        endStrain_ = dict.getReal("run.maxStrain", 20.0, Range::positive());
        steadyTolerance_ = dict.getReal("run.steadyTolerance", 0.05, Range::open(0.0, 1.0));
        steadyMinStrain_ = dict.getReal("run.steadyMinStrain", 5.0, Range::nonNegative());
        averageFrom_ =
            dict.getReal("run.averageFromStrain", 0.0, Range::rightOpen(0.0, endStrain_));
    } else {
        // The keys of run.endStrain = auto may stay in a case run to a fixed strain (as the
        // coefficients of unused models do); summary.json lists them under unusedInputs.
        for (const char* key : {"run.maxStrain", "run.steadyTolerance", "run.steadyMinStrain"})
            dict.markUsed(key);
        endStrain_ = dict.getReal("run.endStrain", Range::positive());
        averageFrom_ = dict.getReal("run.averageFromStrain", 0.5 * endStrain_,
                                    Range::rightOpen(0.0, endStrain_));
    }
    seed_ = dict.getInt("run.seed", 1, Range::nonNegative());
    threads_ = dict.getInt("run.threads", 1, Range::atLeast(1));
    skin_ = dict.getReal("run.neighbourSkin", 0.2, Range::open(0.0, 1.0));
    // A neighbour skin at or below the default inner skin leaves the inner list off by default
    // (results do not depend on it) instead of a default outside its own range.
    const double innerDefault =
        skin_ > ShearSetup::defaultInnerSkin ? ShearSetup::defaultInnerSkin : 0.0;
    innerSkin_ = dict.getReal("run.innerSkin", innerDefault, Range::rightOpen(0.0, skin_));
    seriesInterval_ = dict.getReal("write.seriesInterval", 0.01, Range::positive());
    vtkInterval_ = dict.getReal("write.vtkInterval", 0.0, Range::nonNegative());
    checkpointInterval_ = dict.getReal("write.checkpointInterval", 0.0, Range::nonNegative());
    progressInterval_ = dict.getReal("write.progressInterval", 10.0, Range::nonNegative());
    bins_ = dict.getInt("write.profileBins", 15, Range::atLeast(3));
    const std::string section(kind_->name);
    dict.require(std::string(kind_->modelKey),
                 TransportRegistry::modelList(*kind_) + "; none shears the bed without " + section);
    transport_ = kind_->read(dict, {.shearRate = params_.shearRate,
                                    .diameter = params_.diameter,
                                    .density = params_.density,
                                    .stiffness = params_.kn});
    layerThickness_ =
        dict.getReal(section + ".layerThickness", 1.0, Range::open(0.0, 0.5 * boxLength_ - 0.5));
    // The sections of the other transported quantities belong to the other applications.
    std::map<std::string, std::string> otherSection;
    for (const auto& other : TransportRegistry::entries()) {
        if (other.name == kind_->name) continue;
        std::string hint = "[";
        hint.append(other.name).append("] is read by ").append(other.shearApplication);
        otherSection[std::string(other.name)] = hint + " and staticBed";
    }
    dict.checkKeyTable();
    dict.checkAllUsed(otherSection);

    const auto checkpointPath = caseDir_ / "checkpoint" / "state.h5";
    double particles =
        setup::RandomPacking::particleCount(volumeFraction_, boxLength_, sizes_->meanVolumeRatio());
    if (restart_) {
        checkpoint_ = io::CheckpointFile::open(checkpointPath);
        particles = static_cast<double>(checkpoint_->rows("particles/id"));
    }
    checkCase(dict, particles);
    inputs_.emplace(dict);
    if (checkpoint_) {
        bool averaging = false;
        std::size_t checkpointClasses = 0;
        for (const auto& [key, a] : StateCheckpoint::loadAverages(*checkpoint_)) {
            averaging = averaging || a.count() > 0;
            if (key.starts_with("sizeClass") && key.ends_with(".Zc")) ++checkpointClasses;
        }
        // The per-class averages of the checkpoint must be those of this run's classes.
        if (averaging && classes_ && checkpointClasses != classes_->count() &&
            sizes_->kind() != setup::SizeDistribution::Kind::discrete)
            dict.reject("write.sizeClasses",
                        "differs from the " + std::to_string(checkpointClasses) +
                            " size classes whose averages the checkpoint holds (allowed on "
                            "--restart: the checkpoint's value, once averaging has started)");
        const auto end = StateCheckpoint::loadEnd(*checkpoint_);
        const double strain = checkpoint_->doubleAttribute("solver/time") * params_.shearRate;
        inputs_->checkRestart(*checkpoint_, appName(),
                              {strain, averaging, end ? end->criterion : std::string()});
        // A converged run continued at a tighter tolerance: a run at that tolerance from the
        // start may have stopped at the same evaluation, so there would be nothing to run.
        if (end && end->criterion == "converged" && steady_) {
            auto averages = StateCheckpoint::loadAverages(*checkpoint_);
            if (SteadyStateMonitor::verdict(
                    SteadyStateMonitor::rule(averages, steadyTolerance_, steadyWindowSamples()))
                    .converged)
                dict.reject("run.steadyTolerance",
                            "is met as well by the averages of the checkpointed run, which "
                            "converged at strain " +
                                std::to_string(strain) +
                                ": nothing is left to run (tighten it further to continue)");
        }
    }
    makePlan(particles);
}

void ShearFlowRun::checkCase(const io::CaseDictionary& dict, double particles) {
    strainPerStep_ = params_.shearRate * params_.timeStep;
    const double minStepsPerStrain = 4.0 / skin_;
    if (1.0 / strainPerStep_ < minStepsPerStrain) {
        const double minSteps = std::ceil(static_cast<double>(params_.stepsPerContactTime) *
                                          minStepsPerStrain * strainPerStep_);
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "at run.stepsPerContactTime = %ld gives %.3g steps per unit strain: "
                      "neighbours at the mean shear then move gamma d_p dt = %.3g d_p per "
                      "step, more than a quarter of the neighbour skin (%.3g d_p), so pairs "
                      "could meet between list builds unseen (allowed: at least 4 d_p/skin = "
                      "%.3g steps per unit strain; raise run.stepsPerContactTime to >= %.0f or "
                      "lower gamma*)",
                      params_.stepsPerContactTime, 1.0 / strainPerStep_, strainPerStep_, skin_,
                      minStepsPerStrain, minSteps);
        dict.reject("shear.gammaStar", buf);
    }
    transport_->checkTimeStep(dict, params_.timeStep);
    // Bounded before it is rounded to an integer (a huge end strain would overflow it).
    ResourceCheck::checkSteps(dict, endStrain_ / strainPerStep_,
                              steady_ ? "run.maxStrain" : "run.endStrain");
    transport_->checkResolved(
        dict, {.timeStep = params_.timeStep,
               .stepsPerContactTime = params_.stepsPerContactTime,
               .density = params_.density,
               .diameter = params_.diameter,
               .smallestDiameter = sizes_->minDiameter(),
               .stiffness = params_.kn,
               .stiffer = "lower shear.gammaStar, k_n = rho_p d_p^3 (gamma/gamma*)^2"});
    totalSteps_ = static_cast<long long>(std::ceil(endStrain_ / strainPerStep_ - 1e-9));
    seriesSteps_ = ResourceCheck::intervalSteps(seriesInterval_, strainPerStep_);
    vtkSteps_ = ResourceCheck::intervalSteps(vtkInterval_, strainPerStep_);
    checkpointSteps_ = ResourceCheck::intervalSteps(checkpointInterval_, strainPerStep_);

    // Samples in the averaging window: the rows on the interval from averageFrom on, and the
    // row of the last step when that is off the interval.
    const auto firstStep =
        static_cast<long long>(std::ceil((averageFrom_ - 1e-12) / strainPerStep_ - 1e-9));
    const long long regular =
        totalSteps_ / seriesSteps_ - std::max(0LL, firstStep - 1) / seriesSteps_;
    const long long samples = regular + (totalSteps_ % seriesSteps_ != 0 ? 1 : 0);
    const auto minWindow = static_cast<long long>(steadyWindowSamples());
    if (steady_ && samples < minWindow) {
        dict.reject("run.maxStrain",
                    "leaves " + std::to_string(samples) +
                        " samples after run.averageFromStrain at "
                        "write.seriesInterval = " +
                        std::to_string(seriesInterval_) +
                        "; the steady-state rule of run.endStrain = auto needs at least " +
                        std::to_string(minWindow) +
                        ": raise run.maxStrain or lower write.seriesInterval");
    }
    if (samples < 2) {
        dict.reject("run.averageFromStrain",
                    "leaves " + std::to_string(samples) +
                        " sample(s) before run.endStrain = " + std::to_string(endStrain_) +
                        " at write.seriesInterval = " + std::to_string(seriesInterval_) +
                        "; an average needs at least 2 (its error estimate wants 16 or more): "
                        "lower run.averageFromStrain or write.seriesInterval, or raise "
                        "run.endStrain");
    }
    const double h = boxLength_;
    const double region = particles * std::max(0.0, h - 2.0 * layerThickness_) / h;
    if (static_cast<double>(bins_) > region) {
        dict.reject("write.profileBins",
                    "is more than the " + std::to_string(static_cast<long long>(region)) +
                        " particles of the averaging region: the binned profile that the "
                        "fitted gradient comes from would have empty bins (allowed: at most "
                        "one bin per particle of the region)");
    }
    ResourceCheck::checkParticles(dict, particles, "particles.boxLength");
    const double rows = static_cast<double>(totalSteps_) / static_cast<double>(seriesSteps_) + 2.0;
    const auto columns = static_cast<double>(
        SeriesColumns::shearFlow(transport_->quantity(), transport_->bridgeForces()).size());
    ResourceCheck::checkOutput(dict, caseDir_, rows * columns * ResourceCheck::bytesPerSeriesCell,
                               "write.seriesInterval", "postProcessing/series.csv and series.h5");
    if (vtkSteps_ > 0) {
        const double frames =
            static_cast<double>(totalSteps_) / static_cast<double>(vtkSteps_) + 2.0;
        ResourceCheck::checkOutput(dict, caseDir_,
                                   frames * particles * ResourceCheck::bytesPerSnapshotParticle,
                                   "write.vtkInterval", "VTK snapshots");
    }
}

void ShearFlowRun::makePlan(double particles) {
    plan_.application = appName();
    plan_.model = std::string(transport_->modelName());
    plan_.add("N", particles, "", "particles");
    plan_.add("kn", params_.kn, "N/m", "Eq. 26");
    for (const auto& e : params_.contactPlanEntries()) plan_.add(e.name, e.value, e.unit, e.note);
    if (!sizes_->isMono())
        plan_.add("shortestContactTime", params_.shortestContactTime, "s",
                  "t_c of two smallest spheres (polydisperse)");
    plan_.add("dt", params_.timeStep, "s", "t_c/N_tc");
    transport_->describe(plan_);
    plan_.add("stepsPerUnitStrain", 1.0 / strainPerStep_);
    const long long done = checkpoint_ ? checkpoint_->int64Attribute("solver/step") : 0;
    if (checkpoint_) plan_.add("restartStep", static_cast<double>(done), "", "from the checkpoint");
    if (steady_)
        plan_.add("maxStrain", endStrain_, "", "run.endStrain = auto: steps and cost at most");
    plan_.totalSteps = static_cast<double>(totalSteps_);
    plan_.particleSteps = static_cast<double>(totalSteps_ - done) * particles;
    plan_.particleStepsPerSecond =
        CostModel::particleStepsPerSecond(volumeFraction_, plan_.model, static_cast<int>(threads_));
}

std::size_t ShearFlowRun::steadyWindowSamples() const {
    const double interval = static_cast<double>(seriesSteps_) * strainPerStep_;
    return std::max(measure::SteadyState::Settings{}.minWindowSamples,
                    static_cast<std::size_t>(std::ceil(steadyMinStrain_ / interval - 1e-9)));
}

std::string ShearFlowRun::appName() const { return std::string(kind_->shearApplication); }

void ShearFlowRun::execute() {
    omp_set_num_threads(static_cast<int>(threads_));
    StopRequest::installWithWatchdog(appName());
    solver::DemSolver dem = startSolver();
    Transport& transport = *transport_;
    const auto series = SeriesColumns::shearFlow(transport.quantity(), transport.bridgeForces());
    RunOutputs out = checkpoint_ ? RunOutputs(caseDir_, series.columns(), *checkpoint_)
                                 : RunOutputs(caseDir_, series.columns());

    // The observers, in the order they hear of each output step.
    SeriesRecorder recorder(out, series, transport.referenceFilm());
    SampleAverager averager(
        SampleAverager::shearFlow(transport.bridgeForces()),
        [](const RunSample& s) { return s.strain; }, averageFrom_ - 1e-12,
        checkpoint_ ? StateCheckpoint::loadAverages(*checkpoint_) : SampleAverager::Averages{},
        classAverages());
    checkpoint_.reset();  // everything is restored; the file may now be replaced
    std::optional<SteadyStateMonitor> steady;
    if (steady_) steady.emplace(averager, steadySettings());
    DivergenceGuard guard = divergenceGuard(dem);
    CheckpointPolicy checkpoints(
        caseDir_ / "checkpoint" / "state.h5",
        [&](io::CheckpointWriter& w) {
            w.putStringAttribute("application", appName());
            inputs_->save(w, appName());
            StateCheckpoint::saveSolver(w, dem);
            StateCheckpoint::saveBooks(w, std::string(transport.quantity().name),
                                       transport.runningBooks());
            StateCheckpoint::saveAverages(w, averager.averages());
            out.save(w);
        },
        guard);
    RunSummary summary(caseDir_ / "postProcessing" / "summary.json",
                       {appName(), std::string(transport.modelName()), &*inputs_, threads_},
                       [&](nlohmann::json& s, const solver::DemSolver& solver, const RunEnd& end) {
                           summarise(s, solver, end.criterion, averager.averages(),
                                     steady ? steady->averagedFrom() : averageFrom_);
                       });

    RunLoop loop({.totalSteps = totalSteps_,
                  .seriesSteps = seriesSteps_,
                  .vtkSteps = vtkSteps_,
                  .checkpointSteps = checkpointSteps_,
                  .statistics = true,
                  .stoppable = true},
                 {.label = "strain",
                  .end = endStrain_,
                  .intervalSeconds = progressInterval_,
                  .clock = [](const solver::DemSolver& s) { return s.strain(); }},
                 transport,
                 [&](const solver::DemSolver& solver) { return sample(solver, transport); });
    loop.guard(guard);
    loop.add(recorder);
    loop.add(averager);
    if (steady) loop.add(*steady);
    loop.add(checkpoints);
    loop.add(summary);
    loop.run(dem);
    printResults(averager.averages());
}

solver::DemSolver ShearFlowRun::startSolver() {
    // Everything is read (and a bad checkpoint refused) before any file is written.
    ShearSetup setup{.volumeFraction = volumeFraction_,
                     .boxLengthInDiameters = boxLength_,
                     .seed = static_cast<std::uint64_t>(seed_),
                     .skinInDiameters = skin_,
                     .threads = static_cast<int>(threads_),
                     .innerSkinInDiameters = innerSkin_,
                     .sizes = sizes_};
    std::cout << appName() << ": ";
    solver::DemSolver dem =
        checkpoint_ ? StateCheckpoint::loadSolver(*checkpoint_, params_.contactModel(),
                                                  params_.shearRate, setup.settings(params_))
                    : setup.build(params_, &std::cout);
    if (checkpoint_)
        std::cout << "restart from " << (caseDir_ / "checkpoint" / "state.h5").string()
                  << " at strain " << dem.strain() << " (step " << dem.stepCount() << ")"
                  << std::endl;
    const auto geometry = Transport::Geometry::betweenLayers(
        dem.box().length(), layerThickness_ * params_.diameter, static_cast<std::size_t>(bins_));
    const std::string section(transport_->quantity().name);
    if (checkpoint_)
        transport_->resume(geometry, StateCheckpoint::loadBooks(*checkpoint_, section));
    else
        transport_->start(dem, geometry);
    return dem;
}

SampleAverager::Extra ShearFlowRun::classAverages() {
    if (!classes_) return {};
    return [this, buffer = Transport::ClassSample{}](const solver::DemSolver& dem,
                                                     SampleAverager::Averages& avg) mutable {
        transport_->sampleClasses(dem, *classes_, buffer);
        addClassSample(avg, *classes_, buffer);
    };
}

SteadyStateMonitor::Settings ShearFlowRun::steadySettings() const {
    return {.tolerance = steadyTolerance_,
            .windowSamples = steadyWindowSamples(),
            .minStrain = steadyMinStrain_,
            .maxStrain = endStrain_,
            .averageFrom = averageFrom_,
            .seriesSteps = seriesSteps_,
            .strainPerStep = strainPerStep_,
            .application = appName()};
}

DivergenceGuard ShearFlowRun::divergenceGuard(const solver::DemSolver& dem) const {
    const std::string forceKeys = transport_->forceKeys();
    const auto& radii = dem.particles().radius();
    DivergenceGuard guard(
        2.0 * *std::min_element(radii.begin(), radii.end()),
        (forceKeys.empty() ? "the contact keys (contact.*, shear.gammaStar)" : forceKeys) +
            ", or run.stepsPerContactTime = " + std::to_string(params_.stepsPerContactTime));
    if (dem.stepCount() > 0) guard.checkpointWritten(dem.strain());  // restarted from it
    return guard;
}

void ShearFlowRun::printResults(SampleAverager::Averages& avg) const {
    std::cout << appName() << " (" << transport_->modelName()
              << "): q*_cond = " << avg[keys::qcondStar].mean() << " ± "
              << avg[keys::qcondStar].error() << ", q*_conv = " << avg[keys::qconvStar].mean()
              << " ± " << avg[keys::qconvStar].error() << ", Z_c = " << avg[keys::Zc].mean()
              << ", Z_b = " << avg[keys::Zb].mean() << ", p_c* = " << avg[keys::pcStar].mean()
              << "\nresults: " << (caseDir_ / "postProcessing").string()
              << "/{summary.json,series.csv}\n";
}

RunSample ShearFlowRun::sample(const solver::DemSolver& dem, Transport& transport) const {
    const double d = params_.diameter;
    const double gamma = params_.shearRate;
    const double scale = d / params_.kn;
    const double inertialForce = params_.density * d * d * d * d * gamma * gamma;
    const auto& st = dem.statistics();
    const auto stress = measure::StressTensor::compute(dem.particles(), dem.box(), st.virial);
    return RunSample{
        .time = dem.time(),
        .strain = dem.strain(),
        .transport = transport.sample(dem),
        .pcStar = stress.contactPressure() * scale,
        .pkStar = stress.kineticPressure() * scale,
        .sigmaxyStar = stress.total()(0, 1) * scale,
        .temperatureStar = stress.granularTemperature / (gamma * gamma * d * d),
        .maxOverlapStar = st.maxOverlap / d,
        .capillaryForceStar =
            st.forceBridges > 0
                ? st.capillaryForce / static_cast<double>(st.forceBridges) / inertialForce
                : 0.0,
        .pullingBridgesPerParticle =
            static_cast<double>(st.forceBridges) / static_cast<double>(dem.particles().size())};
}

void ShearFlowRun::summarise(nlohmann::json& summary, const solver::DemSolver& dem,
                             const char* endCriterion, SampleAverager::Averages& avg,
                             double averagedFrom) const {
    summary.update({{"parameters", params_.toJson()},
                    {keys::phi, volumeFraction_},
                    {"boxLengthOverDiameter", dem.box().length() / params_.diameter},
                    {"layerThicknessOverDiameter", layerThickness_},
                    {keys::gammaStar, params_.gammaStar},
                    {"endStrain", dem.strain()},
                    {"averageFromStrain", averagedFrom},
                    {"endCriterion", endCriterion},
                    {"neighbourBuilds", dem.neighbours().buildCount()}});
    if (classes_) summary["sizeClasses"] = classSummary(avg, *classes_, *sizes_, dem.particles());
    if (!sizes_->isMono()) {
        nlohmann::json sizes = SizeDistributionInput::toJson(*sizes_, dem.particles());
        sizes["shortestContactTime"] = params_.shortestContactTime;
        summary["sizeDistribution"] = sizes;
    }
    transport_->summarise(summary, dem);
}

}  // namespace pendular::run
