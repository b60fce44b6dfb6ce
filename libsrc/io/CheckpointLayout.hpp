// What the checkpoint file (checkpoint/state.h5) looks like, shared by its writer and reader.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pendular::io {

/// The conventions of a checkpoint file: the format stamp on its root group, the temporary
/// file it is written to before the atomic rename, and how names address groups: a dataset or
/// attribute name "a/b/c" lives in group "a/b" (groups are created as needed), a name without
/// '/' in the root group.
class CheckpointLayout {
public:
    /// Root string attribute naming the format, and root int64 attribute with its version.
    /// Both are reserved: a run cannot write root attributes of these names.
    static constexpr const char* formatAttribute = "format";
    static constexpr const char* formatName = "pendular checkpoint";
    static constexpr const char* versionAttribute = "formatVersion";
    /// Bumped when the container changes incompatibly (not when a run adds datasets: those are
    /// the run's business and checked by its reader).
    static constexpr std::int64_t formatVersion = 1;

    /// "<path>.tmp" beside the checkpoint (same directory, so the rename stays on one file
    /// system and is atomic).
    static std::filesystem::path temporaryPath(const std::filesystem::path& path);

    /// The components of a name, "a/b/c" -> {a, b, c}. Throws std::invalid_argument for an
    /// empty name, an empty component (leading, trailing or double '/'), "." or "..".
    static std::vector<std::string> split(const std::string& name);

    /// "a/b" for "a/b/c", "" for "c". The name is validated as by split().
    static std::string parentOf(const std::string& name);
    /// "c" for "a/b/c". The name is validated as by split().
    static std::string leafOf(const std::string& name);
};

}  // namespace pendular::io
