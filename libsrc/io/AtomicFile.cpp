// Whole-file replacement that readers never see half done and that survives a power cut.
#include "io/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>

#include "io/OutputFile.hpp"

namespace pendular::io {

namespace {

/// fsync of a file or directory; returns errno, 0 on success.
int syncPath(const std::filesystem::path& path, bool directory) {
    int fd = -1;
    do {
        fd = ::open(path.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
    } while (fd < 0 && errno == EINTR);
    if (fd < 0) return errno;
    const int rc = ::fsync(fd) == 0 ? 0 : errno;
    ::close(fd);
    return rc;
}

}  // namespace

std::filesystem::path AtomicFile::temporaryPath(const std::filesystem::path& path) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    return tmp;
}

void AtomicFile::write(const std::filesystem::path& path, const std::string& text) {
    replace(path, [&text](const std::filesystem::path& tmp) {
        OutputFile out(tmp, OutputFile::Mode::truncate);
        out.write(text);
        out.close();
    });
}

void AtomicFile::replace(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path&)>& produce) {
    OutputFile::createParentDirectories(path);
    const std::filesystem::path tmp = temporaryPath(path);
    try {
        produce(tmp);
        commit(tmp, path);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
}

void AtomicFile::commit(const std::filesystem::path& tmp, const std::filesystem::path& path) {
    if (const int err = syncPath(tmp, false); err != 0) {
        throw std::runtime_error("cannot sync " + tmp.string() + ": " + OutputFile::reason(err));
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                                 ec.message());
    }
    syncPath(path.has_parent_path() ? path.parent_path() : std::filesystem::path("."), true);
}

}  // namespace pendular::io
