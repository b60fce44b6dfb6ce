// Owning wrapper of an HDF5 identifier.
#include "io/H5Handle.hpp"

#include <stdexcept>
#include <utility>

#include "io/H5ErrorScope.hpp"

namespace pendular::io {

H5Handle::H5Handle(H5Handle&& other) noexcept
    : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}

H5Handle& H5Handle::operator=(H5Handle&& other) noexcept {
    if (this != &other) {
        reset();
        id_ = std::exchange(other.id_, H5I_INVALID_HID);
        closer_ = other.closer_;
    }
    return *this;
}

H5Handle H5Handle::checked(hid_t id, Closer closer, const std::string& what) {
    if (id < 0) throw std::runtime_error(what + H5ErrorScope::describeCurrent());
    return H5Handle(id, closer);
}

void H5Handle::close(const std::string& what) {
    if (id_ < 0) return;
    const hid_t id = std::exchange(id_, H5I_INVALID_HID);
    if (closer_ != nullptr && closer_(id) < 0) {
        throw std::runtime_error(what + H5ErrorScope::describeCurrent());
    }
}

void H5Handle::reset() noexcept {
    if (id_ < 0) return;
    const hid_t id = std::exchange(id_, H5I_INVALID_HID);
    if (closer_ != nullptr) closer_(id);
}

}  // namespace pendular::io
