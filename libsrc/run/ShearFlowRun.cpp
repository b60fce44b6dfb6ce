// Homogeneous shear flow in a Lees–Edwards box: the shearFlowLiquid and shearFlowHeat solvers.
#include "run/ShearFlowRun.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

#include "io/Interrupted.hpp"
#include "io/SeriesWriter.hpp"
#include "io/SummaryWriter.hpp"
#include "measure/BlockAverage.hpp"
#include "measure/SteadyState.hpp"
#include "measure/StressTensor.hpp"
#include "run/CostModel.hpp"
#include "run/DivergenceGuard.hpp"
#include "run/ProgressReporter.hpp"
#include "run/ResourceCheck.hpp"
#include "run/RunOutputs.hpp"
#include "run/SeriesLayout.hpp"
#include "run/ShearSetup.hpp"
#include "run/SizeDistributionInput.hpp"
#include "run/StateCheckpoint.hpp"
#include "run/StopRequest.hpp"
#include "setup/RandomPacking.hpp"

namespace pendular::run {

using core::Range;

namespace {

/// What one series row of a shear run is taken from: the transport measurements (docs/physics.md
/// §6) and the stress scaled as Eqs. 27–28 (§3).
struct ShearSample {
    double time = 0.0;
    double strain = 0.0;
    TransportSample transport;
    double pcStar = 0.0;           ///< p_c d_p/k_n
    double pkStar = 0.0;           ///< p_k d_p/k_n
    double sigmaxyStar = 0.0;      ///< σ_xy d_p/k_n
    double temperatureStar = 0.0;  ///< T/(γ d_p)²
    double maxOverlapStar = 0.0;   ///< largest overlap / d_p
    /// With bridge forces: the mean capillary force of the bridges that pull, over the inertial
    /// force scale, F_cap/(ρ_p d_p⁴ γ²), and those bridges per particle.
    double capillaryForceStar = 0.0;
    double pullingBridgesPerParticle = 0.0;
};

/// The columns of series.csv and series.h5 of a shear run moving `quantity` (two more with
/// bridge forces).
SeriesLayout<ShearSample> shearSeries(const Transport::Quantity& quantity, bool bridgeForces) {
    const std::string q(quantity.fluxUnit);
    const std::string what(quantity.name);
    using S = const ShearSample&;
    SeriesLayout<ShearSample> l;
    l.add("time", "s", "simulation time", [](S s) { return s.time; });
    l.add("strain", "1", "shear strain gamma t", [](S s) { return s.strain; });
    l.add("qcondX", q, "conductive " + what + " flux, x (Eq. 31)",
          [](S s) { return s.transport.qCond.x(); });
    l.add("qcondY", q, "conductive " + what + " flux, y (Eq. 31)",
          [](S s) { return s.transport.qCond.y(); });
    l.add("qcondZ", q, "conductive " + what + " flux, z (Eq. 31)",
          [](S s) { return s.transport.qCond.z(); });
    l.add("qconvX", q, "convective " + what + " flux, x",
          [](S s) { return s.transport.qConv.x(); });
    l.add("qconvY", q, "convective " + what + " flux, y",
          [](S s) { return s.transport.qConv.y(); });
    l.add("qconvZ", q, "convective " + what + " flux, z",
          [](S s) { return s.transport.qConv.z(); });
    l.add("qcondStar", "1", "scaled conductive flux, imposed gradient (Eq. 32 / 30)",
          [](S s) { return s.transport.qCondStar; });
    l.add("qconvStar", "1", "scaled convective flux, imposed gradient (Eq. 32 / 30)",
          [](S s) { return s.transport.qConvStar; });
    l.add("qcondStarFitted", "1", "scaled conductive flux, fitted gradient",
          [](S s) { return s.transport.qCondStarFitted; });
    l.add("qconvStarFitted", "1", "scaled convective flux, fitted gradient",
          [](S s) { return s.transport.qConvStarFitted; });
    l.add("fittedGradient", std::string(quantity.gradientUnit),
          "gradient of the binned mean profile", [](S s) { return s.transport.fittedGradient; });
    l.add("Zc", "1", "contact coordination number in the region (Eq. 33)",
          [](S s) { return s.transport.Zc; });
    l.add("Zb", "1", "bridge coordination number in the region (Eq. 33)",
          [](S s) { return s.transport.Zb; });
    l.add("pcStar", "1", "contact pressure p_c d_p/k_n (Eq. 28)", [](S s) { return s.pcStar; });
    l.add("pkStar", "1", "kinetic pressure d_p/k_n", [](S s) { return s.pkStar; });
    l.add("sigmaxyStar", "1", "shear stress sigma_xy d_p/k_n (Eq. 27)",
          [](S s) { return s.sigmaxyStar; });
    l.add("granularTemperatureStar", "1", "granular temperature T/(gamma d_p)^2",
          [](S s) { return s.temperatureStar; });
    l.add(what + "BalanceRelError", "1", "relative error of the " + what + " balance",
          [](S s) { return s.transport.balanceRelError; });
    l.add("maxOverlapOverDiameter", "1", "largest overlap / d_p",
          [](S s) { return s.maxOverlapStar; });
    if (bridgeForces) {
        l.add("capillaryForceStar", "1",
              "mean capillary force of the pulling bridges / (rho_p d_p^4 gamma^2)",
              [](S s) { return s.capillaryForceStar; });
        l.add("pullingBridgesPerParticle", "1", "bridges whose forces act, per particle",
              [](S s) { return s.pullingBridgesPerParticle; });
    }
    return l;
}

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

/// The steady-state rule's verdict on the samples so far. A truncation at the end of MSER's
/// searched half means the transient may still be going on (the run is too short to tell):
/// not converged, wait for more samples.
measure::SteadyState::Result steadyVerdict(const measure::SteadyState& steady) {
    auto result = steady.evaluate();
    for (const auto& sr : result.series)
        if (sr.truncationAtSearchLimit) result.converged = false;
    return result;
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
            if (steadyVerdict(steadyRule(averages)).converged)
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
    const auto columns =
        static_cast<double>(shearSeries(transport_->quantity(), transport_->bridgeForces()).size());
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

measure::SteadyState ShearFlowRun::steadyRule(
    std::map<std::string, measure::BlockAverage>& avg) const {
    measure::SteadyState::Settings st;
    st.relativeTolerance = steadyTolerance_;
    st.minWindowSamples = steadyWindowSamples();
    measure::SteadyState steady(std::vector<std::string>{"qcondStar", "Zc"}, st);
    const auto& q = avg["qcondStar"].samples();
    const auto& z = avg["Zc"].samples();
    for (std::size_t k = 0; k < q.size(); ++k) steady.add({q[k], z[k]});
    return steady;
}

std::string ShearFlowRun::appName() const { return std::string(kind_->shearApplication); }

void ShearFlowRun::execute() {
    omp_set_num_threads(static_cast<int>(threads_));
    StopRequest::installWithWatchdog(appName());
    const double d = params_.diameter;
    const double gamma = params_.shearRate;
    const std::filesystem::path checkpointPath = caseDir_ / "checkpoint" / "state.h5";

    // Everything is read (and a bad checkpoint refused) before any file is written.
    ShearSetup setup{.volumeFraction = volumeFraction_,
                     .boxLengthInDiameters = boxLength_,
                     .seed = static_cast<std::uint64_t>(seed_),
                     .skinInDiameters = skin_,
                     .threads = static_cast<int>(threads_),
                     .innerSkinInDiameters = innerSkin_,
                     .sizes = sizes_};
    std::cout << appName() << ": ";
    solver::DemSolver dem = checkpoint_
                                ? StateCheckpoint::loadSolver(*checkpoint_, params_.contactModel(),
                                                              gamma, setup.settings(params_))
                                : setup.build(params_, &std::cout);
    if (checkpoint_)
        std::cout << "restart from " << checkpointPath.string() << " at strain " << dem.strain()
                  << " (step " << dem.stepCount() << ")" << std::endl;
    const std::size_t n = dem.particles().size();
    const double h = dem.box().length();
    const double ell = layerThickness_ * d;
    const auto geometry =
        Transport::Geometry::betweenLayers(h, ell, static_cast<std::size_t>(bins_));
    Transport& transport = *transport_;
    const std::string section(transport.quantity().name);
    const std::string modelName(transport.modelName());
    if (checkpoint_)
        transport.resume(geometry, StateCheckpoint::loadBooks(*checkpoint_, section));
    else
        transport.start(dem, geometry);
    std::map<std::string, measure::BlockAverage> avg;
    if (checkpoint_) avg = StateCheckpoint::loadAverages(*checkpoint_);
    const bool bridgeForces = transport.bridgeForces();
    const auto series = shearSeries(transport.quantity(), bridgeForces);
    const double inertialForce = params_.density * d * d * d * d * gamma * gamma;
    RunOutputs out = checkpoint_ ? RunOutputs(caseDir_, series.columns(), *checkpoint_)
                                 : RunOutputs(caseDir_, series.columns());
    checkpoint_.reset();  // everything is restored; the file may now be replaced

    const long long totalSteps = totalSteps_;
    const double scale = d / params_.kn;
    const double lp0 = transport.referenceFilm();

    const std::string forceKeys = transport.forceKeys();
    const auto& radii = dem.particles().radius();
    DivergenceGuard guard(
        2.0 * *std::min_element(radii.begin(), radii.end()),
        (forceKeys.empty() ? "the contact keys (contact.*, shear.gammaStar)" : forceKeys) +
            ", or run.stepsPerContactTime = " + std::to_string(params_.stepsPerContactTime));
    if (dem.stepCount() > 0) guard.checkpointWritten(dem.strain());  // restarted from it
    // The checkpoint of the last step records how the run ended (summary.json's endCriterion).
    auto writeCheckpoint = [&](const char* endCriterion) {
        io::CheckpointWriter w(checkpointPath);
        w.putStringAttribute("application", appName());
        inputs_->save(w, appName());
        StateCheckpoint::saveSolver(w, dem);
        StateCheckpoint::saveBooks(w, section, transport.runningBooks());
        StateCheckpoint::saveAverages(w, avg);
        out.save(w);
        if (endCriterion) StateCheckpoint::saveEnd(w, endCriterion, dem.strain());
        w.commit();
        guard.checkpointWritten(dem.strain());
    };
    Transport::ClassSample classSample;  // buffers of the per-class measurements
    // One series row of the current state, added to the averages once they have started.
    auto sampleRow = [&] {
        const auto& st = dem.statistics();
        const auto stress = measure::StressTensor::compute(dem.particles(), dem.box(), st.virial);
        const ShearSample sample{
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
        out.writeRow(series.row(sample));
        const TransportSample& t = sample.transport;
        if (classes_ && dem.strain() >= averageFrom_ - 1e-12) {
            transport.sampleClasses(dem, *classes_, classSample);
            addClassSample(avg, *classes_, classSample);
        }
        if (dem.strain() >= averageFrom_ - 1e-12) {
            avg["qcondStar"].add(t.qCondStar);
            avg["qconvStar"].add(t.qConvStar);
            avg["qcondStarFitted"].add(t.qCondStarFitted);
            avg["qconvStarFitted"].add(t.qConvStarFitted);
            avg["Zc"].add(t.Zc);
            avg["Zb"].add(t.Zb);
            avg["pcStar"].add(sample.pcStar);
            avg["sigmaxyStar"].add(sample.sigmaxyStar);
            avg["granularTemperature"].add(sample.temperatureStar);
            if (bridgeForces) avg["capillaryForceStar"].add(sample.capillaryForceStar);
        }
    };

    // run.endStrain = auto: the averaged samples of q*_cond and Z_c decide when to stop. The
    // rule is evaluated every steadyEvery samples, a fixed cadence, so a restart stops where
    // the run would have.
    std::optional<measure::SteadyState> steady;
    measure::SteadyState::Result steadyResult;
    bool converged = false;
    auto endCriterion = [&] {
        return !steady_ ? "fixed" : (converged ? "converged" : "maxStrain");
    };
    constexpr std::size_t steadyEvery = 10;
    if (steady_) steady.emplace(steadyRule(avg));
    auto checkSteady = [&] {
        const std::size_t count = avg["qcondStar"].count();
        if (!steady || count == steady->count()) return false;  // no averaged sample added
        steady->add({avg["qcondStar"].samples().back(), avg["Zc"].samples().back()});
        if (steady->count() % steadyEvery != 0) return false;
        steadyResult = steadyVerdict(*steady);
        return steadyResult.converged;
    };

    if (dem.stepCount() == 0 && vtkSteps_ > 0) out.writeSnapshot(dem, lp0);
    ProgressReporter progress(std::cout, "strain", endStrain_, progressInterval_, n);
    const long long firstStep = dem.stepCount() + 1;
    for (long long s = firstStep; s <= totalSteps; ++s) {
        const bool regular = s % seriesSteps_ == 0;
        const bool last = s == totalSteps;
        if (regular || last) dem.requestStatistics();
        transport.beforeStep(dem);
        dem.step();
        // Before anything of the step is used or written.
        guard.afterStep(dem);
        if (regular || last) guard.check(dem);
        transport.afterStep(dem);
        progress.update(dem.strain(), s);
        if (vtkSteps_ > 0 && s % vtkSteps_ == 0) out.writeSnapshot(dem, lp0);
        if (regular) {
            sampleRow();
            converged = checkSteady();
            // A stop signal waits for the end of the step: 20 mean steps (and checkpoints).
            StopRequest::setGrace(20.0 * progress.elapsedSeconds() /
                                  static_cast<double>(s - firstStep + 1));
        }
        const bool end = last || converged;
        if ((checkpointSteps_ > 0 && s % checkpointSteps_ == 0) || end)
            writeCheckpoint(end ? endCriterion() : nullptr);
        if (end) {
            // Off-interval outputs of the end, written after (and not counted in) the
            // checkpoint: a continuation to a larger end strain drops them (class comment).
            if (vtkSteps_ > 0 && s % vtkSteps_ != 0) out.writeSnapshot(dem, lp0);
            if (!regular) sampleRow();
        }
        if (converged) break;
        if (StopRequest::requested() && s < totalSteps) {
            writeCheckpoint(nullptr);
            throw io::Interrupted("stopped by signal " + std::to_string(StopRequest::signal()) +
                                      " at strain " + std::to_string(dem.strain()) +
                                      "; checkpoint written to " + checkpointPath.string() +
                                      " (continue with --restart)",
                                  StopRequest::signal());
        }
    }
    StopRequest::setGrace(0.0);  // no more polls: the results are written
    const long long stepsRun = dem.stepCount();
    progress.finish(dem.strain(), stepsRun);
    // The averages: over the window after the steady-state rule's truncation (auto), or from
    // run.averageFromStrain.
    double averagedFrom = averageFrom_;
    if (steady) {
        if (!converged) steadyResult = steady->evaluate();
        const auto cut = static_cast<std::ptrdiff_t>(steadyResult.truncation);
        for (auto& [key, a] : avg) {
            const auto& x = a.samples();
            if (static_cast<std::size_t>(cut) <= x.size())
                a.setSamples(std::vector<double>(x.begin() + cut, x.end()));
        }
        averagedFrom = averageFrom_ + static_cast<double>(steadyResult.truncation) *
                                          static_cast<double>(seriesSteps_) * strainPerStep_;
        if (!converged)
            std::cout << appName() << ": warning: run.maxStrain = " << endStrain_
                      << " reached before the averages were steady (" << steadyResult.reason
                      << "); the averages below are flagged (endCriterion = maxStrain)\n";
    }

    nlohmann::json summary = {
        {"application", appName()},
        {"model", modelName},
        {"inputs", inputs_->summaryEntries()},
        {"defaultedInputs", inputs_->defaultedKeys()},
        {"unusedInputs", inputs_->unusedKeys()},
        {"parameters", params_.toJson()},
        {"N", n},
        {"phi", volumeFraction_},
        {"boxLengthOverDiameter", h / d},
        {"layerThicknessOverDiameter", layerThickness_},
        {"gammaStar", params_.gammaStar},
        {"endStrain", dem.strain()},
        {"averageFromStrain", averagedFrom},
        {"endCriterion", endCriterion()},
        {"samples", avg["Zc"].count()},
        {"steps", stepsRun},
        {"particleSteps", static_cast<double>(stepsRun) * static_cast<double>(n)},
        {"threads", threads_},
        {"neighbourBuilds", dem.neighbours().buildCount()},
        {"wallTime", progress.elapsedSeconds()},
        {"particleStepsPerSecond", progress.rate(stepsRun)}};
    if (steady) {
        nlohmann::json st = {{"tolerance", steadyTolerance_},
                             {"minStrain", steadyMinStrain_},
                             {"maxStrain", endStrain_},
                             {"converged", converged},
                             {"truncatedSamples", steadyResult.truncation},
                             {"windowSamples", steadyResult.window},
                             {"reason", steadyResult.reason}};
        for (const auto& sr : steadyResult.series)
            st[sr.name] = {{"relativeError", sr.relativeError},
                           {"halvesDistance", sr.halvesDistance}};
        summary["steadyState"] = st;
    }
    for (auto& [key, a] : avg) {
        if (key.starts_with("sizeClass")) continue;  // in their own block, below
        summary[key] = a.mean();
        summary[key + "Error"] = a.error();
    }
    if (classes_) summary["sizeClasses"] = classSummary(avg, *classes_, *sizes_, dem.particles());
    if (!sizes_->isMono()) {
        nlohmann::json sizes = SizeDistributionInput::toJson(*sizes_, dem.particles());
        sizes["shortestContactTime"] = params_.shortestContactTime;
        summary["sizeDistribution"] = sizes;
    }
    transport.summarise(summary, dem);
    io::SummaryWriter::writeJsonAtomically(caseDir_ / "postProcessing" / "summary.json", summary);
    std::cout << appName() << " (" << modelName << "): q*_cond = " << avg["qcondStar"].mean()
              << " ± " << avg["qcondStar"].error() << ", q*_conv = " << avg["qconvStar"].mean()
              << " ± " << avg["qconvStar"].error() << ", Z_c = " << avg["Zc"].mean()
              << ", Z_b = " << avg["Zb"].mean() << ", p_c* = " << avg["pcStar"].mean()
              << "\nresults: " << (caseDir_ / "postProcessing").string()
              << "/{summary.json,series.csv}\n";
}

}  // namespace pendular::run
