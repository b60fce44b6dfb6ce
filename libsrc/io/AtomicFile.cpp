// Whole-file writes that readers never see half done: write a temporary file, then rename.
#include "io/AtomicFile.hpp"

#include <stdexcept>
#include <system_error>

#include "io/OutputFile.hpp"

namespace pendular::io {

void AtomicFile::write(const std::filesystem::path& path, const std::string& text) {
    OutputFile::createParentDirectories(path);
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    try {
        OutputFile out(tmp, OutputFile::Mode::truncate);
        out.write(text);
        out.close();
    } catch (const std::runtime_error&) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                                 ec.message());
    }
}

}  // namespace pendular::io
