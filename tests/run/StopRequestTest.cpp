// StopRequest's watchdog: a process that does not poll after a stop signal ends within the
// grace; one that polls stops it and ends as it chooses (its checkpoint written).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

#include "run/StopRequest.hpp"

namespace pendular::run {
namespace {

// A step that never ends: it does not poll.
[[noreturn]] void spin(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    volatile double x = 0.0;
    while (std::chrono::steady_clock::now() < end) x = x + 1.0;
    std::exit(0);
}

TEST(StopRequestDeathTest, AStepThatDoesNotEndIsStoppedByTheWatchdog) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EXIT(
        {
            StopRequest::installWithWatchdog("stuckRun");
            std::raise(SIGTERM);
            spin(60.0);
        },
        testing::KilledBySignal(SIGTERM), "stuckRun: error: no step ended within the grace");
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(took, StopRequest::minGrace + 10.0);
}

TEST(StopRequestDeathTest, APollStopsTheWatchdog) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            StopRequest::installWithWatchdog("cleanRun");
            std::raise(SIGTERM);
            if (!StopRequest::requested() || StopRequest::signal() != SIGTERM) std::exit(1);
            // Writing the checkpoint may take longer than the grace.
            std::this_thread::sleep_for(std::chrono::duration<double>(StopRequest::minGrace + 1.0));
            std::exit(7);
        },
        testing::ExitedWithCode(7), "");
}

}  // namespace
}  // namespace pendular::run
