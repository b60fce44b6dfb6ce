// Scalar attributes (string, double, int64) on HDF5 groups and datasets.
#include "io/H5Attributes.hpp"

#include <stdexcept>
#include <vector>

#include "io/H5ErrorScope.hpp"
#include "io/H5Handle.hpp"
#include "io/H5Types.hpp"

namespace pendular::io {

namespace {

std::string quoted(const std::string& name) { return "attribute '" + name + "'"; }

H5Handle variableStringType() {
    auto type = H5Handle::checked(H5Tcopy(H5T_C_S1), H5Tclose, "cannot make a string type");
    if (H5Tset_size(type.get(), H5T_VARIABLE) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
        throw std::runtime_error("cannot make a string type" + H5ErrorScope::describeCurrent());
    }
    return type;
}

void writeAttribute(hid_t object, const std::string& name, hid_t fileType, hid_t memoryType,
                    const void* value) {
    const auto space =
        H5Handle::checked(H5Screate(H5S_SCALAR), H5Sclose, "cannot make a scalar dataspace");
    const auto attribute = H5Handle::checked(
        H5Acreate2(object, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
        "cannot create " + quoted(name));
    if (H5Awrite(attribute.get(), memoryType, value) < 0) {
        throw std::runtime_error("cannot write " + quoted(name) + H5ErrorScope::describeCurrent());
    }
}

/// Opens an existing scalar attribute; the caller checks its type.
H5Handle openScalar(hid_t object, const std::string& name) {
    const htri_t found = H5Aexists(object, name.c_str());
    if (found < 0) {
        throw std::runtime_error("cannot look up " + quoted(name) +
                                 H5ErrorScope::describeCurrent());
    }
    if (found == 0) throw std::runtime_error(quoted(name) + " is missing");
    auto attribute = H5Handle::checked(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose,
                                       "cannot open " + quoted(name));
    const auto space = H5Handle::checked(H5Aget_space(attribute.get()), H5Sclose,
                                         "cannot read the dataspace of " + quoted(name));
    if (H5Sget_simple_extent_npoints(space.get()) != 1) {
        throw std::runtime_error(quoted(name) + " is not a single value");
    }
    return attribute;
}

template <class T>
T readNumber(hid_t object, const std::string& name) {
    const auto attribute = openScalar(object, name);
    const auto type = H5Handle::checked(H5Aget_type(attribute.get()), H5Tclose,
                                        "cannot read the type of " + quoted(name));
    if (!H5Types::holds<T>(type.get())) {
        throw std::runtime_error(quoted(name) + " holds " + H5Types::describe(type.get()) +
                                 ", expected " + H5Types::name<T>());
    }
    T value{};
    if (H5Aread(attribute.get(), H5Types::memoryType<T>(), &value) < 0) {
        throw std::runtime_error("cannot read " + quoted(name) + H5ErrorScope::describeCurrent());
    }
    return value;
}

}  // namespace

bool H5Attributes::exists(hid_t object, const std::string& name) {
    const htri_t found = H5Aexists(object, name.c_str());
    if (found < 0) {
        throw std::runtime_error("cannot look up " + quoted(name) +
                                 H5ErrorScope::describeCurrent());
    }
    return found > 0;
}

void H5Attributes::writeString(hid_t object, const std::string& name, const std::string& value) {
    const auto type = variableStringType();
    const char* text = value.c_str();
    writeAttribute(object, name, type.get(), type.get(), &text);
}

void H5Attributes::writeDouble(hid_t object, const std::string& name, double value) {
    writeAttribute(object, name, H5Types::fileType<double>(), H5Types::memoryType<double>(),
                   &value);
}

void H5Attributes::writeInt64(hid_t object, const std::string& name, std::int64_t value) {
    writeAttribute(object, name, H5Types::fileType<std::int64_t>(),
                   H5Types::memoryType<std::int64_t>(), &value);
}

std::string H5Attributes::readString(hid_t object, const std::string& name) {
    const auto attribute = openScalar(object, name);
    const auto stored = H5Handle::checked(H5Aget_type(attribute.get()), H5Tclose,
                                          "cannot read the type of " + quoted(name));
    if (!H5Types::isString(stored.get())) {
        throw std::runtime_error(quoted(name) + " holds " + H5Types::describe(stored.get()) +
                                 ", expected a string");
    }
    auto memory = H5Handle::checked(H5Tcopy(H5T_C_S1), H5Tclose, "cannot make a string type");
    H5Tset_cset(memory.get(), H5Tget_cset(stored.get()));
    const htri_t variable = H5Tis_variable_str(stored.get());
    if (variable < 0) {
        throw std::runtime_error("cannot read the type of " + quoted(name) +
                                 H5ErrorScope::describeCurrent());
    }
    if (variable > 0) {
        H5Tset_size(memory.get(), H5T_VARIABLE);
        char* text = nullptr;
        if (H5Aread(attribute.get(), memory.get(), &text) < 0) {
            throw std::runtime_error("cannot read " + quoted(name) +
                                     H5ErrorScope::describeCurrent());
        }
        std::string value = text != nullptr ? std::string(text) : std::string();
        H5free_memory(text);
        return value;
    }
    const std::size_t size = H5Tget_size(stored.get());
    H5Tset_size(memory.get(), size);
    std::vector<char> buffer(size + 1, '\0');
    if (H5Aread(attribute.get(), memory.get(), buffer.data()) < 0) {
        throw std::runtime_error("cannot read " + quoted(name) + H5ErrorScope::describeCurrent());
    }
    return std::string(buffer.data());  // stops at the first NUL of a padded string
}

double H5Attributes::readDouble(hid_t object, const std::string& name) {
    return readNumber<double>(object, name);
}

std::int64_t H5Attributes::readInt64(hid_t object, const std::string& name) {
    return readNumber<std::int64_t>(object, name);
}

}  // namespace pendular::io
