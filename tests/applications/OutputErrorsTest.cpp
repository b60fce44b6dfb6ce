// End-to-end: a file a run cannot write stops it with exit status 1 and one message naming the
// file and the system's reason, nothing from VTK or HDF5 besides. /dev/full answers writes
// with ENOSPC as a full disk does (tests/applications/fullDisk.sh fills a real one, as root).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "RunApplication.hpp"

using pendular::test::CaseCopy;
using pendular::test::runApplication;

namespace {

const std::string tiny =
    "--set particles.boxLength=5 --set run.endStrain=0.05 --set run.averageFromStrain=0.02";

// Runs the tutorial with `file` (relative to the case) on a full disk.
pendular::test::RunResult runWithFullDisk(const CaseCopy& c, const std::string& file) {
    std::filesystem::create_directories((c.path() / file).parent_path());
    std::filesystem::create_symlink("/dev/full", c.path() / file);
    return runApplication("shearFlowLiquid", c.path(), tiny);
}

// The run's output has exactly one error line, expected, and nothing from VTK or HDF5.
void expectOneMessage(const pendular::test::RunResult& r, const std::string& expected) {
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("shearFlowLiquid: error: " + expected + "\n"), std::string::npos)
        << "expected '" << expected << "' in:\n"
        << r.output;
    EXPECT_EQ(r.output.find("error"), r.output.rfind("error")) << r.output;
    for (const char* noise : {"\x1B", "ERR|", "vtk", "HDF5-DIAG", "infinite loop", "errno"}) {
        EXPECT_EQ(r.output.find(noise), std::string::npos) << "'" << noise << "' in:\n" << r.output;
    }
}

}  // namespace

TEST(OutputErrors, VtkSnapshotOnAFullDisk) {
    CaseCopy c("shearFlowLiquid/denseModelC");  // writes a snapshot at strain 0
    const auto r = runWithFullDisk(c, "VTK/particles_0.vtp.tmp");
    expectOneMessage(r, "cannot write VTK snapshot " +
                            (c.path() / "VTK/particles_0.vtp.tmp").string() +
                            ": No space left on device");
}

TEST(OutputErrors, SeriesCsvOnAFullDisk) {
    CaseCopy c("shearFlowLiquid/dry");
    const auto r = runWithFullDisk(c, "postProcessing/series.csv");
    expectOneMessage(r, "cannot write " + (c.path() / "postProcessing/series.csv").string() +
                            ": No space left on device");
}

TEST(OutputErrors, SeriesH5OnAFullDisk) {
    CaseCopy c("shearFlowLiquid/dry");
    const auto r = runWithFullDisk(c, "postProcessing/series.h5");
    expectOneMessage(r, "cannot create " + (c.path() / "postProcessing/series.h5").string() +
                            ": No space left on device (HDF5: unable to create file: file write "
                            "failed)");
}

TEST(OutputErrors, SummaryOnAFullDisk) {
    CaseCopy c("shearFlowLiquid/dry");
    const auto r = runWithFullDisk(c, "postProcessing/summary.json.tmp");
    expectOneMessage(r, "cannot write " + (c.path() / "postProcessing/summary.json.tmp").string() +
                            ": No space left on device");
}

TEST(OutputErrors, AFileWhereTheOutputDirectoryShouldBe) {
    CaseCopy c("shearFlowLiquid/dry");
    std::ofstream(c.path() / "postProcessing") << "not a directory\n";
    const auto r = runApplication("shearFlowLiquid", c.path(), tiny);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("shearFlowLiquid: error: cannot create directory " +
                            (c.path() / "postProcessing").string() + ": "),
              std::string::npos)
        << r.output;
}

TEST(OutputErrors, AReadOnlyCase) {
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories";
    CaseCopy c("shearFlowLiquid/dry");
    std::filesystem::create_directories(c.path() / "postProcessing");
    ::chmod((c.path() / "postProcessing").c_str(), 0555);
    const auto r = runApplication("shearFlowLiquid", c.path(), tiny);
    ::chmod((c.path() / "postProcessing").c_str(), 0755);
    expectOneMessage(r, "cannot create " + (c.path() / "postProcessing/series.csv").string() +
                            ": Permission denied");
}
