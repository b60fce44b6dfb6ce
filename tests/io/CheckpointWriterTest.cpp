// Tests of CheckpointWriter: the atomic replace of checkpoint/state.h5 (an exception or a kill
// while writing leaves the previous checkpoint readable), the temporary file, argument checks.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "CheckpointTestData.hpp"
#include "TempDirectory.hpp"
#include "io/CheckpointFile.hpp"
#include "io/CheckpointWriter.hpp"

namespace pendular::io {
namespace {

/// A checkpoint whose only content is its step and n particle ids.
void writeStep(const std::filesystem::path& path, std::int64_t step, std::size_t n = 10) {
    CheckpointWriter writer(path);
    writer.putInt64Attribute("step", step);
    writer.putInt64s("particles/id", std::vector<std::int64_t>(n, step));
    writer.commit();
}

std::int64_t stepOf(const std::filesystem::path& path) {
    return CheckpointFile::open(path).int64Attribute("step");
}

TEST(CheckpointWriterTest, CommitReplacesTheCheckpointAndLeavesNoTemporaryFile) {
    test::TempDirectory dir;
    const auto path = dir.path() / "checkpoint" / "state.h5";
    const auto tmp = dir.path() / "checkpoint" / "state.h5.tmp";
    {
        CheckpointWriter writer(path);
        EXPECT_EQ(writer.path(), path);
        EXPECT_EQ(writer.temporaryPath(), tmp);
        writer.putInt64Attribute("step", 1);
        EXPECT_TRUE(std::filesystem::exists(tmp));
        EXPECT_FALSE(std::filesystem::exists(path));  // nothing visible before commit()
        writer.commit();
        EXPECT_TRUE(std::filesystem::exists(path));
        EXPECT_FALSE(std::filesystem::exists(tmp));
    }
    EXPECT_EQ(stepOf(path), 1);
    writeStep(path, 2);
    EXPECT_EQ(stepOf(path), 2);
    EXPECT_FALSE(std::filesystem::exists(tmp));
}

TEST(CheckpointWriterTest, AnExceptionWhileWritingKeepsThePreviousCheckpoint) {
    test::TempDirectory dir;
    const auto path = dir.path() / "state.h5";
    writeStep(path, 1);
    const std::string before = test::TempDirectory::read(path);
    try {
        CheckpointWriter writer(path);
        writer.putInt64Attribute("step", 2);
        writer.putInt64s("particles/id", std::vector<std::int64_t>(1000, 2));
        writer.putInt64s("particles/id", std::vector<std::int64_t>(1000, 2));  // throws
        writer.commit();
        FAIL() << "the second putInt64s should throw";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'particles/id' is written twice"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(test::TempDirectory::read(path), before);
    EXPECT_EQ(stepOf(path), 1);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "state.h5.tmp"));
}

TEST(CheckpointWriterTest, AKillWhileWritingKeepsThePreviousCheckpoint) {
    test::TempDirectory dir;
    const auto path = dir.path() / "state.h5";
    const auto tmp = dir.path() / "state.h5.tmp";
    writeStep(path, 1);
    const std::string before = test::TempDirectory::read(path);

    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        CheckpointWriter writer(path);
        writer.putInt64Attribute("step", 2);
        writer.putDoubles("particles/film", std::vector<double>(100000, 2.0));
        raise(SIGKILL);  // killed before commit(): no destructor runs
        _exit(3);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

    EXPECT_TRUE(std::filesystem::exists(tmp));  // the killed run's half checkpoint
    EXPECT_EQ(test::TempDirectory::read(path), before);
    EXPECT_EQ(stepOf(path), 1);
    EXPECT_EQ(CheckpointFile::open(path).int64s("particles/id", 10).front(), 1);

    writeStep(path, 3);  // the next writer overwrites the stale temporary file
    EXPECT_EQ(stepOf(path), 3);
    EXPECT_FALSE(std::filesystem::exists(tmp));
}

TEST(CheckpointWriterTest, AnAbandonedWriterRemovesItsTemporaryFile) {
    test::TempDirectory dir;
    const auto path = dir.path() / "state.h5";
    {
        CheckpointWriter writer(path);
        writer.putInt64Attribute("step", 5);
    }
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "state.h5.tmp"));
}

TEST(CheckpointWriterTest, AnUncreatableTemporaryFileThrowsAndKeepsThePreviousCheckpoint) {
    test::TempDirectory dir;
    const auto path = dir.path() / "state.h5";
    writeStep(path, 1);
    std::filesystem::create_directories(dir.path() / "state.h5.tmp");  // blocks the temporary file
    EXPECT_THROW(CheckpointWriter writer(path), std::runtime_error);
    EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "state.h5.tmp"));  // not ours: kept
    EXPECT_EQ(stepOf(path), 1);
}

TEST(CheckpointWriterTest, AFailingRenameThrowsAndKeepsWhatIsThere) {
    test::TempDirectory dir;
    const auto path = dir.path() / "state.h5";
    dir.write("state.h5/occupied", "x");  // a non-empty directory cannot be renamed over
    CheckpointWriter writer(path);
    writer.putInt64Attribute("step", 1);
    EXPECT_THROW(writer.commit(), std::runtime_error);
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "state.h5" / "occupied"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "state.h5.tmp"));
    EXPECT_THROW(writer.commit(), std::logic_error);
}

TEST(CheckpointWriterTest, BadNamesDuplicatesAndReservedNamesAreRejected) {
    test::TempDirectory dir;
    CheckpointWriter writer(dir.path() / "state.h5");
    const std::vector<double> values{1.0, 2.0};
    for (const std::string bad : {"", "/a", "a/", "a//b", ".", "a/../b", "a/./b"}) {
        EXPECT_THROW(writer.putDoubles(bad, values), std::invalid_argument) << bad;
        EXPECT_THROW(writer.putInt64Attribute(bad, 1), std::invalid_argument) << bad;
    }
    writer.putDoubles("a/b", values);
    EXPECT_THROW(writer.putDoubles("a/b", values), std::invalid_argument);
    EXPECT_THROW(writer.putUInt8s("a/b", std::vector<std::uint8_t>{1}), std::invalid_argument);
    EXPECT_THROW(writer.putDoubles("a", values), std::invalid_argument);      // a is a group
    EXPECT_THROW(writer.putDoubles("a/b/c", values), std::invalid_argument);  // b is a dataset
    writer.putStringAttribute("a/b/units", "m");  // an attribute may sit on a dataset
    EXPECT_THROW(writer.putStringAttribute("a/b/units", "s"), std::invalid_argument);
    EXPECT_THROW(writer.putDoubleAttribute("a/b/units", 1.0), std::invalid_argument);
    EXPECT_THROW(writer.putStringAttribute("format", "mine"), std::invalid_argument);
    EXPECT_THROW(writer.putInt64Attribute("formatVersion", 2), std::invalid_argument);
    writer.putStringAttribute("sub/format", "allowed below the root");
    writer.commit();
    EXPECT_THROW(writer.putDoubles("late", values), std::logic_error);

    const auto checkpoint = CheckpointFile::open(dir.path() / "state.h5");
    EXPECT_EQ(checkpoint.doubles("a/b"), values);
    EXPECT_EQ(checkpoint.stringAttribute("a/b/units"), "m");
    EXPECT_EQ(checkpoint.stringAttribute("sub/format"), "allowed below the root");
}

TEST(CheckpointWriterTest, AMovedWriterKeepsItsTemporaryFile) {
    test::TempDirectory dir;
    const auto path = dir.path() / "state.h5";
    CheckpointWriter first(path);
    first.putInt64Attribute("step", 9);
    CheckpointWriter second(std::move(first));
    second.putDoubles("x", std::vector<double>{1.0});
    second.commit();
    EXPECT_EQ(stepOf(path), 9);
}

}  // namespace
}  // namespace pendular::io
