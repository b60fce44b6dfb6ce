// End-to-end: run.endStrain = auto. A shear run stops once its averages are steady, or at
// run.maxStrain with the averages flagged; a restart from an intermediate checkpoint stops at
// the same step with the same results; a converged run is not continued unless its tolerance
// is tightened.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "RunApplication.hpp"

using pendular::test::CaseCopy;
using pendular::test::runApplication;

namespace {

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

const std::string autoRun =
    "--set particles.boxLength=5 --set run.endStrain=auto --set liquid.model=C "
    "--set run.maxStrain=12 --set run.steadyMinStrain=1 --set run.steadyTolerance=0.2 "
    "--set run.averageFromStrain=0 ";

}  // namespace

TEST(SteadyStateRun, StopsWhenSteadyOrFlagsTheMaximum) {
    CaseCopy c("shearFlowLiquid/modelC");
    const auto r = runApplication("shearFlowLiquid", c.path(), autoRun);
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = c.summary();
    EXPECT_EQ(s["endCriterion"], "converged") << s["steadyState"].dump();
    EXPECT_LT(s["endStrain"].get<double>(), 12.0);
    EXPECT_TRUE(s["steadyState"]["converged"].get<bool>());
    // The window is at least run.steadyMinStrain long and its errors meet the tolerance.
    EXPECT_GE(s["endStrain"].get<double>() - s["averageFromStrain"].get<double>(), 1.0 - 0.02);
    EXPECT_LE(s["qcondStarError"].get<double>(), 0.2 * std::abs(s["qcondStar"].get<double>()));
    EXPECT_LE(s["ZcError"].get<double>(), 0.2 * s["Zc"].get<double>());

    CaseCopy strict("shearFlowLiquid/modelC");
    const auto f = runApplication("shearFlowLiquid", strict.path(),
                                  autoRun + "--set run.steadyTolerance=1e-6 --set run.maxStrain=2");
    ASSERT_EQ(f.status, 0) << f.output;
    EXPECT_NE(f.output.find("warning: run.maxStrain = 2 reached"), std::string::npos) << f.output;
    EXPECT_EQ(strict.summary()["endCriterion"], "maxStrain");
    EXPECT_NEAR(strict.summary()["endStrain"].get<double>(), 2.0, 0.01);

    CaseCopy fixed("shearFlowLiquid/modelC");
    ASSERT_EQ(
        runApplication(
            "shearFlowLiquid", fixed.path(),
            "--set particles.boxLength=5 --set run.endStrain=0.2 --set run.averageFromStrain=0.1")
            .status,
        0);
    EXPECT_EQ(fixed.summary()["endCriterion"], "fixed");
}

TEST(SteadyStateRun, ARestartStopsWhereTheRunWould) {
    CaseCopy straight("shearFlowLiquid/modelC");
    ASSERT_EQ(runApplication("shearFlowLiquid", straight.path(), autoRun).status, 0);
    const double end = straight.summary()["endStrain"].get<double>();
    ASSERT_GT(end, 1.5);
    // The same run stopped early by a smaller run.maxStrain, then continued with the original.
    CaseCopy split("shearFlowLiquid/modelC");
    const auto first =
        runApplication("shearFlowLiquid", split.path(), autoRun + "--set run.maxStrain=1.2");
    ASSERT_EQ(first.status, 0) << first.output;
    ASSERT_EQ(split.summary()["endCriterion"], "maxStrain");
    const auto second = runApplication("shearFlowLiquid", split.path(), autoRun + "--restart");
    ASSERT_EQ(second.status, 0) << second.output;
    EXPECT_EQ(readFile(split.path() / "postProcessing" / "series.csv"),
              readFile(straight.path() / "postProcessing" / "series.csv"));
    auto a = split.summary(), b = straight.summary();
    for (auto* s : {&a, &b}) {
        s->erase("wallTime");
        s->erase("particleStepsPerSecond");
        (*s)["inputs"].erase("run.maxStrain");
        (*s)["steadyState"].erase("maxStrain");
    }
    EXPECT_EQ(a, b);
}

// A run that converged is done: --restart refuses it, leaving every file as it was, unless
// run.steadyTolerance is tightened beyond what its averages meet; the continuation then stops
// where a run at the tighter tolerance from the start stops, with the same results. A run that
// stopped at run.maxStrain continues only to a raised run.maxStrain.
TEST(SteadyStateRun, AConvergedRunIsDoneUnlessTheToleranceIsTightened) {
    CaseCopy c("shearFlowLiquid/modelC");
    ASSERT_EQ(runApplication("shearFlowLiquid", c.path(), autoRun).status, 0);
    ASSERT_EQ(c.summary()["endCriterion"], "converged");
    const double end = c.summary()["endStrain"].get<double>();
    const auto before = c.snapshot();
    for (const std::string& change : {std::string(), std::string("--set run.maxStrain=20 "),
                                      std::string("--set run.steadyTolerance=0.3 ")}) {
        const auto r = runApplication("shearFlowLiquid", c.path(), autoRun + change + "--restart");
        EXPECT_EQ(r.status, 2) << change << r.output;
        EXPECT_NE(r.output.find("converged"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("nothing is left to run (tighten run.steadyTolerance below 0.2"),
                  std::string::npos)
            << r.output;
        EXPECT_EQ(c.snapshot(), before) << change << ": the case's files changed";
    }
    // 0.1 is met by the same averages: a run at 0.1 stops at the same step.
    const auto met = runApplication("shearFlowLiquid", c.path(),
                                    autoRun + "--set run.steadyTolerance=0.1 --restart");
    EXPECT_EQ(met.status, 2) << met.output;
    EXPECT_NE(met.output.find("run.steadyTolerance = 0.1 is met as well"), std::string::npos)
        << met.output;
    EXPECT_EQ(c.snapshot(), before);

    const std::string tighter = "--set run.steadyTolerance=0.03 ";
    CaseCopy straight("shearFlowLiquid/modelC");
    ASSERT_EQ(runApplication("shearFlowLiquid", straight.path(), autoRun + tighter).status, 0);
    ASSERT_EQ(straight.summary()["endCriterion"], "converged");
    ASSERT_GT(straight.summary()["endStrain"].get<double>(), end);
    const auto r = runApplication("shearFlowLiquid", c.path(), autoRun + tighter + "--restart");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(readFile(c.path() / "postProcessing" / "series.csv"),
              readFile(straight.path() / "postProcessing" / "series.csv"));
    auto a = c.summary(), b = straight.summary();
    for (auto* s : {&a, &b}) {
        s->erase("wallTime");
        s->erase("particleStepsPerSecond");
    }
    EXPECT_EQ(a, b);

    // Stopped at run.maxStrain: refused at the same maximum, whatever the tolerance.
    CaseCopy capped("shearFlowLiquid/modelC");
    const std::string cap = "--set run.maxStrain=1.2 ";
    ASSERT_EQ(runApplication("shearFlowLiquid", capped.path(), autoRun + cap).status, 0);
    ASSERT_EQ(capped.summary()["endCriterion"], "maxStrain");
    const auto held = capped.snapshot();
    for (const std::string& change :
         {std::string(), std::string("--set run.steadyTolerance=0.3 ")}) {
        const auto s =
            runApplication("shearFlowLiquid", capped.path(), autoRun + cap + change + "--restart");
        EXPECT_EQ(s.status, 2) << s.output;
        EXPECT_NE(s.output.find("run.maxStrain = 1.2 is at or below"), std::string::npos)
            << s.output;
        EXPECT_EQ(capped.snapshot(), held);
    }
}
