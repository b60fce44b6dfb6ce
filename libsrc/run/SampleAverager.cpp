// Averages a run's samples over its averaging window, with block-averaging errors.
#include "run/SampleAverager.hpp"

#include <utility>

#include "run/RunKeys.hpp"

namespace pendular::run {

namespace {
using S = const RunSample&;
}  // namespace

std::vector<SampleAverager::Quantity> SampleAverager::shearFlow(bool bridgeForces) {
    std::vector<Quantity> q{
        {keys::qcondStar, [](S s) { return s.transport.qCondStar; }},
        {keys::qconvStar, [](S s) { return s.transport.qConvStar; }},
        {keys::qcondStarFitted, [](S s) { return s.transport.qCondStarFitted; }},
        {keys::qconvStarFitted, [](S s) { return s.transport.qConvStarFitted; }},
        {keys::Zc, [](S s) { return s.transport.Zc; }},
        {keys::Zb, [](S s) { return s.transport.Zb; }},
        {keys::pcStar, [](S s) { return s.pcStar; }},
        {keys::sigmaxyStar, [](S s) { return s.sigmaxyStar; }},
        {keys::granularTemperature, [](S s) { return s.temperatureStar; }},
    };
    if (bridgeForces)
        q.push_back({keys::capillaryForceStar, [](S s) { return s.capillaryForceStar; }});
    return q;
}

std::vector<SampleAverager::Quantity> SampleAverager::staticBed() {
    return {
        {keys::qcondStar, [](S s) { return s.transport.qCondStar; }},
        {keys::qconvStar, [](S s) { return s.transport.qConvStar; }},
        {keys::qcondStarFitted, [](S s) { return s.transport.qCondStarFitted; }},
        {keys::Zc, [](S s) { return s.transport.Zc; }},
        {keys::Zb, [](S s) { return s.transport.Zb; }},
    };
}

SampleAverager::SampleAverager(std::vector<Quantity> quantities, double (*clock)(const RunSample&),
                               double from, Averages restored, Extra extra)
    : quantities_(std::move(quantities)),
      clock_(clock),
      from_(from),
      averages_(std::move(restored)),
      extra_(std::move(extra)) {}

bool SampleAverager::sampled(const solver::DemSolver& dem, const RunSample& sample,
                             const RunStep&) {
    if (clock_(sample) < from_) return false;
    if (extra_) extra_(dem, averages_);
    for (const Quantity& q : quantities_) averages_[q.key].add(q.value(sample));
    return false;
}

void SampleAverager::summarise(nlohmann::json& summary, const solver::DemSolver&, const RunEnd&) {
    summary[keys::samples] = averages_[keys::Zc].count();
    for (auto& [key, a] : averages_) {
        if (key.starts_with("sizeClass")) continue;  // the run's own block
        summary[key] = a.mean();
        summary[key + keys::errorSuffix] = a.error();
    }
}

}  // namespace pendular::run
