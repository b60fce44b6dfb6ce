// HDF5 datatypes of the stored element types, and their names for messages.
#include "io/H5Types.hpp"

namespace pendular::io {

bool H5Types::isFloat(hid_t storedType, std::size_t bytes) {
    return H5Tget_class(storedType) == H5T_FLOAT && H5Tget_size(storedType) == bytes;
}

bool H5Types::isInteger(hid_t storedType, std::size_t bytes, bool isSigned) {
    return H5Tget_class(storedType) == H5T_INTEGER && H5Tget_size(storedType) == bytes &&
           H5Tget_sign(storedType) == (isSigned ? H5T_SGN_2 : H5T_SGN_NONE);
}

bool H5Types::isString(hid_t storedType) { return H5Tget_class(storedType) == H5T_STRING; }

std::string H5Types::describe(hid_t storedType) {
    const std::string bits = std::to_string(8 * H5Tget_size(storedType));
    switch (H5Tget_class(storedType)) {
        case H5T_FLOAT:
            return bits == "64" ? "double" : "float" + bits;
        case H5T_INTEGER:
            return (H5Tget_sign(storedType) == H5T_SGN_NONE ? "uint" : "int") + bits;
        case H5T_STRING:
            return "string";
        case H5T_COMPOUND:
            return "compound";
        case H5T_ENUM:
            return "enum";
        case H5T_ARRAY:
            return "array";
        case H5T_VLEN:
            return "variable-length sequence";
        default:
            return "an unsupported type";
    }
}

}  // namespace pendular::io
