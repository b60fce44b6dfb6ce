// Writes a run's checkpoints when the run loop asks: on the interval, at the end, on a signal.
#include "run/CheckpointPolicy.hpp"

#include <string>

#include "io/Interrupted.hpp"
#include "run/StateCheckpoint.hpp"
#include "run/StopRequest.hpp"

namespace pendular::run {

void CheckpointPolicy::checkpoint(const solver::DemSolver& dem, const char* criterion) {
    io::CheckpointWriter w(path_);
    save_(w);
    if (criterion) StateCheckpoint::saveEnd(w, criterion, dem.strain());
    w.commit();
    guard_.checkpointWritten(dem.strain());
}

void CheckpointPolicy::stop(const solver::DemSolver& dem) {
    checkpoint(dem, nullptr);
    throw io::Interrupted("stopped by signal " + std::to_string(StopRequest::signal()) +
                              " at strain " + std::to_string(dem.strain()) +
                              "; checkpoint written to " + path_.string() +
                              " (continue with --restart)",
                          StopRequest::signal());
}

}  // namespace pendular::run
