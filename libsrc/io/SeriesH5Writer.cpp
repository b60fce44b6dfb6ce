// HDF5 time-series writer (postProcessing/series.h5).
#include "io/SeriesH5Writer.hpp"

#include <hdf5.h>

#include <set>
#include <stdexcept>
#include <utility>

#include "io/H5Attributes.hpp"
#include "io/H5ErrorScope.hpp"
#include "io/H5File.hpp"
#include "io/H5Handle.hpp"
#include "io/H5Types.hpp"
#include "io/InputError.hpp"
#include "io/OutputFile.hpp"

namespace pendular::io {

namespace {

// Rows per chunk: 4 KiB of doubles, small enough for short runs, few chunks for long ones.
constexpr hsize_t chunkRows = 512;

std::string joinNames(const std::vector<SeriesH5Writer::Column>& columns) {
    std::string out;
    for (const auto& c : columns) out += (out.empty() ? "" : ",") + c.name;
    return out;
}

std::string hdf5Failure(const std::string& what) { return what + H5ErrorScope::describeCurrent(); }

}  // namespace

struct SeriesH5Writer::Handles {
    // Destroyed in reverse order: datasets before the file.
    H5Handle file;
    std::vector<H5Handle> datasets;
    H5Handle oneValue;  // memory dataspace of a single double
};

void SeriesH5Writer::checkColumns(const std::filesystem::path& path,
                                  const std::vector<Column>& columns) {
    if (columns.empty()) {
        throw std::invalid_argument("SeriesH5Writer " + path.string() + ": no columns");
    }
    std::set<std::string> seen;
    for (const auto& column : columns) {
        if (column.name.empty() || column.name == "." ||
            column.name.find('/') != std::string::npos) {
            throw std::invalid_argument("SeriesH5Writer " + path.string() + ": column name '" +
                                        column.name + "' is empty, '.' or contains '/'");
        }
        if (!seen.insert(column.name).second) {
            throw std::invalid_argument("SeriesH5Writer " + path.string() + ": column '" +
                                        column.name + "' appears twice");
        }
    }
}

SeriesH5Writer::SeriesH5Writer(std::filesystem::path path, std::vector<Column> columns,
                               std::unique_ptr<Handles> handles, std::size_t rows)
    : path_(std::move(path)), columns_(std::move(columns)), h5_(std::move(handles)), rows_(rows) {}

SeriesH5Writer::SeriesH5Writer(const std::filesystem::path& path, std::vector<Column> columns)
    : path_(path), columns_(std::move(columns)), h5_(std::make_unique<Handles>()) {
    checkColumns(path_, columns_);
    const H5ErrorScope quiet;
    OutputFile::createParentDirectories(path_);

    const std::string where = "cannot create " + path_.string();
    const auto fcpl = H5Handle::checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, where);
    if (H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED) < 0) {
        throw std::runtime_error(hdf5Failure(where));
    }
    h5_->file = H5Handle::checked(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT),
                                  H5Fclose, where);

    const hsize_t initial = 0;
    const hsize_t unlimited = H5S_UNLIMITED;
    const auto space =
        H5Handle::checked(H5Screate_simple(1, &initial, &unlimited), H5Sclose, where);
    const auto dcpl = H5Handle::checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, where);
    if (H5Pset_chunk(dcpl.get(), 1, &chunkRows) < 0) throw std::runtime_error(hdf5Failure(where));
    for (const auto& column : columns_) {
        auto dataset = H5Handle::checked(
            H5Dcreate2(h5_->file.get(), column.name.c_str(), H5Types::fileType<double>(),
                       space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            H5Dclose, where + ": column '" + column.name + "'");
        try {
            H5Attributes::writeString(dataset.get(), "units", column.units);
            H5Attributes::writeString(dataset.get(), "description", column.description);
        } catch (const std::runtime_error& e) {
            throw std::runtime_error(where + ": column '" + column.name + "': " + e.what());
        }
        h5_->datasets.push_back(std::move(dataset));
    }
    const hsize_t one = 1;
    h5_->oneValue = H5Handle::checked(H5Screate_simple(1, &one, nullptr), H5Sclose, where);
    if (H5Fflush(h5_->file.get(), H5F_SCOPE_GLOBAL) < 0) {
        throw std::runtime_error(hdf5Failure(where));
    }
}

SeriesH5Writer SeriesH5Writer::resume(const std::filesystem::path& path,
                                      std::vector<Column> columns, std::size_t rows) {
    checkColumns(path, columns);
    const H5ErrorScope quiet;
    const std::string named = "series file '" + path.string() + "'";
    auto handles = std::make_unique<Handles>();
    handles->file = H5File::openExisting(path, H5F_ACC_RDWR, "series file");

    std::vector<std::string> names;
    try {
        names = H5File::memberNames(handles->file.get());
    } catch (const std::runtime_error& e) {
        throw InputError("cannot read " + named + ": " + e.what());
    }
    std::string stored;
    for (const auto& n : names) stored += (stored.empty() ? "" : ",") + n;
    if (stored != joinNames(columns)) {
        throw InputError(named + " holds the columns " + stored + " but this run writes " +
                         joinNames(columns) + ": cannot continue it");
    }

    for (const auto& column : columns) {
        const std::string what = named + ": column '" + column.name + "'";
        auto dataset =
            H5Handle(H5Dopen2(handles->file.get(), column.name.c_str(), H5P_DEFAULT), H5Dclose);
        if (!dataset.valid()) {
            throw InputError("cannot open " + what + H5ErrorScope::describeCurrent());
        }
        const auto type = H5Handle(H5Dget_type(dataset.get()), H5Tclose);
        const auto space = H5Handle(H5Dget_space(dataset.get()), H5Sclose);
        const auto dcpl = H5Handle(H5Dget_create_plist(dataset.get()), H5Pclose);
        hsize_t length = 0;
        hsize_t maxLength = 0;
        if (!type.valid() || !space.valid() || !dcpl.valid() ||
            H5Sget_simple_extent_ndims(space.get()) != 1 ||
            H5Sget_simple_extent_dims(space.get(), &length, &maxLength) < 0 ||
            !H5Types::holds<double>(type.get()) || maxLength != H5S_UNLIMITED ||
            H5Pget_layout(dcpl.get()) != H5D_CHUNKED) {
            throw InputError(what + " is not an extendible 1-D double dataset");
        }
        if (length < rows) {
            throw InputError(what + " has " + std::to_string(length) + " rows, fewer than the " +
                             std::to_string(rows) + " the checkpoint was written after");
        }
        std::string units;
        try {
            units = H5Attributes::readString(dataset.get(), "units");
        } catch (const std::runtime_error& e) {
            throw InputError(what + ": " + e.what());
        }
        if (units != column.units) {
            throw InputError(what + " has units '" + units + "' but this run writes '" +
                             column.units + "': cannot continue it");
        }
        handles->datasets.push_back(std::move(dataset));
    }

    // Only now, with everything checked, change the file.
    for (std::size_t i = 0; i < columns.size(); ++i) {
        const hid_t dataset = handles->datasets[i].get();
        const hsize_t length = rows;
        if (H5Dset_extent(dataset, &length) < 0) {
            throw std::runtime_error(hdf5Failure("SeriesH5Writer: cannot truncate column '" +
                                                 columns[i].name + "' of " + path.string()));
        }
        const bool refresh =
            !H5Attributes::exists(dataset, "description") ||
            H5Attributes::readString(dataset, "description") != columns[i].description;
        if (refresh) {
            if (H5Attributes::exists(dataset, "description")) H5Adelete(dataset, "description");
            H5Attributes::writeString(dataset, "description", columns[i].description);
        }
    }
    const hsize_t one = 1;
    handles->oneValue = H5Handle::checked(H5Screate_simple(1, &one, nullptr), H5Sclose,
                                          "SeriesH5Writer: " + path.string());
    if (H5Fflush(handles->file.get(), H5F_SCOPE_GLOBAL) < 0) {
        throw std::runtime_error(hdf5Failure("SeriesH5Writer: cannot flush " + path.string()));
    }
    return SeriesH5Writer(path, std::move(columns), std::move(handles), rows);
}

SeriesH5Writer::~SeriesH5Writer() {
    if (h5_) {
        const H5ErrorScope quiet;
        h5_.reset();
    }
}

SeriesH5Writer::SeriesH5Writer(SeriesH5Writer&&) noexcept = default;
SeriesH5Writer& SeriesH5Writer::operator=(SeriesH5Writer&&) noexcept = default;

void SeriesH5Writer::appendRow(const std::vector<double>& values) {
    if (values.size() != columns_.size()) {
        throw std::invalid_argument("SeriesH5Writer " + path_.string() + ": row has " +
                                    std::to_string(values.size()) + " values, expected " +
                                    std::to_string(columns_.size()));
    }
    if (!h5_ || !h5_->file.valid()) {
        throw std::logic_error("SeriesH5Writer " + path_.string() + ": appendRow after close");
    }
    const H5ErrorScope quiet;
    const std::string where = "cannot write " + path_.string();
    const hsize_t newLength = rows_ + 1;
    const hsize_t at = rows_;
    const hsize_t one = 1;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const hid_t dataset = h5_->datasets[i].get();
        if (H5Dset_extent(dataset, &newLength) < 0) throw std::runtime_error(hdf5Failure(where));
        const auto fileSpace = H5Handle::checked(H5Dget_space(dataset), H5Sclose, where);
        if (H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, &at, nullptr, &one, nullptr) < 0 ||
            H5Dwrite(dataset, H5T_NATIVE_DOUBLE, h5_->oneValue.get(), fileSpace.get(), H5P_DEFAULT,
                     &values[i]) < 0) {
            throw std::runtime_error(hdf5Failure(where + ": column '" + columns_[i].name + "'"));
        }
    }
    if (H5Fflush(h5_->file.get(), H5F_SCOPE_GLOBAL) < 0) {
        throw std::runtime_error(hdf5Failure(where));
    }
    ++rows_;
}

void SeriesH5Writer::close() {
    if (!h5_) return;
    const H5ErrorScope quiet;
    h5_->oneValue.reset();
    h5_->datasets.clear();
    h5_->file.close("SeriesH5Writer: cannot close " + path_.string());
}

std::vector<SeriesH5Writer::StoredColumn> SeriesH5Writer::readColumns(
    const std::filesystem::path& path) {
    const H5ErrorScope quiet;
    const std::string named = "series file '" + path.string() + "'";
    const auto file = H5File::openExisting(path, H5F_ACC_RDONLY, "series file");
    std::vector<StoredColumn> out;
    try {
        for (const auto& name : H5File::memberNames(file.get())) {
            const auto object = H5Handle::checked(H5Oopen(file.get(), name.c_str(), H5P_DEFAULT),
                                                  H5Oclose, "cannot open '" + name + "'");
            if (H5Iget_type(object.get()) != H5I_DATASET) continue;  // room for metadata groups
            const hid_t dataset = object.get();
            const std::string what = "dataset '" + name + "'";
            const auto type =
                H5Handle::checked(H5Dget_type(dataset), H5Tclose, "cannot read " + what);
            const auto space =
                H5Handle::checked(H5Dget_space(dataset), H5Sclose, "cannot read " + what);
            const auto dcpl =
                H5Handle::checked(H5Dget_create_plist(dataset), H5Pclose, "cannot read " + what);
            hsize_t length = 0;
            hsize_t maxLength = 0;
            if (H5Sget_simple_extent_ndims(space.get()) != 1 ||
                H5Sget_simple_extent_dims(space.get(), &length, &maxLength) < 0) {
                throw std::runtime_error(what + " is not one-dimensional");
            }
            if (!H5Types::holds<double>(type.get())) {
                throw std::runtime_error(what + " holds " + H5Types::describe(type.get()) +
                                         ", expected double");
            }
            StoredColumn column;
            column.column.name = name;
            if (H5Attributes::exists(dataset, "units")) {
                column.column.units = H5Attributes::readString(dataset, "units");
            }
            if (H5Attributes::exists(dataset, "description")) {
                column.column.description = H5Attributes::readString(dataset, "description");
            }
            column.extendible = maxLength == H5S_UNLIMITED;
            column.chunked = H5Pget_layout(dcpl.get()) == H5D_CHUNKED;
            column.values.resize(static_cast<std::size_t>(length));
            if (length > 0 && H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                      column.values.data()) < 0) {
                throw std::runtime_error(hdf5Failure("cannot read " + what));
            }
            out.push_back(std::move(column));
        }
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw InputError(named + ": " + e.what());
    }
    return out;
}

std::map<std::string, std::vector<double>> SeriesH5Writer::readAll(
    const std::filesystem::path& path) {
    std::map<std::string, std::vector<double>> out;
    for (auto& column : readColumns(path)) out[column.column.name] = std::move(column.values);
    return out;
}

}  // namespace pendular::io
