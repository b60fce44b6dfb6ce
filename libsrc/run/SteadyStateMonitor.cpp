// Ends a run.endStrain = auto shear run once its averages are steady.
#include "run/SteadyStateMonitor.hpp"

#include <iostream>
#include <utility>
#include <vector>

#include "run/RunKeys.hpp"

namespace pendular::run {

namespace {
constexpr std::size_t evaluateEvery = 10;  // samples
}  // namespace

measure::SteadyState SteadyStateMonitor::rule(SampleAverager::Averages& averages, double tolerance,
                                              std::size_t windowSamples) {
    measure::SteadyState::Settings st;
    st.relativeTolerance = tolerance;
    st.minWindowSamples = windowSamples;
    measure::SteadyState steady(std::vector<std::string>{keys::qcondStar, keys::Zc}, st);
    const auto& q = averages[keys::qcondStar].samples();
    const auto& z = averages[keys::Zc].samples();
    for (std::size_t k = 0; k < q.size(); ++k) steady.add({q[k], z[k]});
    return steady;
}

measure::SteadyState::Result SteadyStateMonitor::verdict(const measure::SteadyState& steady) {
    auto result = steady.evaluate();
    for (const auto& sr : result.series)
        if (sr.truncationAtSearchLimit) result.converged = false;
    return result;
}

SteadyStateMonitor::SteadyStateMonitor(SampleAverager& averager, Settings settings)
    : averager_(averager),
      settings_(std::move(settings)),
      steady_(rule(averager.averages(), settings_.tolerance, settings_.windowSamples)),
      averagedFrom_(settings_.averageFrom) {}

bool SteadyStateMonitor::sampled(const solver::DemSolver&, const RunSample&, const RunStep& step) {
    if (!step.regular) return false;  // the end's off-interval sample is not judged
    auto& avg = averager_.averages();
    const std::size_t count = avg[keys::qcondStar].count();
    if (count == steady_.count()) return false;  // no averaged sample added
    steady_.add({avg[keys::qcondStar].samples().back(), avg[keys::Zc].samples().back()});
    if (steady_.count() % evaluateEvery != 0) return false;
    result_ = verdict(steady_);
    converged_ = result_.converged;
    return converged_;
}

void SteadyStateMonitor::settle(const solver::DemSolver&) {
    if (!converged_) result_ = steady_.evaluate();
    const auto cut = static_cast<std::ptrdiff_t>(result_.truncation);
    for (auto& [key, a] : averager_.averages()) {
        const auto& x = a.samples();
        if (static_cast<std::size_t>(cut) <= x.size())
            a.setSamples(std::vector<double>(x.begin() + cut, x.end()));
    }
    averagedFrom_ = settings_.averageFrom + static_cast<double>(result_.truncation) *
                                                static_cast<double>(settings_.seriesSteps) *
                                                settings_.strainPerStep;
    if (!converged_)
        std::cout << settings_.application << ": warning: run.maxStrain = " << settings_.maxStrain
                  << " reached before the averages were steady (" << result_.reason
                  << "); the averages below are flagged (endCriterion = maxStrain)\n";
}

void SteadyStateMonitor::summarise(nlohmann::json& summary, const solver::DemSolver&,
                                   const RunEnd&) {
    nlohmann::json st = {{"tolerance", settings_.tolerance},
                         {"minStrain", settings_.minStrain},
                         {"maxStrain", settings_.maxStrain},
                         {"converged", converged_},
                         {"truncatedSamples", result_.truncation},
                         {"windowSamples", result_.window},
                         {"reason", result_.reason}};
    for (const auto& sr : result_.series)
        st[sr.name] = {{"relativeError", sr.relativeError}, {"halvesDistance", sr.halvesDistance}};
    summary["steadyState"] = st;
}

}  // namespace pendular::run
