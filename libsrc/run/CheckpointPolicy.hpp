// Writes a run's checkpoints when the run loop asks: on the interval, at the end, on a signal.
#pragma once

#include <filesystem>
#include <functional>

#include "io/CheckpointWriter.hpp"
#include "run/DivergenceGuard.hpp"
#include "run/RunObserver.hpp"

namespace pendular::run {

/// The checkpoint policy of a run loop: checkpoint/state.h5 with what save() puts in (the
/// solver, the books, the averages, the outputs' state), and at the end how the run ended
/// (summary.json's endCriterion of a restart). A stop signal writes one and throws
/// io::Interrupted, naming it; the guard learns the strain of each for its message.
class CheckpointPolicy : public RunObserver {
public:
    using Save = std::function<void(io::CheckpointWriter&)>;

    CheckpointPolicy(std::filesystem::path path, Save save, DivergenceGuard& guard)
        : path_(std::move(path)), save_(std::move(save)), guard_(guard) {}

    void checkpoint(const solver::DemSolver& dem, const char* criterion) override;
    void stop(const solver::DemSolver& dem) override;

private:
    std::filesystem::path path_;
    Save save_;
    DivergenceGuard& guard_;
};

}  // namespace pendular::run
