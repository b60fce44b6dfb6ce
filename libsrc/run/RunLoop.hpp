// The one time loop of shearFlowLiquid, shearFlowHeat and staticBed.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run/DivergenceGuard.hpp"
#include "run/RunObserver.hpp"
#include "run/Transport.hpp"

namespace pendular::run {

/// Steps the solver and the transported quantity to the end and tells the observers (in the
/// order added) what each output step brings. Per step: motion and forces (DemSolver::step)
/// between Transport::beforeStep and afterStep, the divergence guard, then
///  1. a snapshot on write.vtkInterval, a sample on write.seriesInterval;
///  2. a checkpoint on its interval and at the end (the last step, or an observer's verdict);
///  3. at the end, the snapshot and sample that are off their intervals: after, and not in,
///     the checkpoint, so a continuation to a later end drops them and goes on as a run that
///     went straight there;
///  4. a stop signal: the observers' stop() (the checkpoint policy writes and throws).
/// After the last step the observers settle and add to summary.json (the summary writes it).
class RunLoop {
public:
    /// When things happen, in steps (0: never; a checkpoint is still written at the end).
    struct Schedule {
        long long totalSteps = 0;
        long long seriesSteps = 1;
        long long vtkSteps = 0;
        long long checkpointSteps = 0;
        bool statistics = false;  ///< samples need the solver's statistics (stress, overlap)
        bool stoppable = false;   ///< polls StopRequest, whose grace follows the step time
    };
    /// What progress is counted in: "strain" or "time", up to end.
    struct Progress {
        std::string label;
        double end = 0.0;
        double intervalSeconds = 0.0;
        double (*clock)(const solver::DemSolver&) = nullptr;
    };
    using Sampler = std::function<RunSample(const solver::DemSolver&)>;

    RunLoop(Schedule schedule, Progress progress, Transport& transport, Sampler sampler);

    void add(RunObserver& observer) { observers_.push_back(&observer); }
    /// Checks every step (and every particle at a sample) before anything is written.
    void guard(const DivergenceGuard& guard) { guard_ = &guard; }

    /// Runs from the solver's current step to the end; returns summary.json as written.
    nlohmann::json run(solver::DemSolver& dem);
    /// The observers' end criterion, "fixed" if none decides it.
    const char* endCriterion() const;

private:
    bool sample(const solver::DemSolver& dem, const RunStep& step);
    void snapshot(const solver::DemSolver& dem);

    Schedule schedule_;
    Progress progress_;
    Transport& transport_;
    Sampler sampler_;
    const DivergenceGuard* guard_ = nullptr;
    std::vector<RunObserver*> observers_;
};

}  // namespace pendular::run
