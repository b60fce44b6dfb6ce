// CaseCopy copies a tutorial's input only: no test depends on whether the tutorial has been run
// (./Allrun in the source tree leaves VTK/, checkpoint/, log.* and .lock in the default case).
#include <gtest/gtest.h>

#include <fstream>

#include "RunApplication.hpp"
#include "io/TempDirectory.hpp"

namespace fs = std::filesystem;
using pendular::test::CaseCopy;
using pendular::test::isCaseOutput;

namespace {

void touch(const fs::path& p) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x\n";
}

// The names in a directory, sorted.
std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
    return names;
}

}  // namespace

// A tutorial with every kind of output a run leaves (etc/caseOutputs) is copied without them.
TEST(CaseCopy, LeavesOutTheOutputsOfRuns) {
    const pendular::io::test::TempDirectory tutorials;
    const fs::path c = tutorials.path() / "solver" / "case";
    for (const char* input : {"constant/particleProperties", "system/controlDict", "Allrun",
                              "Allclean", "README.md", "table.py"})
        touch(c / input);
    for (const char* output :
         {"postProcessing/summary.json", "VTK/particles_0.vtp", "checkpoint/state.h5",
          "points/phi0.5/system/controlDict", "runs/B2/log.binaryCollision", "log.shearFlowLiquid",
          "log.timeSeries", ".lock"})
        touch(c / output);
    const CaseCopy copy("solver/case", tutorials.path());
    EXPECT_EQ(entries(copy.path()), (std::set<std::string>{"Allclean", "Allrun", "README.md",
                                                           "constant", "system", "table.py"}));
    EXPECT_TRUE(fs::is_regular_file(copy.path() / "constant" / "particleProperties"));
    EXPECT_TRUE(fs::is_regular_file(copy.path() / "system" / "controlDict"));
}

// Every tutorial (of the source tree, or of $PENDULAR_TEST_TUTORIALS: the test
// tutorial.readmeOrder runs this after ./Allrun) copies its whole input and no output.
TEST(CaseCopy, EveryTutorialCopiesItsInputOnly) {
    const fs::path root = pendular::test::tutorialsDirectory();
    int cases = 0;
    for (const auto& solver : fs::directory_iterator(root)) {
        if (!solver.is_directory()) continue;
        for (const auto& tutorial : fs::directory_iterator(solver.path())) {
            const std::string name = fs::relative(tutorial.path(), root).string();
            const CaseCopy copy(name, root);
            std::set<std::string> inputs;
            for (const auto& e : entries(tutorial.path()))
                if (!isCaseOutput(e)) inputs.insert(e);
            EXPECT_EQ(entries(copy.path()), inputs) << name;
            EXPECT_TRUE(inputs.count("constant") && inputs.count("system")) << name;
            ++cases;
        }
    }
    EXPECT_GE(cases, 20) << root;
}
