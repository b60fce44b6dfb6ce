// End-to-end: regimeMap sweeps. The table equals the points' own summaries (serially, with
// --jobs and under mpirun), a killed sweep continues where it stopped, a failing point is
// recorded while the others finish, and bad sweep input stops before any point runs. A
// finished point is never rerun or lost whatever its status file says, a point whose summary
// is lost reruns from its start, and --dry-run and sweep.csv show the points that run.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <thread>

#include "RunApplication.hpp"
#include "io/CaseLock.hpp"
#include "io/SeriesReader.hpp"

extern char** environ;

using pendular::io::SeriesReader;
using pendular::test::CaseCopy;
using pendular::test::runApplication;
using pendular::test::runCommand;

namespace {

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// A sweep case from the modelC tutorial: tiny boxes, short fixed-strain points.
void makeSweep(const CaseCopy& c, const std::string& values, const std::string& extra = "") {
    std::ofstream(c.path() / "system" / "sweepDict")
        << "[sweep]\nsolver = shearFlowLiquid\nsteadyState = false\n"
        << extra << "\n[values]\n"
        << values;
    std::ofstream(c.path() / "system" / "controlDict")
        << "[run]\nendStrain = 0.3\naverageFromStrain = 0.1\n[write]\nprogressInterval = 0\n";
    std::string pp = readFile(c.path() / "constant" / "particleProperties");
    pp.replace(pp.find("boxLength = 15"), 14, "boxLength = 5");
    std::ofstream(c.path() / "constant" / "particleProperties") << pp;
}

/// The table without the columns that measure the machine (wall time, speed).
std::vector<std::vector<std::string>> comparableTable(const std::filesystem::path& csv) {
    const SeriesReader t(csv);
    std::vector<std::vector<std::string>> out;
    for (const auto& name : t.columnNames()) {
        if (name == "wallTime" || name == "particleStepsPerSecond") continue;
        out.push_back(t.text(name));
    }
    return out;
}

void expectTableMatchesSummaries(const std::filesystem::path& caseDir, std::size_t points) {
    const SeriesReader t(caseDir / "postProcessing" / "sweep.csv");
    ASSERT_EQ(t.rows(), points);
    const auto names = t.text("point");
    const auto status = t.text("status");
    for (const std::string key : {"qcondStar", "qcondStarError", "Zc", "Zb", "phi", "gammaStar"}) {
        const auto column = t.numbers(key);
        for (std::size_t r = 0; r < t.rows(); ++r) {
            EXPECT_EQ(status[r], "done") << names[r];
            std::ifstream in(caseDir / "points" / names[r] / "postProcessing" / "summary.json");
            const auto s = nlohmann::json::parse(in);
            EXPECT_EQ(column[r], s[key].get<double>()) << names[r] << " " << key;
        }
    }
}

const std::string threePoints = "particles.volumeFraction = 0.3 0.5\nshear.gammaStar = 0.01 0.1\n";
const std::string excludeOne = "exclude = particles.volumeFraction=0.3 shear.gammaStar=0.1\n";

}  // namespace

TEST(RegimeMap, ThreePointsSeriallyGiveATableOfTheirSummaries) {
    CaseCopy c("shearFlowLiquid/modelC");
    makeSweep(c, threePoints, excludeOne);
    const auto r = runApplication("regimeMap", c.path(), "");
    ASSERT_EQ(r.status, 0) << r.output;
    expectTableMatchesSummaries(c.path(), 3);
    EXPECT_TRUE(std::filesystem::exists(c.path() / "postProcessing" / "sweep.h5"));
    // Each point is an ordinary case: it reruns alone.
    const auto alone =
        runApplication("shearFlowLiquid", c.path() / "points" / "phi0.5_gammaStar0.1", "--dry-run");
    EXPECT_EQ(alone.status, 0) << alone.output;
    // A rerun finds everything done and runs nothing.
    const auto summary =
        readFile(c.path() / "points" / "phi0.5_gammaStar0.1" / "postProcessing" / "summary.json");
    const auto again = runApplication("regimeMap", c.path(), "");
    EXPECT_EQ(again.status, 0) << again.output;
    EXPECT_TRUE(contains(again.output, "0 to run")) << again.output;
    EXPECT_EQ(
        readFile(c.path() / "points" / "phi0.5_gammaStar0.1" / "postProcessing" / "summary.json"),
        summary);

    // --jobs 2 and mpirun -np 2 give the same table.
    CaseCopy jobs("shearFlowLiquid/modelC");
    makeSweep(jobs, threePoints, excludeOne);
    ASSERT_EQ(runApplication("regimeMap", jobs.path(), "--jobs 2").status, 0);
    EXPECT_EQ(comparableTable(jobs.path() / "postProcessing" / "sweep.csv"),
              comparableTable(c.path() / "postProcessing" / "sweep.csv"));
    if (runCommand("command -v mpirun").status != 0) GTEST_SKIP() << "no mpirun";
    CaseCopy mpi("shearFlowLiquid/modelC");
    makeSweep(mpi, threePoints, excludeOne);
    const auto m = runCommand(
        "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 " +
        std::string(PENDULAR_BIN_DIR) + "/regimeMap --case " + mpi.path().string());
    ASSERT_EQ(m.status, 0) << m.output;
    EXPECT_TRUE(contains(m.output, "2 MPI ranks")) << m.output;
    expectTableMatchesSummaries(mpi.path(), 3);
    EXPECT_EQ(comparableTable(mpi.path() / "postProcessing" / "sweep.csv"),
              comparableTable(c.path() / "postProcessing" / "sweep.csv"));
}

TEST(RegimeMap, APolydisperseSweepTabulatesItsSizeClasses) {
    // Two spreads of the polydisperse tutorial: the per-class results and the pairings' shares
    // of the conductive flux of each point's summary become columns of the sweep table.
    CaseCopy c("shearFlowLiquid/polydisperse");
    std::ofstream(c.path() / "system" / "sweepDict")
        << "[sweep]\nsolver = shearFlowLiquid\nsteadyState = false\n\n[values]\n"
        << "particles.sizeSpread = 0.1 0.25\n";
    std::ofstream(c.path() / "system" / "controlDict")
        << "[run]\nendStrain = 0.04\naverageFromStrain = 0.02\nstepsPerContactTime = 50\n"
        << "[write]\nprogressInterval = 0\nsizeClasses = 3\n";
    std::string pp = readFile(c.path() / "constant" / "particleProperties");
    pp.replace(pp.find("boxLength = 15"), 14, "boxLength = 9");
    std::ofstream(c.path() / "constant" / "particleProperties") << pp;
    const auto r = runApplication("regimeMap", c.path(), "");
    ASSERT_EQ(r.status, 0) << r.output;
    const SeriesReader t(c.path() / "postProcessing" / "sweep.csv");
    ASSERT_EQ(t.rows(), 2u);
    const auto names = t.text("point");
    std::size_t checked = 0;
    for (std::size_t row = 0; row < t.rows(); ++row) {
        std::ifstream in(c.path() / "points" / names[row] / "postProcessing" / "summary.json");
        const auto s = nlohmann::json::parse(in);
        const auto& classes = s.at("sizeClasses").at("classes");
        ASSERT_EQ(classes.size(), 3u) << names[row];
        for (std::size_t k = 0; k < classes.size(); ++k)
            for (const std::string key : {"Zc", "Zb", "lowerDiameter", "ZcError"}) {
                EXPECT_EQ(t.numbers("sizeClass" + std::to_string(k) + "." + key)[row],
                          classes[k].at(key).get<double>())
                    << names[row] << " class " << k << " " << key;
                ++checked;
            }
        for (const auto& pairing : s.at("sizeClasses").at("pairings")) {
            const std::string column =
                "sizeClassPairing" + std::to_string(pairing.at("classes")[0].get<long>()) + "-" +
                std::to_string(pairing.at("classes")[1].get<long>()) + ".qcondShare";
            EXPECT_EQ(t.numbers(column)[row], pairing.at("qcondShare").get<double>())
                << names[row] << " " << column;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 2u * (3u * 4u + 6u));
}

TEST(RegimeMap, AKilledSweepContinuesWhereItStopped) {
    // Two short points and a long one (largest first: the long one starts, and with two jobs
    // the short ones finish while it runs).
    const std::string values = "particles.volumeFraction = 0.3 0.5\nrun.endStrain = 0.3 40\n";
    const std::string exclude = "exclude = particles.volumeFraction=0.3 run.endStrain=40\n";
    CaseCopy reference("shearFlowLiquid/modelC");
    makeSweep(reference, values, exclude);
    ASSERT_EQ(runApplication("regimeMap", reference.path(), "--jobs 2").status, 0);

    CaseCopy c("shearFlowLiquid/modelC");
    makeSweep(c, values, exclude);
    std::vector<std::string> args = {std::string(PENDULAR_BIN_DIR) + "/regimeMap", "--case",
                                     c.path().string(), "--jobs", "2"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
    const auto longPoint = c.path() / "points" / "phi0.5_endStrain40";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    auto done = [&](const std::string& name) {
        return contains(readFile(c.path() / "points" / name / "sweepStatus.json"), "\"done\"");
    };
    while (std::chrono::steady_clock::now() < deadline &&
           !(done("phi0.3_endStrain0.3") && done("phi0.5_endStrain0.3") &&
             std::filesystem::exists(longPoint / "checkpoint" / "state.h5")))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed";
    ASSERT_FALSE(done("phi0.5_endStrain40")) << "the long point had finished";
    // The long point stops on its own (it gets SIGTERM when its sweep dies) and releases its lock.
    const auto lockDeadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < lockDeadline &&
           !contains(readFile(longPoint / "log.shearFlowLiquid"), "stopped by signal"))
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));

    const auto shortSummary =
        readFile(c.path() / "points" / "phi0.3_endStrain0.3" / "postProcessing" / "summary.json");
    const auto r = runApplication("regimeMap", c.path(), "--jobs 2");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "1 to run")) << "the finished points are not run again\n"
                                                << r.output;
    EXPECT_TRUE(contains(readFile(longPoint / "log.shearFlowLiquid"), "restart from"))
        << "it continued from its checkpoint";
    EXPECT_EQ(
        readFile(c.path() / "points" / "phi0.3_endStrain0.3" / "postProcessing" / "summary.json"),
        shortSummary);
    EXPECT_EQ(comparableTable(c.path() / "postProcessing" / "sweep.csv"),
              comparableTable(reference.path() / "postProcessing" / "sweep.csv"));
    EXPECT_EQ(readFile(longPoint / "postProcessing" / "series.csv"),
              readFile(reference.path() / "points" / "phi0.5_endStrain40" / "postProcessing" /
                       "series.csv"));
}

TEST(RegimeMap, AFailingPointIsRecordedAndTheOthersFinish) {
    CaseCopy c("shearFlowLiquid/modelC");
    makeSweep(c, "particles.volumeFraction = 0.5 0.69\n");  // 0.69 cannot be packed
    const auto r = runApplication("regimeMap", c.path(), "");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "1 point(s) failed")) << r.output;
    const SeriesReader t(c.path() / "postProcessing" / "sweep.csv");
    ASSERT_EQ(t.rows(), 2u);
    const auto status = t.text("status");
    const auto message = t.text("message");
    EXPECT_EQ(status[0], "done");
    EXPECT_EQ(status[1], "failed");
    EXPECT_TRUE(contains(message[1], "RandomPacking")) << message[1];
    // Not retried unless asked to.
    const auto again = runApplication("regimeMap", c.path(), "");
    EXPECT_TRUE(contains(again.output, "0 to run")) << again.output;
    const auto retry = runApplication("regimeMap", c.path(), "--retry-failed");
    EXPECT_TRUE(contains(retry.output, "1 to run")) << retry.output;
}

TEST(RegimeMap, BadSweepInputStopsBeforeAnyPointRuns) {
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"particles.volumeFractio = 0.3 0.5\n", "particles.volumeFractio"},
        {"particles.volumeFraction = 0.3 0.8\n", "particles.volumeFraction = 0.8 is out of range"},
        {"particles.volumeFraction =\n", "empty list"},
        {"shear.gammaStar = 0.01 1e10\n", "shear.gammaStar"},
    };
    for (const auto& [values, expected] : bad) {
        CaseCopy c("shearFlowLiquid/modelC");
        makeSweep(c, values);
        const auto before = c.snapshot();
        const auto r = runApplication("regimeMap", c.path(), "");
        EXPECT_EQ(r.status, 2) << values << r.output;
        EXPECT_TRUE(contains(r.output, expected)) << values << r.output;
        EXPECT_TRUE(c.snapshot() == before) << values << ": something was written";
    }
    CaseCopy c("shearFlowLiquid/modelC");
    std::ofstream(c.path() / "system" / "sweepDict")
        << "[sweep]\nsolver = nosuchSolver\n[values]\nrun.seed = 1 2\n";
    const auto r = runApplication("regimeMap", c.path(), "");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "unknown solver")) << r.output;
}

namespace {

/// A sweep of a fixed-strain point and a converging run.endStrain = auto point, each a
/// fraction of a second.
void makeFixedAndAutoSweep(const CaseCopy& c) {
    makeSweep(c, "run.endStrain = 0.3 auto\n");
    std::ofstream(c.path() / "system" / "sweepDict")
        << "[sweep]\nsolver = shearFlowLiquid\n\n[values]\nrun.endStrain = 0.3 auto\n";
    std::ofstream(c.path() / "system" / "controlDict")
        << "[run]\nendStrain = 0.3\naverageFromStrain = 0\nmaxStrain = 12\nsteadyMinStrain = 1\n"
        << "steadyTolerance = 0.2\n[write]\nprogressInterval = 0\n";
}

const std::vector<std::string> fixedAndAuto = {"endStrain0.3", "auto"};

/// The outputs of a sweep's points that must never change once they are done.
std::map<std::string, std::string> pointResults(const std::filesystem::path& caseDir) {
    std::map<std::string, std::string> out;
    for (const auto& name : fixedAndAuto)
        for (const char* file : {"summary.json", "series.csv"})
            out[name + "/" + file] = readFile(caseDir / "points" / name / "postProcessing" / file);
    return out;
}

std::string status(const std::filesystem::path& caseDir, const std::string& point) {
    return nlohmann::json::parse(readFile(caseDir / "points" / point / "sweepStatus.json"))
        .value("status", "");
}

}  // namespace

// A finished point is known from its own outputs (summary and final checkpoint agree), so a
// status file that is missing, empty, corrupt, still "running" or "failed" (as a sweep killed
// between the end of a point and its status left it, or an older pendular's refused restart)
// neither reruns nor loses it; the status file is rewritten.
TEST(RegimeMap, AFinishedPointIsDoneWhateverItsStatusFileSays) {
    CaseCopy c("shearFlowLiquid/modelC");
    makeFixedAndAutoSweep(c);
    ASSERT_EQ(runApplication("regimeMap", c.path(), "").status, 0);
    const auto results = pointResults(c.path());
    const auto table = comparableTable(c.path() / "postProcessing" / "sweep.csv");
    ASSERT_EQ(nlohmann::json::parse(results.at("auto/summary.json"))["endCriterion"], "converged");
    const std::vector<std::pair<std::string, std::string>> statuses = {
        {"missing", ""},
        {"empty", ""},
        {"corrupt", "{\"status\": \"do"},
        {"running", "{\"status\": \"running\", \"message\": \"\"}"},
        {"failed",
         "{\"status\": \"failed\", \"message\": \"--restart refused. (exit status 2)\"}"}};
    for (const auto& [what, text] : statuses) {
        for (const auto& name : fixedAndAuto) {
            const auto file = c.path() / "points" / name / "sweepStatus.json";
            if (what == "missing")
                std::filesystem::remove(file);
            else
                std::ofstream(file) << text;
        }
        const auto dry = runApplication("regimeMap", c.path(), "--dry-run");
        EXPECT_TRUE(contains(dry.output, "(0 to run)")) << what << "\n" << dry.output;
        for (const std::string options : {"", "--retry-failed"}) {
            const auto r = runApplication("regimeMap", c.path(), options);
            EXPECT_EQ(r.status, 0) << what << "\n" << r.output;
            EXPECT_TRUE(contains(r.output, "0 to run")) << what << "\n" << r.output;
        }
        EXPECT_EQ(pointResults(c.path()), results) << what;
        EXPECT_EQ(comparableTable(c.path() / "postProcessing" / "sweep.csv"), table) << what;
        for (const auto& name : fixedAndAuto) EXPECT_EQ(status(c.path(), name), "done") << what;
    }
}

// A point whose summary.json is lost but whose checkpoint is final reruns from its start into
// its own outputs (a continuation would have nothing to run): the same results, bit for bit. A
// point recorded as failed that way runs again with --retry-failed.
TEST(RegimeMap, APointWhoseSummaryIsLostRerunsFromItsStart) {
    CaseCopy c("shearFlowLiquid/modelC");
    makeFixedAndAutoSweep(c);
    ASSERT_EQ(runApplication("regimeMap", c.path(), "").status, 0);
    const auto results = pointResults(c.path());
    const auto table = comparableTable(c.path() / "postProcessing" / "sweep.csv");
    auto comparableSummaries = [&] {
        std::map<std::string, nlohmann::json> out;
        for (const auto& name : fixedAndAuto) {
            auto s = nlohmann::json::parse(
                readFile(c.path() / "points" / name / "postProcessing" / "summary.json"));
            s.erase("wallTime");
            s.erase("particleStepsPerSecond");
            out[name] = s;
        }
        return out;
    };
    const auto summaries = comparableSummaries();
    for (const auto& name : fixedAndAuto)
        std::filesystem::remove(c.path() / "points" / name / "postProcessing" / "summary.json");
    const auto dry = runApplication("regimeMap", c.path(), "--dry-run");
    EXPECT_TRUE(contains(dry.output, "(2 to run)")) << dry.output;
    EXPECT_TRUE(contains(dry.output, "reruns from the start")) << dry.output;
    const auto r = runApplication("regimeMap", c.path(), "");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "2 to run")) << r.output;
    EXPECT_EQ(comparableSummaries(), summaries);
    EXPECT_EQ(comparableTable(c.path() / "postProcessing" / "sweep.csv"), table);
    for (const auto& name : fixedAndAuto) {
        EXPECT_EQ(status(c.path(), name), "done") << name;
        EXPECT_EQ(readFile(c.path() / "points" / name / "postProcessing" / "series.csv"),
                  results.at(name + "/series.csv"))
            << name;
    }

    // Recorded as failed (a restart refused by an older pendular) with the summary lost.
    const auto fixedPoint = c.path() / "points" / "endStrain0.3";
    std::filesystem::remove(fixedPoint / "postProcessing" / "summary.json");
    std::ofstream(fixedPoint / "sweepStatus.json")
        << "{\"status\": \"failed\", \"message\": \"--restart refused. (exit status 2)\"}";
    const auto kept = runApplication("regimeMap", c.path(), "");
    EXPECT_EQ(kept.status, 1) << kept.output;
    EXPECT_TRUE(contains(kept.output, "0 to run")) << kept.output;
    const auto retry = runApplication("regimeMap", c.path(), "--retry-failed");
    ASSERT_EQ(retry.status, 0) << retry.output;
    EXPECT_TRUE(contains(retry.output, "1 to run")) << retry.output;
    EXPECT_EQ(comparableSummaries(), summaries);
    EXPECT_EQ(comparableTable(c.path() / "postProcessing" / "sweep.csv"), table);
}

// The sweep stopped (SIGSTOP) while a point runs, the point finishes, then the sweep is killed
// with SIGKILL before it writes the point's status ("running"): the rerun finds it done.
TEST(RegimeMap, ASweepKilledBeforeAFinishedPointsStatusLosesNothing) {
    // A point of a third of a second: the sweep is stopped long before it ends.
    const std::string longerPoint = "run.endStrain = 1\n";
    CaseCopy reference("shearFlowLiquid/modelC");
    makeSweep(reference, longerPoint);
    ASSERT_EQ(runApplication("regimeMap", reference.path(), "").status, 0);

    CaseCopy c("shearFlowLiquid/modelC");
    makeSweep(c, longerPoint);
    const auto point = c.path() / "points" / "endStrain1";
    const pid_t pid =
        pendular::test::spawnApplication("regimeMap", c.path(), {}, c.path() / "log.regimeMap");
    ASSERT_GT(pid, 0);
    auto waitFor = [&](const std::function<bool()>& condition) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (std::chrono::steady_clock::now() < deadline && !condition())
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        return condition();
    };
    // The point's child has started (its log exists): stop the sweep, let the point finish.
    ASSERT_TRUE(waitFor([&] { return std::filesystem::exists(point / "log.shearFlowLiquid"); }));
    kill(pid, SIGSTOP);
    ASSERT_TRUE(waitFor([&] {
        return contains(readFile(point / "log.shearFlowLiquid"), "results:") &&
               !pendular::io::CaseLock::holder(point);
    })) << readFile(point / "log.shearFlowLiquid");
    kill(pid, SIGKILL);
    int st = 0;
    waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFSIGNALED(st));
    ASSERT_EQ(status(c.path(), "endStrain1"), "running");

    const auto summary = readFile(point / "postProcessing" / "summary.json");
    const auto r = runApplication("regimeMap", c.path(), "");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "0 to run")) << r.output;
    EXPECT_EQ(status(c.path(), "endStrain1"), "done");
    EXPECT_EQ(readFile(point / "postProcessing" / "summary.json"), summary);
    EXPECT_EQ(comparableTable(c.path() / "postProcessing" / "sweep.csv"),
              comparableTable(reference.path() / "postProcessing" / "sweep.csv"));
}

// regimeMap --dry-run on a sweep that runs now names the holder of its case and lists its
// running points as running (the status file of a running sweep, or a point's own lock).
TEST(RegimeMap, ADryRunOnARunningSweepSaysSo) {
    CaseCopy c("shearFlowLiquid/modelC");
    makeSweep(c, "particles.volumeFraction = 0.3 0.4 0.5\n");
    std::filesystem::create_directories(c.path() / "points" / "phi0.3");
    std::ofstream(c.path() / "points" / "phi0.3" / "sweepStatus.json")
        << "{\"status\": \"running\", \"message\": \"\"}";
    std::filesystem::create_directories(c.path() / "points" / "phi0.4");
    const auto before = c.snapshot();
    {
        const auto sweepLock = pendular::io::CaseLock::acquire(c.path(), "regimeMap");
        const auto pointLock =
            pendular::io::CaseLock::acquire(c.path() / "points" / "phi0.4", "shearFlowLiquid");
        const auto r = runApplication("regimeMap", c.path(), "--dry-run");
        ASSERT_EQ(r.status, 0) << r.output;
        EXPECT_TRUE(contains(r.output, "in use by regimeMap, PID " + std::to_string(getpid())))
            << r.output;
        EXPECT_TRUE(contains(r.output, "(1 to run)")) << r.output;
        for (const std::string line : {"phi0.3  running", "phi0.4  running", "phi0.5  pending"})
            EXPECT_TRUE(contains(r.output, line)) << line << "\n" << r.output;
    }
    // Not held: the point that was running continues when the sweep is rerun.
    const auto r = runApplication("regimeMap", c.path(), "--dry-run");
    EXPECT_FALSE(contains(r.output, "in use")) << r.output;
    EXPECT_TRUE(contains(r.output, "(3 to run)")) << r.output;
    EXPECT_TRUE(contains(r.output, "phi0.3  pending")) << r.output;
    std::filesystem::remove(c.path() / ".lock");
    std::filesystem::remove(c.path() / "points" / "phi0.4" / ".lock");
    EXPECT_TRUE(c.snapshot() == before) << "--dry-run wrote something";
}

// sweep.csv shows a point running while it runs, with --jobs 1 as with more.
TEST(RegimeMap, TheTableShowsARunningPointWithOneJob) {
    CaseCopy c("shearFlowLiquid/modelC");
    makeSweep(c, "particles.volumeFraction = 0.5\n");
    const pid_t pid = pendular::test::spawnApplication("regimeMap", c.path(), {"--jobs", "1"},
                                                       c.path() / "log.regimeMap");
    ASSERT_GT(pid, 0);
    bool seen = false;
    int st = 0;
    while (waitpid(pid, &st, WNOHANG) == 0) {
        const auto table = readFile(c.path() / "postProcessing" / "sweep.csv");
        seen = seen || contains(table, "phi0.5,0.5,running");
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << readFile(c.path() / "log.regimeMap");
    EXPECT_TRUE(seen) << "sweep.csv never showed the point running";
    EXPECT_TRUE(contains(readFile(c.path() / "postProcessing" / "sweep.csv"), "phi0.5,0.5,done"));
}

// A value longer than a file name (0.5 followed by 300 zeros) names its point by its shortest
// exact text; on 77fe909 "File name too long", exit 1, after sweep.csv and points/ existed.
TEST(RegimeMap, AValueLongerThanAFileNameNamesItsPointByItsNumber) {
    CaseCopy c("shearFlowLiquid/modelC");
    makeSweep(c, "particles.volumeFraction = 0.5" + std::string(300, '0') + "\n");
    const auto r = runApplication("regimeMap", c.path(), "");
    ASSERT_EQ(r.status, 0) << r.output;
    expectTableMatchesSummaries(c.path(), 1);
    EXPECT_TRUE(std::filesystem::exists(c.path() / "points" / "phi0.5" / "postProcessing" /
                                        "summary.json"));
}
