// Tests of io::SeriesReader: header, numbers and text, column selection, and its input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "TempDirectory.hpp"
#include "io/InputError.hpp"
#include "io/SeriesReader.hpp"

namespace pendular::io {
namespace {

using test::TempDirectory;

template <class F>
std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}

TEST(SeriesReaderTest, ReadsHeaderNumbersAndText) {
    TempDirectory dir;
    dir.write("t.csv", "series, x ,y\r\nA,0.5,1e-3\r\n\nB,-inf,nan\r\n");
    const SeriesReader t(dir.path() / "t.csv");
    EXPECT_EQ(t.columnNames(), (std::vector<std::string>{"series", "x", "y"}));
    EXPECT_EQ(t.rows(), 2u);
    EXPECT_EQ(t.columnIndex("y"), 2u);
    EXPECT_TRUE(t.hasColumn("x"));
    EXPECT_FALSE(t.hasColumn("z"));
    EXPECT_EQ(t.text("series"), (std::vector<std::string>{"A", "B"}));
    const auto x = t.numbers("x");
    EXPECT_EQ(x[0], 0.5);
    EXPECT_TRUE(std::isinf(x[1]) && x[1] < 0);
    const auto y = t.numbers("y");
    EXPECT_EQ(y[0], 1e-3);
    EXPECT_TRUE(std::isnan(y[1]));
}

TEST(SeriesReaderTest, SelectColumns) {
    TempDirectory dir;
    dir.write("s.csv", "time,strain,Zc\n0,0,1\n");
    const SeriesReader s(dir.path() / "s.csv");
    EXPECT_EQ(s.selectColumns(""), s.columnNames());
    EXPECT_EQ(s.selectColumns("Zc,time"), (std::vector<std::string>{"Zc", "time"}));
    const auto msg = inputErrorOf([&] { s.selectColumns("Zc,Zb"); });
    EXPECT_NE(msg.find("unknown column 'Zb'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("time, strain, Zc"), std::string::npos) << msg;
    EXPECT_NE(inputErrorOf([&] { s.selectColumns("Zc,Zc"); }).find("twice"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { s.selectColumns("Zc,"); }).find("empty"), std::string::npos);
}

TEST(SeriesReaderTest, SingleCellsOfRowsInUse) {
    // A sweep table: the failed run's row has no numbers, which only matters when it is read.
    TempDirectory dir;
    dir.write("sweep.csv", "status,phi,qcondStar\ndone,0.5,1e-3\nfailed,0.6,\n\ndone,0.64,2\n");
    const SeriesReader t(dir.path() / "sweep.csv");
    EXPECT_EQ(t.cell(1, "status"), "failed");
    EXPECT_EQ(t.number(0, "qcondStar"), 1e-3);
    EXPECT_EQ(t.number(2, "phi"), 0.64);
    EXPECT_EQ(t.lineNumber(2), 5u);
    const auto msg = inputErrorOf([&] { t.number(1, "qcondStar"); });
    EXPECT_NE(msg.find("sweep.csv:3: column 'qcondStar': '' is not a number"), std::string::npos)
        << msg;
    EXPECT_NE(inputErrorOf([&] { t.cell(0, "Gamma"); }).find("unknown column 'Gamma'"),
              std::string::npos);
    EXPECT_EQ(SeriesReader::parseNumber("1e-4"), 1e-4);
    EXPECT_TRUE(std::isnan(*SeriesReader::parseNumber("nan")));
    EXPECT_FALSE(SeriesReader::parseNumber("done"));
    EXPECT_FALSE(SeriesReader::parseNumber("1.5x"));
    EXPECT_FALSE(SeriesReader::parseNumber(""));
}

TEST(SeriesReaderTest, InputErrorsNameFileAndLine) {
    TempDirectory dir;
    const auto missing = inputErrorOf([&] { SeriesReader(dir.path() / "none.csv"); });
    EXPECT_NE(missing.find("none.csv' does not exist"), std::string::npos) << missing;

    dir.write("empty.csv", "");
    EXPECT_NE(inputErrorOf([&] { SeriesReader(dir.path() / "empty.csv"); }).find("no header"),
              std::string::npos);

    dir.write("dup.csv", "a,b,a\n");
    EXPECT_NE(inputErrorOf([&] { SeriesReader(dir.path() / "dup.csv"); }).find("twice"),
              std::string::npos);

    dir.write("short.csv", "a,b\n1,2\n3\n");
    const auto shortRow = inputErrorOf([&] { SeriesReader(dir.path() / "short.csv"); });
    EXPECT_NE(shortRow.find("short.csv:3"), std::string::npos) << shortRow;

    dir.write("text.csv", "a,b\n1,2\n3,4x\n");
    const SeriesReader text(dir.path() / "text.csv");
    const auto notNumber = inputErrorOf([&] { text.numbers("b"); });
    EXPECT_NE(notNumber.find("text.csv:3"), std::string::npos) << notNumber;
    EXPECT_NE(notNumber.find("'4x' is not a number"), std::string::npos) << notNumber;
    EXPECT_EQ(text.numbers("a"), (std::vector<double>{1, 3}));
}

}  // namespace
}  // namespace pendular::io
