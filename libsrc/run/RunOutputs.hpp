// The files a run appends to: series.csv and series.h5, VTK snapshots; their restart state.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "io/CheckpointFile.hpp"
#include "io/CheckpointWriter.hpp"
#include "io/SeriesH5Writer.hpp"
#include "io/SeriesWriter.hpp"
#include "io/VtkWriter.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::run {

/// postProcessing/series.csv and postProcessing/series.h5 (the same rows; the HDF5 datasets
/// carry units and descriptions) and the VTK snapshots of a run. A fresh run creates the
/// files; a restarted one keeps exactly the rows and snapshots its checkpoint had seen and
/// appends after them (save()/the restoring constructor).
class RunOutputs {
public:
    using Column = io::SeriesH5Writer::Column;

    /// Fresh run: creates (truncates) the series files.
    RunOutputs(const std::filesystem::path& caseDir, std::vector<Column> columns);
    /// Restart: resumes the series at the checkpoint's row count and restores the snapshots.
    RunOutputs(const std::filesystem::path& caseDir, std::vector<Column> columns,
               const io::CheckpointFile& checkpoint);

    void writeRow(const std::vector<double>& values);
    std::size_t rows() const { return rows_; }

    /// Writes VTK/particles_<i>.vtp and bridges_<i>.vtp for the current state.
    void writeSnapshot(const solver::DemSolver& dem, double referenceFilm);

    /// Row count and snapshot lists for the checkpoint.
    void save(io::CheckpointWriter& w) const;

private:
    static std::vector<std::string> names(const std::vector<Column>& columns);

    std::size_t rows_ = 0;
    io::SeriesWriter csv_;
    io::SeriesH5Writer h5_;
    io::VtkWriter vtk_;
    int nextSnapshot_ = 0;
};

}  // namespace pendular::run
