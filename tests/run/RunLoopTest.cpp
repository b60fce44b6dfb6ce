// Tests of RunLoop: when its observers hear of samples, snapshots, checkpoints and the end.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "contact/LinearSpringDashpot.hpp"
#include "run/RunLoop.hpp"
#include "setup/OrderedChain.hpp"

namespace pendular::run {
namespace {

using ::testing::ElementsAre;

constexpr double d = 1e-3;

/// A frozen chain at step 0 (nothing moves; the loop's schedule is what is tested).
solver::DemSolver frozenChain() {
    auto chain = setup::OrderedChain::generate(3, d, 1000.0);
    solver::DemSolver dem(
        std::move(chain.particles), core::LeesEdwardsBox(chain.boxLength, 0.0),
        contact::LinearSpringDashpot(
            {.kn = 1.0, .restitution = 1.0, .stiffnessRatio = 1.0, .friction = 0.0}),
        {.timeStep = 1.0, .skin = 0.2 * d, .sortInterval = 0});
    dem.setFrozen(true);
    return dem;
}

/// A quantity that only counts the steps it is told of.
class StepCounter final : public Transport {
public:
    Quantity quantity() const override { return {"count", "1", "1"}; }
    std::string_view modelName() const override { return "counting"; }
    void beforeStep(solver::DemSolver&) override { ++before; }
    void afterStep(solver::DemSolver&) override { ++after; }
    TransportSample sample(const solver::DemSolver&) override { return {}; }
    void describe(RunPlan&) const override {}
    double transferTime(const solver::DemSolver&) const override { return 1.0; }
    int before = 0, after = 0;

protected:
    void initialise(solver::DemSolver&) override {}
    void addStock(nlohmann::json&, const solver::DemSolver&) const override {}
    void addModelSummary(nlohmann::json&) const override {}
};

/// Writes down every event with its step; ends the run at the sample of step endAt (if any).
class Journal final : public RunObserver {
public:
    explicit Journal(long long endAt = -1) : endAt_(endAt) {}
    void snapshot(const solver::DemSolver& dem) override { add("snapshot", dem); }
    bool sampled(const solver::DemSolver& dem, const RunSample& s, const RunStep& step) override {
        EXPECT_EQ(s.time, dem.time());
        add(step.regular ? "sample" : "endSample", dem);
        converged_ = step.step == endAt_;
        return converged_;
    }
    void checkpoint(const solver::DemSolver& dem, const char* criterion) override {
        add(std::string("checkpoint:") + (criterion ? criterion : "-"), dem);
    }
    const char* endCriterion() const override { return endAt_ < 0 ? nullptr : "converged"; }
    void settle(const solver::DemSolver& dem) override { add("settle", dem); }
    void summarise(nlohmann::json& summary, const solver::DemSolver& dem,
                   const RunEnd& end) override {
        add(std::string("summarise:") + end.criterion, dem);
        summary["journal"] = events.size();
    }
    std::vector<std::string> events;

private:
    void add(const std::string& what, const solver::DemSolver& dem) {
        events.push_back(what + "@" + std::to_string(dem.stepCount()));
    }
    long long endAt_;
    bool converged_ = false;
};

RunLoop loopOf(StepCounter& transport) {
    return RunLoop({.totalSteps = 10, .seriesSteps = 3, .vtkSteps = 4, .checkpointSteps = 5},
                   {.label = "time",
                    .end = 10.0,
                    .intervalSeconds = 1e9,  // no progress lines
                    .clock = [](const solver::DemSolver& s) { return s.time(); }},
                   transport, [](const solver::DemSolver& dem) {
                       RunSample s;
                       s.time = dem.time();
                       return s;
                   });
}

TEST(RunLoopTest, OutputsOnTheirIntervalsAndTheEndsOffIntervalOnesAfterItsCheckpoint) {
    auto dem = frozenChain();
    StepCounter transport;
    Journal journal;
    RunLoop loop = loopOf(transport);
    loop.add(journal);
    const auto summary = loop.run(dem);
    EXPECT_THAT(journal.events,
                ElementsAre("snapshot@0", "sample@3", "snapshot@4", "checkpoint:-@5", "sample@6",
                            "snapshot@8", "sample@9", "checkpoint:fixed@10", "snapshot@10",
                            "endSample@10", "settle@10", "summarise:fixed@10"));
    EXPECT_EQ(transport.before, 10);
    EXPECT_EQ(transport.after, 10);
    EXPECT_EQ(summary["journal"], journal.events.size());
    EXPECT_STREQ(loop.endCriterion(), "fixed");
}

TEST(RunLoopTest, AnObserverEndsTheRunAtASampleWithItsCriterion) {
    auto dem = frozenChain();
    StepCounter transport;
    Journal journal(6);
    RunLoop loop = loopOf(transport);
    loop.add(journal);
    loop.run(dem);
    // Step 6 is on the series interval, off the snapshot interval: no second sample.
    EXPECT_THAT(journal.events, ElementsAre("snapshot@0", "sample@3", "snapshot@4",
                                            "checkpoint:-@5", "sample@6", "checkpoint:converged@6",
                                            "snapshot@6", "settle@6", "summarise:converged@6"));
    EXPECT_EQ(dem.stepCount(), 6);
}

TEST(RunLoopTest, AContinuedRunStartsAfterItsStepWithoutTheFirstSnapshot) {
    auto dem = frozenChain();
    for (int k = 0; k < 7; ++k) dem.step();
    StepCounter transport;
    Journal journal;
    RunLoop loop = loopOf(transport);
    loop.add(journal);
    loop.run(dem);
    EXPECT_THAT(journal.events,
                ElementsAre("snapshot@8", "sample@9", "checkpoint:fixed@10", "snapshot@10",
                            "endSample@10", "settle@10", "summarise:fixed@10"));
    EXPECT_EQ(transport.before, 3);
}

}  // namespace
}  // namespace pendular::run
