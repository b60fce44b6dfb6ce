// ParaView Data collection (.pvd): the list of snapshot files of one kind with their times.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pendular::io {

/// A ParaView Data collection file, e.g. VTK/particles.pvd, that lists the snapshot files
/// "<prefix>_<index>.vtp" of one kind in the same directory with their simulation times [s]:
///
///     <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
///       <Collection>
///         <DataSet timestep="0.5" group="" part="0" file="particles_3.vtp"/>
///
/// ParaView opens this one file and plays the run with the simulation time. The file is
/// rewritten completely by add() (to "<file>.tmp", then renamed over it), so a reader never
/// sees a half-written list and a list shortened by a restart replaces the old one. The
/// entries live in memory only; the directory is never scanned, so a restarted run restores
/// them with setEntries() (from its checkpoint). Times are written in the shortest form that
/// reads back to the same double.
class PvdCollection {
public:
    /// One snapshot: its file index and simulation time [s].
    struct Entry {
        int index = 0;
        double time = 0.0;
        bool operator==(const Entry&) const = default;
    };

    /// file: the .pvd path; prefix: the data file stem, e.g. "particles". Writes nothing.
    PvdCollection(std::filesystem::path file, std::string prefix);

    /// "<prefix>_<index>.vtp", the data file name of a snapshot, relative to the .pvd.
    std::string dataFileName(int index) const;

    /// Records snapshot index at time (replacing the time of an index already listed; the list
    /// stays sorted by index) and rewrites the file atomically, creating its directory. Throws
    /// std::invalid_argument for a negative index or a non-finite time (nothing changed), and
    /// std::runtime_error when the file cannot be written (the old file is then kept).
    void add(int index, double time);

    /// Restores the list (e.g. from a checkpoint) without writing; the next add() rewrites the
    /// file. Throws std::invalid_argument unless indices are non-negative and strictly
    /// increasing and times finite.
    void setEntries(std::vector<Entry> entries);

    const std::vector<Entry>& entries() const { return entries_; }
    const std::filesystem::path& file() const { return file_; }

    /// Writes the current list atomically (what add() does after recording).
    void write() const;

private:
    std::filesystem::path file_;
    std::string prefix_;
    std::vector<Entry> entries_;
};

}  // namespace pendular::io
