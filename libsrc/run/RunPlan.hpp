// What a run will do, derived from its case before any step: printed by --dry-run.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace pendular::run {

/// The derived parameters and the expected cost of a run. Every run class fills one while it
/// reads its case; `--dry-run` prints it and exits without writing anything, and the sweep
/// application orders its points by estimatedSeconds. Entries are (key, value, unit, note)
/// rows in a fixed order, so the printed keys are the documented interface (README, "Dry run").
struct RunPlan {
    struct Entry {
        std::string key;
        double value;
        std::string unit;
        std::string note;
    };
    std::string application;
    std::string model;
    std::vector<Entry> entries;
    /// Total steps and particle-steps; the estimate of the wall time [s] and its speed basis.
    double totalSteps = 0.0;
    double particleSteps = 0.0;
    double particleStepsPerSecond = 0.0;
    double estimatedSeconds() const;

    void add(std::string key, double value, std::string unit = "", std::string note = "");
    /// A value by key (for tests and the sweep); empty if not in the plan.
    std::optional<double> find(const std::string& key) const;

    /// The plan as aligned "key  value unit  (note)" lines, ending with the cost estimate.
    void print(std::ostream& out) const;
    nlohmann::json toJson() const;
};

}  // namespace pendular::run
