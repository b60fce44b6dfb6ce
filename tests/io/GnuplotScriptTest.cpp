// Tests of io::GnuplotScript: quoting, exact numbers, data blocks, curve plots, running gnuplot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "TempDirectory.hpp"
#include "io/GnuplotScript.hpp"

namespace pendular::io {
namespace {

TEST(GnuplotScript, QuotesAndNumbers) {
    EXPECT_EQ(GnuplotScript::quoted("it's"), "'it''s'");
    EXPECT_EQ(GnuplotScript::quoted("q*_cond"), "'q*_cond'");
    EXPECT_EQ(GnuplotScript::number(0.1), "0.1");
    EXPECT_EQ(GnuplotScript::number(1e-4), "1e-04");
    EXPECT_EQ(std::stod(GnuplotScript::number(1.0 / 3.0)), 1.0 / 3.0);  // reads back exactly
    EXPECT_EQ(GnuplotScript::number(std::nan("")), "NaN");
    EXPECT_EQ(GnuplotScript::number(-INFINITY), "-Inf");
}

TEST(GnuplotScript, HeaderAndDataBlocks) {
    GnuplotScript s("someTool", "table.csv");
    EXPECT_EQ(s.text().rfind("# Written by someTool (pendular ", 0), 0u);
    EXPECT_NE(s.text().find("set terminal pngcairo"), std::string::npos);
    EXPECT_EQ(s.addData({{1, 2}, {3, 4.5}}, "first"), "$data1");
    EXPECT_EQ(s.addData({}), "$data2");
    EXPECT_NE(s.text().find("# first\n$data1 << EOD\n1 2\n3 4.5\nEOD\n"), std::string::npos)
        << s.text();
}

TEST(GnuplotScript, CurvesAreSortedStyledAndTitled) {
    GnuplotScript s("t", "src");
    GnuplotScript::Axes axes;
    axes.xLabel = "phi";
    axes.yLabel = "q";
    axes.logy = true;
    s.plotCurves("/tmp/a.png", axes,
                 {{"with errors", {{0.6, 2, 0.1}, {0.5, 1, 0.2}}, GnuplotScript::Style::automatic},
                  {"no errors", {{1, 1, 0}, {2, 2, std::nan("")}}, GnuplotScript::Style::automatic},
                  {"empty", {}, GnuplotScript::Style::lines},
                  {"", {{1, 3}}, GnuplotScript::Style::lines}});
    const auto& t = s.text();
    EXPECT_NE(t.find("0.5 1 0.2\n0.6 2 0.1\n"), std::string::npos) << t;  // sorted by x
    EXPECT_NE(t.find("2 2 0\n"), std::string::npos) << t;                 // nan error: no bar
    EXPECT_NE(t.find("$data1 using 1:2:3 with yerrorlines"), std::string::npos) << t;
    EXPECT_NE(t.find("$data2 using 1:2 with linespoints"), std::string::npos) << t;
    EXPECT_NE(t.find("$data3 using 1:2 with lines linewidth 2 notitle"), std::string::npos) << t;
    EXPECT_EQ(t.find("'empty'"), std::string::npos) << t;  // a curve without points is left out
    EXPECT_NE(t.find("set logscale y\n"), std::string::npos);
    EXPECT_EQ(t.find("set logscale x\n"), std::string::npos);
    EXPECT_NE(t.find("set format y '%g'\n"), std::string::npos);  // decades, not 0.0010000
    EXPECT_EQ(t.find("set format x '%g'\n"), std::string::npos);
    EXPECT_NE(t.find("set output '/tmp/a.png'\nplot "), std::string::npos) << t;
    ASSERT_EQ(s.outputs().size(), 1u);
    // A second plot starts from clean axis settings.
    s.plotCurves("/tmp/b.png", {}, {{"x", {{1, 1}}, GnuplotScript::Style::points}});
    EXPECT_NE(s.text().find("unset logscale\n"), std::string::npos);
    EXPECT_NE(s.text().find("set format x\nset format y\n"), std::string::npos);
    EXPECT_EQ(s.outputs().size(), 2u);
    EXPECT_THROW(s.plotCurves("/tmp/c.png", {}, {{"none", {}, GnuplotScript::Style::lines}}),
                 std::invalid_argument);
}

TEST(GnuplotScript, MissingProgramSaysHowToInstallIt) {
    test::TempDirectory dir;
    GnuplotScript s("t", "src");
    s.setOutput(dir.path() / "x.png");
    const auto script = dir.path() / "sub" / "x.gp";
    s.write(script);
    EXPECT_TRUE(std::filesystem::exists(script));
    try {
        s.run("/nonexistent/gnuplot", script);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("gnuplot-nox"), std::string::npos) << msg;
        EXPECT_NE(msg.find(script.string()), std::string::npos) << msg;
    }
}

}  // namespace
}  // namespace pendular::io
