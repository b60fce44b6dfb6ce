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
    /// ...)", or "" if the stack is empty. When a system call failed it starts with the
    /// system's reason: ": No space left on device (HDF5: unable to create file: file write
    /// failed)" (the driver's dump of buffers and offsets is left out). Call right after the
    /// failing HDF5 call.
    static std::string describeCurrent();

    /// For applications (io::runGuarded calls it first): HDF5 neither prints errors (pendular
    /// reports them) nor runs its exit-time cleanup for the rest of the process. The cleanup is
    /// not needed (every file pendular opens is closed by its handle's destructor before main
    /// returns) and is harmful after a write failed on a full disk: HDF5 1.10 then crashes in
    /// it (SIGSEGV in H5F__close_cb, exit status 139, after pendular's message), or, after a
    /// failed file creation, prints "HDF5: infinite loop closing library". Must come before any
    /// other HDF5 call to keep the cleanup from being registered; later it only silences.
    static void quietProcess();

private:
    H5E_auto2_t previousFunction_ = nullptr;
    void* previousData_ = nullptr;
    bool saved_ = false;
};

}  // namespace pendular::io
