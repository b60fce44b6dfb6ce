// Silences HDF5's own error printing while pendular reports HDF5 failures itself.
// Internal to pendularIO (see H5Handle.hpp): include only from .cpp files of libsrc/io.
#pragma once

#include <hdf5.h>

#include <string>

namespace pendular::io {

/// While alive, HDF5 does not print its error stack to stderr (H5Eset_auto2 with no handler),
/// so a user sees only the one message pendular throws; the previous setting is restored on
/// destruction. Every public entry point of the HDF5-based classes opens one, before any HDF5
/// handle, so that handles are closed while it is still in force.
class H5ErrorScope {
public:
    H5ErrorScope();
    ~H5ErrorScope();
    H5ErrorScope(const H5ErrorScope&) = delete;
    H5ErrorScope& operator=(const H5ErrorScope&) = delete;

    /// The current HDF5 error stack condensed for a message: " (HDF5: <outermost description>:
    /// <innermost description>)", e.g. " (HDF5: unable to open file: truncated file: eof = 1024
    /// ...)", or "" if the stack is empty. Call right after the failing HDF5 call.
    static std::string describeCurrent();

private:
    H5E_auto2_t previousFunction_ = nullptr;
    void* previousData_ = nullptr;
    bool saved_ = false;
};

}  // namespace pendular::io
