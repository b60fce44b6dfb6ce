// Opening existing HDF5 files with clear errors, and listing a group's members in order.
// Internal to pendularIO (see H5Handle.hpp): include only from .cpp files of libsrc/io.
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/H5Handle.hpp"

namespace pendular::io {

/// File-level helpers shared by the HDF5 readers and writers.
class H5File {
public:
    /// Opens an existing file with H5F_ACC_RDONLY or H5F_ACC_RDWR. Every way it can fail is an
    /// InputError naming the file as "<kind> '<path>'" (kind e.g. "checkpoint", "series file")
    /// and what is wrong: it does not exist, is not a regular file, is not HDF5 (H5Fis_hdf5),
    /// or HDF5 cannot open it (truncated, corrupt, locked by another process), with HDF5's
    /// reason appended. Call inside an H5ErrorScope.
    static H5Handle openExisting(const std::filesystem::path& path, unsigned flags,
                                 const std::string& kind);

    /// Names of the direct members of a group, in creation order if the group tracks it (our
    /// writers turn tracking on), else in name order.
    static std::vector<std::string> memberNames(hid_t group);

    /// True if every component of a relative path "a/b/c" (already validated) exists below
    /// location; false as soon as one is missing (H5Lexists alone fails on a missing parent).
    static bool linkExists(hid_t location, const std::string& path);
};

}  // namespace pendular::io
