// What a run loop tells the parts that record, average, judge, checkpoint and summarise a run.
#pragma once

#include <nlohmann/json.hpp>

#include "run/RunSample.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::run {

/// The step an event belongs to.
struct RunStep {
    long long step = 0;
    bool regular = false;  ///< on the series interval
    bool last = false;     ///< the last step of the run (run.endStrain, run.endTime)
};

/// How the run ended, for summary.json.
struct RunEnd {
    const char* criterion = "fixed";  ///< fixed | converged | maxStrain
    double wallTime = 0.0;            ///< [s]
    double particleStepsPerSecond = 0.0;
};

/// An observer of RunLoop. The loop calls it at output steps only (samples, snapshots,
/// checkpoints, the end), never per pair or particle; every event does nothing by default.
class RunObserver {
public:
    virtual ~RunObserver() = default;

    /// A snapshot is due (the start, write.vtkInterval, the end).
    virtual void snapshot(const solver::DemSolver&) {}
    /// A series sample was taken; returning true ends the run at this step.
    virtual bool sampled(const solver::DemSolver&, const RunSample&, const RunStep&) {
        return false;
    }
    /// A checkpoint is due; criterion is how the run ends, nullptr while it goes on.
    virtual void checkpoint(const solver::DemSolver&, const char* /*criterion*/) {}
    /// A stop signal arrived (SIGINT/SIGTERM): save what a restart needs, throw io::Interrupted.
    virtual void stop(const solver::DemSolver&) {}
    /// How the run ends, if this observer decides it (nullptr: it does not).
    virtual const char* endCriterion() const { return nullptr; }
    /// After the last step, before any summary entry (the monitor cuts off the transient).
    virtual void settle(const solver::DemSolver&) {}
    /// Adds its entries to summary.json, in the order the observers were added.
    virtual void summarise(nlohmann::json&, const solver::DemSolver&, const RunEnd&) {}
};

}  // namespace pendular::run
