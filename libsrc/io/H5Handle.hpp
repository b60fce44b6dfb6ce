// Owning wrapper of an HDF5 identifier (file, group, dataset, dataspace, type, property list).
// Internal to pendularIO: HDF5's headers are a private dependency, so include this header only
// from .cpp files of libsrc/io.
#pragma once

#include <hdf5.h>

#include <string>

namespace pendular::io {

/// Owns one HDF5 identifier and closes it with the matching H5?close function on destruction,
/// so no handle leaks when an exception leaves a function half-way. Move-only. An empty handle
/// holds H5I_INVALID_HID.
class H5Handle {
public:
    using Closer = herr_t (*)(hid_t);

    H5Handle() = default;
    /// Takes ownership of id (which may be invalid: then nothing is closed).
    H5Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    ~H5Handle() { reset(); }

    H5Handle(H5Handle&& other) noexcept;
    H5Handle& operator=(H5Handle&& other) noexcept;
    H5Handle(const H5Handle&) = delete;
    H5Handle& operator=(const H5Handle&) = delete;

    /// Takes ownership of id, throwing std::runtime_error("<what>: <HDF5's message>") if the
    /// HDF5 call that produced it failed (id < 0).
    static H5Handle checked(hid_t id, Closer closer, const std::string& what);

    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }

    /// Closes the identifier now; throws std::runtime_error if HDF5 reports a failure (an
    /// H5Fclose that fails may mean data did not reach the file).
    void close(const std::string& what);

    /// Closes the identifier, ignoring failures (for destructors and unwinding).
    void reset() noexcept;

private:
    hid_t id_ = H5I_INVALID_HID;
    Closer closer_ = nullptr;
};

}  // namespace pendular::io
