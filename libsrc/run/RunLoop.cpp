// The one time loop of shearFlowLiquid, shearFlowHeat and staticBed.
#include "run/RunLoop.hpp"

#include <iostream>
#include <utility>

#include "run/ProgressReporter.hpp"
#include "run/StopRequest.hpp"

namespace pendular::run {

RunLoop::RunLoop(Schedule schedule, Progress progress, Transport& transport, Sampler sampler)
    : schedule_(schedule),
      progress_(std::move(progress)),
      transport_(transport),
      sampler_(std::move(sampler)) {}

const char* RunLoop::endCriterion() const {
    for (const RunObserver* o : observers_)
        if (const char* c = o->endCriterion()) return c;
    return "fixed";
}

bool RunLoop::sample(const solver::DemSolver& dem, const RunStep& step) {
    const RunSample s = sampler_(dem);
    bool end = false;
    for (RunObserver* o : observers_) end = o->sampled(dem, s, step) || end;
    return end;
}

void RunLoop::snapshot(const solver::DemSolver& dem) {
    for (RunObserver* o : observers_) o->snapshot(dem);
}

nlohmann::json RunLoop::run(solver::DemSolver& dem) {
    const Schedule& at = schedule_;
    if (dem.stepCount() == 0 && at.vtkSteps > 0) snapshot(dem);
    ProgressReporter progress(std::cout, progress_.label, progress_.end, progress_.intervalSeconds,
                              dem.particles().size());
    const long long firstStep = dem.stepCount() + 1;
    for (long long s = firstStep; s <= at.totalSteps; ++s) {
        const RunStep step{
            .step = s, .regular = s % at.seriesSteps == 0, .last = s == at.totalSteps};
        const bool sampling = step.regular || step.last;
        if (at.statistics && sampling) dem.requestStatistics();
        transport_.beforeStep(dem);
        dem.step();
        // Before anything of the step is used or written.
        if (guard_) {
            guard_->afterStep(dem);
            if (sampling) guard_->check(dem);
        }
        transport_.afterStep(dem);
        progress.update(progress_.clock(dem), s);
        if (at.vtkSteps > 0 && s % at.vtkSteps == 0) snapshot(dem);
        bool ended = false;
        if (step.regular) {
            ended = sample(dem, step);
            // A stop signal waits for the end of the step: 20 mean steps (and checkpoints).
            if (at.stoppable)
                StopRequest::setGrace(20.0 * progress.elapsedSeconds() /
                                      static_cast<double>(s - firstStep + 1));
        }
        const bool end = step.last || ended;
        if ((at.checkpointSteps > 0 && s % at.checkpointSteps == 0) || end)
            for (RunObserver* o : observers_) o->checkpoint(dem, end ? endCriterion() : nullptr);
        if (end) {
            if (at.vtkSteps > 0 && s % at.vtkSteps != 0) snapshot(dem);
            if (!step.regular) sample(dem, step);
        }
        if (ended) break;
        if (at.stoppable && StopRequest::requested() && s < at.totalSteps)
            for (RunObserver* o : observers_) o->stop(dem);
    }
    if (at.stoppable) StopRequest::setGrace(0.0);  // no more polls: the results are written
    const long long steps = dem.stepCount();
    progress.finish(progress_.clock(dem), steps);
    for (RunObserver* o : observers_) o->settle(dem);
    const RunEnd end{.criterion = endCriterion(),
                     .wallTime = progress.elapsedSeconds(),
                     .particleStepsPerSecond = progress.rate(steps)};
    nlohmann::json summary = nlohmann::json::object();
    for (RunObserver* o : observers_) o->summarise(summary, dem, end);
    return summary;
}

}  // namespace pendular::run
