// Tests of SweepPoint: the grid (product minus excludes), names and the point's case files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "TempDirectory.hpp"
#include "sweep/SweepPoint.hpp"

namespace pendular::sweep {
namespace {

using ::testing::HasSubstr;

TEST(SweepPointTest, GridIsTheProductWithoutTheExcludedCombinations) {
    SweepDict d;
    d.values = {{"particles.volumeFraction", {"0.3", "0.5", "0.64"}},
                {"shear.gammaStar", {"1e-4", "1e-2"}},
                {"liquid.model", {"B2", "C"}}};
    EXPECT_EQ(SweepPoint::grid(d).size(), 12u);
    d.excludes = {{{"particles.volumeFraction", "0.3"}, {"shear.gammaStar", "1e-4"}},
                  {{"liquid.model", "B2"}}};
    const auto g = SweepPoint::grid(d);
    ASSERT_EQ(g.size(), 5u);  // 6 of C, less (0.3, 1e-4)
    for (const auto& p : g) {
        EXPECT_EQ(p.values[2].second, "C");
        EXPECT_FALSE(p.values[0].second == "0.3" && p.values[1].second == "1e-4");
    }
    EXPECT_EQ(g.front().name, "phi0.3_gammaStar1e-2_C");
    EXPECT_EQ(g.front().overrides(),
              (std::vector<std::string>{"particles.volumeFraction=0.3", "shear.gammaStar=1e-2",
                                        "liquid.model=C"}));
}

TEST(SweepPointTest, CaseFilesHoldTheBaseCaseWithThePointsValues) {
    io::test::TempDirectory dir;
    std::filesystem::create_directories(dir.path() / "system");
    std::filesystem::create_directories(dir.path() / "constant");
    std::ofstream(dir.path() / "system" / "controlDict") << "[run]\nendStrain = 2 # comment\n";
    std::ofstream(dir.path() / "constant" / "particleProperties")
        << "[particles]\nvolumeFraction = 0.5\n[shear]\ngammaStar = 0.01\n";
    const auto files =
        SweepPoint::caseFiles(dir.path(), {"particles.volumeFraction=0.3", "liquid.model=C"});
    ASSERT_EQ(files.size(), 3u);
    std::map<std::string, std::string> byName(files.begin(), files.end());
    EXPECT_THAT(byName.at("constant/particleProperties"),
                HasSubstr("[particles]\nvolumeFraction = 0.3\n"));
    EXPECT_THAT(byName.at("constant/particleProperties"), HasSubstr("[shear]\ngammaStar = 0.01\n"));
    EXPECT_THAT(byName.at("constant/transferProperties"), HasSubstr("[liquid]\nmodel = C\n"));
    EXPECT_THAT(byName.at("system/controlDict"), HasSubstr("endStrain = 2\n"));
}

}  // namespace
}  // namespace pendular::sweep
