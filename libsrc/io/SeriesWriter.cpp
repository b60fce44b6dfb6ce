// CSV time-series writer (postProcessing/series.csv).
#include "io/SeriesWriter.hpp"

#include <array>
#include <charconv>
#include <stdexcept>
#include <utility>

namespace pendular::io {

SeriesWriter::SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columnNames)
    : path_(path), columnNames_(std::move(columnNames)) {
    if (columnNames_.empty()) {
        throw std::invalid_argument("SeriesWriter " + path_.string() + ": no columns");
    }
    for (const auto& name : columnNames_) {
        if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
            throw std::invalid_argument("SeriesWriter " + path_.string() + ": column name '" +
                                        name + "' is empty or contains , \" or a line break");
        }
    }
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
    out_.open(path_, std::ios::out | std::ios::trunc);
    if (!out_) throw std::runtime_error("SeriesWriter: cannot create " + path_.string());

    for (std::size_t i = 0; i < columnNames_.size(); ++i) {
        if (i != 0) out_ << ',';
        out_ << columnNames_[i];
    }
    out_ << '\n' << std::flush;
    if (!out_) throw std::runtime_error("SeriesWriter: cannot write " + path_.string());
}

void SeriesWriter::writeRow(const std::vector<double>& values) {
    if (values.size() != columnNames_.size()) {
        throw std::invalid_argument("SeriesWriter " + path_.string() + ": row has " +
                                    std::to_string(values.size()) + " values, expected " +
                                    std::to_string(columnNames_.size()));
    }
    std::string line;
    std::array<char, 32> buf{};
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i != 0) line += ',';
        const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), values[i]);
        if (ec != std::errc()) throw std::runtime_error("SeriesWriter: cannot format a value");
        line.append(buf.data(), end);
    }
    line += '\n';
    out_ << line << std::flush;
    if (!out_) throw std::runtime_error("SeriesWriter: cannot write " + path_.string());
}

}  // namespace pendular::io
