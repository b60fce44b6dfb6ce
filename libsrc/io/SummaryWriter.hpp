// Run summary (postProcessing/summary.json) written atomically.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace pendular::io {

/// Writes JSON documents so that a reader never sees a half-written file: the text goes to
/// "<path>.tmp", which is then renamed over path (an atomic replace on POSIX file systems).
/// Output is pretty-printed with an indent of 2 and ends in a newline. JSON has no NaN or
/// infinity and nlohmann::json would silently write them as null, so a non-finite number is
/// rejected instead, naming where it is (e.g. "averages.q_cond[1]").
class SummaryWriter {
public:
    /// Creates parent directories. Throws std::invalid_argument for a non-finite number (before
    /// anything is written) and std::runtime_error if writing or renaming fails (the old file,
    /// if any, is then left untouched).
    static void writeJsonAtomically(const std::filesystem::path& path, const nlohmann::json& doc);
};

}  // namespace pendular::io
