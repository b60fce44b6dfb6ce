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

// A value of any length makes a name that fits a file name (at most 255 bytes): a long number
// is named by its shortest exact text, a long name is cut and ends in a stable hash.
TEST(SweepPointTest, NamesOfLongValuesAreBounded) {
    SweepDict d;
    const std::string longHalf = "0.5" + std::string(300, '0');
    d.values = {{"particles.volumeFraction", {"0.3", longHalf}}};
    const auto g = SweepPoint::grid(d);
    ASSERT_EQ(g.size(), 2u);
    EXPECT_EQ(g[0].name, "phi0.3");
    EXPECT_EQ(g[1].name, "phi0.5");
    EXPECT_EQ(g[1].values[0].second, longHalf);  // the point runs with the value as written
    SweepDict words;
    words.values = {{"liquid.model", {std::string(150, 'a'), std::string(150, 'a') + "b"}},
                    {"liquid.bridgeLifetime", {std::string(150, 'c')}}};
    const auto w = SweepPoint::grid(words);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_LE(w[0].name.size(), 200u);
    EXPECT_LE(w[1].name.size(), 200u);
    EXPECT_NE(w[0].name, w[1].name);
    EXPECT_EQ(w[0].name, SweepPoint::grid(words)[0].name);  // stable
}

}  // namespace
}  // namespace pendular::sweep
