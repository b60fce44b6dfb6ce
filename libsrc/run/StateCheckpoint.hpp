// Saving and restoring the state of a run in checkpoint/state.h5.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "io/CheckpointFile.hpp"
#include "io/CheckpointWriter.hpp"
#include "measure/BlockAverage.hpp"
#include "run/TransportBooks.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::run {

/// The pieces of a run's state in checkpoint/state.h5, each under its own group:
///  - `particles/...`: every per-particle array in memory order (ids, radius, density,
///    position, velocity, angular velocity, force, torque, liquid, temperature);
///  - `box/...`, `solver/...`: Lees–Edwards offset and edge, time, step, interaction range,
///    frozen flags, the statistics of the last evaluation;
///  - `neighbour/...`: the whole Verlet list with its pair histories (VerletList::State);
///  - `averages/<key>`: the samples of every time average; `books/<kind>`: the liquid or heat
///  books;
///  - `run/endCriterion`, `run/endStrain`: how the run ended (fixed, converged or maxStrain, as
///    summary.json's endCriterion), only in the checkpoint of its last step: the checkpoints on
///    the way (write.checkpointInterval, a signal) have none. A restart and a sweep tell a
///    finished run from an interrupted one by it.
/// Restoring gives a solver that continues bit-identically (same thread count).
class StateCheckpoint {
public:
    static void saveSolver(io::CheckpointWriter& w, const solver::DemSolver& dem);
    /// A solver with the saved state; contact model and settings come from the (validated) case.
    static solver::DemSolver loadSolver(const io::CheckpointFile& f,
                                        const contact::ContactModel& contact, double shearRate,
                                        const solver::DemSettings& settings);

    static void saveAverages(io::CheckpointWriter& w,
                             const std::map<std::string, measure::BlockAverage>& averages);
    static std::map<std::string, measure::BlockAverage> loadAverages(const io::CheckpointFile& f);

    static void saveBooks(io::CheckpointWriter& w, const std::string& kind,
                          const TransportBooks& b);
    static TransportBooks loadBooks(const io::CheckpointFile& f, const std::string& kind);

    /// How a run ended: summary.json's endCriterion, endStrain and steps.
    struct End {
        std::string criterion;
        double strain = 0.0;
        long long step = 0;
    };
    static void saveEnd(io::CheckpointWriter& w, const std::string& criterion, double strain);
    /// The end of a finished run; empty for a checkpoint written on the way (or by an older
    /// pendular).
    static std::optional<End> loadEnd(const io::CheckpointFile& f);
};

}  // namespace pendular::run
