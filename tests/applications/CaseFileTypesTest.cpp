// End-to-end: a case file that is not a regular text file (a named pipe, /dev/zero) or is larger
// than 1 MiB is refused at once with exit status 2 and a message naming it, before anything is
// written; it is never waited on or read without end. The same for system/sweepDict, regimeMap's
// --dict FILE and the checkpoint of --restart.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "RunApplication.hpp"

namespace fs = std::filesystem;
using pendular::test::CaseCopy;

namespace {

// Runs app on the case; `timeout` turns a run that would wait for ever into status 124.
pendular::test::RunResult runBounded(const std::string& app, const CaseCopy& c,
                                     const std::string& args) {
    return pendular::test::runCommand("timeout -s KILL 60 " + std::string(PENDULAR_BIN_DIR) + "/" +
                                      app + " --case '" + c.path().string() + "' " + args);
}

void expectRefused(const pendular::test::RunResult& r, const std::string& message) {
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in:\n"
                                                         << r.output;
}

void makeFifo(const fs::path& p) {
    fs::remove(p);
    ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0) << p;
}

const std::string tiny =
    "--set particles.boxLength=5 --set run.endStrain=0.05 --set run.averageFromStrain=0.02";

}  // namespace

TEST(CaseFileTypes, ANamedPipeIsRefusedNotWaitedOn) {
    CaseCopy c("shearFlowLiquid/modelC");
    makeFifo(c.path() / "constant" / "particleProperties");
    const auto before = c.snapshot();
    expectRefused(runBounded("shearFlowLiquid", c, tiny),
                  "shearFlowLiquid: error: constant/particleProperties: " +
                      (c.path() / "constant" / "particleProperties").string() +
                      " is a named pipe (FIFO), not a regular file");
    EXPECT_TRUE(c.snapshot() == before) << "the refused run wrote something";
    expectRefused(runBounded("shearFlowLiquid", c, tiny + " --dry-run"), "is a named pipe");
}

TEST(CaseFileTypes, DevZeroIsRefusedNotReadWithoutEnd) {
    CaseCopy c("staticBed/chainModelA");
    fs::remove(c.path() / "system" / "controlDict");
    fs::create_symlink("/dev/zero", c.path() / "system" / "controlDict");
    const auto before = c.snapshot();
    expectRefused(
        runBounded("staticBed", c, ""),
        "staticBed: error: system/controlDict: " + (c.path() / "system" / "controlDict").string() +
            " is a character device, not a regular file");
    EXPECT_TRUE(c.snapshot() == before) << "the refused run wrote something";
}

TEST(CaseFileTypes, ACaseFileLargerThanOneMebibyteIsRefused) {
    CaseCopy c("binaryCollision/headOn");
    const fs::path file = c.path() / "constant" / "particleProperties";
    std::string text;
    {
        std::ifstream in(file);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    text.resize((std::size_t{1} << 20) + 1, '\n');  // still a valid case file, only too large
    std::ofstream(file) << text;
    const auto before = c.snapshot();
    expectRefused(runBounded("binaryCollision", c, ""),
                  "constant/particleProperties: " + file.string() +
                      " is 1048577 bytes, larger than a case file may be (1048576 bytes, 1 MiB)");
    EXPECT_TRUE(c.snapshot() == before) << "the refused run wrote something";
}

TEST(CaseFileTypes, SweepDictDictAndCheckpointMustBeRegularFiles) {
    CaseCopy c("shearFlowLiquid/sweepPhi");
    makeFifo(c.path() / "system" / "sweepDict");
    expectRefused(runBounded("regimeMap", c, "--dry-run"),
                  (c.path() / "system" / "sweepDict").string() + ": " +
                      (c.path() / "system" / "sweepDict").string() + " is a named pipe (FIFO)");
    expectRefused(runBounded("regimeMap", c, "--dry-run --dict /dev/zero"),
                  "/dev/zero is a character device, not a regular file");
    EXPECT_FALSE(fs::exists(c.path() / "points")) << "the refused sweep wrote points";

    CaseCopy r("shearFlowLiquid/dry");
    fs::create_directories(r.path() / "checkpoint");
    makeFifo(r.path() / "checkpoint" / "state.h5");
    expectRefused(runBounded("shearFlowLiquid", r, tiny + " --restart"),
                  "checkpoint '" + (r.path() / "checkpoint" / "state.h5").string() +
                      "' is not a regular file");
}
