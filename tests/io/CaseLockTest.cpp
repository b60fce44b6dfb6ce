// Tests of CaseLock: one holder per case, released with its owner, and who holds it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "TempDirectory.hpp"
#include "io/CaseLock.hpp"
#include "io/InputError.hpp"

namespace pendular::io {
namespace {

using ::testing::HasSubstr;

TEST(CaseLockTest, SecondLockOnTheSameCaseIsRefusedNamingTheHolder) {
    test::TempDirectory dir;
    const auto first = CaseLock::acquire(dir.path(), "firstApp");
    try {
        CaseLock::acquire(dir.path(), "secondApp");
        FAIL() << "a second lock on the same case was granted";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(dir.path().string()));
        EXPECT_THAT(e.what(), HasSubstr("firstApp, PID " + std::to_string(getpid())));
    }
    const auto holder = CaseLock::holder(dir.path());
    ASSERT_TRUE(holder.has_value());
    EXPECT_THAT(*holder, HasSubstr("firstApp"));
}

TEST(CaseLockTest, ReleasedWhenTheHolderGoesAway) {
    test::TempDirectory dir;
    EXPECT_FALSE(CaseLock::holder(dir.path()).has_value()) << "no lock file yet";
    { const auto lock = CaseLock::acquire(dir.path(), "app"); }
    EXPECT_TRUE(std::filesystem::exists(CaseLock::lockFile(dir.path())));
    EXPECT_FALSE(CaseLock::holder(dir.path()).has_value());
    const auto again = CaseLock::acquire(dir.path(), "app");
    EXPECT_TRUE(CaseLock::holder(dir.path()).has_value());
}

TEST(CaseLockTest, ALockHeldByAnotherProcessBlocksAndADeadOneDoesNot) {
    test::TempDirectory dir;
    int ready[2], release[2];
    ASSERT_EQ(pipe(ready), 0);
    ASSERT_EQ(pipe(release), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        const auto lock = CaseLock::acquire(dir.path(), "childApp");
        char c = 'x';
        [[maybe_unused]] auto w = write(ready[1], &c, 1);
        [[maybe_unused]] auto r = read(release[0], &c, 1);  // until the parent has tried
        _exit(0);
    }
    char c = 0;
    ASSERT_EQ(read(ready[0], &c, 1), 1);
    EXPECT_THROW(CaseLock::acquire(dir.path(), "parentApp"), InputError);
    kill(child, SIGKILL);  // the holder dies without releasing anything itself
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_NO_THROW(CaseLock::acquire(dir.path(), "parentApp"));
    close(ready[0]);
    close(ready[1]);
    close(release[0]);
    close(release[1]);
}

TEST(CaseLockTest, UnwritableCaseIsAClearError) {
    try {
        CaseLock::acquire("/proc/no-such-case", "app");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("/proc/no-such-case/.lock"));
        EXPECT_THAT(e.what(), HasSubstr("No such file or directory"));
    }
}

}  // namespace
}  // namespace pendular::io
