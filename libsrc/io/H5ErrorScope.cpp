// Silences HDF5's own error printing and condenses its error stack into a message.
#include "io/H5ErrorScope.hpp"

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

}  // namespace

std::string H5ErrorScope::describeCurrent() {
    std::vector<std::string> descriptions;  // innermost (where the error arose) first
    if (H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collectDescription, &descriptions) < 0 ||
        descriptions.empty()) {
        return "";
    }
    std::string text = descriptions.back();
    if (descriptions.size() > 1 && descriptions.front() != descriptions.back()) {
        text += ": " + descriptions.front();
    }
    return " (HDF5: " + text + ")";
}

}  // namespace pendular::io
