// Writes a run's full state to checkpoint/state.h5, replacing the previous checkpoint atomically.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace pendular::io {

/// A generic container for everything a restart needs (positions, velocities, films, pair
/// history, Lees–Edwards offset, RNG state, step): named 1-D datasets of double, int64, uint32
/// and uint8, N×3 double datasets of vectors, and scalar attributes (double, int64, string).
/// A name "a/b/c" puts the dataset or attribute into group "a/b", creating groups as needed;
/// an attribute may also hang on a dataset ("particles/position/units"). Values are stored in
/// little-endian IEEE/two's-complement types and read back bit for bit by CheckpointFile.
///
/// Everything goes to "<path>.tmp" (state.h5.tmp) in the same directory; commit() flushes and
/// closes it, fsyncs it, renames it over path and fsyncs the directory (AtomicFile::commit). Until
/// the rename the previous checkpoint is untouched, so a run killed at any moment, or a writer
/// destroyed without commit() (e.g. by an exception while the state is being gathered), leaves the
/// last good checkpoint readable; an abandoned temporary file is removed (a killed run leaves one,
/// which the next writer overwrites).
///
/// The root group carries the format stamp of CheckpointLayout ("format", "formatVersion").
class CheckpointWriter {
public:
    /// Creates parent directories and the temporary file (truncating a stale one). Throws
    /// std::runtime_error if it cannot be created.
    explicit CheckpointWriter(const std::filesystem::path& path);
    /// Discards the temporary file unless commit() succeeded.
    ~CheckpointWriter();
    CheckpointWriter(CheckpointWriter&&) noexcept;
    CheckpointWriter& operator=(CheckpointWriter&&) noexcept;
    CheckpointWriter(const CheckpointWriter&) = delete;
    CheckpointWriter& operator=(const CheckpointWriter&) = delete;

    // Datasets. Each throws std::invalid_argument for a bad name (see CheckpointLayout::split)
    // or one already written, or whose parent is a dataset; std::runtime_error if HDF5 fails;
    // std::logic_error after commit().
    void putDoubles(const std::string& name, std::span<const double> values);
    void putInt64s(const std::string& name, std::span<const std::int64_t> values);
    void putUInt32s(const std::string& name, std::span<const std::uint32_t> values);
    void putUInt8s(const std::string& name, std::span<const std::uint8_t> values);
    /// An N×3 double dataset, row i = values[i].
    void putVectors(const std::string& name, const std::vector<Eigen::Vector3d>& values);

    // Scalar attributes on the group (or dataset) named by everything before the last '/'.
    // Errors as for datasets; the root names "format" and "formatVersion" are reserved.
    void putDoubleAttribute(const std::string& name, double value);
    void putInt64Attribute(const std::string& name, std::int64_t value);
    void putStringAttribute(const std::string& name, const std::string& value);

    /// Makes the new checkpoint the current one (see the class comment). Throws
    /// std::runtime_error if any step fails; the previous checkpoint is then still in place.
    void commit();

    const std::filesystem::path& path() const { return path_; }
    const std::filesystem::path& temporaryPath() const { return tmpPath_; }

private:
    struct Handles;  // HDF5 identifiers; HDF5's headers are private to pendularIO
    template <class T>
    void putArray(const std::string& name, const T* data, std::size_t rows, std::size_t columns);
    template <class Write>
    void putAttribute(const std::string& name, Write write);
    void checkOpen(const std::string& name) const;
    void discard() noexcept;

    std::filesystem::path path_;
    std::filesystem::path tmpPath_;
    std::unique_ptr<Handles> h5_;
    bool committed_ = false;
    bool ownsTemporary_ = false;  // we created tmpPath_, so discard() may remove it
};

}  // namespace pendular::io
