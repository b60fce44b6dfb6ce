// Tests of RunPlan and CostModel: the dry-run description and the speed it assumes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "run/CostModel.hpp"
#include "run/RunPlan.hpp"

namespace pendular::run {
namespace {

using ::testing::HasSubstr;

TEST(RunPlanTest, PrintsEveryKeyAndTheCost) {
    RunPlan p;
    p.application = "shearFlowLiquid";
    p.model = "C";
    p.add("N", 4125);
    p.add("dt", 3.2e-7, "s");
    p.totalSteps = 1e6;
    p.particleSteps = 4.125e9;
    p.particleStepsPerSecond = 4.125e6;
    EXPECT_DOUBLE_EQ(p.estimatedSeconds(), 1000.0);
    std::ostringstream out;
    p.print(out);
    for (const char* key : {"N ", "dt ", "totalSteps", "particleSteps", "estimatedWallTime"})
        EXPECT_THAT(out.str(), HasSubstr(key));
    EXPECT_THAT(out.str(), HasSubstr("16.7 min"));
    EXPECT_EQ(p.find("N"), 4125.0);
    EXPECT_EQ(p.find("particleSteps"), 4.125e9);
    EXPECT_FALSE(p.find("nothing").has_value());
    EXPECT_EQ(p.toJson()["estimatedWallTime"], 1000.0);
}

TEST(CostModelTest, DenserAndWetterBedsAreSlowerAndThreadsFaster) {
    EXPECT_NEAR(CostModel::particleStepsPerSecond(0.5, "none", 1), 1.2e7, 1.0);
    EXPECT_NEAR(CostModel::particleStepsPerSecond(0.64, "none", 1), 4.0e6, 1.0);
    EXPECT_GT(CostModel::particleStepsPerSecond(0.55, "none", 1),
              CostModel::particleStepsPerSecond(0.60, "none", 1));
    EXPECT_NEAR(CostModel::particleStepsPerSecond(0.64, "C", 1), 4.0e6 / 1.65, 1.0);
    EXPECT_LT(CostModel::particleStepsPerSecond(0.5, "C", 1),
              CostModel::particleStepsPerSecond(0.5, "B2", 1));
    EXPECT_NEAR(CostModel::particleStepsPerSecond(0.5, "none", 2), 1.6 * 1.2e7, 1.0);
}

}  // namespace
}  // namespace pendular::run
