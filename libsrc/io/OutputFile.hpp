// A file written with POSIX calls, so that every failure names the path and the system's reason.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace pendular::io {

/// An open output file (a file descriptor) whose failures throw std::runtime_error with the
/// path and errno's text, e.g. "cannot write postProcessing/series.csv: No space left on device".
/// write() hands the bytes to the kernel at once (no user-space buffer), so a killed process
/// loses nothing that write() returned from. Movable, not copyable; the destructor closes
/// without reporting (call close() to learn about errors the file system reports only then).
class OutputFile {
public:
    enum class Mode {
        truncate,  ///< create, or empty an existing file
        append,    ///< open an existing file and write at its end
    };

    OutputFile() = default;
    /// Opens path; throws "cannot create <path>: <reason>" (truncate) or "cannot open <path>:
    /// <reason>" (append). Does not create directories (see createDirectories).
    OutputFile(const std::filesystem::path& path, Mode mode);
    ~OutputFile();
    OutputFile(OutputFile&& other) noexcept;
    OutputFile& operator=(OutputFile&& other) noexcept;
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    /// Writes all of text; throws "cannot write <path>: <reason>".
    void write(std::string_view text);
    /// Closes the file; throws "cannot close <path>: <reason>" (e.g. a quota that a network file
    /// system checks only at close). Closing a closed file does nothing.
    void close();

    bool isOpen() const { return fd_ >= 0; }
    const std::filesystem::path& path() const { return path_; }

    /// Creates directory and its parents; throws "cannot create directory <dir>: <reason>".
    static void createDirectories(const std::filesystem::path& directory);
    /// Creates the parent directories of a file path (none for a bare file name).
    static void createParentDirectories(const std::filesystem::path& file);
    /// The system's text for an errno value ("No space left on device").
    static std::string reason(int error);

private:
    std::filesystem::path path_;
    int fd_ = -1;
};

}  // namespace pendular::io
