// Runs one sweep point through the library in a child process, and reads how it ended.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>

namespace pendular::sweep {

/// How a point's run ended.
struct PointOutcome {
    enum class Status { done, failed, interrupted };
    Status status = Status::failed;
    std::string message;    ///< why it failed or stopped ("" when done)
    double wallTime = 0.0;  ///< [s] of this attempt
    static const char* text(Status s);
};

/// A point runs in a child process made by fork(): the child reads the point's case, takes its
/// case lock and runs the solver through run::SolverRegistry (no program is started and no
/// command line parsed), writing its output to `<point>/log.<solver>` (appended on a restart).
/// The child shares nothing with the sweep but the files, so a point that crashes, runs out of
/// memory or is killed ends only itself: its exit is decoded into a PointOutcome and the sweep
/// goes on. A point whose sweep dies (even by SIGKILL) gets SIGTERM: it writes its checkpoint
/// and stops, so a rerun continues it. The parent must not have started OpenMP threads or MPI
/// communication the child would use (the sweep only reads cases and waits).
class PointRunner {
public:
    /// Starts the point; returns the child's pid (std::runtime_error if fork fails).
    static pid_t start(const std::string& solver, const std::filesystem::path& pointDir,
                       bool restart);
    /// The outcome of a child that ended with waitStatus (from waitpid): exit 0 is done;
    /// 128 + SIGINT/SIGTERM is interrupted (it wrote a checkpoint); any other exit or signal is
    /// failed, with the last error message of the log (all its lines) or the signal as the
    /// message.
    static PointOutcome outcome(int waitStatus, const std::filesystem::path& pointDir,
                                const std::string& solver, double wallTime);
    static std::filesystem::path logFile(const std::filesystem::path& pointDir,
                                         const std::string& solver);
};

}  // namespace pendular::sweep
