// CSV table reader for post-processing (postProcessing/series.csv, sweep tables).
#include "io/SeriesReader.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <stdexcept>
#include <system_error>

#include "io/InputError.hpp"

namespace pendular::io {

namespace {

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return {};
    const auto last = s.find_last_not_of(" \t\r");
    return s.substr(first, last - first + 1);
}

std::vector<std::string> splitCells(const std::string& line) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        cells.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return cells;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

}  // namespace

SeriesReader::SeriesReader(const std::filesystem::path& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::exists(path_, ec)) {
        throw InputError("series file '" + path_.string() + "' does not exist");
    }
    if (std::filesystem::is_directory(path_, ec)) {
        throw InputError("series file '" + path_.string() + "' is a directory");
    }
    std::ifstream in(path_);
    if (!in) throw InputError("cannot read series file '" + path_.string() + "'");

    std::size_t lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        if (trim(line).empty()) continue;
        auto cells = splitCells(line);
        if (columnNames_.empty()) {
            std::set<std::string> seen;
            for (const auto& name : cells) {
                if (name.empty()) {
                    throw InputError(path_.string() + ":" + std::to_string(lineNumber) +
                                     ": empty column name in the header");
                }
                if (!seen.insert(name).second) {
                    throw InputError(path_.string() + ":" + std::to_string(lineNumber) +
                                     ": column '" + name + "' appears twice in the header");
                }
            }
            columnNames_ = std::move(cells);
            continue;
        }
        if (cells.size() != columnNames_.size()) {
            throw InputError(path_.string() + ":" + std::to_string(lineNumber) + ": " +
                             std::to_string(cells.size()) + " cells, the header has " +
                             std::to_string(columnNames_.size()) + " columns");
        }
        cells_.push_back(std::move(cells));
        lineNumbers_.push_back(lineNumber);
    }
    if (in.bad()) throw InputError("cannot read series file '" + path_.string() + "'");
    if (columnNames_.empty()) {
        throw InputError("series file '" + path_.string() + "' is empty (no header line)");
    }
}

bool SeriesReader::hasColumn(const std::string& name) const {
    return std::find(columnNames_.begin(), columnNames_.end(), name) != columnNames_.end();
}

std::size_t SeriesReader::columnIndex(const std::string& name) const {
    const auto it = std::find(columnNames_.begin(), columnNames_.end(), name);
    if (it == columnNames_.end()) {
        throw InputError("unknown column '" + name + "' in " + path_.string() +
                         " (columns: " + joined(columnNames_) + ")");
    }
    return static_cast<std::size_t>(it - columnNames_.begin());
}

std::optional<double> SeriesReader::parseNumber(const std::string& text) {
    double v = 0.0;
    const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || err != std::errc() || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return v;
}

std::vector<double> SeriesReader::numbers(const std::string& name) const {
    const auto c = columnIndex(name);
    std::vector<double> out;
    out.reserve(cells_.size());
    for (std::size_t r = 0; r < cells_.size(); ++r) out.push_back(numberAt(r, c));
    return out;
}

const std::string& SeriesReader::cell(std::size_t row, const std::string& name) const {
    return cells_.at(row)[columnIndex(name)];
}

double SeriesReader::number(std::size_t row, const std::string& name) const {
    if (row >= cells_.size()) throw std::out_of_range("SeriesReader::number: no such row");
    return numberAt(row, columnIndex(name));
}

double SeriesReader::numberAt(std::size_t row, std::size_t column) const {
    const auto& text = cells_[row][column];
    const auto v = parseNumber(text);
    if (!v) {
        throw InputError(path_.string() + ":" + std::to_string(lineNumbers_[row]) + ": column '" +
                         columnNames_[column] + "': '" + text + "' is not a number");
    }
    return *v;
}

std::vector<std::string> SeriesReader::text(const std::string& name) const {
    const auto c = columnIndex(name);
    std::vector<std::string> out;
    out.reserve(cells_.size());
    for (const auto& row : cells_) out.push_back(row[c]);
    return out;
}

std::vector<std::string> SeriesReader::selectColumns(const std::string& commaList) const {
    if (trim(commaList).empty()) return columnNames_;
    std::vector<std::string> out;
    for (const auto& name : splitCells(commaList)) {
        if (name.empty()) {
            throw InputError("empty column name in the list '" + commaList + "'");
        }
        columnIndex(name);  // throws for an unknown name
        if (std::find(out.begin(), out.end(), name) != out.end()) {
            throw InputError("column '" + name + "' is listed twice in '" + commaList + "'");
        }
        out.push_back(name);
    }
    return out;
}

}  // namespace pendular::io
