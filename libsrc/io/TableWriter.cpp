// A table of named numeric and text columns, written whole as CSV and HDF5, atomically.
#include "io/TableWriter.hpp"

#include <hdf5.h>

#include <cmath>
#include <stdexcept>

#include "io/AtomicFile.hpp"
#include "io/H5ErrorScope.hpp"
#include "io/H5Handle.hpp"
#include "io/NumberText.hpp"

namespace pendular::io {

namespace {

std::string number(double v) { return std::isnan(v) ? "nan" : exactText(v); }

}  // namespace

TableWriter::TableWriter(std::vector<Column> columns) : columns_(std::move(columns)) {}

void TableWriter::addRow(std::vector<Cell> row) {
    if (row.size() != columns_.size())
        throw std::invalid_argument("TableWriter: row of " + std::to_string(row.size()) +
                                    " cells for " + std::to_string(columns_.size()) + " columns");
    for (std::size_t c = 0; c < row.size(); ++c) {
        const bool isNumber = std::holds_alternative<double>(row[c]);
        if (isNumber != (columns_[c].kind == Kind::number))
            throw std::invalid_argument("TableWriter: cell of the wrong kind in column " +
                                        columns_[c].name);
    }
    rows_.push_back(std::move(row));
}

std::string TableWriter::csvText(const std::string& text) {
    std::string out = text;
    for (char& ch : out) {
        if (ch == ',') ch = ';';
        if (ch == '\n' || ch == '\r') ch = ' ';
    }
    return out;
}

void TableWriter::writeCsv(const std::filesystem::path& path) const {
    std::string text;
    for (std::size_t c = 0; c < columns_.size(); ++c) text += (c ? "," : "") + columns_[c].name;
    text += '\n';
    for (const auto& row : rows_) {
        for (std::size_t c = 0; c < row.size(); ++c) {
            if (c) text += ',';
            if (const auto* v = std::get_if<double>(&row[c]))
                text += number(*v);
            else
                text += csvText(std::get<std::string>(row[c]));
        }
        text += '\n';
    }
    AtomicFile::write(path, text);
}

void TableWriter::writeH5(const std::filesystem::path& path) const {
    const H5ErrorScope quiet;
    AtomicFile::replace(path, [this](const std::filesystem::path& tmp) {
        const std::string where = "cannot write " + tmp.string();
        const auto fcpl = H5Handle::checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, where);
        if (H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED) <
            0)
            throw std::runtime_error(where + H5ErrorScope::describeCurrent());
        auto file = H5Handle::checked(
            H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), H5Fclose, where);
        const hsize_t n = rows_.size();
        const auto space = H5Handle::checked(H5Screate_simple(1, &n, nullptr), H5Sclose, where);
        for (std::size_t c = 0; c < columns_.size(); ++c) {
            const std::string& name = columns_[c].name;
            if (columns_[c].kind == Kind::number) {
                std::vector<double> values(rows_.size());
                for (std::size_t r = 0; r < rows_.size(); ++r)
                    values[r] = std::get<double>(rows_[r][c]);
                const auto set = H5Handle::checked(
                    H5Dcreate2(file.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT),
                    H5Dclose, where + ": dataset " + name);
                if (!values.empty() && H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
                                                H5P_DEFAULT, values.data()) < 0)
                    throw std::runtime_error(where + ": dataset " + name +
                                             H5ErrorScope::describeCurrent());
            } else {
                std::size_t width = 1;
                for (const auto& row : rows_)
                    width = std::max(width, std::get<std::string>(row[c]).size());
                std::vector<char> values(rows_.size() * width, '\0');
                for (std::size_t r = 0; r < rows_.size(); ++r) {
                    const auto& s = std::get<std::string>(rows_[r][c]);
                    std::copy(s.begin(), s.end(),
                              values.begin() + static_cast<std::ptrdiff_t>(r * width));
                }
                const auto type = H5Handle::checked(H5Tcopy(H5T_C_S1), H5Tclose, where);
                if (H5Tset_size(type.get(), width) < 0 ||
                    H5Tset_strpad(type.get(), H5T_STR_NULLPAD) < 0 ||
                    H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
                    throw std::runtime_error(where + H5ErrorScope::describeCurrent());
                const auto set =
                    H5Handle::checked(H5Dcreate2(file.get(), name.c_str(), type.get(), space.get(),
                                                 H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                      H5Dclose, where + ": dataset " + name);
                if (!values.empty() && H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL,
                                                H5P_DEFAULT, values.data()) < 0)
                    throw std::runtime_error(where + ": dataset " + name +
                                             H5ErrorScope::describeCurrent());
            }
        }
        file.close(where);
    });
}

}  // namespace pendular::io
