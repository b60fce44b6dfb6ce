// Writes a run's full state to checkpoint/state.h5, replacing the previous checkpoint atomically.
#include "io/CheckpointWriter.hpp"

#include <hdf5.h>

#include <stdexcept>
#include <system_error>
#include <utility>

#include "io/AtomicFile.hpp"
#include "io/CheckpointLayout.hpp"
#include "io/H5Attributes.hpp"
#include "io/H5ErrorScope.hpp"
#include "io/H5Handle.hpp"
#include "io/H5Types.hpp"
#include "io/OutputFile.hpp"

namespace pendular::io {

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double),
              "putVectors writes std::vector<Eigen::Vector3d> as one contiguous N x 3 block");

struct CheckpointWriter::Handles {
    H5Handle file;
    H5Handle groupCreation;  // property list: groups track creation order, like the root

    /// Opens the object at path (the root for ""), creating missing groups on the way. Every
    /// component must be a group, except that the last may be a dataset if allowDataset.
    H5Handle openParent(const std::string& path, bool allowDataset, const std::string& forName) {
        if (path.empty()) {
            return H5Handle::checked(H5Oopen(file.get(), "/", H5P_DEFAULT), H5Oclose,
                                     "cannot open the root group");
        }
        const auto parts = CheckpointLayout::split(path);
        H5Handle object;
        std::string prefix;
        for (std::size_t i = 0; i < parts.size(); ++i) {
            prefix += (i == 0 ? "" : "/") + parts[i];
            const htri_t found = H5Lexists(file.get(), prefix.c_str(), H5P_DEFAULT);
            if (found < 0) {
                throw std::runtime_error("cannot look up '" + prefix + "'" +
                                         H5ErrorScope::describeCurrent());
            }
            if (found == 0) {
                object = H5Handle::checked(H5Gcreate2(file.get(), prefix.c_str(), H5P_DEFAULT,
                                                      groupCreation.get(), H5P_DEFAULT),
                                           H5Oclose, "cannot create group '" + prefix + "'");
                continue;
            }
            object = H5Handle::checked(H5Oopen(file.get(), prefix.c_str(), H5P_DEFAULT), H5Oclose,
                                       "cannot open '" + prefix + "'");
            const H5I_type_t type = H5Iget_type(object.get());
            const bool last = i + 1 == parts.size();
            if (type != H5I_GROUP && !(last && allowDataset && type == H5I_DATASET)) {
                throw std::invalid_argument("checkpoint: '" + prefix +
                                            "' is not a group, so it cannot hold '" + forName +
                                            "'");
            }
        }
        return object;
    }
};

CheckpointWriter::CheckpointWriter(const std::filesystem::path& path)
    : path_(path),
      tmpPath_(CheckpointLayout::temporaryPath(path)),
      h5_(std::make_unique<Handles>()) {
    const H5ErrorScope quiet;
    OutputFile::createParentDirectories(path_);
    const std::string where = "CheckpointWriter: cannot create " + tmpPath_.string();
    try {
        const auto fcpl = H5Handle::checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, where);
        h5_->groupCreation = H5Handle::checked(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, where);
        const unsigned order = H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED;
        // Report every object still open at close time instead of closing the file late.
        const auto fapl = H5Handle::checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, where);
        if (H5Pset_link_creation_order(fcpl.get(), order) < 0 ||
            H5Pset_link_creation_order(h5_->groupCreation.get(), order) < 0 ||
            H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI) < 0) {
            throw std::runtime_error(where + H5ErrorScope::describeCurrent());
        }
        // Owned from before H5Fcreate, which makes the file and may then fail on a full disk,
        // leaving a 0-byte state.h5.tmp; unless something other than a file (an earlier run's
        // temporary, which H5F_ACC_TRUNC replaces anyway) is in the way: that is not ours.
        std::error_code ec;
        const auto existing = std::filesystem::symlink_status(tmpPath_, ec).type();
        ownsTemporary_ = existing == std::filesystem::file_type::not_found ||
                         existing == std::filesystem::file_type::regular;
        h5_->file = H5Handle::checked(
            H5Fcreate(tmpPath_.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose, where);
        const auto root = h5_->openParent("", false, "");
        H5Attributes::writeString(root.get(), CheckpointLayout::formatAttribute,
                                  CheckpointLayout::formatName);
        H5Attributes::writeInt64(root.get(), CheckpointLayout::versionAttribute,
                                 CheckpointLayout::formatVersion);
    } catch (...) {
        discard();
        throw;
    }
}

CheckpointWriter::~CheckpointWriter() {
    if (h5_) discard();
}

CheckpointWriter::CheckpointWriter(CheckpointWriter&& other) noexcept
    : path_(std::move(other.path_)),
      tmpPath_(std::move(other.tmpPath_)),
      h5_(std::move(other.h5_)),
      committed_(other.committed_),
      ownsTemporary_(std::exchange(other.ownsTemporary_, false)) {}

CheckpointWriter& CheckpointWriter::operator=(CheckpointWriter&& other) noexcept {
    if (this != &other) {
        if (h5_) discard();
        path_ = std::move(other.path_);
        tmpPath_ = std::move(other.tmpPath_);
        h5_ = std::move(other.h5_);
        committed_ = other.committed_;
        ownsTemporary_ = std::exchange(other.ownsTemporary_, false);
    }
    return *this;
}

void CheckpointWriter::discard() noexcept {
    {
        const H5ErrorScope quiet;
        h5_.reset();
    }
    if (ownsTemporary_) {
        std::error_code ignored;
        std::filesystem::remove(tmpPath_, ignored);
        ownsTemporary_ = false;
    }
}

void CheckpointWriter::checkOpen(const std::string& name) const {
    if (!h5_ || committed_) {
        throw std::logic_error("CheckpointWriter " + path_.string() + ": '" + name +
                               "': the checkpoint is already committed");
    }
}

template <class T>
void CheckpointWriter::putArray(const std::string& name, const T* data, std::size_t rows,
                                std::size_t columns) {
    checkOpen(name);
    const H5ErrorScope quiet;
    const std::string leaf = CheckpointLayout::leafOf(name);
    const auto parent = h5_->openParent(CheckpointLayout::parentOf(name), false, name);
    const htri_t found = H5Lexists(parent.get(), leaf.c_str(), H5P_DEFAULT);
    if (found != 0) {
        if (found > 0) {
            throw std::invalid_argument("CheckpointWriter " + path_.string() + ": '" + name +
                                        "' is written twice");
        }
        throw std::runtime_error("CheckpointWriter: cannot look up '" + name + "'" +
                                 H5ErrorScope::describeCurrent());
    }
    const std::string where =
        "CheckpointWriter: cannot write '" + name + "' to " + tmpPath_.string();
    const hsize_t dims[2] = {rows, columns};
    const auto space =
        H5Handle::checked(H5Screate_simple(columns == 0 ? 1 : 2, dims, nullptr), H5Sclose, where);
    const auto dataset =
        H5Handle::checked(H5Dcreate2(parent.get(), leaf.c_str(), H5Types::fileType<T>(),
                                     space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                          H5Dclose, where);
    if (rows > 0 && H5Dwrite(dataset.get(), H5Types::memoryType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                             data) < 0) {
        throw std::runtime_error(where + H5ErrorScope::describeCurrent());
    }
}

void CheckpointWriter::putDoubles(const std::string& name, std::span<const double> values) {
    putArray(name, values.data(), values.size(), 0);
}

void CheckpointWriter::putInt64s(const std::string& name, std::span<const std::int64_t> values) {
    putArray(name, values.data(), values.size(), 0);
}

void CheckpointWriter::putUInt32s(const std::string& name, std::span<const std::uint32_t> values) {
    putArray(name, values.data(), values.size(), 0);
}

void CheckpointWriter::putUInt8s(const std::string& name, std::span<const std::uint8_t> values) {
    putArray(name, values.data(), values.size(), 0);
}

void CheckpointWriter::putVectors(const std::string& name,
                                  const std::vector<Eigen::Vector3d>& values) {
    putArray(name, values.empty() ? nullptr : values.front().data(), values.size(), 3);
}

template <class Write>
void CheckpointWriter::putAttribute(const std::string& name, Write write) {
    checkOpen(name);
    const H5ErrorScope quiet;
    const std::string leaf = CheckpointLayout::leafOf(name);
    const std::string parentPath = CheckpointLayout::parentOf(name);
    if (parentPath.empty() &&
        (leaf == CheckpointLayout::formatAttribute || leaf == CheckpointLayout::versionAttribute)) {
        throw std::invalid_argument("CheckpointWriter " + path_.string() + ": attribute '" + name +
                                    "' is reserved for the format stamp");
    }
    const auto parent = h5_->openParent(parentPath, true, name);
    if (H5Attributes::exists(parent.get(), leaf)) {
        throw std::invalid_argument("CheckpointWriter " + path_.string() + ": attribute '" + name +
                                    "' is written twice");
    }
    try {
        write(parent.get(), leaf);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error("CheckpointWriter " + tmpPath_.string() + ": '" + name +
                                 "': " + e.what());
    }
}

void CheckpointWriter::putDoubleAttribute(const std::string& name, double value) {
    putAttribute(name, [value](hid_t object, const std::string& leaf) {
        H5Attributes::writeDouble(object, leaf, value);
    });
}

void CheckpointWriter::putInt64Attribute(const std::string& name, std::int64_t value) {
    putAttribute(name, [value](hid_t object, const std::string& leaf) {
        H5Attributes::writeInt64(object, leaf, value);
    });
}

void CheckpointWriter::putStringAttribute(const std::string& name, const std::string& value) {
    putAttribute(name, [&value](hid_t object, const std::string& leaf) {
        H5Attributes::writeString(object, leaf, value);
    });
}

void CheckpointWriter::commit() {
    checkOpen("commit");
    try {
        {
            const H5ErrorScope quiet;
            const std::string where = "CheckpointWriter: cannot finish " + tmpPath_.string();
            if (H5Fflush(h5_->file.get(), H5F_SCOPE_GLOBAL) < 0) {
                throw std::runtime_error(where + H5ErrorScope::describeCurrent());
            }
            h5_->groupCreation.reset();
            h5_->file.close(where);
        }
        try {
            AtomicFile::commit(tmpPath_, path_);
        } catch (const std::runtime_error& e) {
            throw std::runtime_error(std::string("CheckpointWriter: ") + e.what());
        }
    } catch (...) {
        discard();
        throw;
    }
    committed_ = true;
    ownsTemporary_ = false;
    h5_.reset();
}

}  // namespace pendular::io
