// CSV time-series writer (postProcessing/series.csv): one header line, then one row per sample.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "io/OutputFile.hpp"

namespace pendular::io {

/// Writes a time series as CSV: a header line of column names, then one row of doubles per
/// writeRow(). Values are written in the shortest form that reads back to the same double
/// (std::to_chars), so nothing is lost; non-finite values appear as nan, inf, -inf. Every row
/// is handed to the system at once, so a killed run leaves every completed row on disk; a
/// failed write names the file and the system's reason. The file is truncated on
/// construction; parent directories are created. For a restart, resume() keeps the rows an
/// earlier run wrote up to its checkpoint and appends after them.
class SeriesWriter {
public:
    /// Throws std::invalid_argument for no columns or a name that is empty or contains a comma,
    /// quote or line break; std::runtime_error ("cannot create <path>: <reason>") if the file
    /// cannot be created.
    SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columnNames);

    /// Reopens the series.csv of an earlier run for a restart: its header must equal the column
    /// names, its first `rows` data rows are kept (each must have one cell per column) and
    /// everything after them is cut off (rows written after the checkpoint, a half-written last
    /// line), then rows are appended. Every problem with the file is an InputError naming it
    /// (missing, unreadable, header differs, a kept row has the wrong number of cells, fewer than
    /// `rows` complete rows); the file is not changed then. Bad column names as the constructor.
    static SeriesWriter resume(const std::filesystem::path& path,
                               std::vector<std::string> columnNames, std::size_t rows);

    /// Appends one row; throws std::invalid_argument unless values.size() equals the number of
    /// columns, std::runtime_error ("cannot write <path>: No space left on device") if writing
    /// fails.
    void writeRow(const std::vector<double>& values);

    const std::filesystem::path& path() const { return path_; }
    const std::vector<std::string>& columnNames() const { return columnNames_; }

private:
    SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columnNames,
                 std::size_t keepRows);
    void checkColumnNames() const;
    std::string header() const;

    std::filesystem::path path_;
    std::vector<std::string> columnNames_;
    OutputFile out_;
};

}  // namespace pendular::io
