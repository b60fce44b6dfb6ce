// Tests of PointRunner::outcome: how a point's exit is read, and the message of a failure.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "TempDirectory.hpp"
#include "sweep/PointRunner.hpp"

namespace pendular::sweep {
namespace {

using ::testing::HasSubstr;

/// The wait status of a child that exited with code.
int exited(int code) { return code << 8; }

TEST(PointRunnerTest, AFailureKeepsEveryLineOfTheErrorMessage) {
    io::test::TempDirectory dir;
    dir.write("log.shearFlowLiquid",
              "regimeMap: continuing /p from its checkpoint\n"
              "shearFlowLiquid: error: /p/checkpoint/state.h5: --restart refused.\n"
              "  run.endStrain = 0.3 is at or below the checkpoint's strain 0.300000: nothing "
              "is left to run (raise it to continue)\n");
    const auto o = PointRunner::outcome(exited(2), dir.path(), "shearFlowLiquid", 1.0);
    ASSERT_TRUE(WIFEXITED(exited(2)));
    EXPECT_EQ(o.status, PointOutcome::Status::failed);
    EXPECT_THAT(o.message, HasSubstr("--restart refused.; run.endStrain = 0.3 is at or below"));
    EXPECT_THAT(o.message,
                HasSubstr("nothing is left to run (raise it to continue) (exit status 2)"));
}

TEST(PointRunnerTest, TheMessageIsThatOfTheLastAttempt) {
    io::test::TempDirectory dir;
    dir.write("log.shearFlowLiquid",
              "shearFlowLiquid: error: first failure\n  its reason\n"
              "regimeMap: continuing /p from its checkpoint\n"
              "shearFlowLiquid: restart from /p/checkpoint/state.h5\n"
              "shearFlowLiquid: error: second failure\n");
    const auto o = PointRunner::outcome(exited(1), dir.path(), "shearFlowLiquid", 1.0);
    EXPECT_EQ(o.message, "second failure (exit status 1)");
}

}  // namespace
}  // namespace pendular::sweep
