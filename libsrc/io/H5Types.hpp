// HDF5 datatypes of the element types pendular stores, and their names for messages.
// Internal to pendularIO (see H5Handle.hpp): include only from .cpp files of libsrc/io.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <type_traits>

namespace pendular::io {

/// Maps the stored element types (double, std::int64_t, std::uint32_t, std::uint8_t) to their
/// HDF5 file types (little-endian IEEE / two's complement, the same on every machine we run on,
/// so values round-trip bit for bit) and memory types, and checks what a file holds: a reader
/// accepts a dataset or attribute only if its class, size and signedness are exactly the
/// requested type's, so an int64 is never silently read as a double.
class H5Types {
public:
    template <class T>
    static hid_t fileType() {
        if constexpr (std::is_same_v<T, double>) return H5T_IEEE_F64LE;
        if constexpr (std::is_same_v<T, std::int64_t>) return H5T_STD_I64LE;
        if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_STD_U32LE;
        if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_STD_U8LE;
    }

    template <class T>
    static hid_t memoryType() {
        if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
        if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
        if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
        if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
    }

    /// Our name of T: "double", "int64", "uint32", "uint8".
    template <class T>
    static const char* name() {
        if constexpr (std::is_same_v<T, double>) return "double";
        if constexpr (std::is_same_v<T, std::int64_t>) return "int64";
        if constexpr (std::is_same_v<T, std::uint32_t>) return "uint32";
        if constexpr (std::is_same_v<T, std::uint8_t>) return "uint8";
    }

    /// True if the stored type is exactly T's kind (class, size, sign).
    template <class T>
    static bool holds(hid_t storedType) {
        if constexpr (std::is_same_v<T, double>) return isFloat(storedType, 8);
        if constexpr (std::is_same_v<T, std::int64_t>) return isInteger(storedType, 8, true);
        if constexpr (std::is_same_v<T, std::uint32_t>) return isInteger(storedType, 4, false);
        if constexpr (std::is_same_v<T, std::uint8_t>) return isInteger(storedType, 1, false);
    }

    /// A short description of a stored type for messages: "double", "int64", "uint8", "float32",
    /// "string", "compound", ...
    static std::string describe(hid_t storedType);

    static bool isFloat(hid_t storedType, std::size_t bytes);
    static bool isInteger(hid_t storedType, std::size_t bytes, bool isSigned);
    static bool isString(hid_t storedType);
};

}  // namespace pendular::io
