// Tests of SweepDict: reading system/sweepDict and refusing what makes no sweep.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "TempDirectory.hpp"
#include "io/InputError.hpp"
#include "sweep/SweepDict.hpp"

namespace pendular::sweep {
namespace {

using ::testing::HasSubstr;

class SweepDictTest : public ::testing::Test {
protected:
    std::filesystem::path write(const std::string& text) {
        const auto p = dir_.path() / "sweepDict";
        std::ofstream(p) << text;
        return p;
    }
    std::string error(const std::string& text) {
        try {
            SweepDict::read(write(text));
        } catch (const io::InputError& e) {
            return e.what();
        }
        return "";
    }
    io::test::TempDirectory dir_;
};

TEST_F(SweepDictTest, ReadsSolverValuesAndExcludes) {
    const auto d = SweepDict::read(
        write("[sweep]\nsolver = shearFlowLiquid\nsteadyState = false\n"
              "exclude = particles.volumeFraction=0.3 shear.gammaStar=1e-4\n"
              "[values]\nparticles.volumeFraction = 0.3 0.5, 0.64\nshear.gammaStar = 1e-4 1e-2\n"));
    EXPECT_EQ(d.solver, "shearFlowLiquid");
    EXPECT_FALSE(d.steadyState);
    ASSERT_EQ(d.values.size(), 2u);
    EXPECT_EQ(d.values[0].first, "particles.volumeFraction");
    EXPECT_EQ(d.values[0].second, (std::vector<std::string>{"0.3", "0.5", "0.64"}));
    ASSERT_EQ(d.excludes.size(), 1u);
    EXPECT_EQ(d.excludes[0].at("shear.gammaStar"), "1e-4");
}

TEST_F(SweepDictTest, BadDescriptionsAreInputErrors) {
    const std::string ok = "[sweep]\nsolver = shearFlowLiquid\n";
    EXPECT_THAT(error("[values]\nparticles.volumeFraction = 1\n"),
                HasSubstr("missing required key sweep.solver"));
    EXPECT_THAT(error(ok), HasSubstr("no [values]"));
    EXPECT_THAT(error(ok + "[values]\nparticles.volumeFraction =\n"), HasSubstr("empty list"));
    EXPECT_THAT(error(ok + "[values]\nparticles.volumeFraction = 0.3 0.3\n"), HasSubstr("twice"));
    EXPECT_THAT(error(ok + "[values]\nnosuch.key = 1\n"), HasSubstr("unknown section [nosuch]"));
    EXPECT_THAT(
        error(ok + "exclude = shear.gammaStar=1\n[values]\nparticles.volumeFraction = 0.3\n"),
        HasSubstr("shear.gammaStar is not a varied key"));
    EXPECT_THAT(
        error(ok +
              "exclude = particles.volumeFraction=0.4\n[values]\nparticles.volumeFraction = 0.3\n"),
        HasSubstr("0.4 is not among the values"));
    EXPECT_THAT(error(ok + "typo = 1\n[values]\nparticles.volumeFraction = 0.3\n"),
                HasSubstr("unknown key sweep.typo"));
    EXPECT_THAT(error(ok + "steadyState = maybe\n[values]\nparticles.volumeFraction = 0.3\n"),
                HasSubstr("not a boolean"));
    try {
        SweepDict::read(dir_.path() / "missing");
        FAIL();
    } catch (const io::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("does not exist"));
    }
}

}  // namespace
}  // namespace pendular::sweep
