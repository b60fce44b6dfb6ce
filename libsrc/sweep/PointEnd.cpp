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
    try {
        const auto path = pointDir / "checkpoint" / "state.h5";
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) return State::unfinished;
        end = run::StateCheckpoint::loadEnd(io::CheckpointFile::open(path));
    } catch (const std::exception&) {
        return State::unfinished;  // unreadable: a restart will say why
    }
    if (!end) return State::unfinished;
    try {
        std::ifstream in(pointDir / "postProcessing" / "summary.json");
        const auto s = nlohmann::json::parse(in);
        if (s.value("endCriterion", std::string()) == end->criterion &&
            s.value("steps", -1LL) == end->step && s.value("endStrain", -1.0) == end->strain)
            return State::finished;
    } catch (const std::exception&) {
        // missing or unreadable: lost
    }
    return State::summaryLost;
}

}  // namespace pendular::sweep
