// Homogeneous shear flow in a Lees–Edwards box: the shearFlowLiquid and shearFlowHeat solvers.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "io/CaseDictionary.hpp"
#include "io/CheckpointFile.hpp"
#include "measure/BlockAverage.hpp"
#include "measure/SizeClasses.hpp"
#include "run/DivergenceGuard.hpp"
#include "run/ParticleParameters.hpp"
#include "run/RunInputs.hpp"
#include "run/RunObserver.hpp"
#include "run/RunPlan.hpp"
#include "run/SampleAverager.hpp"
#include "run/SteadyStateMonitor.hpp"
#include "run/Transport.hpp"
#include "run/TransportRegistry.hpp"
#include "setup/SizeDistribution.hpp"

namespace pendular::run {

/// Homogeneous shear of a bed of spheres to run.endStrain (or until steady, run.endStrain =
/// auto), moving liquid (shearFlowLiquid) or heat (shearFlowHeat) between a wet/hot top and a
/// dry/cold bottom layer; it measures stress, coordination and fluxes in the region between them
/// (docs/physics.md §2–6, §10). The keys, their defaults and ranges are in docs/cases.md. The
/// constructor reads and refuses the whole case before any file is written; execute() runs the
/// one RunLoop with its observers (recorder, averager, steady-state monitor, checkpoint policy,
/// summary), so that --restart continues bit-identically.
class ShearFlowRun {
public:
    /// Reads and validates the whole case (and, with restart, the checkpoint); nothing is
    /// written. transport names the transported quantity (TransportRegistry: liquid for
    /// shearFlowLiquid, heat for shearFlowHeat).
    ShearFlowRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict,
                 std::string_view transport, bool restart = false);
    /// Derived parameters and expected cost (printed by --dry-run).
    const RunPlan& plan() const { return plan_; }
    void execute();

private:
    std::string appName() const;
    void checkCase(const io::CaseDictionary& dict, double particles);
    void makePlan(double particles);

    std::filesystem::path caseDir_;
    const TransportRegistry::Entry* kind_;
    ParticleParameters params_;
    std::optional<setup::SizeDistribution> sizes_;  ///< always set once the case is read
    std::optional<measure::SizeClasses> classes_;   ///< polydisperse beds only
    double volumeFraction_, boxLength_, endStrain_, averageFrom_, skin_, innerSkin_,
        seriesInterval_;
    double progressInterval_, layerThickness_, vtkInterval_, checkpointInterval_;
    bool restart_;
    long seed_, threads_, bins_;
    std::unique_ptr<Transport> transport_;
    double strainPerStep_ = 0.0;
    bool steady_ = false;  ///< run.endStrain = auto (endStrain_ holds run.maxStrain)
    double steadyTolerance_ = 0.0, steadyMinStrain_ = 0.0;
    /// Fewest samples in the window of the steady-state rule: 64, and run.steadyMinStrain.
    std::size_t steadyWindowSamples() const;
    /// The packed bed (or the checkpoint's), its transport started (or resumed).
    solver::DemSolver startSolver();
    /// A polydisperse bed's per-class averages (none for equal spheres).
    SampleAverager::Extra classAverages();
    SteadyStateMonitor::Settings steadySettings() const;
    DivergenceGuard divergenceGuard(const solver::DemSolver& dem) const;
    /// One series sample of the current state.
    RunSample sample(const solver::DemSolver& dem, Transport& transport) const;
    /// The closing line on stdout.
    void printResults(SampleAverager::Averages& avg) const;
    /// The run's own entries of summary.json.
    void summarise(nlohmann::json& summary, const solver::DemSolver& dem, const char* endCriterion,
                   SampleAverager::Averages& avg, double averagedFrom) const;
    long long totalSteps_ = 0, seriesSteps_ = 0, vtkSteps_ = 0, checkpointSteps_ = 0;
    std::optional<io::CheckpointFile> checkpoint_;
    std::optional<RunInputs> inputs_;
    RunPlan plan_;
};

}  // namespace pendular::run
