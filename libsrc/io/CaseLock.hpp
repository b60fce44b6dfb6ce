// An advisory lock on a case directory, so that two runs never write into one case at once.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace pendular::io {

/// Exclusive advisory lock on `<case>/.lock`, held for the lifetime of the object.
///
/// A run takes it before it opens any file of the case for writing; a second run on the same
/// case then stops at once with an InputError (exit status 2) naming the case and the holder
/// (application, PID, host, start time), and touches nothing. The lock is an open-file-
/// description lock (fcntl F_OFD_SETLK, Linux >= 3.15): it conflicts between processes and
/// between two locks taken in one process (a sweep running several points in-process), it works
/// on NFS (as a POSIX byte-range lock), and the kernel releases it when its holder dies, so a
/// run killed with SIGKILL leaves a `.lock` file behind that does not block the next run. The
/// file is never removed (removing it would let a waiting process lock an unlinked file); its
/// content is one line describing the current or last holder.
class CaseLock {
public:
    /// Takes the lock on caseDir for the application; throws InputError if another run holds
    /// it, std::runtime_error (naming the path and the system's reason) if the lock file cannot
    /// be created or locked for another reason.
    static CaseLock acquire(const std::filesystem::path& caseDir, const std::string& appName);

    /// The holder's description if a run holds the lock now, without taking it and without
    /// creating the file (for --dry-run).
    static std::optional<std::string> holder(const std::filesystem::path& caseDir);

    /// Path of the lock file of a case.
    static std::filesystem::path lockFile(const std::filesystem::path& caseDir);

    CaseLock(CaseLock&& other) noexcept;
    CaseLock& operator=(CaseLock&& other) noexcept;
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;
    /// Releases the lock.
    ~CaseLock();

private:
    explicit CaseLock(int fd) : fd_(fd) {}
    int fd_ = -1;
};

}  // namespace pendular::io
