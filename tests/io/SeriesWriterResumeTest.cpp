// Tests of SeriesWriter::resume: a restart keeps exactly the rows up to the checkpoint of
// series.csv, cuts the rest (including a half-written line) and appends; bad files are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "TempDirectory.hpp"
#include "io/InputError.hpp"
#include "io/SeriesWriter.hpp"
#include "support/ExpectInputError.hpp"

namespace pendular::io {
namespace {

using pendular::test::expectInputErrorNaming;

TEST(SeriesWriterResumeTest, KeepsTheFirstRowsCutsTheRestAndAppends) {
    test::TempDirectory dir;
    const auto path = dir.path() / "postProcessing" / "series.csv";
    {
        SeriesWriter writer(path, {"time", "strain"});
        for (int n = 0; n < 5; ++n) writer.writeRow({double(n), 0.5 * n});
    }
    auto writer = SeriesWriter::resume(path, {"time", "strain"}, 3);
    EXPECT_EQ(test::TempDirectory::read(path), "time,strain\n0,0\n1,0.5\n2,1\n");
    writer.writeRow({30.0, 0.25});
    EXPECT_EQ(test::TempDirectory::read(path), "time,strain\n0,0\n1,0.5\n2,1\n30,0.25\n");
    EXPECT_EQ(writer.path(), path);
    EXPECT_EQ(writer.columnNames(), (std::vector<std::string>{"time", "strain"}));
}

TEST(SeriesWriterResumeTest, AHalfWrittenLastLineIsCut) {
    test::TempDirectory dir;
    dir.write("series.csv", "a,b\n1,2\n3,4\n5,");
    const auto path = dir.path() / "series.csv";
    {
        auto writer = SeriesWriter::resume(path, {"a", "b"}, 2);
        EXPECT_EQ(test::TempDirectory::read(path), "a,b\n1,2\n3,4\n");
        writer.writeRow({7.0, 8.0});
    }
    EXPECT_EQ(test::TempDirectory::read(path), "a,b\n1,2\n3,4\n7,8\n");
}

TEST(SeriesWriterResumeTest, ZeroRowsKeepsOnlyTheHeaderAndAllRowsKeepsEverything) {
    test::TempDirectory dir;
    dir.write("series.csv", "a,b\n1,2\n3,4\n");
    const auto path = dir.path() / "series.csv";
    { auto writer = SeriesWriter::resume(path, {"a", "b"}, 2); }
    EXPECT_EQ(test::TempDirectory::read(path), "a,b\n1,2\n3,4\n");
    { auto writer = SeriesWriter::resume(path, {"a", "b"}, 0); }
    EXPECT_EQ(test::TempDirectory::read(path), "a,b\n");
}

TEST(SeriesWriterResumeTest, BadFilesAreRefusedAndLeftUnchanged) {
    test::TempDirectory dir;
    const std::string text = "a,b\n1,2\n3,4\n5,";
    dir.write("series.csv", text);
    const auto path = dir.path() / "series.csv";

    expectInputErrorNaming([&] { SeriesWriter::resume(path, {"a", "c"}, 1); }, path, "a,b");
    expectInputErrorNaming([&] { SeriesWriter::resume(path, {"a"}, 1); }, path, "header");
    // The half line does not count as a row.
    expectInputErrorNaming(
        [&] {
            SeriesWriter::resume(path, {"a", "b"}, 3);
        },
        path, "2 complete rows");
    EXPECT_EQ(test::TempDirectory::read(path), text);

    dir.write("short.csv", "a,b\n1,2\n3\n");
    const auto shortRow = dir.path() / "short.csv";
    expectInputErrorNaming([&] { SeriesWriter::resume(shortRow, {"a", "b"}, 2); }, shortRow, ":3:");
    EXPECT_EQ(test::TempDirectory::read(shortRow), "a,b\n1,2\n3\n");

    dir.write("empty.csv", "");
    expectInputErrorNaming([&] { SeriesWriter::resume(dir.path() / "empty.csv", {"a"}, 0); },
                           dir.path() / "empty.csv", "header");

    const auto missing = dir.path() / "missing.csv";
    expectInputErrorNaming([&] { SeriesWriter::resume(missing, {"a"}, 0); }, missing,
                           "does not exist");
    EXPECT_FALSE(std::filesystem::exists(missing));

    EXPECT_THROW(SeriesWriter::resume(path, {"a,b"}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace pendular::io
