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

TEST_F(SweepDictTest, SolverAndSteadyStateGivenTwiceAreRefused) {
    const std::string values = "[values]\nparticles.volumeFraction = 0.3\n";
    const auto twice =
        error("[sweep]\nsolver = shearFlowLiquid\nsolver = shearFlowHeat\n" + values);
    EXPECT_THAT(twice, HasSubstr("sweepDict:3: sweep.solver is given twice (first on line 2)"));
    EXPECT_THAT(
        error("[sweep]\nsolver = staticBed\nsteadyState = true\nsteadyState = false\n" + values),
        HasSubstr("sweepDict:4: sweep.steadyState is given twice"));
}

// The parser of the case files: what is not plain UTF-8 text is refused with its line and
// column, and never echoed.
TEST_F(SweepDictTest, TextThatIsNotPlainIsRefusedWithoutEchoingIt) {
    const std::string body = "[sweep]\nsolver = shearFlowLiquid\n[values]\n";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"\xEF\xBB\xBF" + body + "particles.volumeFraction = 0.3\n", "byte-order mark"},
        {body + "particles.volumeFraction = 0.3 \xFF\xFE\n",
         "sweepDict:4: contains bytes that are not UTF-8"},
        {body + "particles.volumeFraction = 0.3 \x1B[31m\n",
         "sweepDict:4: contains the control character 0x1b"},
        {body + std::string("particles.volumeFraction = 0.3\0 0.4\n", 36),
         "sweepDict:4: contains a NUL byte"}};
    for (const auto& [text, expected] : cases) {
        const auto e = error(text);
        EXPECT_THAT(e, HasSubstr(expected));
        for (const char c : e)
            EXPECT_TRUE(c == '\t' || (c >= 0x20 && c != 0x7F)) << "raw byte in: " << e;
    }
}

TEST_F(SweepDictTest, TheSameNumberTwiceIsRefused) {
    const std::string ok = "[sweep]\nsolver = shearFlowLiquid\n[values]\n";
    EXPECT_THAT(error(ok + "particles.volumeFraction = 0.5 0.50 5e-1\n"),
                HasSubstr("sweepDict:4: values.particles.volumeFraction lists '0.5' and '0.50', "
                          "the same number, twice"));
    EXPECT_THAT(error(ok + "shear.gammaStar = 1e-3 0.001\n"), HasSubstr("the same number"));
    // Words are compared as written.
    const auto d = SweepDict::read(write(ok + "liquid.model = A B1 C\n"));
    EXPECT_EQ(d.values[0].second.size(), 3u);
}

TEST_F(SweepDictTest, AnExcludeMatchesItsValueByNumber) {
    const auto d =
        SweepDict::read(write("[sweep]\nsolver = shearFlowLiquid\nexclude = shear.gammaStar=0.001\n"
                              "[values]\nshear.gammaStar = 1e-3 1e-2\n"));
    ASSERT_EQ(d.excludes.size(), 1u);
    EXPECT_EQ(d.excludes[0].at("shear.gammaStar"), "1e-3");  // as the list writes it
}

TEST_F(SweepDictTest, AGridBeyondTheBoundIsRefusedBeforeItIsBuilt) {
    std::string list;
    for (int k = 1; k <= 1000; ++k) list += std::to_string(k) + " ";
    const std::string text = "[sweep]\nsolver = shearFlowLiquid\n[values]\nrun.seed = " + list +
                             "\nparticles.boxLength = " + list + "\nrun.threads = " + list + "\n";
    EXPECT_THAT(error(text), HasSubstr("sweepDict:5: values.particles.boxLength makes the grid "
                                       "1000000 points or more"));
    EXPECT_THAT(error(text), HasSubstr("at most 100000"));
}

}  // namespace
}  // namespace pendular::sweep
