// HDF5 time-series writer (postProcessing/series.h5): one extendible dataset per column.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pendular::io {

/// Writes a time series to HDF5: every column is its own 1-D, chunked, extendible (unlimited)
/// little-endian float64 dataset `/<name>` with string attributes `units` and `description`,
/// in the order of the column list (the root group tracks creation order). appendRow() grows
/// every dataset by one row and then flushes the file (H5Fflush), so a killed run keeps every
/// completed row, as series.csv does. It is the HDF5 twin of SeriesWriter; a run writes the
/// same rows to both.
///
/// Restart: resume() reopens the file of an earlier run and cuts every column back to the rows
/// that were written up to the checkpoint (H5Dset_extent), so that the continued run's rows
/// follow without a gap or duplicate.
///
/// The file is locked by HDF5 while open (a second run of the same case fails to open it); to
/// read it during a run, use series.csv or set HDF5_USE_FILE_LOCKING=FALSE in the reader.
class SeriesH5Writer {
public:
    /// One column: its dataset name (non-empty, no '/', not "."), units (e.g. "s", "1" for
    /// dimensionless) and a one-line description.
    struct Column {
        std::string name;
        std::string units;
        std::string description;
        bool operator==(const Column&) const = default;
    };

    /// A column as read back from a file, with how it is stored.
    struct StoredColumn {
        Column column;
        std::vector<double> values;
        bool extendible = false;  ///< maximum length unlimited
        bool chunked = false;     ///< chunked layout (needed to extend and shrink)
    };

    /// Creates (truncating) path with one empty dataset per column; creates parent directories.
    /// Throws std::invalid_argument for no columns, a bad or repeated name (nothing is written
    /// then), std::runtime_error if the file cannot be created.
    SeriesH5Writer(const std::filesystem::path& path, std::vector<Column> columns);

    /// Reopens the existing file for a restart, keeps exactly the first `rows` rows of every
    /// column and appends after them. The file must hold exactly these columns in this order
    /// with these units (descriptions are refreshed to the given ones) and every column at least
    /// `rows` rows. Every problem is an InputError naming the file: missing, not HDF5,
    /// unreadable, columns differ, too few rows. Throws std::invalid_argument for bad columns.
    static SeriesH5Writer resume(const std::filesystem::path& path, std::vector<Column> columns,
                                 std::size_t rows);

    ~SeriesH5Writer();
    SeriesH5Writer(SeriesH5Writer&&) noexcept;
    SeriesH5Writer& operator=(SeriesH5Writer&&) noexcept;
    SeriesH5Writer(const SeriesH5Writer&) = delete;
    SeriesH5Writer& operator=(const SeriesH5Writer&) = delete;

    /// Appends one row and flushes. Throws std::invalid_argument unless values.size() equals
    /// the number of columns (nothing is written then), std::runtime_error if HDF5 fails.
    void appendRow(const std::vector<double>& values);

    /// Closes the file, throwing std::runtime_error if that fails; the destructor closes
    /// silently. No row may be appended afterwards.
    void close();

    /// Rows written so far (including those kept by resume()).
    std::size_t rows() const { return rows_; }
    const std::filesystem::path& path() const { return path_; }
    const std::vector<Column>& columns() const { return columns_; }

    /// Every column of a series file by name (for tests and utilities). InputError naming the
    /// file if it is missing, not HDF5, unreadable, or holds a dataset that is not 1-D float64.
    static std::map<std::string, std::vector<double>> readAll(const std::filesystem::path& path);

    /// Every column with its attributes (missing ones read as "") and layout, in file order;
    /// errors as readAll().
    static std::vector<StoredColumn> readColumns(const std::filesystem::path& path);

private:
    struct Handles;  // HDF5 identifiers; HDF5's headers are private to pendularIO
    SeriesH5Writer(std::filesystem::path path, std::vector<Column> columns,
                   std::unique_ptr<Handles> handles, std::size_t rows);
    static void checkColumns(const std::filesystem::path& path, const std::vector<Column>& columns);

    std::filesystem::path path_;
    std::vector<Column> columns_;
    std::unique_ptr<Handles> h5_;
    std::size_t rows_ = 0;
};

}  // namespace pendular::io
