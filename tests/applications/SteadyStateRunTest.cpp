// End-to-end: run.endStrain = auto. A shear run stops once its averages are steady, or at
// run.maxStrain with the averages flagged; a restart from an intermediate checkpoint stops at
// the same step with the same results.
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
