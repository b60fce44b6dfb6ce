// Whole-file replacement that readers never see half done and that survives a power cut.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace pendular::io {

/// The one write-temporary-then-rename of pendular's writers (text files, VTK snapshots, HDF5
/// tables and checkpoints): the new content goes to "<path>.tmp" in the same directory, which
/// is fsynced, renamed over path (an atomic replace on POSIX file systems) and its directory
/// fsynced. A reader, or a run killed at any moment, sees either the old file or the new one.
/// Errors are std::runtime_error naming the file and the system's reason ("cannot write
/// VTK/particles.pvd.tmp: No space left on device"); the old file is then left as it was and
/// no temporary is left behind.
class AtomicFile {
public:
    /// Writes text to path atomically, creating parent directories.
    static void write(const std::filesystem::path& path, const std::string& text);
    /// Creates parent directories, calls produce(temporaryPath(path)) to write the temporary
    /// file, then commit()s it. If produce or commit throws, the temporary is removed.
    static void replace(const std::filesystem::path& path,
                        const std::function<void(const std::filesystem::path&)>& produce);
    /// fsyncs the finished temporary file tmp, renames it over path and fsyncs the directory.
    /// Throws "cannot sync <tmp>: <reason>" or "cannot rename <tmp> to <path>: <reason>"; it
    /// leaves tmp to the caller. The directory's fsync is best effort: once the rename is
    /// done, the new file is in place whatever that fsync reports.
    static void commit(const std::filesystem::path& tmp, const std::filesystem::path& path);
    /// "<path>.tmp".
    static std::filesystem::path temporaryPath(const std::filesystem::path& path);
};

}  // namespace pendular::io
