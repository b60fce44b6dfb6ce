// What defines a run: the values a case gave, kept in the checkpoint and compared on --restart.
#include "run/RunInputs.hpp"

#include <charconv>
#include <optional>
#include <vector>

#include "io/InputError.hpp"

namespace pendular::run {

namespace {

constexpr const char* endStrainKey = "run.endStrain";
constexpr const char* averageFromKey = "run.averageFromStrain";
constexpr const char* toleranceKey = "run.steadyTolerance";

std::optional<double> number(const std::string& text) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return v;
}

std::string describe(const nlohmann::json& values, const std::string& key) {
    return values.contains(key) ? values[key].get<std::string>() : std::string("(not used)");
}

}  // namespace

bool RunInputs::isRunControl(const std::string& key) {
    return key.rfind("write.", 0) == 0 || key == endStrainKey || key == "run.maxStrain" ||
           key == "run.steadyTolerance" || key == "run.threads" || key == "run.innerSkin";
}

RunInputs::RunInputs(const io::CaseDictionary& dict)
    : used_(nlohmann::json::object()),
      summary_(dict.entries()),
      defaulted_(nlohmann::json::array()),
      unused_(dict.unreadKeys()) {
    for (const auto& [key, used] : dict.usedValues()) {
        used_[key] = used.value;
        if (used.origin == "default") {
            summary_[key] = used.value;
            defaulted_.push_back(key);
        }
    }
}

void RunInputs::save(io::CheckpointWriter& w, const std::string& application) const {
    w.putStringAttribute("run/application", application);
    w.putStringAttribute("run/inputs", used_.dump());
}

void RunInputs::checkRestart(const io::CheckpointFile& f, const std::string& application,
                             const Checkpointed& at) const {
    const std::string where = f.path().string();
    if (!f.hasAttribute("run/application") || !f.hasAttribute("run/inputs")) {
        throw io::InputError(where +
                             ": the checkpoint does not record the inputs of its run (written by "
                             "an older pendular), so a restart cannot be checked; start a fresh "
                             "run");
    }
    const std::string written = f.stringAttribute("run/application");
    if (written != application) {
        throw io::InputError(where + ": checkpoint of " + written + ", not of " + application +
                             "; continue it with " + written + " --restart");
    }
    nlohmann::json old;
    try {
        old = nlohmann::json::parse(f.stringAttribute("run/inputs"));
    } catch (const nlohmann::json::exception&) {
        throw io::InputError(where + ": the stored inputs of the run are not readable");
    }
    const nlohmann::json& now = used_;

    std::vector<std::string> changed;
    std::vector<std::string> problems;
    std::vector<std::string> keys;
    for (const auto& [key, v] : old.items()) keys.push_back(key);
    for (const auto& [key, v] : now.items())
        if (!old.contains(key)) keys.push_back(key);
    for (const auto& key : keys) {
        const std::string before = describe(old, key), after = describe(now, key);
        if (before == after || isRunControl(key)) continue;
        if (key == averageFromKey && now.contains(key)) {
            const auto value = number(after);
            if (at.averagingStarted) {
                problems.push_back(key + ": " + before + " -> " + after +
                                   " (averages have started, so the averaging window is fixed)");
            } else if (value && *value < at.strain) {
                problems.push_back(key + ": " + before + " -> " + after +
                                   " (below the checkpoint's strain " + std::to_string(at.strain) +
                                   ": the samples before it were not taken)");
            }
            continue;
        }
        changed.push_back(key + ": " + before + " (checkpoint) -> " + after + " (now)");
    }
    // The end (run.endStrain, or run.maxStrain of run.endStrain = auto) must lie ahead.
    for (const char* key : {endStrainKey, "run.maxStrain"}) {
        if (!now.contains(key)) continue;
        const auto end = number(now[key].get<std::string>());
        if (end && *end <= at.strain * (1.0 + 1e-12)) {
            problems.push_back(std::string(key) + " = " + now[key].get<std::string>() +
                               " is at or below the checkpoint's strain " +
                               std::to_string(at.strain) +
                               ": nothing is left to run (raise it to continue)");
        }
    }
    // A converged run is done at its tolerance; only a tighter one leaves something to run.
    if (at.endCriterion == "converged" && describe(now, endStrainKey) == "auto") {
        const std::string before = describe(old, toleranceKey), after = describe(now, toleranceKey);
        const auto tight = number(before), tighter = number(after);
        if (!tight || !tighter || *tighter >= *tight) {
            problems.push_back("the checkpointed run converged (run.endStrain = auto) at strain " +
                               std::to_string(at.strain) + " with " + toleranceKey + " = " +
                               before + ", and " + toleranceKey + " = " + after +
                               " is not tighter: nothing is left to run (tighten " + toleranceKey +
                               " below " + before + " to continue)");
        }
    }
    if (changed.empty() && problems.empty()) return;
    std::string message = where + ": --restart refused.";
    if (!changed.empty()) {
        message +=
            " The checkpoint was written with other physics or state; a restart may change only "
            "run control (run.endStrain, run.threads, run.innerSkin, write.*, and "
            "run.averageFromStrain before averaging starts). Changed:";
        for (const auto& c : changed) message += "\n  " + c;
    }
    for (const auto& p : problems) message += "\n  " + p;
    if (!changed.empty())
        message +=
            "\nRestore these values, or start a fresh run (without --restart) in a new case.";
    throw io::InputError(message);
}

}  // namespace pendular::run
