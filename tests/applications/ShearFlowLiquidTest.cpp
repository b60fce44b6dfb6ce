// End-to-end: the dry shearFlowLiquid tutorial runs on a tiny case and writes its summary.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "RunApplication.hpp"

using pendular::test::CaseCopy;
using pendular::test::runApplication;

TEST(ShearFlowLiquid, DryTutorialTinyCaseWritesSummary) {
    CaseCopy c("shearFlowLiquid/dry");
    const auto r =
        runApplication("shearFlowLiquid", c.path(),
                       "--set particles.boxLength=6 --set run.endStrain=0.1 "
                       "--set run.averageFromStrain=0.05 --set write.seriesInterval=0.005");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = c.summary();
    for (const char* key :
         {"N", "phi", "gammaStar", "pcStar", "sigmaxyStar", "Zc", "granularTemperature"}) {
        ASSERT_TRUE(s.contains(key)) << key;
        EXPECT_TRUE(std::isfinite(s[key].get<double>())) << key;
    }
    EXPECT_DOUBLE_EQ(s["phi"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(s["gammaStar"].get<double>(), 0.01);
    EXPECT_GT(s["pcStar"].get<double>(), 0.0);
    EXPECT_GT(s["Zc"].get<double>(), 0.0);
    // Series: header plus one row per 0.005 of strain.
    std::ifstream in(c.path() / "postProcessing" / "series.csv");
    std::string line;
    int rows = -1;
    while (std::getline(in, line)) ++rows;
    EXPECT_GE(rows, 19);
}
