// Writes a run's postProcessing/summary.json once the other observers have added theirs.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "run/RunInputs.hpp"
#include "run/RunObserver.hpp"

namespace pendular::run {

/// The summary of a run loop, added last: the entries every run has (application, model, the
/// inputs, N, threads, steps, wall time and speed), the run's own (entries()), then the file,
/// written atomically with what the observers before it added.
class RunSummary : public RunObserver {
public:
    using Entries = std::function<void(nlohmann::json&, const solver::DemSolver&, const RunEnd&)>;
    /// What every run's summary names.
    struct Run {
        std::string application;
        std::string model;
        const RunInputs* inputs = nullptr;
        long threads = 1;
    };

    RunSummary(std::filesystem::path file, Run run, Entries entries)
        : file_(std::move(file)), run_(std::move(run)), entries_(std::move(entries)) {}

    void summarise(nlohmann::json& summary, const solver::DemSolver& dem,
                   const RunEnd& end) override;

private:
    std::filesystem::path file_;
    Run run_;
    Entries entries_;
};

}  // namespace pendular::run
