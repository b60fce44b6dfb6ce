// A table of named numeric and text columns, written whole as CSV and HDF5, atomically.
#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace pendular::io {

/// A results table such as a sweep's postProcessing/sweep.csv and sweep.h5: a fixed list of
/// columns, each all numbers or all text, and rows of cells. Both files are written whole, to a
/// temporary file that is then renamed over the old one, so a reader (or a sweep killed at any
/// moment) only ever sees a complete table.
///  - CSV: a header line of column names, then one line per row. Numbers in shortest
///    round-trip form (a missing number is `nan`); text as is, with commas turned into ';' and
///    line breaks into spaces, so that io::SeriesReader reads every cell back.
///  - HDF5: one 1-D dataset per column in column order: float64 for numbers, fixed-length
///    strings (UTF-8, null-padded) for text.
class TableWriter {
public:
    enum class Kind { number, text };
    struct Column {
        std::string name;
        Kind kind;
    };
    using Cell = std::variant<double, std::string>;

    explicit TableWriter(std::vector<Column> columns);

    /// Appends a row: one cell per column, a double for a number column, a string for a text
    /// column (std::invalid_argument otherwise).
    void addRow(std::vector<Cell> row);
    std::size_t rows() const { return rows_.size(); }
    const std::vector<Column>& columns() const { return columns_; }

    /// Writes the CSV file atomically; std::runtime_error naming the path and reason on failure.
    void writeCsv(const std::filesystem::path& path) const;
    /// Writes the HDF5 file atomically; std::runtime_error naming the path on failure.
    void writeH5(const std::filesystem::path& path) const;

    /// A cell of text made safe for CSV (no commas or line breaks).
    static std::string csvText(const std::string& text);

private:
    std::vector<Column> columns_;
    std::vector<std::vector<Cell>> rows_;
};

}  // namespace pendular::io
