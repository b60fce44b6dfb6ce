// The files a run appends to: series.csv and series.h5, VTK snapshots; their restart state.
#include "run/RunOutputs.hpp"

namespace pendular::run {

namespace {

std::filesystem::path csvPath(const std::filesystem::path& c) {
    return c / "postProcessing" / "series.csv";
}
std::filesystem::path h5Path(const std::filesystem::path& c) {
    return c / "postProcessing" / "series.h5";
}

std::vector<io::PvdCollection::Entry> loadEntries(const io::CheckpointFile& f,
                                                  const std::string& kind) {
    const auto index = f.int64s("outputs/" + kind + "Index");
    const auto time = f.doubles("outputs/" + kind + "Time", index.size());
    std::vector<io::PvdCollection::Entry> e(index.size());
    for (std::size_t k = 0; k < e.size(); ++k) e[k] = {static_cast<int>(index[k]), time[k]};
    return e;
}

void saveEntries(io::CheckpointWriter& w, const std::string& kind,
                 const std::vector<io::PvdCollection::Entry>& e) {
    std::vector<std::int64_t> index(e.size());
    std::vector<double> time(e.size());
    for (std::size_t k = 0; k < e.size(); ++k) {
        index[k] = e[k].index;
        time[k] = e[k].time;
    }
    w.putInt64s("outputs/" + kind + "Index", index);
    w.putDoubles("outputs/" + kind + "Time", time);
}

}  // namespace

std::vector<std::string> RunOutputs::names(const std::vector<Column>& columns) {
    std::vector<std::string> n;
    for (const auto& c : columns) n.push_back(c.name);
    return n;
}

RunOutputs::RunOutputs(const std::filesystem::path& caseDir, std::vector<Column> columns)
    : csv_(csvPath(caseDir), names(columns)),
      h5_(h5Path(caseDir), columns),
      vtk_(caseDir / "VTK") {}

RunOutputs::RunOutputs(const std::filesystem::path& caseDir, std::vector<Column> columns,
                       const io::CheckpointFile& f)
    : rows_(static_cast<std::size_t>(f.int64Attribute("outputs/rows"))),
      csv_(io::SeriesWriter::resume(csvPath(caseDir), names(columns), rows_)),
      h5_(io::SeriesH5Writer::resume(h5Path(caseDir), columns, rows_)),
      vtk_(caseDir / "VTK") {
    io::VtkWriter::Entries e;
    e.particles = loadEntries(f, "particles");
    e.bridges = loadEntries(f, "bridges");
    vtk_.setEntries(e);
    nextSnapshot_ = static_cast<int>(f.int64Attribute("outputs/nextSnapshot"));
}

void RunOutputs::writeRow(const std::vector<double>& values) {
    csv_.writeRow(values);
    h5_.appendRow(values);
    ++rows_;
}

void RunOutputs::writeSnapshot(const solver::DemSolver& dem, double referenceFilm) {
    vtk_.writeSnapshot(nextSnapshot_++, dem.time(), dem.particles(), dem.box(), dem.neighbours(),
                       referenceFilm);
}

void RunOutputs::save(io::CheckpointWriter& w) const {
    w.putInt64Attribute("outputs/rows", static_cast<std::int64_t>(rows_));
    w.putInt64Attribute("outputs/nextSnapshot", nextSnapshot_);
    const auto e = vtk_.entries();
    saveEntries(w, "particles", e.particles);
    saveEntries(w, "bridges", e.bridges);
}

}  // namespace pendular::run
