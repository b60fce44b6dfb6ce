// Whole-file writes that readers never see half done: write a temporary file, then rename.
#pragma once

#include <filesystem>
#include <string>

namespace pendular::io {

/// Writes text to "<path>.tmp" and renames it over path (an atomic replace on POSIX file
/// systems), creating parent directories. On failure the temporary file is removed, the old
/// file is left as it was, and std::runtime_error names the file and the system's reason
/// ("cannot write VTK/particles.pvd.tmp: No space left on device").
class AtomicFile {
public:
    static void write(const std::filesystem::path& path, const std::string& text);
};

}  // namespace pendular::io
