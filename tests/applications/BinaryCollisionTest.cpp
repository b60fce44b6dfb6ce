// End-to-end: the binaryCollision tutorial runs and reproduces Eqs. 5–7.
#include <gtest/gtest.h>

#include <cmath>

#include "RunApplication.hpp"

using pendular::test::CaseCopy;
using pendular::test::runApplication;

TEST(BinaryCollision, TutorialHeadOnMatchesClosedForms) {
    CaseCopy c("binaryCollision/headOn");
    const auto r = runApplication("binaryCollision", c.path(), "");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = c.summary();
    for (const char* key : {"restitutionMeasured", "restitutionTarget", "contactTimeMeasured",
                            "contactTimeTheory", "kn", "etan", "dt"}) {
        ASSERT_TRUE(s.contains(key)) << key;
        EXPECT_TRUE(std::isfinite(s[key].get<double>())) << key;
    }
    EXPECT_NEAR(s["restitutionMeasured"].get<double>() / s["restitutionTarget"].get<double>(), 1.0,
                0.01);
    EXPECT_NEAR(s["contactTimeMeasured"].get<double>() / s["contactTimeTheory"].get<double>(), 1.0,
                0.01);
    EXPECT_TRUE(std::filesystem::exists(c.path() / "postProcessing" / "series.csv"));
}

TEST(BinaryCollision, RestitutionSweepWithOverrides) {
    for (const char* e : {"0.5", "1.0"}) {
        CaseCopy c("binaryCollision/headOn");
        const auto r = runApplication(
            "binaryCollision", c.path(),
            std::string("--set contact.restitution=") + e + " --set collision.transverseVelocity=0");
        ASSERT_EQ(r.status, 0) << r.output;
        const auto s = c.summary();
        EXPECT_NEAR(s["restitutionMeasured"].get<double>(), std::stod(e), 0.01 * std::stod(e));
        EXPECT_NEAR(s["contactTimeMeasured"].get<double>() / s["contactTimeTheory"].get<double>(),
                    1.0, 0.01);
    }
}
