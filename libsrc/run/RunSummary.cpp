// Writes a run's postProcessing/summary.json once the other observers have added theirs.
#include "run/RunSummary.hpp"

#include "io/SummaryWriter.hpp"
#include "run/RunKeys.hpp"

namespace pendular::run {

void RunSummary::summarise(nlohmann::json& summary, const solver::DemSolver& dem,
                           const RunEnd& end) {
    const std::size_t n = dem.particles().size();
    const long long steps = dem.stepCount();
    summary.update({{keys::application, run_.application},
                    {keys::model, run_.model},
                    {keys::inputs, run_.inputs->summaryEntries()},
                    {keys::defaultedInputs, run_.inputs->defaultedKeys()},
                    {keys::unusedInputs, run_.inputs->unusedKeys()},
                    {keys::particleCount, n},
                    {keys::threads, run_.threads},
                    {keys::steps, steps},
                    {keys::particleSteps, static_cast<double>(steps) * static_cast<double>(n)},
                    {keys::wallTime, end.wallTime},
                    {keys::particleStepsPerSecond, end.particleStepsPerSecond}});
    entries_(summary, dem, end);
    io::SummaryWriter::writeJsonAtomically(file_, summary);
}

}  // namespace pendular::run
