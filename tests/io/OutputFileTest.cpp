// Tests of OutputFile and AtomicFile: every failure names the path and the system's reason
// (/dev/full gives ENOSPC without filling a disk; a file where a directory should be, ENOTDIR).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "TempDirectory.hpp"
#include "io/AtomicFile.hpp"
#include "io/OutputFile.hpp"

namespace pendular::io {
namespace {

using ::testing::HasSubstr;

std::string runtimeErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected a std::runtime_error";
    return {};
}

TEST(OutputFile, WritesTruncatesAndAppends) {
    const test::TempDirectory dir;
    const auto path = dir.path() / "f.txt";
    {
        OutputFile out(path, OutputFile::Mode::truncate);
        EXPECT_TRUE(out.isOpen());
        EXPECT_EQ(out.path(), path);
        out.write("first\n");
        EXPECT_EQ(test::TempDirectory::read(path), "first\n");  // at once, no buffer
        OutputFile moved = std::move(out);
        EXPECT_FALSE(out.isOpen());
        moved.write("second\n");
        moved.close();
        EXPECT_FALSE(moved.isOpen());
        EXPECT_NO_THROW(moved.close());
        EXPECT_THROW(moved.write("x"), std::logic_error);
    }
    OutputFile(path, OutputFile::Mode::append).write("third\n");
    EXPECT_EQ(test::TempDirectory::read(path), "first\nsecond\nthird\n");
    OutputFile(path, OutputFile::Mode::truncate).write("new\n");
    EXPECT_EQ(test::TempDirectory::read(path), "new\n");
}

TEST(OutputFile, AFullDeviceIsNamedWithItsReason) {
    const test::TempDirectory dir;
    const auto path = dir.path() / "series.csv";
    std::filesystem::create_symlink("/dev/full", path);
    OutputFile out(path, OutputFile::Mode::truncate);
    EXPECT_EQ(runtimeErrorOf([&] { out.write("time,strain\n"); }),
              "cannot write " + path.string() + ": No space left on device");
}

TEST(OutputFile, MissingOrBlockedPlacesAreNamedWithTheirReason) {
    const test::TempDirectory dir;
    EXPECT_EQ(
        runtimeErrorOf([&] { OutputFile(dir.path() / "no" / "f", OutputFile::Mode::truncate); }),
        "cannot create " + (dir.path() / "no" / "f").string() + ": No such file or directory");
    EXPECT_EQ(runtimeErrorOf([&] { OutputFile(dir.path() / "absent", OutputFile::Mode::append); }),
              "cannot open " + (dir.path() / "absent").string() + ": No such file or directory");
    dir.write("file", "a file where a directory should be");
    EXPECT_EQ(
        runtimeErrorOf([&] { OutputFile(dir.path() / "file" / "f", OutputFile::Mode::truncate); }),
        "cannot create " + (dir.path() / "file" / "f").string() + ": Not a directory");
    EXPECT_THAT(runtimeErrorOf([&] { OutputFile::createDirectories(dir.path() / "file" / "sub"); }),
                HasSubstr("cannot create directory " + (dir.path() / "file" / "sub").string() +
                          ": Not a directory"));
    EXPECT_NO_THROW(OutputFile::createParentDirectories(dir.path() / "a" / "b" / "f"));
    EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "a" / "b"));
    EXPECT_NO_THROW(OutputFile::createParentDirectories("bare-name"));
}

TEST(OutputFile, AReadOnlyDirectoryIsNamedWithItsReason) {
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories";
    const test::TempDirectory dir;
    const auto locked = dir.path() / "locked";
    std::filesystem::create_directories(locked);
    ::chmod(locked.c_str(), 0555);
    const std::string message =
        runtimeErrorOf([&] { OutputFile(locked / "f", OutputFile::Mode::truncate); });
    ::chmod(locked.c_str(), 0755);
    EXPECT_EQ(message, "cannot create " + (locked / "f").string() + ": Permission denied");
}

TEST(AtomicFile, ReplacesTheFileWhole) {
    const test::TempDirectory dir;
    const auto path = dir.path() / "sub" / "summary.json";
    AtomicFile::write(path, "one\n");
    AtomicFile::write(path, "two\n");
    EXPECT_EQ(test::TempDirectory::read(path), "two\n");
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "sub" / "summary.json.tmp"));
}

TEST(AtomicFile, AFailedWriteNamesTheReasonAndKeepsTheOldFile) {
    const test::TempDirectory dir;
    const auto path = dir.path() / "summary.json";
    AtomicFile::write(path, "old\n");
    auto tmp = path;
    tmp += ".tmp";
    std::filesystem::create_symlink("/dev/full", tmp);  // the temporary file lands on a full disk
    EXPECT_EQ(runtimeErrorOf([&] { AtomicFile::write(path, "new\n"); }),
              "cannot write " + tmp.string() + ": No space left on device");
    EXPECT_EQ(test::TempDirectory::read(path), "old\n");
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(tmp)));

    dir.write("file", "x");
    EXPECT_THAT(runtimeErrorOf([&] { AtomicFile::write(dir.path() / "file" / "s.json", "x"); }),
                HasSubstr(": Not a directory"));
}

}  // namespace
}  // namespace pendular::io
