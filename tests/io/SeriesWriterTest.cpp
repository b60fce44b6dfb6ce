// Tests of SeriesWriter: CSV header, exact round trip of values, flushing, argument checks.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "TempDirectory.hpp"
#include "io/SeriesWriter.hpp"

namespace pendular::io {
namespace {

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<double> parseRow(const std::string& line) {
    std::vector<double> out;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) {
        double v = 0.0;
        const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        EXPECT_TRUE(ec == std::errc() && end == cell.data() + cell.size()) << cell;
        out.push_back(v);
    }
    return out;
}

TEST(SeriesWriterTest, WritesHeaderAndCreatesParentDirectories) {
    test::TempDirectory dir;
    const auto path = dir.path() / "postProcessing" / "deep" / "series.csv";
    SeriesWriter writer(path, {"time", "strain", "Z_c"});
    EXPECT_EQ(writer.path(), path);
    EXPECT_EQ(writer.columnNames().size(), 3u);
    EXPECT_EQ(test::TempDirectory::read(path), "time,strain,Z_c\n");
}

TEST(SeriesWriterTest, RowsRoundTripExactlyAndAreFlushedAtOnce) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.csv";
    const std::vector<double> row1{0.1, 1.0 / 3.0, -2.5e-17};
    const std::vector<double> row2{std::nextafter(1.0, 2.0), 6.02214076e23,
                                   std::numeric_limits<double>::denorm_min()};
    SeriesWriter writer(path, {"a", "b", "c"});
    writer.writeRow(row1);
    // Read while the writer is still open: a killed run must leave every finished row.
    auto text = lines(test::TempDirectory::read(path));
    ASSERT_EQ(text.size(), 2u);
    EXPECT_EQ(text[1], "0.1,0.3333333333333333,-2.5e-17");
    writer.writeRow(row2);
    text = lines(test::TempDirectory::read(path));
    ASSERT_EQ(text.size(), 3u);
    EXPECT_EQ(parseRow(text[1]), row1);
    EXPECT_EQ(parseRow(text[2]), row2);
}

TEST(SeriesWriterTest, NonFiniteValuesAreWrittenReadably) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.csv";
    SeriesWriter writer(path, {"a", "b", "c"});
    writer.writeRow({std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()});
    EXPECT_EQ(lines(test::TempDirectory::read(path)).at(1), "nan,inf,-inf");
}

TEST(SeriesWriterTest, WrongRowSizeThrowsAndWritesNothing) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.csv";
    SeriesWriter writer(path, {"a", "b"});
    EXPECT_THROW(writer.writeRow({1.0}), std::invalid_argument);
    EXPECT_THROW(writer.writeRow({1.0, 2.0, 3.0}), std::invalid_argument);
    EXPECT_EQ(test::TempDirectory::read(path), "a,b\n");
    writer.writeRow({1.0, 2.0});
    EXPECT_EQ(test::TempDirectory::read(path), "a,b\n1,2\n");
}

TEST(SeriesWriterTest, ExistingFileIsReplaced) {
    test::TempDirectory dir;
    dir.write("series.csv", "old,header\n1,2\n");
    SeriesWriter writer(dir.path() / "series.csv", {"time"});
    EXPECT_EQ(test::TempDirectory::read(dir.path() / "series.csv"), "time\n");
}

TEST(SeriesWriterTest, BadColumnNamesAreRejected) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.csv";
    EXPECT_THROW(SeriesWriter(path, {}), std::invalid_argument);
    EXPECT_THROW(SeriesWriter(path, {"a", ""}), std::invalid_argument);
    EXPECT_THROW(SeriesWriter(path, {"a,b"}), std::invalid_argument);
    EXPECT_THROW(SeriesWriter(path, {"a\nb"}), std::invalid_argument);
    EXPECT_THROW(SeriesWriter(path, {"\"a\""}), std::invalid_argument);
}

TEST(SeriesWriterTest, UnwritablePathThrows) {
    test::TempDirectory dir;
    dir.write("aFile", "x");
    EXPECT_THROW(SeriesWriter(dir.path() / "aFile" / "series.csv", {"a"}), std::exception);
}

TEST(SeriesWriterTest, AFullDiskIsNamedWithTheSystemsReason) {
    // /dev/full answers every write with ENOSPC, as a full disk does.
    test::TempDirectory dir;
    const auto path = dir.path() / "series.csv";
    std::filesystem::create_symlink("/dev/full", path);
    try {
        SeriesWriter writer(path, {"time", "strain"});
        ADD_FAILURE() << "no error for a full disk";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot write " + path.string() + ": No space left on device");
    }
    dir.write("aFile", "x");
    try {
        SeriesWriter writer(dir.path() / "aFile" / "series.csv", {"a"});
        ADD_FAILURE() << "no error for a file where a directory should be";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find((dir.path() / "aFile").string() + ": Not a directory"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace pendular::io
