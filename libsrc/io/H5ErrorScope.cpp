// Silences HDF5's own error printing and condenses its error stack into a message.
#include "io/H5ErrorScope.hpp"

#include <string>
#include <vector>

namespace pendular::io {

H5ErrorScope::H5ErrorScope() {
    saved_ = H5Eget_auto2(H5E_DEFAULT, &previousFunction_, &previousData_) >= 0;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

H5ErrorScope::~H5ErrorScope() {
    if (saved_) H5Eset_auto2(H5E_DEFAULT, previousFunction_, previousData_);
}

namespace {

herr_t collectDescription(unsigned /*n*/, const H5E_error2_t* error, void* clientData) {
    auto* out = static_cast<std::vector<std::string>*>(clientData);
    if (error != nullptr && error->desc != nullptr && error->desc[0] != '\0') {
        out->emplace_back(error->desc);
    }
    return 0;
}

// HDF5's file drivers describe a failed system call as "file write failed: time = ...,
// filename = '...', file descriptor = 3, errno = 28, error message = 'No space left on device',
// buf = ..., offset = 0": the system's reason, and a first part worth showing.
std::string systemReason(const std::string& description) {
    const std::string key = "error message = '";
    const auto at = description.find(key);
    if (at == std::string::npos || description.find("errno = ") == std::string::npos) return "";
    const auto end = description.find('\'', at + key.size());
    if (end == std::string::npos) return "";
    return description.substr(at + key.size(), end - at - key.size());
}

std::string withoutDetails(const std::string& description) {
    for (const char* cut : {": time = ", ", time = "}) {
        if (const auto at = description.find(cut); at != std::string::npos) {
            return description.substr(0, at);
        }
    }
    return description;
}

}  // namespace

std::string H5ErrorScope::describeCurrent() {
    std::vector<std::string> descriptions;  // innermost (where the error arose) first
    if (H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collectDescription, &descriptions) < 0 ||
        descriptions.empty()) {
        return "";
    }
    std::string reason;
    for (const auto& d : descriptions) {
        reason = systemReason(d);
        if (!reason.empty()) break;
    }
    const std::string inner = withoutDetails(descriptions.front());
    std::string text = descriptions.back();
    if (descriptions.size() > 1 && inner != text) text += ": " + inner;
    return (reason.empty() ? "" : ": " + reason) + " (HDF5: " + text + ")";
}

void H5ErrorScope::quietProcess() {
    H5dont_atexit();  // fails harmlessly if the library is already initialised
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

}  // namespace pendular::io
