// Points run on MPI ranks: rank 0 schedules, every rank (rank 0 too) runs one point at a time.
#pragma once

#include <chrono>
#include <map>
#include <vector>

#include "sweep/LocalPool.hpp"
#include "sweep/WorkerPool.hpp"

namespace pendular::sweep {

/// The pool of `mpirun -np K regimeMap`: K slots, one per rank. Rank 0 keeps one slot of its
/// own (a local child process) and hands the others to ranks 1..K−1, which run serve(): they
/// receive a job, run it as a child process (PointRunner), and send its outcome back. Only
/// rank 0 writes the sweep's files; the ranks share the sweep case through a common file
/// system, as every MPI application's case does. Messages are small strings (point-to-point,
/// MPI_COMM_WORLD); the ranks poll every 20 ms while a point runs, which costs nothing
/// measurable next to a point. MPI must be initialised by the caller.
class MpiPool : public WorkerPool {
public:
    MpiPool();
    int slots() const override;
    int idle() const override;
    void start(const PointJob& job) override;
    std::optional<PointCompletion> wait(double timeoutSeconds) override;
    void interrupt(int signal) override;
    std::string describe() const override;
    /// Tells every worker rank to leave serve() (rank 0, once the sweep is over).
    void shutdown();

    /// The loop of ranks 1..K−1: run the jobs rank 0 sends until it says stop. A SIGINT or
    /// SIGTERM to the rank is passed on to its running point.
    static void serve();
    static int rank();
    static int size();

private:
    LocalPool local_{1};
    std::vector<bool> busy_;  // per rank >= 1
    std::map<int, PointJob> remote_;
    std::map<int, std::chrono::steady_clock::time_point> started_;
};

}  // namespace pendular::sweep
