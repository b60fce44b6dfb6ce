// A file written with POSIX calls, so that every failure names the path and the system's reason.
#include "io/OutputFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace pendular::io {

std::string OutputFile::reason(int error) { return std::strerror(error); }

OutputFile::OutputFile(const std::filesystem::path& path, Mode mode) : path_(path) {
    const int flags =
        O_WRONLY | O_CLOEXEC | (mode == Mode::truncate ? O_CREAT | O_TRUNC : O_APPEND);
    do {
        fd_ = ::open(path_.c_str(), flags, 0666);
    } while (fd_ < 0 && errno == EINTR);
    if (fd_ < 0) {
        throw std::runtime_error((mode == Mode::truncate ? "cannot create " : "cannot open ") +
                                 path_.string() + ": " + reason(errno));
    }
}

OutputFile::~OutputFile() {
    if (fd_ >= 0) ::close(fd_);
}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        path_ = std::move(other.path_);
        fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
}

void OutputFile::write(std::string_view text) {
    if (fd_ < 0) throw std::logic_error("OutputFile " + path_.string() + ": write after close");
    while (!text.empty()) {
        const ssize_t n = ::write(fd_, text.data(), text.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            throw std::runtime_error("cannot write " + path_.string() + ": " + reason(errno));
        }
        text.remove_prefix(static_cast<std::size_t>(n));
    }
}

void OutputFile::close() {
    if (fd_ < 0) return;
    // Not retried on EINTR: on Linux the descriptor is released either way.
    if (::close(std::exchange(fd_, -1)) != 0) {
        throw std::runtime_error("cannot close " + path_.string() + ": " + reason(errno));
    }
}

void OutputFile::createDirectories(const std::filesystem::path& directory) {
    std::error_code ec;
    std::filesystem::create_directories(directory, ec);
    if (ec) {
        throw std::runtime_error("cannot create directory " + directory.string() + ": " +
                                 ec.message());
    }
}

void OutputFile::createParentDirectories(const std::filesystem::path& file) {
    if (file.has_parent_path()) createDirectories(file.parent_path());
}

}  // namespace pendular::io
