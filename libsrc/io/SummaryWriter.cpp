// Run summary (postProcessing/summary.json) written atomically.
#include "io/SummaryWriter.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "io/AtomicFile.hpp"

namespace pendular::io {

namespace {

// Throws for the first NaN or infinity, naming its place as "a.b[2].c".
void checkFinite(const nlohmann::json& value, const std::string& where) {
    if (value.is_number_float()) {
        if (!std::isfinite(value.get<double>())) {
            throw std::invalid_argument("summary value " + (where.empty() ? "<root>" : where) +
                                        " is not finite (" + std::to_string(value.get<double>()) +
                                        "); JSON cannot represent it");
        }
    } else if (value.is_object()) {
        for (const auto& [key, child] : value.items()) {
            checkFinite(child, where.empty() ? key : where + "." + key);
        }
    } else if (value.is_array()) {
        for (std::size_t i = 0; i < value.size(); ++i) {
            checkFinite(value[i], where + "[" + std::to_string(i) + "]");
        }
    }
}

}  // namespace

void SummaryWriter::writeJsonAtomically(const std::filesystem::path& path,
                                        const nlohmann::json& doc) {
    checkFinite(doc, "");
    const std::string text = doc.dump(2) + "\n";

    AtomicFile::write(path, text);
}

}  // namespace pendular::io
