// Snapshots of LAMMPS text dumps (dump custom / dump local), read for conversion to ParaView.
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Vector.hpp"

namespace pendular::io {

/// Reads LAMMPS's text dump format one snapshot at a time: the ITEM: sections TIMESTEP, TIME
/// (dump_modify time yes), NUMBER OF ATOMS or NUMBER OF ENTRIES, BOX BOUNDS (orthogonal or
/// triclinic, with the boundary flags) and ATOMS or ENTRIES with its column names, as written by
/// `dump custom` and `dump local`. Columns are found by name (e.g. "x", "f_wet[1]",
/// "c_bridges[3]"). Every malformed line is an io::InputError naming the file and line.
class LammpsDump {
public:
    /// The simulation box of a snapshot: lo, hi, the tilts xy, xz, yz and which directions are
    /// periodic.
    struct Box {
        Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
        double xy = 0.0, xz = 0.0, yz = 0.0;
        bool periodic[3] = {false, false, false};
        /// d turned into its minimum image over the periodic directions (z, then y, then x,
        /// as LAMMPS's Domain::minimum_image does with tilts).
        Vec3 minimumImage(Vec3 d) const;
    };
    struct Snapshot {
        std::int64_t step = 0;
        std::optional<double> time;  ///< ITEM: TIME, when the dump has it
        Box box;
        std::vector<std::string> columns;
        std::vector<double> values;  ///< rows × columns, row-major
        std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
        /// The index of a column, or nothing.
        std::optional<std::size_t> column(const std::string& name) const;
        double at(std::size_t row, std::size_t column) const {
            return values[row * columns.size() + column];
        }
    };

    /// Opens a dump file (a regular file). Throws io::InputError if it cannot be read.
    explicit LammpsDump(std::filesystem::path file);
    /// The next snapshot, or nothing at the end of the file.
    std::optional<Snapshot> next();

    const std::filesystem::path& file() const { return file_; }

private:
    [[noreturn]] void fail(const std::string& what) const;
    bool readLine(std::string& line);

    std::filesystem::path file_;
    std::unique_ptr<std::istream> in_;
    std::size_t line_ = 0;
    std::string pending_;  // an ITEM: line read ahead
};

}  // namespace pendular::io
