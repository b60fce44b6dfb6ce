// Scalar attributes (string, double, int64) on HDF5 groups and datasets.
// Internal to pendularIO (see H5Handle.hpp): include only from .cpp files of libsrc/io.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>

namespace pendular::io {

/// Writes and reads one scalar attribute of an open group or dataset. Strings are stored as
/// variable-length UTF-8 strings (what h5py writes for a Python str, so they read back as str);
/// fixed-length strings are accepted too when reading. Numbers are stored as little-endian
/// float64 / int64. Failures throw std::runtime_error with a message naming the attribute but
/// not the file (callers add it): missing, wrong type ("holds int64, expected double"), not
/// scalar, or HDF5 failed.
class H5Attributes {
public:
    static bool exists(hid_t object, const std::string& name);

    /// Creates the attribute; it must not exist yet.
    static void writeString(hid_t object, const std::string& name, const std::string& value);
    static void writeDouble(hid_t object, const std::string& name, double value);
    static void writeInt64(hid_t object, const std::string& name, std::int64_t value);

    static std::string readString(hid_t object, const std::string& name);
    static double readDouble(hid_t object, const std::string& name);
    static std::int64_t readInt64(hid_t object, const std::string& name);
};

}  // namespace pendular::io
