// Reads a checkpoint (checkpoint/state.h5) written by CheckpointWriter, for --restart.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pendular::io {

/// Read access to a checkpoint written by CheckpointWriter. A checkpoint comes from outside
/// the run (a user may point --restart at any case), so every problem with it is an
/// io::InputError (exit status 2) whose message names the file and what is wrong: it does not
/// exist, is not HDF5, is truncated or corrupt (HDF5 cannot open or read it), is not a pendular
/// checkpoint or has a newer format version, or lacks a dataset or attribute the run requires,
/// or one has the wrong type, shape or length. HDF5's own error printing is silenced. The file
/// is opened read-only and never changed. Names are as in CheckpointWriter ("a/b/c").
class CheckpointFile {
public:
    /// Opens and checks the format stamp.
    static CheckpointFile open(const std::filesystem::path& path);

    ~CheckpointFile();
    CheckpointFile(CheckpointFile&&) noexcept;
    CheckpointFile& operator=(CheckpointFile&&) noexcept;
    CheckpointFile(const CheckpointFile&) = delete;
    CheckpointFile& operator=(const CheckpointFile&) = delete;

    const std::filesystem::path& path() const { return path_; }

    /// True if a dataset or group of this name exists.
    bool has(const std::string& name) const;
    /// True if the attribute exists (its group or dataset must exist too).
    bool hasAttribute(const std::string& name) const;
    /// Names of the datasets and groups directly in a group ("" = root), in writing order.
    std::vector<std::string> members(const std::string& group = "") const;
    /// Number of elements of a 1-D dataset or rows of an N×3 one.
    std::size_t rows(const std::string& name) const;

    // Datasets: the stored type must be exactly the requested one; with expectedLength, the
    // length must equal it ("dataset 'particles/radius' has 99 elements, expected 100").
    std::vector<double> doubles(const std::string& name,
                                std::optional<std::size_t> expectedLength = std::nullopt) const;
    std::vector<std::int64_t> int64s(
        const std::string& name, std::optional<std::size_t> expectedLength = std::nullopt) const;
    std::vector<std::uint32_t> uint32s(
        const std::string& name, std::optional<std::size_t> expectedLength = std::nullopt) const;
    std::vector<std::uint8_t> uint8s(
        const std::string& name, std::optional<std::size_t> expectedLength = std::nullopt) const;
    /// An N×3 double dataset as vectors.
    std::vector<Eigen::Vector3d> vectors(
        const std::string& name, std::optional<std::size_t> expectedLength = std::nullopt) const;

    // Scalar attributes of the stored type.
    double doubleAttribute(const std::string& name) const;
    std::int64_t int64Attribute(const std::string& name) const;
    std::string stringAttribute(const std::string& name) const;

private:
    struct Handles;  // HDF5 identifiers; HDF5's headers are private to pendularIO
    CheckpointFile(std::filesystem::path path, std::unique_ptr<Handles> handles);
    template <class T>
    std::vector<T> readArray(const std::string& name, std::size_t columns,
                             std::optional<std::size_t> expectedLength) const;
    template <class Read>
    auto readAttribute(const std::string& name, Read read) const;
    [[noreturn]] void fail(const std::string& what) const;

    std::filesystem::path path_;
    std::unique_ptr<Handles> h5_;
};

}  // namespace pendular::io
