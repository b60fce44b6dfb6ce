// An advisory lock on a case directory, so that two runs never write into one case at once.
#include "io/CaseLock.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <utility>

#include "io/InputError.hpp"

namespace pendular::io {

namespace {

std::string systemReason() { return std::strerror(errno); }

/// Whole-file write lock request (or test) for fcntl.
struct flock wholeFile(short type) {
    struct flock l {};
    l.l_type = type;
    l.l_whence = SEEK_SET;
    l.l_start = 0;
    l.l_len = 0;
    return l;
}

std::string readHolder(int fd) {
    std::string text(512, '\0');
    const ssize_t got = pread(fd, text.data(), text.size(), 0);
    text.resize(got > 0 ? static_cast<std::size_t>(got) : 0);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
    return text.empty() ? std::string("another run") : text;
}

std::string hostName() {
    char name[256] = {};
    if (gethostname(name, sizeof(name) - 1) != 0) return "unknown host";
    return name;
}

std::string now() {
    const std::time_t t = std::time(nullptr);
    char buf[64] = {};
    std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S", std::localtime(&t));
    return buf;
}

}  // namespace

std::filesystem::path CaseLock::lockFile(const std::filesystem::path& caseDir) {
    return caseDir / ".lock";
}

CaseLock CaseLock::acquire(const std::filesystem::path& caseDir, const std::string& appName) {
    const auto path = lockFile(caseDir);
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
        throw std::runtime_error("cannot create the case lock " + path.string() + ": " +
                                 systemReason());
    }
    struct flock l = wholeFile(F_WRLCK);
    if (fcntl(fd, F_OFD_SETLK, &l) != 0) {
        const int err = errno;
        if (err == EAGAIN || err == EACCES) {
            const std::string who = readHolder(fd);
            ::close(fd);
            throw InputError("case " + caseDir.string() + " is in use by " + who + " (lock " +
                             path.string() +
                             "); wait for that run to finish or stop it, or run in a copy of "
                             "the case");
        }
        ::close(fd);
        errno = err;
        throw std::runtime_error("cannot lock " + path.string() + ": " + systemReason());
    }
    const std::string line = appName + ", PID " + std::to_string(getpid()) + " on " + hostName() +
                             ", started " + now() + "\n";
    // The description is only informative: a failure to write it does not stop the run.
    if (ftruncate(fd, 0) == 0) {
        [[maybe_unused]] const ssize_t w = pwrite(fd, line.data(), line.size(), 0);
    }
    return CaseLock(fd);
}

std::optional<std::string> CaseLock::holder(const std::filesystem::path& caseDir) {
    const auto path = lockFile(caseDir);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return std::nullopt;
    struct flock l = wholeFile(F_WRLCK);
    std::optional<std::string> who;
    if (fcntl(fd, F_OFD_GETLK, &l) == 0 && l.l_type != F_UNLCK) who = readHolder(fd);
    ::close(fd);
    return who;
}

CaseLock::CaseLock(CaseLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

CaseLock& CaseLock::operator=(CaseLock&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
}

CaseLock::~CaseLock() {
    if (fd_ >= 0) ::close(fd_);
}

}  // namespace pendular::io
