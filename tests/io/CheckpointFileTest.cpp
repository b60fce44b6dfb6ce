// Tests of CheckpointFile: bit-exact round trip of every type, typed getters with length and type
// checks, and refusal (InputError naming the file) of missing, non-HDF5, truncated and foreign
// files, which are left untouched.
#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "CheckpointTestData.hpp"
#include "TempDirectory.hpp"
#include "io/CheckpointFile.hpp"
#include "io/CheckpointWriter.hpp"
#include "io/InputError.hpp"
#include "io/SeriesH5Writer.hpp"
#include "support/ExpectInputError.hpp"

namespace pendular::io {
namespace {

using pendular::test::expectInputErrorNaming;

/// Bytes and modification time, to show a refused read changed nothing.
struct Snapshot {
    std::string bytes;
    std::filesystem::file_time_type modified;
    explicit Snapshot(const std::filesystem::path& path)
        : bytes(test::TempDirectory::read(path)),
          modified(std::filesystem::last_write_time(path)) {}
    bool operator==(const Snapshot&) const = default;
};

void copyPrefix(const std::filesystem::path& from, const std::filesystem::path& to,
                std::size_t bytes) {
    const std::string all = test::TempDirectory::read(from);
    std::ofstream(to, std::ios::binary | std::ios::trunc)
        .write(all.data(), static_cast<long>(bytes));
}

TEST(CheckpointFileTest, EveryTypeRoundTripsBitExactly) {
    test::TempDirectory dir;
    const auto path = dir.path() / "checkpoint" / "state.h5";
    const test::CheckpointSample sample;
    sample.write(path);

    const auto checkpoint = CheckpointFile::open(path);
    EXPECT_EQ(checkpoint.path(), path);
    EXPECT_TRUE(test::sameBits(checkpoint.doubles("particles/film"), sample.doubles));
    EXPECT_EQ(checkpoint.int64s("particles/id"), sample.int64s);
    EXPECT_EQ(checkpoint.uint32s("history/pairs/first"), sample.uint32s);
    EXPECT_EQ(checkpoint.uint8s("history/pairs/hasBridge"), sample.uint8s);
    const auto vectors = checkpoint.vectors("particles/position", sample.vectors.size());
    ASSERT_EQ(vectors.size(), sample.vectors.size());
    for (std::size_t i = 0; i < vectors.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(vectors[i][k]),
                      std::bit_cast<std::uint64_t>(sample.vectors[i][k]));
        }
    }
    EXPECT_TRUE(checkpoint.doubles("empty/doubles", 0).empty());
    EXPECT_TRUE(checkpoint.int64s("empty/int64s").empty());
    EXPECT_TRUE(checkpoint.uint32s("empty/uint32s").empty());
    EXPECT_TRUE(checkpoint.uint8s("empty/uint8s").empty());
    EXPECT_TRUE(checkpoint.vectors("empty/vectors", 0).empty());

    EXPECT_EQ(std::bit_cast<std::uint64_t>(checkpoint.doubleAttribute("box/leesEdwardsOffset")),
              std::bit_cast<std::uint64_t>(sample.offset));
    EXPECT_EQ(checkpoint.int64Attribute("step"), sample.step);
    EXPECT_EQ(checkpoint.stringAttribute("transfer/model"), sample.model);
    EXPECT_EQ(checkpoint.stringAttribute("transfer/empty"), "");
    EXPECT_EQ(checkpoint.stringAttribute("particles/position/units"), "m");

    // Structure: groups in writing order, presence tests, lengths.
    EXPECT_EQ(checkpoint.members(),
              (std::vector<std::string>{"particles", "history", "empty", "box", "transfer"}));
    EXPECT_EQ(checkpoint.members("particles"),
              (std::vector<std::string>{"film", "id", "position"}));
    EXPECT_TRUE(checkpoint.has("history/pairs"));
    EXPECT_TRUE(checkpoint.has("history/pairs/first"));
    EXPECT_FALSE(checkpoint.has("history/pairs/second"));
    EXPECT_FALSE(checkpoint.has("nothing/here/at/all"));
    EXPECT_TRUE(checkpoint.hasAttribute("step"));
    EXPECT_TRUE(checkpoint.hasAttribute("box/leesEdwardsOffset"));
    EXPECT_FALSE(checkpoint.hasAttribute("box/other"));
    EXPECT_FALSE(checkpoint.hasAttribute("nothing/here"));
    EXPECT_EQ(checkpoint.rows("particles/film"), sample.doubles.size());
    EXPECT_EQ(checkpoint.rows("particles/position"), sample.vectors.size());
}

TEST(CheckpointFileTest, GettersCheckPresenceTypeShapeAndLength) {
    test::TempDirectory dir;
    const auto path = dir.path() / "state.h5";
    test::CheckpointSample().write(path);
    const auto checkpoint = CheckpointFile::open(path);

    expectInputErrorNaming([&] { checkpoint.doubles("particles/radius"); }, path,
                           "lacks dataset 'particles/radius'");
    expectInputErrorNaming([&] { checkpoint.doubles("particles/id"); }, path,
                           "'particles/id' holds int64, expected double");
    expectInputErrorNaming([&] { checkpoint.int64s("particles/film"); }, path,
                           "holds double, expected int64");
    expectInputErrorNaming([&] { checkpoint.uint32s("history/pairs/hasBridge"); }, path,
                           "holds uint8, expected uint32");
    expectInputErrorNaming([&] { checkpoint.uint8s("history/pairs/first"); }, path,
                           "holds uint32, expected uint8");
    expectInputErrorNaming([&] { checkpoint.doubles("particles/film", 8); }, path,
                           "has 7 elements, expected 8");
    expectInputErrorNaming([&] { checkpoint.vectors("particles/position", 2); }, path,
                           "has 3 rows, expected 2");
    expectInputErrorNaming([&] { checkpoint.vectors("particles/film"); }, path, "shape 7");
    expectInputErrorNaming([&] { checkpoint.doubles("particles/position"); }, path,
                           "shape 3x3, expected one dimension");
    expectInputErrorNaming([&] { checkpoint.doubles("particles"); }, path, "not a dataset");
    expectInputErrorNaming([&] { checkpoint.members("particles/film"); }, path, "not a group");
    expectInputErrorNaming([&] { checkpoint.int64Attribute("seed"); }, path,
                           "lacks attribute 'seed'");
    expectInputErrorNaming([&] { checkpoint.doubleAttribute("step"); }, path,
                           "attribute 'step' holds int64, expected double");
    expectInputErrorNaming([&] { checkpoint.int64Attribute("box/leesEdwardsOffset"); }, path,
                           "attribute 'box/leesEdwardsOffset' holds double, expected int64");
    expectInputErrorNaming([&] { checkpoint.stringAttribute("step"); }, path, "expected a string");
    EXPECT_THROW(checkpoint.doubles("a//b"), std::invalid_argument);
}

TEST(CheckpointFileTest, MissingDirectoryAndTextFilesAreRefused) {
    test::TempDirectory dir;
    const auto missing = dir.path() / "checkpoint" / "state.h5";
    expectInputErrorNaming([&] { CheckpointFile::open(missing); }, missing, "does not exist");
    EXPECT_FALSE(std::filesystem::exists(missing));

    std::filesystem::create_directories(dir.path() / "isADirectory.h5");
    expectInputErrorNaming([&] { CheckpointFile::open(dir.path() / "isADirectory.h5"); },
                           dir.path() / "isADirectory.h5", "not a regular file");

    dir.write("checkpoint/state.h5", "step = 10\npositions = ...\n");
    const Snapshot before(missing);
    expectInputErrorNaming([&] { CheckpointFile::open(missing); }, missing, "not an HDF5 file");
    dir.write("empty.h5", "");
    expectInputErrorNaming([&] { CheckpointFile::open(dir.path() / "empty.h5"); },
                           dir.path() / "empty.h5", "not an HDF5 file");
    EXPECT_TRUE(Snapshot(missing) == before);
}

TEST(CheckpointFileTest, TruncatedFilesAreRefusedAndLeftUntouched) {
    test::TempDirectory dir;
    const auto good = dir.path() / "good.h5";
    test::CheckpointSample().write(good);
    const auto size = std::filesystem::file_size(good);

    const auto half = dir.path() / "half.h5";
    copyPrefix(good, half, size / 2);
    const Snapshot before(half);
    expectInputErrorNaming([&] { CheckpointFile::open(half); }, half, "truncated");
    EXPECT_TRUE(Snapshot(half) == before);

    // Every cut, from the superblock to the last byte, is refused with an InputError: either at
    // open() or when the lost data is read; never a crash, never silently short data.
    for (const std::size_t cut : {std::size_t{0}, std::size_t{8}, std::size_t{100}, size / 4,
                                  size / 2, 3 * size / 4, size - 100, size - 1}) {
        const auto path = dir.path() / ("cut" + std::to_string(cut) + ".h5");
        copyPrefix(good, path, cut);
        const Snapshot untouched(path);
        EXPECT_THROW(
            {
                const auto checkpoint = CheckpointFile::open(path);
                checkpoint.doubles("particles/film");
                checkpoint.vectors("particles/position");
                checkpoint.int64Attribute("step");
            },
            InputError)
            << "cut at " << cut << " of " << size;
        EXPECT_TRUE(Snapshot(path) == untouched) << cut;
    }
    // The original is fine.
    EXPECT_EQ(CheckpointFile::open(good).int64s("particles/id").size(), 5u);
}

TEST(CheckpointFileTest, AnHdf5FileThatIsNotACheckpointIsRefused) {
    test::TempDirectory dir;
    const auto series = dir.path() / "series.h5";
    { SeriesH5Writer writer(series, {{"time", "s", "simulated time"}}); }
    const Snapshot before(series);
    expectInputErrorNaming([&] { CheckpointFile::open(series); }, series,
                           "not a pendular checkpoint");
    EXPECT_TRUE(Snapshot(series) == before);
}

TEST(CheckpointFileTest, ARefusedReadPrintsNothingButTheException) {
    test::TempDirectory dir;
    const auto good = dir.path() / "good.h5";
    test::CheckpointSample().write(good);
    const auto half = dir.path() / "half.h5";
    copyPrefix(good, half, std::filesystem::file_size(good) / 2);
    dir.write("text.h5", "hello");

    ::testing::internal::CaptureStderr();
    EXPECT_THROW(CheckpointFile::open(half), InputError);
    EXPECT_THROW(CheckpointFile::open(dir.path() / "text.h5"), InputError);
    const auto checkpoint = CheckpointFile::open(good);
    EXPECT_THROW(checkpoint.doubles("particles/id"), InputError);
    EXPECT_THROW(checkpoint.doubles("no/such"), InputError);
    EXPECT_THROW(checkpoint.stringAttribute("missing"), InputError);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace pendular::io
