// A parameter sweep (regimeMap): its points, their state, the schedule and the results table.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "sweep/SweepDict.hpp"
#include "sweep/SweepPoint.hpp"
#include "sweep/WorkerPool.hpp"

namespace pendular::sweep {

/// A sweep case: system/sweepDict (SweepDict) beside an ordinary base case. The constructor
/// reads the description, builds the grid and checks every point as its solver would (the
/// base case with the point's values), so that bad sweep input stops before any point runs;
/// it also estimates each point's cost (run::RunPlan) and reads the state of points that an
/// earlier run of the sweep left under points/. Nothing is written until run().
///
/// run() writes each point's case directory, hands the points to the pool's slots largest
/// estimated cost first, and after every point that ends rewrites postProcessing/sweep.csv and
/// sweep.h5 (TableWriter: atomically) and the point's points/<name>/sweepStatus.json; the table
/// is also rewritten when points start, so it shows them running. Rerunning a sweep skips the
/// points that are done, and the failed ones unless retryFailed; a point that was running (the
/// sweep was killed or stopped) continues from its checkpoint. A shear point is done when its
/// own outputs say so (PointEnd), whatever its status file says (missing, unreadable, or
/// "running" when the sweep died before writing it), and its status file is then rewritten; a
/// point whose final checkpoint has lost its summary reruns from its start. A point whose
/// case files no longer match what the sweep would write (the base case or its values changed)
/// but that has outputs is an error: its results would not be those of the sweep.
///
/// Shear points run to a steady state (run.endStrain = auto) unless sweep.steadyState = false
/// or the sweep varies run.endStrain; they write a checkpoint every unit of strain unless the
/// base case sets write.checkpointInterval, so a killed sweep loses at most that much of each
/// running point.
class Sweep {
public:
    struct Options {
        std::filesystem::path caseDir = ".";
        std::filesystem::path dictFile;  ///< default <case>/system/sweepDict
        bool retryFailed = false;
        double progressInterval = 10.0;  ///< [s] between progress lines
    };

    enum class State { pending, running, done, failed };
    struct Point {
        SweepPoint point;
        std::vector<std::string> overrides;  ///< values and the sweep's settings
        double estimatedSeconds = 0.0;
        State state = State::pending;
        std::string message;
        double wallTime = 0.0;  ///< of the attempts of this sweep run
        bool hasCheckpoint = false;
        bool wasRunning = false;     ///< its status file says "running"
        bool rewriteStatus = false;  ///< its status file does not say what its outputs do
        bool fromStart = false;      ///< rerun without --restart (PointEnd::State::summaryLost)
    };

    explicit Sweep(const Options& options);

    const SweepDict& dict() const { return dict_; }
    const std::vector<Point>& points() const { return points_; }
    /// Points that run() would run (not done, and not failed unless retryFailed).
    std::size_t pointsToRun() const;

    /// Prints the points and their estimated cost (regimeMap --dry-run). With the holder of the
    /// sweep's case lock (a sweep running now) it says so, and lists the points that run as
    /// running (their status file says so, or their own case is locked).
    void describe(std::ostream& out, const std::optional<std::string>& holder) const;

    /// Runs the sweep on the pool; progress goes to out. Returns the number of failed points.
    /// Throws io::Interrupted after a SIGINT/SIGTERM (the running points checkpoint and stop).
    int run(WorkerPool& pool, std::ostream& out);

    /// Writes postProcessing/sweep.csv and sweep.h5 from the points' states and summaries.
    void writeTable() const;
    /// The table's file: postProcessing/sweep<extension> for system/sweepDict, and
    /// sweep.<suffix><extension> for a description system/sweepDict.<suffix> (or
    /// sweep.<file name> for another name), so that several sweeps of one case keep their tables.
    std::filesystem::path tablePath(const std::string& extension) const;

    static std::filesystem::path statusFile(const std::filesystem::path& pointDir);

private:
    void readEarlierState(Point& p) const;
    void writePointCase(const Point& p) const;
    void writeStatus(const Point& p) const;
    void progress(std::ostream& out, double elapsed, double speedRatio, int slots) const;

    Options options_;
    SweepDict dict_;
    bool restartable_ = false;
    std::vector<Point> points_;
};

}  // namespace pendular::sweep
