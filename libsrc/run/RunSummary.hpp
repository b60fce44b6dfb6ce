// Writes a run's postProcessing/summary.json once the other observers have added theirs.
#pragma once

#include <filesystem>
#include <functional>

#include "run/RunObserver.hpp"

namespace pendular::run {

/// The summary of a run loop, added last: the run's own entries (entries()), then the file,
/// written atomically with what the observers before it added.
class RunSummary : public RunObserver {
public:
    using Entries = std::function<void(nlohmann::json&, const solver::DemSolver&, const RunEnd&)>;

    RunSummary(std::filesystem::path file, Entries entries)
        : file_(std::move(file)), entries_(std::move(entries)) {}

    void summarise(nlohmann::json& summary, const solver::DemSolver& dem,
                   const RunEnd& end) override;

private:
    std::filesystem::path file_;
    Entries entries_;
};

}  // namespace pendular::run
