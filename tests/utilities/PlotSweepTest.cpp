// End-to-end tests of plotSweep: lines per group, --where, --ratio, log axes, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "RunUtility.hpp"

namespace pendular::utilities::test {
namespace {

namespace fs = std::filesystem;

/// A small regime-map table: models C and A, two Γ, two γ*; a failed run without numbers, a
/// run still going, a C point with q* = 0.
std::string sweepTable() {
    return "status,steadyState,model,phi,gammaStar,Gamma,qcondStar,qcondStarError,Zc,ZcError,"
           "Zb\n"
           "done,converged,C,0.5,1e-4,0.01,0.02,0.001,4,0.1,4.4\n"
           "done,converged,C,0.6,1e-4,0.01,0.05,0.002,5,0.1,5.5\n"
           "done,converged,C,0.3,0.0001,0.01,0.004,0.0005,2,0.05,2.2\n"
           "done,converged,C,0.5,1e-4,1,0,0.001,4,0.1,4\n"
           "done,maxStrain,C,0.6,1e-4,1,0.009,0.001,5,0.1,5\n"
           "done,converged,C,0.5,1e-2,0.01,0.2,0.01,3,0.1,3\n"
           "failed,,C,0.64,1e-4,0.01,,,,,\n"
           "running,,C,0.62,1e-4,0.01,nan,nan,nan,nan,nan\n"
           "done,fixed,A,0.5,1e-4,0.01,0.1,0.01,4,0.1,4\n";
}

class PlotSweepTest : public ::testing::Test {
protected:
    void SetUp() override { dir.write("postProcessing/sweep.csv", sweepTable()); }
    RunResult run(const std::string& args) const {
        return runUtility("plotSweep", "--case " + dir.quoted() + " " + args);
    }
    fs::path out(const std::string& name) const { return dir.path() / name; }
    TempCase dir;
};

TEST_F(PlotSweepTest, OneLinePerGroupWithErrorBarsAndOnlyDoneRows) {
    if (!gnuplotAvailable()) GTEST_SKIP() << "gnuplot with pngcairo is not installed";
    const auto png = out("q.png");
    const auto r =
        run("--x phi --y qcondStar --group model,Gamma --where gammaStar=1e-4 "
            "--output '" +
            png.string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string bytes = TempCase::read(png);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const std::string script = TempCase::read(out("q.gp"));
    // γ* = 0.0001 written another way is the same number; sorted by φ; the failed and running
    // rows and the γ* = 10⁻² row are left out.
    EXPECT_NE(script.find("# curve model=C, Gamma=0.01\n$data2 << EOD\n0.3 0.004 5e-04\n"
                          "0.5 0.02 0.001\n0.6 0.05 0.002\nEOD\n"),
              std::string::npos)
        << script;
    EXPECT_NE(script.find("# curve model=C, Gamma=1\n$data3 << EOD\n0.5 0 0.001\n"
                          "0.6 0.009 0.001\nEOD\n"),
              std::string::npos)
        << script;
    // Groups sorted: text A before C, then Γ by value.
    EXPECT_NE(script.find("# curve model=A, Gamma=0.01\n$data1 << EOD\n0.5 0.1 0.01\nEOD\n"),
              std::string::npos)
        << script;
    EXPECT_EQ(script.find("0.64"), std::string::npos) << script;
    EXPECT_EQ(script.find("0.2 0.01"), std::string::npos) << script;
    EXPECT_NE(script.find("with yerrorlines"), std::string::npos) << script;
    EXPECT_NE(script.find("title 'model=C, Gamma=0.01'"), std::string::npos) << script;
    EXPECT_NE(script.find("set xlabel 'phi'\nset ylabel 'qcondStar'"), std::string::npos) << script;
    EXPECT_NE(r.output.find("2 rows left out: status is not done"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 rows left out by --where"), std::string::npos) << r.output;
}

TEST_F(PlotSweepTest, RatioPropagatesErrorsAndLogAxesDropNonPositiveValues) {
    const auto r =
        run("--x phi --ratio qcondStar/Zc --where model=C --where Gamma=0.01 "
            "--where gammaStar=1e-4 --logy --script-only");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto script =
        TempCase::read(dir.path() / "postProcessing" / "sweep_qcondStar_Zc_vs_phi.gp");
    // 0.02/4 = 0.005 with error 0.005 · hypot(0.001/0.02, 0.1/4).
    const auto line = script.find("\n0.5 0.005 ");
    ASSERT_NE(line, std::string::npos) << script;
    EXPECT_NEAR(std::stod(script.substr(line + 11)), 0.005 * std::hypot(0.001 / 0.02, 0.1 / 4),
                1e-15)
        << script;
    EXPECT_NE(script.find("set logscale y\n"), std::string::npos);
    EXPECT_NE(script.find("set ylabel 'qcondStar/Zc'"), std::string::npos) << script;

    // Zb has no error column: no bars. q* = 0 cannot go on a log axis: dropped with a note.
    const auto noErrors =
        run("--x phi --ratio Zb/Zc --script-only --output '" + out("zb.png").string() + "'");
    ASSERT_EQ(noErrors.status, 0) << noErrors.output;
    const auto zb = TempCase::read(out("zb.gp"));
    EXPECT_EQ(zb.find("yerrorlines"), std::string::npos) << zb;
    EXPECT_NE(zb.find("0.5 1.1 0\n"), std::string::npos) << zb;

    const auto logy = run("--x phi --y qcondStar --logy --logx --script-only --output '" +
                          out("log.png").string() + "'");
    ASSERT_EQ(logy.status, 0) << logy.output;
    EXPECT_NE(logy.output.find("1 rows dropped: qcondStar <= 0 on the logarithmic y axis"),
              std::string::npos)
        << logy.output;
    EXPECT_EQ(TempCase::read(out("log.gp")).find("0.5 0 0.001"), std::string::npos);
}

TEST_F(PlotSweepTest, AnyTableWithLinesAndAxisLabels) {
    // A table that is not a sweep (no status column): a time series per run, as the
    // binaryCollision/modelsB2vsC tutorial writes it; points sorted by x within a line.
    dir.write("curves.csv",
              "run,timeOverContactTime,bridgeVolumeStar\nB2,0.5,0.13\nB2,0,0\nC,0,0\n"
              "C,0.5,0.05\nC,1,0.08\n");
    const auto r = runUtility("plotSweep", "--table " + dir.quoted("curves.csv") +
                                               " --x timeOverContactTime --y bridgeVolumeStar "
                                               "--group run --lines --xlabel t/t_c --ylabel "
                                               "'V_b/L_p,0' --script-only");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string script =
        TempCase::read(out("curves_bridgeVolumeStar_vs_timeOverContactTime.gp"));
    EXPECT_NE(script.find("# curve run=B2\n$data1 << EOD\n0 0 0\n0.5 0.13 0\nEOD\n"),
              std::string::npos)
        << script;
    EXPECT_NE(script.find("with lines"), std::string::npos) << script;
    EXPECT_EQ(script.find("errorlines"), std::string::npos) << script;
    EXPECT_NE(script.find("set xlabel 't/t_c'\nset ylabel 'V_b/L_p,0'"), std::string::npos)
        << script;
    EXPECT_NE(r.output.find("no status column"), std::string::npos) << r.output;
}

TEST_F(PlotSweepTest, BadInputIsStatusTwoAndWritesNothing) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--x phi --y qcondstar", "unknown column 'qcondstar'"},
        {"--x phii --y qcondStar", "unknown column 'phii'"},
        {"--x phi --y qcondStar --group model,Gama", "unknown column 'Gama'"},
        {"--x phi --y qcondStar --where gamma=1", "unknown column 'gamma'"},
        {"--x phi --y qcondStar --where gammaStar", "column=value"},
        {"--x phi --ratio Zb", "A/B"},
        {"--x phi --ratio Zb/Zc --y Zc", "one of --y"},
        {"--y Zc", "--x COLUMN is required"},
        {"--x phi --y Zc --where model=D", "nothing to plot"},
        {"--x phi --y model", "'C' is not a number"},
    };
    for (const auto& [args, expect] : cases) {
        const auto r = run(args + " --output '" + out("bad.png").string() + "'");
        EXPECT_EQ(r.status, 2) << args << ": " << r.output;
        EXPECT_NE(r.output.find(expect), std::string::npos) << args << ": " << r.output;
        EXPECT_NE(r.output.find("plotSweep: error:"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(out("bad.gp")));
    EXPECT_FALSE(fs::exists(out("bad.png")));
    const auto missing =
        runUtility("plotSweep", "--table " + dir.quoted("none.csv") + " --x a --y b");
    EXPECT_EQ(missing.status, 2) << missing.output;
    EXPECT_NE(missing.output.find("does not exist"), std::string::npos) << missing.output;
}

TEST(PlotSweepInput, HelpAndMissingGnuplot) {
    const auto help = runUtility("plotSweep", "--help");
    EXPECT_EQ(help.status, 0);
    for (const char* s : {"Usage: plotSweep", "--ratio", "--where", "--group", "--logy",
                          "--gnuplot", "status is done"}) {
        EXPECT_NE(help.output.find(s), std::string::npos) << s;
    }
    TempCase dir;
    dir.write("t.csv", "x,y\n1,2\n2,3\n");
    const auto r = runUtility("plotSweep", "--table " + dir.quoted("t.csv") +
                                               " --x x --y y --gnuplot /nonexistent/gnuplot");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("gnuplot-nox"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("no status column"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir.path() / "t_y_vs_x.gp"));
}

// A nan error (a point whose block average has too few blocks) is not drawn as a zero error
// bar, which would look exact: the point gets an open symbol of its own and no bar, the line
// still runs through it, and a warning names the rows and the column.
TEST_F(PlotSweepTest, ANanErrorIsSaidAndNotDrawnAsAZeroBar) {
    TempCase t;
    t.write("t.csv",
            "status,phi,qcondStar,qcondStarError\n"
            "done,0.3,0.1,0.01\n"
            "done,0.4,0.2,nan\n"
            "done,0.5,0.3,0.02\n"
            "done,0.6,0.4,nan\n");
    const auto r = runUtility("plotSweep", "--table " + t.quoted("t.csv") +
                                               " --x phi --y qcondStar --script-only --output " +
                                               t.quoted("q.png"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("plotSweep: warning: 2 rows plotted have no error: qcondStarError "
                            "is not a finite number (nan) in rows 2, 4 of "),
              std::string::npos)
        << r.output;
    const std::string script = TempCase::read(t.path() / "q.gp");
    // The bars: the two points with an error only; the open symbols: the two without.
    EXPECT_NE(script.find("(known errors)\n$data2 << EOD\n0.3 0.1 0.01\n0.5 0.3 0.02\nEOD\n"),
              std::string::npos)
        << script;
    EXPECT_NE(script.find("(error unknown)\n$data3 << EOD\n0.4 0.2 0\n0.6 0.4 0\nEOD\n"),
              std::string::npos)
        << script;
    EXPECT_NE(script.find("$data1 using 1:2 with lines linewidth 2 linecolor 1 notitle"),
              std::string::npos)
        << script;
    EXPECT_NE(
        script.find("$data2 using 1:2:3 with yerrorlines linewidth 2 pointtype 5 linecolor 1"),
        std::string::npos)
        << script;
    EXPECT_NE(script.find("$data3 using 1:2 with points pointsize 1.5 pointtype 4 linecolor 1 "
                          "title 'qcondStar: error unknown, no bar'"),
              std::string::npos)
        << script;
    // A table whose errors are all known draws as before, without a warning.
    t.write("k.csv", "phi,qcondStar,qcondStarError\n0.3,0.1,0.01\n0.4,0.2,0.03\n");
    const auto k = runUtility(
        "plotSweep", "--table " + t.quoted("k.csv") + " --x phi --y qcondStar --script-only");
    ASSERT_EQ(k.status, 0) << k.output;
    EXPECT_EQ(k.output.find("warning"), std::string::npos) << k.output;
}

}  // namespace
}  // namespace pendular::utilities::test
