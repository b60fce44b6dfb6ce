// Opening existing HDF5 files with clear errors, and listing a group's members in order.
#include "io/H5File.hpp"

#include <stdexcept>
#include <system_error>
#include <utility>

#include "io/H5ErrorScope.hpp"
#include "io/InputError.hpp"

namespace pendular::io {

H5Handle H5File::openExisting(const std::filesystem::path& path, unsigned flags,
                              const std::string& kind) {
    const std::string named = kind + " '" + path.string() + "'";
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) throw InputError(named + " does not exist");
    if (!std::filesystem::is_regular_file(status)) {
        throw InputError(named + " is not a regular file");
    }
    const htri_t isHdf5 = H5Fis_hdf5(path.c_str());
    if (isHdf5 == 0) throw InputError(named + " is not an HDF5 file");
    if (isHdf5 < 0) {
        throw InputError("cannot read " + named + H5ErrorScope::describeCurrent());
    }
    const hid_t file = H5Fopen(path.c_str(), flags, H5P_DEFAULT);
    if (file < 0) {
        throw InputError("cannot open " + named +
                         " (truncated, corrupt or in use by another process?)" +
                         H5ErrorScope::describeCurrent());
    }
    return H5Handle(file, H5Fclose);
}

std::vector<std::string> H5File::memberNames(hid_t group) {
    H5_index_t index = H5_INDEX_NAME;
    // A file id stands for its root group in most calls, but not in H5Gget_create_plist.
    const H5Handle self(H5Oopen(group, ".", H5P_DEFAULT), H5Oclose);
    const hid_t gcpl = self.valid() ? H5Gget_create_plist(self.get()) : H5I_INVALID_HID;
    if (gcpl >= 0) {
        const H5Handle owned(gcpl, H5Pclose);
        unsigned orderFlags = 0;
        if (H5Pget_link_creation_order(gcpl, &orderFlags) >= 0 &&
            (orderFlags & H5P_CRT_ORDER_TRACKED) != 0) {
            index = H5_INDEX_CRT_ORDER;
        }
    }
    H5G_info_t info{};
    if (H5Gget_info(group, &info) < 0) {
        throw std::runtime_error("cannot list a group" + H5ErrorScope::describeCurrent());
    }
    std::vector<std::string> names;
    names.reserve(info.nlinks);
    for (hsize_t n = 0; n < info.nlinks; ++n) {
        const ssize_t length =
            H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, n, nullptr, 0, H5P_DEFAULT);
        if (length < 0) {
            throw std::runtime_error("cannot list a group" + H5ErrorScope::describeCurrent());
        }
        std::string name(static_cast<std::size_t>(length) + 1, '\0');
        H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, n, name.data(), name.size(),
                           H5P_DEFAULT);
        name.resize(static_cast<std::size_t>(length));
        names.push_back(std::move(name));
    }
    return names;
}

bool H5File::linkExists(hid_t location, const std::string& path) {
    std::size_t end = 0;
    do {
        end = path.find('/', end + 1);
        const std::string prefix = path.substr(0, end);
        const htri_t found = H5Lexists(location, prefix.c_str(), H5P_DEFAULT);
        if (found < 0) {
            throw std::runtime_error("cannot look up '" + prefix + "'" +
                                     H5ErrorScope::describeCurrent());
        }
        if (found == 0) return false;
    } while (end != std::string::npos);
    return true;
}

}  // namespace pendular::io
