// Whether a sweep point's run has finished, told from the point's own outputs.
#include "sweep/PointEnd.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "run/StateCheckpoint.hpp"

namespace pendular::sweep {

PointEnd::State PointEnd::of(const std::filesystem::path& pointDir) {
    std::optional<run::StateCheckpoint::End> end;
    long long step = -1;
    try {
        const auto path = pointDir / "checkpoint" / "state.h5";
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) return State::unfinished;
        const auto f = io::CheckpointFile::open(path);
        end = run::StateCheckpoint::loadEnd(f);
        step = f.int64Attribute("solver/step");
    } catch (const std::exception&) {
        return State::unfinished;  // unreadable: a restart will say why
    }
    nlohmann::json s;
    try {
        std::ifstream in(pointDir / "postProcessing" / "summary.json");
        s = nlohmann::json::parse(in);
        // A checkpoint of an older pendular has no end record: the summary of its step is that
        // of its end (a continuation's checkpoints lie beyond it).
        if (!end) return s.value("steps", -1LL) == step ? State::finished : State::unfinished;
        if (s.value("endCriterion", std::string()) == end->criterion &&
            s.value("steps", -1LL) == end->step && s.value("endStrain", -1.0) == end->strain)
            return State::finished;
    } catch (const std::exception&) {
        // missing or unreadable
    }
    return end ? State::summaryLost : State::unfinished;
}

}  // namespace pendular::sweep
