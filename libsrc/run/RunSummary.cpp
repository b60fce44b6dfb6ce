// Writes a run's postProcessing/summary.json once the other observers have added theirs.
#include "run/RunSummary.hpp"

#include "io/SummaryWriter.hpp"

namespace pendular::run {

void RunSummary::summarise(nlohmann::json& summary, const solver::DemSolver& dem,
                           const RunEnd& end) {
    entries_(summary, dem, end);
    io::SummaryWriter::writeJsonAtomically(file_, summary);
}

}  // namespace pendular::run
