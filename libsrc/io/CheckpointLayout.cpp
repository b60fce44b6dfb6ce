// What the checkpoint file looks like, shared by its writer and reader.
#include "io/CheckpointLayout.hpp"

#include <stdexcept>

#include "io/AtomicFile.hpp"

namespace pendular::io {

std::filesystem::path CheckpointLayout::temporaryPath(const std::filesystem::path& path) {
    return AtomicFile::temporaryPath(path);
}

std::vector<std::string> CheckpointLayout::split(const std::string& name) {
    std::vector<std::string> parts;
    std::size_t begin = 0;
    while (true) {
        const std::size_t slash = name.find('/', begin);
        const std::string part =
            name.substr(begin, slash == std::string::npos ? std::string::npos : slash - begin);
        if (part.empty() || part == "." || part == "..") {
            throw std::invalid_argument("checkpoint name '" + name +
                                        "' is empty or has an empty, '.' or '..' component");
        }
        parts.push_back(part);
        if (slash == std::string::npos) break;
        begin = slash + 1;
    }
    return parts;
}

std::string CheckpointLayout::parentOf(const std::string& name) {
    split(name);
    const std::size_t slash = name.rfind('/');
    return slash == std::string::npos ? std::string() : name.substr(0, slash);
}

std::string CheckpointLayout::leafOf(const std::string& name) { return split(name).back(); }

}  // namespace pendular::io
