// End-to-end (issue 23, defect 1): bridge forces the step does not resolve are refused before
// the run; a run that diverges anyway stops with exit status 3 and keeps its last checkpoint; a
// stop signal is never ignored; a sweep's points die with the sweep and release its lock.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <thread>

#include "RunApplication.hpp"
#include "io/CaseLock.hpp"
#include "io/CheckpointFile.hpp"
#include "io/SeriesReader.hpp"

extern char** environ;

using pendular::test::CaseCopy;
using pendular::test::runCommand;

namespace {

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

/// The application under a time limit: the runs of issue 23 used to hang.
pendular::test::RunResult runFor(int seconds, const std::string& app,
                                 const std::filesystem::path& caseDir, const std::string& args) {
    return runCommand("timeout -k 5 " + std::to_string(seconds) + " " +
                      std::string(PENDULAR_BIN_DIR) + "/" + app + " --case '" + caseDir.string() +
                      "' " + args);
}

// A short run on a small box of the modelC tutorial, with capillary bridges (issue 23).
const std::string smallWillett =
    "--set particles.boxLength=6 --set run.endStrain=0.2 --set run.averageFromStrain=0.1 "
    "--set liquid.model=C --set liquid.bridgeForce=willett ";
// A dry case that passes every bound and diverges at once: a tangential spring 10⁴ times k_n
// with no Coulomb limit, far from resolved at N_tc = 50 (it hung in the wrap on 77fe909).
const std::string unresolvedContact =
    "--set particles.boxLength=6 --set run.endStrain=0.2 --set run.averageFromStrain=0.1 "
    "--set particles.volumeFraction=0.6 --set contact.stiffnessRatio=1e4 "
    "--set contact.friction=1e6 ";

// How long after SIGTERM a run may take to end: the watchdog's grace (5 s) and margin; a
// set-up of these beds takes longer (16 s measured on 77fe909, which waited for it).
constexpr double kGraceLimit = 10.0;

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Waits up to `limit` seconds for pid to end; true if it did (status set).
bool waitFor(pid_t pid, double limit, int& status) {
    const auto start = std::chrono::steady_clock::now();
    while (seconds(start) < limit) {
        if (waitpid(pid, &status, WNOHANG) == pid) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

}  // namespace

TEST(BridgeForceBounds, UnresolvedForcesAreRefusedBeforeAnyFileIsWritten) {
    struct Case {
        std::string app, tutorial, args, key, bound;
    };
    const std::vector<Case> cases = {
        {"shearFlowLiquid", "shearFlowLiquid/modelC",
         smallWillett + "--set liquid.viscousForce=pitois --set liquid.viscosity=1",
         "liquid.viscosity = 1 is not resolved", "run.stepsPerContactTime >= 144751"},
        {"shearFlowLiquid", "shearFlowLiquid/modelC",
         smallWillett + "--set liquid.viscousForce=pitois --set liquid.viscosity=0.01",
         "liquid.viscosity = 0.01 is not resolved", "allowed: <= 0.1"},
        // μ_l derived from σ_l by Eq. 21: the given key is named, with what it derives.
        {"shearFlowLiquid", "shearFlowLiquid/modelC",
         smallWillett + "--set liquid.viscousForce=pitois --set liquid.surfaceTension=5e-3",
         "liquid.surfaceTension = 0.005 derives liquid.viscosity = 0.01 Pa s", "allowed: <= 0.1"},
        {"shearFlowLiquid", "shearFlowLiquid/modelC",
         smallWillett + "--set liquid.surfaceTension=1e20", "liquid.surfaceTension = 1e+20 pulls",
         "allowed: <= 0.1 d_p"},
        {"binaryCollision", "binaryCollision/viscousCapture", "--set liquid.viscosity=1e3",
         "liquid.viscosity = 1000 is not resolved", "allowed: <= 0.1"},
    };
    for (const auto& c : cases) {
        for (const std::string dry : {"--dry-run ", ""}) {
            CaseCopy copy(c.tutorial);
            const auto before = copy.snapshot();
            const auto r = runFor(60, c.app, copy.path(), dry + c.args);
            EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
            EXPECT_TRUE(contains(r.output, c.key)) << c.args << "\n" << r.output;
            EXPECT_TRUE(contains(r.output, c.bound)) << c.args << "\n" << r.output;
            EXPECT_TRUE(copy.snapshot() == before) << c.args << ": files were written";
        }
    }
}

TEST(BridgeForceBounds, TheTutorialsAndTheirSweepsAreWithinTheBounds) {
    // cohesiveC's sweep up to σ_l = 10⁻² N/m (F_cap/(k_n d_p) = 0.031), both models, both φ.
    for (const std::string point : {"--set liquid.surfaceTension=1e-2 --set liquid.model=C",
                                    "--set liquid.surfaceTension=1e-2 --set liquid.model=B2 "
                                    "--set particles.volumeFraction=0.6"}) {
        CaseCopy c("shearFlowLiquid/cohesiveC");
        const auto r = runFor(60, "shearFlowLiquid", c.path(), "--dry-run " + point);
        EXPECT_EQ(r.status, 0) << point << "\n" << r.output;
    }
    // viscousCapture's sweep: c_max Δt/m_eff = 0.05 at its slowest impact.
    for (const std::string point : {"--set collision.velocity=0.2 --set contact.restitution=0.5",
                                    "--set collision.velocity=1 --set contact.restitution=0.9"}) {
        CaseCopy c("binaryCollision/viscousCapture");
        const auto r = runFor(60, "binaryCollision", c.path(), "--dry-run " + point);
        EXPECT_EQ(r.status, 0) << point << "\n" << r.output;
    }
}

TEST(DivergenceGuard, ADivergedRunStopsWithItsOwnStatusAndKeepsTheLastCheckpoint) {
    CaseCopy c("shearFlowLiquid/modelC");
    const auto r = runFor(60, "shearFlowLiquid", c.path(),
                          unresolvedContact + "--set write.checkpointInterval=0.002");
    ASSERT_EQ(r.status, 3) << r.output;
    EXPECT_TRUE(contains(r.output, "shearFlowLiquid: error: the run diverged at strain"))
        << r.output;
    EXPECT_TRUE(contains(r.output, "likely cause: the contact keys")) << r.output;
    EXPECT_TRUE(contains(r.output, "run.stepsPerContactTime = 50")) << r.output;
    EXPECT_FALSE(std::filesystem::exists(c.path() / "postProcessing" / "summary.json"));
    // The checkpoint is one written before the divergence was seen, not of the diverged state.
    const auto at = r.output.find("diverged at strain ");
    ASSERT_NE(at, std::string::npos);
    const double diverged = std::stod(r.output.substr(at + 19));
    const auto checkpoint =
        pendular::io::CheckpointFile::open(c.path() / "checkpoint" / "state.h5");
    EXPECT_LT(checkpoint.doubleAttribute("solver/time") * 10.0, diverged);
    EXPECT_TRUE(contains(r.output, "the last checkpoint (strain")) << r.output;
    // Continued from it, the run diverges again and says the checkpoint it started from stays.
    const auto again = runFor(60, "shearFlowLiquid", c.path(),
                              unresolvedContact + "--set write.checkpointInterval=0.002 --restart");
    EXPECT_EQ(again.status, 3) << again.output;
    EXPECT_TRUE(contains(again.output, "the last checkpoint (strain")) << again.output;

    // With bridge forces, the message names their keys.
    CaseCopy wet("shearFlowLiquid/modelC");
    const auto w = runFor(60, "shearFlowLiquid", wet.path(),
                          unresolvedContact +
                              "--set liquid.bridgeForce=willett --set liquid.surfaceTension=1e-4 "
                              "--set liquid.viscousForce=pitois");
    ASSERT_EQ(w.status, 3) << w.output;
    EXPECT_TRUE(contains(w.output, "liquid.viscosity = 0.0002 Pa s (derived by Eq. 21)"))
        << w.output;
    EXPECT_TRUE(contains(w.output,
                         "liquid.surfaceTension = 0.0001 N/m of liquid.bridgeForce = "
                         "willett"))
        << w.output;
    EXPECT_TRUE(contains(w.output, "no checkpoint had been written")) << w.output;
    EXPECT_FALSE(std::filesystem::exists(wet.path() / "checkpoint" / "state.h5"));
}

TEST(DivergenceGuard, ASweepRecordsADivergedPointAsFailedWithItsMessage) {
    CaseCopy c("shearFlowLiquid/modelC");
    std::ofstream(c.path() / "system" / "sweepDict")
        << "[sweep]\nsolver = shearFlowLiquid\nsteadyState = false\n[values]\n"
           "contact.stiffnessRatio = 1 1e4\n";
    std::ofstream(c.path() / "system" / "controlDict")
        << "[run]\nendStrain = 0.2\naverageFromStrain = 0.1\n[write]\nprogressInterval = 0\n";
    std::string pp = readFile(c.path() / "constant" / "particleProperties");
    pp.replace(pp.find("boxLength = 15"), 14, "boxLength = 6");
    pp.replace(pp.find("friction = 0.1"), 14, "friction = 1e6");
    pp.replace(pp.find("volumeFraction = 0.5"), 20, "volumeFraction = 0.6");
    std::ofstream(c.path() / "constant" / "particleProperties") << pp;
    const auto r = runFor(120, "regimeMap", c.path(), "");
    EXPECT_EQ(r.status, 1) << r.output;
    const pendular::io::SeriesReader t(c.path() / "postProcessing" / "sweep.csv");
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_EQ(t.text("status")[0], "done");
    EXPECT_EQ(t.text("status")[1], "failed");
    EXPECT_TRUE(contains(t.text("message")[1], "the run diverged at strain"))
        << t.text("message")[1];
    EXPECT_TRUE(contains(t.text("message")[1], "(exit status 3)")) << t.text("message")[1];
}

namespace {

// A bed whose set-up (packing and relaxation) takes seconds: a run far from its first step.
const std::vector<std::string> slowSetUp = {
    "--set", "particles.boxLength=50",    "--set", "particles.volumeFraction=0.6",
    "--set", "run.endStrain=0.02",        "--set", "run.averageFromStrain=0.01",
    "--set", "write.seriesInterval=0.001"};

}  // namespace

TEST(StopSignal, ARunThatCannotReachTheEndOfItsStepEndsWithinSecondsOfSIGTERM) {
    CaseCopy c("shearFlowLiquid/modelC");
    const pid_t pid =
        pendular::test::spawnApplication("shearFlowLiquid", c.path(), slowSetUp, c.path() / "log");
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    kill(pid, SIGTERM);
    const auto sent = std::chrono::steady_clock::now();
    int status = 0;
    const bool ended = waitFor(pid, kGraceLimit, status);
    if (!ended) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
    }
    ASSERT_TRUE(ended) << "still running " << seconds(sent) << " s after SIGTERM\n"
                       << readFile(c.path() / "log");
    // Either it reached a step and stopped cleanly (checkpoint, 128 + 15), or the watchdog
    // ended it by the signal.
    EXPECT_TRUE((WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM) ||
                (WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM))
        << readFile(c.path() / "log");
}

TEST(StopSignal, ASweepsPointDiesWithItsSweepAndTheRerunIsNotRefused) {
    CaseCopy c("shearFlowLiquid/modelC");
    std::ofstream(c.path() / "system" / "sweepDict")
        << "[sweep]\nsolver = shearFlowLiquid\nsteadyState = false\n[values]\n"
           "particles.boxLength = 50\n";
    std::ofstream(c.path() / "system" / "controlDict")
        << "[run]\nendStrain = 0.02\naverageFromStrain = 0.01\n[write]\nseriesInterval = "
           "0.001\nprogressInterval = 0\n";
    std::string pp = readFile(c.path() / "constant" / "particleProperties");
    pp.replace(pp.find("volumeFraction = 0.5"), 20, "volumeFraction = 0.6");
    std::ofstream(c.path() / "constant" / "particleProperties") << pp;
    std::vector<std::string> args = {std::string(PENDULAR_BIN_DIR) + "/regimeMap", "--case",
                                     c.path().string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
    const auto point = c.path() / "points" / "boxLength50";
    const auto start = std::chrono::steady_clock::now();
    while (seconds(start) < 60 && !pendular::io::CaseLock::holder(point))
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(pendular::io::CaseLock::holder(point)) << "the point did not start";
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed";
    // The point gets SIGTERM from the dying sweep; it is still setting up its bed, and the
    // watchdog ends it: the point's and the sweep's locks are free within seconds.
    const auto killed = std::chrono::steady_clock::now();
    while (seconds(killed) < kGraceLimit &&
           (pendular::io::CaseLock::holder(point) || pendular::io::CaseLock::holder(c.path())))
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_FALSE(pendular::io::CaseLock::holder(point))
        << "the point still runs " << seconds(killed) << " s after its sweep was killed";
    EXPECT_FALSE(pendular::io::CaseLock::holder(c.path()));
    // The rerun takes the sweep's lock (it then runs the point again; stopped here).
    const pid_t again =
        pendular::test::spawnApplication("regimeMap", c.path(), {}, c.path() / "rerun.log");
    ASSERT_GT(again, 0);
    const auto rerun = std::chrono::steady_clock::now();
    while (seconds(rerun) < 60 && !pendular::io::CaseLock::holder(point) &&
           waitpid(again, &status, WNOHANG) != again)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::string log = readFile(c.path() / "rerun.log");
    EXPECT_FALSE(contains(log, "is in use by")) << log;
    EXPECT_TRUE(pendular::io::CaseLock::holder(point)) << "the rerun did not start the point\n"
                                                       << log;
    kill(again, SIGTERM);
    EXPECT_TRUE(waitFor(again, kGraceLimit, status)) << readFile(c.path() / "rerun.log");
}
