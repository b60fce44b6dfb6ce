// Where a sweep's points run: slots that take one point each and report when it ends.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "sweep/PointRunner.hpp"

namespace pendular::sweep {

/// One point to run.
struct PointJob {
    std::size_t task;  ///< the sweep's index of the point
    std::string solver;
    std::filesystem::path directory;
    bool restart;
};

/// The end of a point.
struct PointCompletion {
    std::size_t task;
    PointOutcome outcome;
};

/// A set of slots that run points (local child processes, or MPI ranks). The scheduler hands
/// a job to a free slot and waits for completions; it never blocks a slot's worker. Virtual:
/// called once per point, never in a loop over particles.
class WorkerPool {
public:
    virtual ~WorkerPool() = default;
    /// Slots in all (points that can run at once).
    virtual int slots() const = 0;
    /// Slots without a point.
    virtual int idle() const = 0;
    /// Starts a job on a free slot (precondition: idle() > 0).
    virtual void start(const PointJob& job) = 0;
    /// The next completion, waiting at most timeoutSeconds; empty if none came.
    virtual std::optional<PointCompletion> wait(double timeoutSeconds) = 0;
    /// Passes a stop signal on to every running point (they checkpoint and stop).
    virtual void interrupt(int signal) = 0;
    /// Where the slots are, for the log ("2 local processes", "4 MPI ranks").
    virtual std::string describe() const = 0;
};

}  // namespace pendular::sweep
