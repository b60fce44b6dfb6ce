// Ends a run.endStrain = auto shear run once its averages are steady.
#pragma once

#include <cstddef>
#include <string>

#include "measure/SteadyState.hpp"
#include "run/RunObserver.hpp"
#include "run/SampleAverager.hpp"

namespace pendular::run {

/// The steady-state monitor of a run loop (docs/physics.md §10): the averaged samples of
/// q*_cond and Z_c go into measure::SteadyState, evaluated every 10 samples (a fixed cadence,
/// so a restart stops where the run would have). At the end it cuts the transient off every
/// average and reports the rule's numbers in summary.json's steadyState block.
class SteadyStateMonitor : public RunObserver {
public:
    struct Settings {
        double tolerance = 0.05;        ///< run.steadyTolerance
        std::size_t windowSamples = 0;  ///< fewest samples of the window
        double minStrain = 0.0;         ///< run.steadyMinStrain (for the summary)
        double maxStrain = 0.0;         ///< run.maxStrain
        double averageFrom = 0.0;       ///< run.averageFromStrain
        long long seriesSteps = 1;      ///< steps between samples
        double strainPerStep = 0.0;
        std::string application;  ///< for the warning of a run that did not converge
    };

    /// The rule with the averaged samples of averages so far.
    static measure::SteadyState rule(SampleAverager::Averages& averages, double tolerance,
                                     std::size_t windowSamples);
    /// The rule's verdict; a transient cut at the end of MSER's searched half may still be going
    /// on (the run is too short to tell): not converged, wait for more samples.
    static measure::SteadyState::Result verdict(const measure::SteadyState& steady);

    SteadyStateMonitor(SampleAverager& averager, Settings settings);

    bool sampled(const solver::DemSolver&, const RunSample&, const RunStep& step) override;
    const char* endCriterion() const override { return converged_ ? "converged" : "maxStrain"; }
    /// Cuts the transient off the averages (and warns if the rule never held).
    void settle(const solver::DemSolver&) override;
    void summarise(nlohmann::json& summary, const solver::DemSolver&, const RunEnd&) override;

    /// Where the averages start after the cut [strain].
    double averagedFrom() const { return averagedFrom_; }

private:
    SampleAverager& averager_;
    Settings settings_;
    measure::SteadyState steady_;
    measure::SteadyState::Result result_;
    bool converged_ = false;
    double averagedFrom_;
};

}  // namespace pendular::run
