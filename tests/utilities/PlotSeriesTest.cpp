// End-to-end tests of plotSeries: PNGs of a series and of a sweep table, the script, bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "RunUtility.hpp"

namespace pendular::utilities::test {
namespace {

namespace fs = std::filesystem;

#define REQUIRE_GNUPLOT() \
    if (!gnuplotAvailable()) GTEST_SKIP() << "gnuplot with the pngcairo terminal is not installed"

void expectPng(const fs::path& file) {
    ASSERT_TRUE(fs::exists(file)) << file;
    const std::string bytes = TempCase::read(file);
    ASSERT_GT(bytes.size(), 8u) << file;
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << file;
}

/// A shear-like series: strain, time, the default quantities, an extra column; qconvStar is
/// nan throughout (nothing to plot).
std::string shearSeries() {
    std::ostringstream s;
    s << "time,strain,qcondStar,qconvStar,Zc,Zb,pcStar,maxOverlapOverDiameter\n";
    for (int i = 0; i < 20; ++i) {
        s << 0.01 * i << ',' << 0.1 * i << ',' << 0.2 + 0.01 * (i % 3) << ",nan," << 4 + 0.1 * i
          << ',' << 2 - 0.05 * i << ',' << 1e-3 * (1 + i % 2) << ',' << 1e-3 << '\n';
    }
    return s.str();
}

class PlotSeriesTest : public ::testing::Test {
protected:
    void SetUp() override { dir.write("postProcessing/series.csv", shearSeries()); }
    RunResult run(const std::string& args) const {
        return runUtility("plotSeries", "--case " + dir.quoted() + " " + args);
    }
    fs::path plots() const { return dir.path() / "postProcessing" / "plots"; }
    TempCase dir;
};

TEST_F(PlotSeriesTest, DefaultPlotsThePresentQuantitiesAgainstStrain) {
    REQUIRE_GNUPLOT();
    const auto r = run("");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* q : {"qcondStar", "Zc", "Zb", "pcStar"}) {
        expectPng(plots() / (std::string(q) + ".png"));
    }
    // All-nan column: noted and skipped; columns outside the default set are not plotted.
    EXPECT_FALSE(fs::exists(plots() / "qconvStar.png"));
    EXPECT_NE(r.output.find("qconvStar"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(plots() / "maxOverlapOverDiameter.png"));

    const std::string script = TempCase::read(plots() / "plotSeries.gp");
    EXPECT_NE(script.find("set terminal pngcairo"), std::string::npos) << script;
    EXPECT_NE(script.find("set xlabel 'strain'"), std::string::npos) << script;
    EXPECT_NE(script.find("using 2:5"), std::string::npos) << script;  // strain : Zc
}

TEST_F(PlotSeriesTest, ColumnsAndOutputDirChooseWhatAndWhere) {
    REQUIRE_GNUPLOT();
    const auto out = dir.path() / "figures";
    const auto r =
        run("--columns Zc,maxOverlapOverDiameter --over time --output-dir '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    expectPng(out / "Zc.png");
    expectPng(out / "maxOverlapOverDiameter.png");
    EXPECT_FALSE(fs::exists(out / "Zb.png"));
    EXPECT_FALSE(fs::exists(plots()));
    const std::string script = TempCase::read(out / "plotSeries.gp");
    EXPECT_NE(script.find("using 1:5"), std::string::npos) << script;  // time : Zc
}

TEST_F(PlotSeriesTest, TimeIsTheAxisWithoutStrainAndOtherColumnsAreTheDefault) {
    REQUIRE_GNUPLOT();
    dir.write("postProcessing/series.csv", "time,overlap,normalForce\n0,0,0\n1,2e-6,3\n2,1e-6,1\n");
    const auto r = run("");
    ASSERT_EQ(r.status, 0) << r.output;
    expectPng(plots() / "overlap.png");
    expectPng(plots() / "normalForce.png");
    EXPECT_FALSE(fs::exists(plots() / "time.png"));
    EXPECT_NE(TempCase::read(plots() / "plotSeries.gp").find("set xlabel 'time [s]'"),
              std::string::npos);
}

TEST_F(PlotSeriesTest, MissingGnuplotIsStatusOneWithAClearMessage) {
    const auto r = run("--gnuplot /nonexistent/gnuplot");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("gnuplot"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("gnuplot-nox"), std::string::npos) << r.output;
    // The script is still there for a machine that has gnuplot.
    EXPECT_TRUE(fs::exists(plots() / "plotSeries.gp"));

    const auto noPath =
        runUtility("plotSeries", "--case " + dir.quoted(), "/usr/bin/env PATH=/nonexistent");
    EXPECT_EQ(noPath.status, 1) << noPath.output;
    EXPECT_NE(noPath.output.find("gnuplot-nox"), std::string::npos) << noPath.output;
}

TEST_F(PlotSeriesTest, ScriptOnlyDoesNotNeedGnuplot) {
    const auto r = run("--script-only --gnuplot /nonexistent/gnuplot");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(plots() / "plotSeries.gp"));
    EXPECT_FALSE(fs::exists(plots() / "Zc.png"));
}

TEST_F(PlotSeriesTest, BadInputIsStatusTwo) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--columns Zc,nope", "unknown column 'nope'"},
        {"--over shear", "unknown column 'shear'"},
        {"--columns qconvStar", "nothing to plot"},
        {"--sweep table.csv", "unrecognised option '--sweep'"},  // plotSweep's now
        {"--logx", "unrecognised option '--logx'"},
        {"--colums Zc", "colums"},
    };
    for (const auto& [args, expect] : cases) {
        const auto r = run(args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.output;
        EXPECT_NE(r.output.find(expect), std::string::npos) << args << ": " << r.output;
    }
    EXPECT_FALSE(fs::exists(plots()));
}

TEST(PlotSeriesInput, MissingSeriesFileIsStatusTwo) {
    TempCase dir;
    const auto r = runUtility("plotSeries", "--case " + dir.quoted());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("series.csv"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
}

TEST(PlotSeriesInput, HelpNamesItsOptionsAndPointsToPlotSweepForTables) {
    const auto r = runUtility("plotSeries", "--help");
    EXPECT_EQ(r.status, 0);
    for (const char* s : {"Usage: plotSeries", "--columns", "--over", "--output-dir", "--case",
                          "pngcairo", "plotSweep"}) {
        EXPECT_NE(r.output.find(s), std::string::npos) << s;
    }
}

}  // namespace
}  // namespace pendular::utilities::test
