// CSV table reader for post-processing: postProcessing/series.csv and parameter-sweep tables.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pendular::io {

/// Reads a CSV table with one header line of column names, as SeriesWriter writes it
/// (postProcessing/series.csv) or as a sweep script writes its results (e.g. the header
/// series,x,y,yerr). Cells are kept as text and converted on request, so a table may hold a text
/// column (a model name) beside numbers. Blank lines are skipped, a trailing '\r' and spaces
/// around a cell are dropped; numbers are read with std::from_chars (nan, inf, -inf allowed).
/// Every problem with the file is an InputError naming the file and, where it applies, the line
/// number and column: the file is missing or unreadable, it has no header, a column name is
/// empty or repeated, a row has the wrong number of cells, a cell is not a number.
class SeriesReader {
public:
    explicit SeriesReader(const std::filesystem::path& path);

    const std::filesystem::path& path() const { return path_; }
    const std::vector<std::string>& columnNames() const { return columnNames_; }
    /// Number of data rows (the header not counted).
    std::size_t rows() const { return cells_.size(); }

    bool hasColumn(const std::string& name) const;
    /// Position of a column; an unknown name is an InputError listing every column of the file.
    std::size_t columnIndex(const std::string& name) const;

    /// The cells of one column as numbers; InputError naming line and cell if one is not a number.
    std::vector<double> numbers(const std::string& name) const;
    /// The cells of one column as text.
    std::vector<std::string> text(const std::string& name) const;

    /// One cell as text (row counted from 0, the header not counted).
    const std::string& cell(std::size_t row, const std::string& name) const;
    /// One cell as a number; InputError naming line and column if it is not one. For tables
    /// whose rows do not all hold numbers (a sweep's failed runs): read only the rows in use.
    double number(std::size_t row, const std::string& name) const;
    /// The line of the file a row is on, for messages.
    std::size_t lineNumber(std::size_t row) const { return lineNumbers_.at(row); }
    /// A cell's text as a number as the reader reads it (std::from_chars: nan, inf allowed), or
    /// nothing if it is not one.
    static std::optional<double> parseNumber(const std::string& text);

    /// Column names from a comma-separated list such as "Zc,Zb" (every column if the list is
    /// empty), in list order; an unknown name, an empty item or a repeated name is an InputError.
    std::vector<std::string> selectColumns(const std::string& commaList) const;

private:
    double numberAt(std::size_t row, std::size_t column) const;

    std::filesystem::path path_;
    std::vector<std::string> columnNames_;
    std::vector<std::vector<std::string>> cells_;  // [row][column]
    std::vector<std::size_t> lineNumbers_;         // file line of each row, for messages
};

}  // namespace pendular::io
