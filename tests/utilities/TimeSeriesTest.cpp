// End-to-end tests of timeSeries: exact window statistics of a known series, CSV output, bad input.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "RunUtility.hpp"
#include "measure/BlockAverage.hpp"

namespace pendular::utilities::test {
namespace {

/// 24 rows, i = 0..23: time = 0.5 i, strain = 0.25 i (exact in binary), ramp = i,
/// constant = 3.5, gappy = i for even i and nan for odd i.
std::string knownSeries() {
    std::ostringstream s;
    s << "time,strain,ramp,constant,gappy\n";
    for (int i = 0; i < 24; ++i) {
        s << 0.5 * i << ',' << 0.25 * i << ',' << i << ",3.5,"
          << (i % 2 == 0 ? std::to_string(i) : "nan") << '\n';
    }
    return s.str();
}

struct Row {
    double mean, error;
    long samples;
    double min, max;
};

double number(const std::string& cell) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    EXPECT_TRUE(ec == std::errc() && end == cell.data() + cell.size()) << "'" << cell << "'";
    return v;
}

/// Parses column,mean,error,samples,min,max; checks the header; keeps the column order.
std::vector<std::pair<std::string, Row>> readOutput(const std::filesystem::path& file) {
    std::istringstream in(TempCase::read(file));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "column,mean,error,samples,min,max");
    std::vector<std::pair<std::string, Row>> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> c;
        std::istringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
        EXPECT_EQ(c.size(), 6u) << line;
        if (c.size() != 6) continue;
        rows.push_back(
            {c[0], {number(c[1]), number(c[2]), std::stol(c[3]), number(c[4]), number(c[5])}});
    }
    return rows;
}

std::map<std::string, Row> byName(const std::vector<std::pair<std::string, Row>>& rows) {
    return {rows.begin(), rows.end()};
}

double blockError(int first, int last, int step) {
    measure::BlockAverage avg;
    for (int i = first; i <= last; i += step) avg.add(i);
    return avg.error();
}

class TimeSeriesTest : public ::testing::Test {
protected:
    void SetUp() override { dir.write("postProcessing/series.csv", knownSeries()); }
    RunResult run(const std::string& args) const {
        return runUtility("timeSeries", "--case " + dir.quoted() + " " + args);
    }
    std::filesystem::path defaultOutput() const {
        return dir.path() / "postProcessing" / "timeSeries.csv";
    }
    TempCase dir;
};

TEST_F(TimeSeriesTest, WindowInStrainGivesExactStatistics) {
    // strain in [2, 5.75] selects i = 8..23.
    const auto r = run("--from 2 --to 5.75 --columns ramp,constant,gappy");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto rows = readOutput(defaultOutput());
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].first, "ramp");
    EXPECT_EQ(rows[1].first, "constant");
    EXPECT_EQ(rows[2].first, "gappy");

    const Row& ramp = rows[0].second;
    EXPECT_EQ(ramp.mean, 15.5);
    EXPECT_EQ(ramp.error, blockError(8, 23, 1));
    // 16 values spaced 1: levels of 16 and 8 blocks; the 8 pair means (spacing 2) give
    // sqrt(var/(n-1)) = sqrt(21/7) = sqrt(3), the largest estimate.
    EXPECT_NEAR(ramp.error, std::sqrt(3.0), 1e-14);
    EXPECT_EQ(ramp.samples, 16);
    EXPECT_EQ(ramp.min, 8.0);
    EXPECT_EQ(ramp.max, 23.0);

    const Row& constant = rows[1].second;
    EXPECT_EQ(constant.mean, 3.5);
    EXPECT_EQ(constant.error, 0.0);
    EXPECT_EQ(constant.samples, 16);
    EXPECT_EQ(constant.min, 3.5);
    EXPECT_EQ(constant.max, 3.5);

    // nan rows are left out: the even i = 8..22 remain.
    const Row& gappy = rows[2].second;
    EXPECT_EQ(gappy.mean, 15.0);
    EXPECT_EQ(gappy.error, blockError(8, 22, 2));
    EXPECT_NEAR(gappy.error, std::sqrt(3.0), 1e-14);
    EXPECT_EQ(gappy.samples, 8);
    EXPECT_EQ(gappy.min, 8.0);
    EXPECT_EQ(gappy.max, 22.0);

    EXPECT_NE(r.output.find("16 rows"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("ramp"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("15.5"), std::string::npos) << r.output;
}

TEST_F(TimeSeriesTest, DefaultIsWholeSeriesAndEveryColumnInFileOrder) {
    const auto r = run("");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto rows = readOutput(defaultOutput());
    ASSERT_EQ(rows.size(), 5u);
    const std::vector<std::string> names = {"time", "strain", "ramp", "constant", "gappy"};
    for (std::size_t k = 0; k < names.size(); ++k) EXPECT_EQ(rows[k].first, names[k]);
    const auto m = byName(rows);
    EXPECT_EQ(m.at("ramp").mean, 11.5);
    EXPECT_EQ(m.at("ramp").samples, 24);
    EXPECT_EQ(m.at("ramp").error, blockError(0, 23, 1));
    EXPECT_EQ(m.at("strain").min, 0.0);
    EXPECT_EQ(m.at("strain").max, 5.75);
    EXPECT_EQ(m.at("time").max, 11.5);
    EXPECT_EQ(m.at("gappy").samples, 12);
}

TEST_F(TimeSeriesTest, OneSidedWindowAndOverTime) {
    // time in [4, 11.5] is again i = 8..23; --from alone runs to the end.
    const auto r = run("--over time --from 4 --columns ramp");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto m = byName(readOutput(defaultOutput()));
    EXPECT_EQ(m.at("ramp").mean, 15.5);
    EXPECT_EQ(m.at("ramp").samples, 16);

    // --to alone starts at the first row; both ends are inclusive.
    const auto r2 = run("--to 1 --columns ramp");
    ASSERT_EQ(r2.status, 0) << r2.output;
    const auto m2 = byName(readOutput(defaultOutput()));
    EXPECT_EQ(m2.at("ramp").samples, 5);
    EXPECT_EQ(m2.at("ramp").mean, 2.0);
    EXPECT_EQ(m2.at("ramp").max, 4.0);
}

TEST_F(TimeSeriesTest, WindowIsInTimeWhenThereIsNoStrainColumn) {
    dir.write("postProcessing/series.csv", "time,overlap\n0,1\n1,2\n2,3\n3,5\n");
    const auto r = run("--from 1 --to 2");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto m = byName(readOutput(defaultOutput()));
    EXPECT_EQ(m.at("overlap").mean, 2.5);
    EXPECT_EQ(m.at("overlap").samples, 2);
    EXPECT_NE(r.output.find("time in"), std::string::npos) << r.output;
}

TEST_F(TimeSeriesTest, DefaultWindowIsTheAveragingWindowOfTheSummary) {
    dir.write("postProcessing/summary.json",
              "{\"averageFromStrain\": 2, \"averageFromTime\": 9}\n");
    const auto r = run("--columns ramp");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(byName(readOutput(defaultOutput())).at("ramp").samples, 16);  // strain >= 2
    EXPECT_NE(r.output.find("summary.json"), std::string::npos) << r.output;

    const auto overTime = run("--columns ramp --over time");
    ASSERT_EQ(overTime.status, 0) << overTime.output;
    EXPECT_EQ(byName(readOutput(defaultOutput())).at("ramp").samples, 6);  // time >= 9: i >= 18

    const auto whole = run("--columns ramp --from 0");
    ASSERT_EQ(whole.status, 0) << whole.output;
    EXPECT_EQ(byName(readOutput(defaultOutput())).at("ramp").samples, 24);

    // Another --over column has no averaging start: the whole series.
    const auto overRamp = run("--columns constant --over ramp");
    ASSERT_EQ(overRamp.status, 0) << overRamp.output;
    EXPECT_EQ(byName(readOutput(defaultOutput())).at("constant").samples, 24);
}

TEST_F(TimeSeriesTest, OutputOptionWritesThere) {
    const auto out = dir.path() / "elsewhere" / "stats.csv";
    const auto r = run("--columns constant --output '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(std::filesystem::exists(defaultOutput()));
    const auto rows = readOutput(out);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].second.mean, 3.5);
}

struct BadCase {
    const char* name;
    const char* args;
    std::vector<std::string> expect;
};

TEST_F(TimeSeriesTest, BadInputExitsWithStatusTwoAndWritesNothing) {
    const std::vector<BadCase> cases = {
        {"unknown column", "--columns ramp,nope", {"unknown column 'nope'", "ramp", "constant"}},
        {"unknown --over", "--over shear", {"unknown column 'shear'"}},
        {"empty window", "--from 100", {"empty window", "strain", "5.75"}},
        {"from after to", "--from 3 --to 2", {"empty window"}},
        {"window between rows", "--from 1.1 --to 1.2", {"empty window"}},
        {"not a number", "--from abc", {"from"}},
        {"unknown option", "--form 2", {"form"}},
        {"positional argument", "ramp", {"ramp"}},
        {"empty list item", "--columns ramp,,constant", {"empty column name"}},
    };
    for (const auto& c : cases) {
        const auto r = run(c.args);
        EXPECT_EQ(r.status, 2) << c.name << ": " << r.output;
        EXPECT_NE(r.output.find("timeSeries: error:"), std::string::npos) << c.name;
        for (const auto& e : c.expect) {
            EXPECT_NE(r.output.find(e), std::string::npos)
                << c.name << ": expected '" << e << "' in: " << r.output;
        }
        EXPECT_FALSE(std::filesystem::exists(defaultOutput())) << c.name;
    }
}

TEST(TimeSeriesInput, MissingSeriesFileOrCaseIsStatusTwo) {
    TempCase dir;
    const auto r = runUtility("timeSeries", "--case " + dir.quoted());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("series.csv"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;

    const auto r2 = runUtility("timeSeries", "--case " + dir.quoted("noSuchCase"));
    EXPECT_EQ(r2.status, 2) << r2.output;
    EXPECT_NE(r2.output.find("noSuchCase"), std::string::npos) << r2.output;
}

TEST(TimeSeriesInput, MalformedOrEmptySeriesIsStatusTwo) {
    TempCase dir;
    dir.write("postProcessing/series.csv", "time,strain\n0,0\n1,x\n");
    const auto r = runUtility("timeSeries", "--case " + dir.quoted());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("series.csv:3"), std::string::npos) << r.output;

    dir.write("postProcessing/series.csv", "time,strain\n");
    const auto r2 = runUtility("timeSeries", "--case " + dir.quoted());
    EXPECT_EQ(r2.status, 2) << r2.output;
    EXPECT_NE(r2.output.find("no data rows"), std::string::npos) << r2.output;
}

TEST(TimeSeriesInput, HelpAndVersion) {
    const auto r = runUtility("timeSeries", "--help");
    EXPECT_EQ(r.status, 0);
    for (const char* s : {"Usage: timeSeries", "--from", "--to", "--over", "--columns", "--output",
                          "--case", "column,mean,error,samples,min,max"}) {
        EXPECT_NE(r.output.find(s), std::string::npos) << s;
    }
    const auto v = runUtility("timeSeries", "--version");
    EXPECT_EQ(v.status, 0);
    EXPECT_NE(v.output.find("pendular"), std::string::npos) << v.output;
}

}  // namespace
}  // namespace pendular::utilities::test
