// CSV time-series writer (postProcessing/series.csv).
#include "io/SeriesWriter.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "io/InputError.hpp"
#include "io/NumberText.hpp"

namespace pendular::io {

void SeriesWriter::checkColumnNames() const {
    if (columnNames_.empty()) {
        throw std::invalid_argument("SeriesWriter " + path_.string() + ": no columns");
    }
    for (const auto& name : columnNames_) {
        if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
            throw std::invalid_argument("SeriesWriter " + path_.string() + ": column name '" +
                                        name + "' is empty or contains , \" or a line break");
        }
    }
}

std::string SeriesWriter::header() const {
    std::string line;
    for (std::size_t i = 0; i < columnNames_.size(); ++i) {
        if (i != 0) line += ',';
        line += columnNames_[i];
    }
    return line;
}

SeriesWriter::SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columnNames)
    : path_(path), columnNames_(std::move(columnNames)) {
    checkColumnNames();
    OutputFile::createParentDirectories(path_);
    out_ = OutputFile(path_, OutputFile::Mode::truncate);
    out_.write(header() + '\n');
}

SeriesWriter SeriesWriter::resume(const std::filesystem::path& path,
                                  std::vector<std::string> columnNames, std::size_t rows) {
    return SeriesWriter(path, std::move(columnNames), rows);
}

SeriesWriter::SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columnNames,
                           std::size_t keepRows)
    : path_(path), columnNames_(std::move(columnNames)) {
    checkColumnNames();
    const std::string named = "series file '" + path_.string() + "'";
    std::error_code ec;
    if (!std::filesystem::exists(path_, ec)) throw InputError(named + " does not exist");
    if (!std::filesystem::is_regular_file(path_, ec)) {
        throw InputError(named + " is not a regular file");
    }
    std::string text;
    {
        std::ifstream in(path_, std::ios::binary);
        if (!in) throw InputError("cannot read " + named);
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        if (in.bad()) throw InputError("cannot read " + named);
    }

    const std::size_t headerEnd = text.find('\n');
    if (headerEnd == std::string::npos) throw InputError(named + " has no complete header line");
    const std::string stored = text.substr(0, headerEnd);
    if (stored != header()) {
        throw InputError(named + " has the header '" + stored + "' but this run writes '" +
                         header() + "': cannot continue it");
    }

    // Find the end of the keepRows-th complete data row, checking each kept row's cell count.
    std::size_t end = headerEnd + 1;
    for (std::size_t row = 0; row < keepRows; ++row) {
        const std::size_t lineEnd = text.find('\n', end);
        if (lineEnd == std::string::npos) {
            throw InputError(named + " has " + std::to_string(row) +
                             " complete rows, fewer than the " + std::to_string(keepRows) +
                             " the checkpoint was written after");
        }
        std::size_t cells = 1;
        for (std::size_t i = end; i < lineEnd; ++i) cells += text[i] == ',' ? 1 : 0;
        if (cells != columnNames_.size()) {
            throw InputError(path_.string() + ":" + std::to_string(row + 2) + ": row has " +
                             std::to_string(cells) + " cells, expected " +
                             std::to_string(columnNames_.size()));
        }
        end = lineEnd + 1;
    }

    if (end < text.size()) {
        std::filesystem::resize_file(path_, end, ec);
        if (ec) {
            throw std::runtime_error("cannot truncate " + path_.string() + ": " + ec.message());
        }
    }
    out_ = OutputFile(path_, OutputFile::Mode::append);
}

void SeriesWriter::writeRow(const std::vector<double>& values) {
    if (values.size() != columnNames_.size()) {
        throw std::invalid_argument("SeriesWriter " + path_.string() + ": row has " +
                                    std::to_string(values.size()) + " values, expected " +
                                    std::to_string(columnNames_.size()));
    }
    std::string line;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i != 0) line += ',';
        line += exactText(values[i]);
    }
    line += '\n';
    out_.write(line);
}

}  // namespace pendular::io
