// Tests of SeriesH5Writer: datasets and attributes of series.h5 read back through HDF5, the same
// rows as series.csv, rows on disk after each append (also after a kill), resume truncation.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "TempDirectory.hpp"
#include "io/InputError.hpp"
#include "io/SeriesH5Writer.hpp"
#include "io/SeriesWriter.hpp"
#include "support/ExpectInputError.hpp"

namespace pendular::io {
namespace {

using Column = SeriesH5Writer::Column;
using ::testing::HasSubstr;
using ::testing::Not;

std::vector<Column> threeColumns() {
    return {{"time", "s", "simulated time"},
            {"strain", "1", "accumulated shear strain gamma t"},
            {"Z_c", "1", "contact coordination number 2 N_contacts / N"}};
}

/// Equal bit patterns (so -0.0 differs from 0.0 and NaN payloads count).
::testing::AssertionResult sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) {
        return ::testing::AssertionFailure() << "lengths " << a.size() << " and " << b.size();
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) {
            return ::testing::AssertionFailure()
                   << "element " << i << ": " << a[i] << " vs " << b[i];
        }
    }
    return ::testing::AssertionSuccess();
}

/// Same values, NaN equal to NaN of any payload (CSV keeps "nan", not its bits).
::testing::AssertionResult sameValues(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) {
        return ::testing::AssertionFailure() << "lengths " << a.size() << " and " << b.size();
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        const bool equal = (std::isnan(a[i]) && std::isnan(b[i])) ||
                           std::bit_cast<std::uint64_t>(a[i]) == std::bit_cast<std::uint64_t>(b[i]);
        if (!equal) {
            return ::testing::AssertionFailure()
                   << "element " << i << ": " << a[i] << " vs " << b[i];
        }
    }
    return ::testing::AssertionSuccess();
}

/// series.csv parsed column-wise: header names and one vector per column.
struct Csv {
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;
};

Csv parseCsv(const std::string& text) {
    Csv csv;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    std::istringstream header(line);
    for (std::string cell; std::getline(header, cell, ',');) csv.names.push_back(cell);
    csv.columns.resize(csv.names.size());
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::size_t c = 0;
        for (std::string cell; std::getline(row, cell, ','); ++c) {
            double v = 0.0;
            const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
            EXPECT_TRUE(ec == std::errc() && end == cell.data() + cell.size()) << cell;
            csv.columns.at(c).push_back(v);
        }
        EXPECT_EQ(c, csv.names.size()) << line;
    }
    return csv;
}

std::vector<std::vector<double>> sampleRows() {
    return {{0.0, 0.0, 0.0},
            {1e-5, 1.0 / 3.0, 4.25},
            {2e-5, -0.0, std::numeric_limits<double>::denorm_min()},
            {3e-5, std::nextafter(1.0, 2.0), std::numeric_limits<double>::quiet_NaN()},
            {4e-5, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::max()}};
}

std::vector<double> column(const std::vector<std::vector<double>>& rows, std::size_t c) {
    std::vector<double> out;
    for (const auto& row : rows) out.push_back(row[c]);
    return out;
}

using pendular::test::expectInputErrorNaming;

TEST(SeriesH5WriterTest, EveryColumnIsAnExtendibleDoubleDatasetWithAttributes) {
    test::TempDirectory dir;
    const auto path = dir.path() / "postProcessing" / "series.h5";
    const auto rows = sampleRows();
    {
        SeriesH5Writer writer(path, threeColumns());
        EXPECT_EQ(writer.path(), path);
        EXPECT_EQ(writer.columns(), threeColumns());
        for (const auto& row : rows) writer.appendRow(row);
        EXPECT_EQ(writer.rows(), rows.size());
    }
    const auto stored = SeriesH5Writer::readColumns(path);
    ASSERT_EQ(stored.size(), 3u);
    for (std::size_t c = 0; c < stored.size(); ++c) {
        EXPECT_EQ(stored[c].column, threeColumns()[c]);  // name, units, description, in order
        EXPECT_TRUE(stored[c].extendible);
        EXPECT_TRUE(stored[c].chunked);
        EXPECT_TRUE(sameBits(stored[c].values, column(rows, c))) << stored[c].column.name;
    }
    const auto all = SeriesH5Writer::readAll(path);
    ASSERT_EQ(all.size(), 3u);
    EXPECT_TRUE(sameBits(all.at("strain"), column(rows, 1)));
}

TEST(SeriesH5WriterTest, HoldsTheSameRowsAsTheCsvWrittenAlongside) {
    test::TempDirectory dir;
    const auto h5Path = dir.path() / "postProcessing" / "series.h5";
    const auto csvPath = dir.path() / "postProcessing" / "series.csv";
    std::vector<std::string> names;
    for (const auto& c : threeColumns()) names.push_back(c.name);
    {
        SeriesH5Writer h5(h5Path, threeColumns());
        SeriesWriter csv(csvPath, names);
        for (const auto& row : sampleRows()) {
            h5.appendRow(row);
            csv.writeRow(row);
        }
    }
    const Csv csv = parseCsv(test::TempDirectory::read(csvPath));
    const auto h5 = SeriesH5Writer::readColumns(h5Path);
    ASSERT_EQ(csv.names.size(), h5.size());
    for (std::size_t c = 0; c < h5.size(); ++c) {
        EXPECT_EQ(csv.names[c], h5[c].column.name);
        EXPECT_TRUE(sameValues(csv.columns[c], h5[c].values)) << csv.names[c];
    }
}

TEST(SeriesH5WriterTest, EveryRowIsOnDiskAsSoonAsItIsAppended) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.h5";
    const auto copy = dir.path() / "copy.h5";
    SeriesH5Writer writer(path, threeColumns());
    for (std::size_t n = 1; n <= 3; ++n) {
        writer.appendRow({double(n), 2.0 * n, 3.0 * n});
        // Copy the bytes on disk while the writer is open: what a kill at this point would leave.
        std::filesystem::copy_file(path, copy, std::filesystem::copy_options::overwrite_existing);
        const auto all = SeriesH5Writer::readAll(copy);
        EXPECT_EQ(all.at("time").size(), n);
        EXPECT_EQ(all.at("Z_c").back(), 3.0 * n);
    }
}

TEST(SeriesH5WriterTest, AKilledRunKeepsEveryCompletedRowAndCanBeResumed) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.h5";
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        SeriesH5Writer writer(path, threeColumns());
        for (int n = 0; n < 7; ++n) writer.appendRow({double(n), 0.5 * n, 1.0});
        raise(SIGKILL);  // no destructor, no close
        _exit(3);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

    const auto all = SeriesH5Writer::readAll(path);
    for (const auto& [name, values] : all) EXPECT_EQ(values.size(), 7u) << name;
    EXPECT_EQ(all.at("strain").back(), 3.0);

    auto writer = SeriesH5Writer::resume(path, threeColumns(), 5);
    writer.appendRow({50.0, 51.0, 52.0});
    writer.close();
    const auto resumed = SeriesH5Writer::readAll(path);
    EXPECT_EQ(resumed.at("time"), (std::vector<double>{0, 1, 2, 3, 4, 50}));
}

TEST(SeriesH5WriterTest, ResumeKeepsExactlyTheGivenRowsThenAppends) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.h5";
    {
        SeriesH5Writer writer(path, threeColumns());
        for (int n = 0; n < 10; ++n) writer.appendRow({double(n), 10.0 + n, 20.0 + n});
    }
    auto changed = threeColumns();
    changed[1].description = "reworded description";  // refreshed, not an error
    {
        auto writer = SeriesH5Writer::resume(path, changed, 4);
        EXPECT_EQ(writer.rows(), 4u);
        const auto truncated = SeriesH5Writer::readAll(path);
        EXPECT_EQ(truncated.at("time"), (std::vector<double>{0, 1, 2, 3}));
        writer.appendRow({100.0, 110.0, 120.0});
        writer.appendRow({101.0, 111.0, 121.0});
        EXPECT_EQ(writer.rows(), 6u);
    }
    const auto stored = SeriesH5Writer::readColumns(path);
    ASSERT_EQ(stored.size(), 3u);
    EXPECT_EQ(stored[0].values, (std::vector<double>{0, 1, 2, 3, 100, 101}));
    EXPECT_EQ(stored[1].values, (std::vector<double>{10, 11, 12, 13, 110, 111}));
    EXPECT_EQ(stored[2].values, (std::vector<double>{20, 21, 22, 23, 120, 121}));
    EXPECT_EQ(stored[1].column.description, "reworded description");
    EXPECT_TRUE(stored[1].extendible);

    // Resuming at the full length or at zero rows works too.
    { auto writer = SeriesH5Writer::resume(path, threeColumns(), 6); }
    EXPECT_EQ(SeriesH5Writer::readAll(path).at("time").size(), 6u);
    { auto writer = SeriesH5Writer::resume(path, threeColumns(), 0); }
    EXPECT_TRUE(SeriesH5Writer::readAll(path).at("time").empty());
}

TEST(SeriesH5WriterTest, ResumeRefusesADifferentColumnListAndLeavesTheFile) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.h5";
    {
        SeriesH5Writer writer(path, threeColumns());
        for (int n = 0; n < 3; ++n) writer.appendRow({1.0, 2.0, 3.0});
    }
    const std::string before = test::TempDirectory::read(path);

    auto renamed = threeColumns();
    renamed[2].name = "Z_b";
    expectInputErrorNaming([&] { SeriesH5Writer::resume(path, renamed, 2); }, path, "Z_b");
    auto reordered = threeColumns();
    std::swap(reordered[0], reordered[1]);
    expectInputErrorNaming([&] { SeriesH5Writer::resume(path, reordered, 2); }, path, "columns");
    auto extra = threeColumns();
    extra.push_back({"Z_b", "1", "bridge coordination number"});
    expectInputErrorNaming([&] { SeriesH5Writer::resume(path, extra, 2); }, path, "Z_b");
    auto fewer = threeColumns();
    fewer.pop_back();
    expectInputErrorNaming([&] { SeriesH5Writer::resume(path, fewer, 2); }, path, "Z_c");
    auto units = threeColumns();
    units[0].units = "ms";
    expectInputErrorNaming([&] { SeriesH5Writer::resume(path, units, 2); }, path, "units");
    expectInputErrorNaming([&] { SeriesH5Writer::resume(path, threeColumns(), 4); }, path,
                           "3 rows");

    EXPECT_EQ(test::TempDirectory::read(path), before);
    EXPECT_EQ(SeriesH5Writer::readAll(path).at("time").size(), 3u);
}

TEST(SeriesH5WriterTest, ResumeAndReadRefuseMissingAndNonHdf5Files) {
    test::TempDirectory dir;
    const auto missing = dir.path() / "postProcessing" / "series.h5";
    expectInputErrorNaming([&] { SeriesH5Writer::resume(missing, threeColumns(), 0); }, missing,
                           "does not exist");
    expectInputErrorNaming([&] { SeriesH5Writer::readAll(missing); }, missing, "does not exist");
    dir.write("text.h5", "time,strain,Z_c\n1,2,3\n");
    const auto text = dir.path() / "text.h5";
    expectInputErrorNaming([&] { SeriesH5Writer::resume(text, threeColumns(), 0); }, text,
                           "not an HDF5 file");
    expectInputErrorNaming([&] { SeriesH5Writer::readAll(text); }, text, "not an HDF5 file");
    EXPECT_EQ(test::TempDirectory::read(text), "time,strain,Z_c\n1,2,3\n");
    EXPECT_FALSE(std::filesystem::exists(missing));
}

TEST(SeriesH5WriterTest, ExistingFileIsReplaced) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.h5";
    {
        SeriesH5Writer writer(path, threeColumns());
        writer.appendRow({1.0, 2.0, 3.0});
    }
    { SeriesH5Writer writer(path, {{"time", "s", "simulated time"}}); }
    const auto all = SeriesH5Writer::readAll(path);
    ASSERT_EQ(all.size(), 1u);
    EXPECT_TRUE(all.at("time").empty());
}

TEST(SeriesH5WriterTest, BadColumnsAndRowsAreRejectedBeforeWriting) {
    test::TempDirectory dir;
    const auto path = dir.path() / "series.h5";
    EXPECT_THROW(SeriesH5Writer(path, {}), std::invalid_argument);
    EXPECT_THROW(SeriesH5Writer(path, {{"", "s", ""}}), std::invalid_argument);
    EXPECT_THROW(SeriesH5Writer(path, {{"q/y", "1", ""}}), std::invalid_argument);
    EXPECT_THROW(SeriesH5Writer(path, {{".", "1", ""}}), std::invalid_argument);
    EXPECT_THROW(SeriesH5Writer(path, {{"a", "1", ""}, {"a", "1", ""}}), std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(path));

    SeriesH5Writer writer(path, threeColumns());
    EXPECT_THROW(writer.appendRow({1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(writer.appendRow({1.0, 2.0, 3.0, 4.0}), std::invalid_argument);
    EXPECT_EQ(writer.rows(), 0u);
    writer.appendRow({1.0, 2.0, 3.0});
    writer.close();
    EXPECT_THROW(writer.appendRow({1.0, 2.0, 3.0}), std::logic_error);
    EXPECT_EQ(SeriesH5Writer::readAll(path).at("Z_c"), std::vector<double>{3.0});
}

TEST(SeriesH5WriterTest, UnwritablePathThrows) {
    test::TempDirectory dir;
    dir.write("aFile", "x");
    EXPECT_THROW(SeriesH5Writer(dir.path() / "aFile" / "series.h5", threeColumns()),
                 std::exception);
}

TEST(SeriesH5WriterTest, AFullDiskIsNamedWithTheSystemsReason) {
    // /dev/full answers every write with ENOSPC, as a full disk does; HDF5's driver dump
    // (time, descriptor, buffer address, offsets) stays out of the message. (When this test
    // binary exits, HDF5 1.10 prints "infinite loop closing library" after such a failure; the
    // applications turn that off, see H5ErrorScope::quietProcess.)
    test::TempDirectory dir;
    const auto path = dir.path() / "series.h5";
    std::filesystem::create_symlink("/dev/full", path);
    ::testing::internal::CaptureStderr();
    try {
        SeriesH5Writer writer(path, threeColumns());
        ADD_FAILURE() << "no error for a full disk";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(
                      "cannot create " + path.string() + ": No space left on device (HDF5: ", 0),
                  0u)
            << message;
        EXPECT_THAT(message, Not(HasSubstr("errno")));
        EXPECT_THAT(message, Not(HasSubstr("\n")));
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(SeriesH5WriterTest, HdfFailuresPrintNothing) {
    test::TempDirectory dir;
    dir.write("text.h5", "not hdf5");
    const auto good = dir.path() / "good.h5";
    { SeriesH5Writer writer(good, threeColumns()); }
    ::testing::internal::CaptureStderr();
    EXPECT_THROW(SeriesH5Writer::readAll(dir.path() / "text.h5"), InputError);
    auto other = threeColumns();
    other[0].name = "t";
    EXPECT_THROW(SeriesH5Writer::resume(good, other, 0), InputError);
    EXPECT_THROW(SeriesH5Writer::resume(good, threeColumns(), 1), InputError);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace pendular::io
