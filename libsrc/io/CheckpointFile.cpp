// Reads a checkpoint (checkpoint/state.h5) written by CheckpointWriter, for --restart.
#include "io/CheckpointFile.hpp"

#include <hdf5.h>

#include <stdexcept>
#include <utility>

#include "io/CheckpointLayout.hpp"
#include "io/H5Attributes.hpp"
#include "io/H5ErrorScope.hpp"
#include "io/H5File.hpp"
#include "io/H5Handle.hpp"
#include "io/H5Types.hpp"
#include "io/InputError.hpp"

namespace pendular::io {

struct CheckpointFile::Handles {
    H5Handle file;
};

CheckpointFile::CheckpointFile(std::filesystem::path path, std::unique_ptr<Handles> handles)
    : path_(std::move(path)), h5_(std::move(handles)) {}

CheckpointFile::~CheckpointFile() {
    if (h5_) {
        const H5ErrorScope quiet;
        h5_.reset();
    }
}

CheckpointFile::CheckpointFile(CheckpointFile&&) noexcept = default;
CheckpointFile& CheckpointFile::operator=(CheckpointFile&&) noexcept = default;

void CheckpointFile::fail(const std::string& what) const {
    throw InputError("checkpoint '" + path_.string() + "': " + what);
}

CheckpointFile CheckpointFile::open(const std::filesystem::path& path) {
    const H5ErrorScope quiet;
    auto handles = std::make_unique<Handles>();
    handles->file = H5File::openExisting(path, H5F_ACC_RDONLY, "checkpoint");
    CheckpointFile checkpoint(path, std::move(handles));

    const hid_t root = checkpoint.h5_->file.get();  // a file id stands for its root group
    const std::string stamp = std::string("the root attribute '") +
                              CheckpointLayout::formatAttribute + "' = \"" +
                              CheckpointLayout::formatName + "\"";
    try {
        if (!H5Attributes::exists(root, CheckpointLayout::formatAttribute) ||
            H5Attributes::readString(root, CheckpointLayout::formatAttribute) !=
                CheckpointLayout::formatName) {
            checkpoint.fail("not a pendular checkpoint (it lacks " + stamp + ")");
        }
        const std::int64_t version =
            H5Attributes::readInt64(root, CheckpointLayout::versionAttribute);
        if (version < 1 || version > CheckpointLayout::formatVersion) {
            checkpoint.fail("format version " + std::to_string(version) +
                            " is not one this pendular reads (1 to " +
                            std::to_string(CheckpointLayout::formatVersion) + ")");
        }
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        checkpoint.fail(e.what());
    }
    return checkpoint;
}

bool CheckpointFile::has(const std::string& name) const {
    CheckpointLayout::split(name);
    const H5ErrorScope quiet;
    try {
        return H5File::linkExists(h5_->file.get(), name);
    } catch (const std::runtime_error& e) {
        fail(e.what());
    }
}

bool CheckpointFile::hasAttribute(const std::string& name) const {
    const std::string parent = CheckpointLayout::parentOf(name);
    const std::string leaf = CheckpointLayout::leafOf(name);
    if (!parent.empty() && !has(parent)) return false;
    const H5ErrorScope quiet;
    try {
        const auto object = H5Handle::checked(
            H5Oopen(h5_->file.get(), parent.empty() ? "/" : parent.c_str(), H5P_DEFAULT), H5Oclose,
            "cannot open '" + parent + "'");
        return H5Attributes::exists(object.get(), leaf);
    } catch (const std::runtime_error& e) {
        fail(e.what());
    }
}

std::vector<std::string> CheckpointFile::members(const std::string& group) const {
    if (!group.empty() && !has(group)) fail("lacks group '" + group + "'");
    const H5ErrorScope quiet;
    try {
        const auto object = H5Handle::checked(
            H5Oopen(h5_->file.get(), group.empty() ? "/" : group.c_str(), H5P_DEFAULT), H5Oclose,
            "cannot open '" + group + "'");
        if (H5Iget_type(object.get()) != H5I_GROUP) fail("'" + group + "' is not a group");
        return H5File::memberNames(object.get());
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        fail(e.what());
    }
}

std::size_t CheckpointFile::rows(const std::string& name) const {
    if (!has(name)) fail("lacks dataset '" + name + "'");
    const H5ErrorScope quiet;
    try {
        const auto object = H5Handle::checked(H5Oopen(h5_->file.get(), name.c_str(), H5P_DEFAULT),
                                              H5Oclose, "cannot open '" + name + "'");
        if (H5Iget_type(object.get()) != H5I_DATASET) fail("'" + name + "' is not a dataset");
        const auto space = H5Handle::checked(H5Dget_space(object.get()), H5Sclose,
                                             "cannot read the shape of '" + name + "'");
        hsize_t dims[H5S_MAX_RANK] = {};
        if (H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 1) {
            fail("dataset '" + name + "' is scalar or unreadable");
        }
        return static_cast<std::size_t>(dims[0]);
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        fail(e.what());
    }
}

template <class T>
std::vector<T> CheckpointFile::readArray(const std::string& name, std::size_t columns,
                                         std::optional<std::size_t> expectedLength) const {
    if (!has(name)) fail("lacks dataset '" + name + "'");
    const H5ErrorScope quiet;
    const std::string what = "dataset '" + name + "'";
    try {
        const auto object = H5Handle::checked(H5Oopen(h5_->file.get(), name.c_str(), H5P_DEFAULT),
                                              H5Oclose, "cannot open " + what);
        if (H5Iget_type(object.get()) != H5I_DATASET) fail("'" + name + "' is not a dataset");
        const hid_t dataset = object.get();
        const auto type =
            H5Handle::checked(H5Dget_type(dataset), H5Tclose, "cannot read the type of " + what);
        if (!H5Types::holds<T>(type.get())) {
            fail(what + " holds " + H5Types::describe(type.get()) + ", expected " +
                 H5Types::name<T>());
        }
        const auto space =
            H5Handle::checked(H5Dget_space(dataset), H5Sclose, "cannot read the shape of " + what);
        const int rank = H5Sget_simple_extent_ndims(space.get());
        hsize_t dims[H5S_MAX_RANK] = {};
        if (rank < 0 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) {
            fail("cannot read the shape of " + what + H5ErrorScope::describeCurrent());
        }
        const int expectedRank = columns == 0 ? 1 : 2;
        if (rank != expectedRank || (columns != 0 && dims[1] != columns)) {
            std::string shape;
            for (int i = 0; i < rank; ++i) {
                if (i != 0) shape += 'x';
                shape += std::to_string(dims[i]);
            }
            fail(what + " has shape " + (rank == 0 ? std::string("scalar") : shape) +
                 ", expected " + (columns == 0 ? "one dimension" : "N x 3"));
        }
        const auto length = static_cast<std::size_t>(dims[0]);
        if (expectedLength && length != *expectedLength) {
            fail(what + " has " + std::to_string(length) + (columns == 0 ? " elements" : " rows") +
                 ", expected " + std::to_string(*expectedLength));
        }
        std::vector<T> values(length * (columns == 0 ? 1 : columns));
        if (!values.empty() && H5Dread(dataset, H5Types::memoryType<T>(), H5S_ALL, H5S_ALL,
                                       H5P_DEFAULT, values.data()) < 0) {
            fail("cannot read " + what + " (truncated or corrupt?)" +
                 H5ErrorScope::describeCurrent());
        }
        return values;
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        fail(e.what());
    }
}

std::vector<double> CheckpointFile::doubles(const std::string& name,
                                            std::optional<std::size_t> expectedLength) const {
    return readArray<double>(name, 0, expectedLength);
}

std::vector<std::int64_t> CheckpointFile::int64s(const std::string& name,
                                                 std::optional<std::size_t> expectedLength) const {
    return readArray<std::int64_t>(name, 0, expectedLength);
}

std::vector<std::uint32_t> CheckpointFile::uint32s(
    const std::string& name, std::optional<std::size_t> expectedLength) const {
    return readArray<std::uint32_t>(name, 0, expectedLength);
}

std::vector<std::uint8_t> CheckpointFile::uint8s(const std::string& name,
                                                 std::optional<std::size_t> expectedLength) const {
    return readArray<std::uint8_t>(name, 0, expectedLength);
}

std::vector<Eigen::Vector3d> CheckpointFile::vectors(
    const std::string& name, std::optional<std::size_t> expectedLength) const {
    const auto flat = readArray<double>(name, 3, expectedLength);
    std::vector<Eigen::Vector3d> out(flat.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i] = Eigen::Vector3d(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
    }
    return out;
}

template <class Read>
auto CheckpointFile::readAttribute(const std::string& name, Read read) const {
    if (!hasAttribute(name)) fail("lacks attribute '" + name + "'");
    const std::string parent = CheckpointLayout::parentOf(name);
    const std::string leaf = CheckpointLayout::leafOf(name);
    const H5ErrorScope quiet;
    try {
        const auto object = H5Handle::checked(
            H5Oopen(h5_->file.get(), parent.empty() ? "/" : parent.c_str(), H5P_DEFAULT), H5Oclose,
            "cannot open '" + parent + "'");
        return read(object.get(), leaf);
    } catch (const std::runtime_error& e) {
        // H5Attributes names only the leaf; name the whole path instead.
        std::string message = e.what();
        const std::string shortName = "attribute '" + leaf + "'";
        if (const auto at = message.find(shortName); at != std::string::npos) {
            message.replace(at, shortName.size(), "attribute '" + name + "'");
        }
        fail(message);
    }
}

double CheckpointFile::doubleAttribute(const std::string& name) const {
    return readAttribute(name, [](hid_t object, const std::string& leaf) {
        return H5Attributes::readDouble(object, leaf);
    });
}

std::int64_t CheckpointFile::int64Attribute(const std::string& name) const {
    return readAttribute(name, [](hid_t object, const std::string& leaf) {
        return H5Attributes::readInt64(object, leaf);
    });
}

std::string CheckpointFile::stringAttribute(const std::string& name) const {
    return readAttribute(name, [](hid_t object, const std::string& leaf) {
        return H5Attributes::readString(object, leaf);
    });
}

}  // namespace pendular::io
