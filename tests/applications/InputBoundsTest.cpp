// End-to-end: inputs inside their ranges that would fail during the run (a transfer too fast
// for the step, a collision that cannot happen, overflowing coefficients or step counts, a
// grid too large) are refused before the first file, with exit status 2 and the key named, and
// --dry-run says the same.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>

#include "RunApplication.hpp"

using pendular::test::CaseCopy;
using pendular::test::runApplication;

namespace {

/// Runs app on a copy of the tutorial with args, then with args and --dry-run: each exits 2
/// with every expected text in its message, the message without "error: " internals
/// ("CaseDictionary::", "overdamped"), and nothing of the case changed.
void expectRefused(const std::string& app, const std::string& tutorial, const std::string& args,
                   const std::vector<std::string>& expect,
                   const std::function<void(const CaseCopy&)>& edit = {}) {
    CaseCopy c(tutorial);
    if (edit) edit(c);
    const auto before = c.snapshot();
    for (const std::string mode : {"", " --dry-run"}) {
        const auto r = runApplication(app, c.path(), args + mode);
        EXPECT_EQ(r.status, 2) << app << " " << args << mode << ": " << r.output;
        for (const auto& e : expect)
            EXPECT_NE(r.output.find(e), std::string::npos)
                << args << mode << ": expected '" << e << "' in: " << r.output;
        EXPECT_EQ(r.output.find("CaseDictionary::"), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("contact is overdamped"), std::string::npos) << r.output;
        EXPECT_EQ(c.snapshot(), before) << args << mode << ": the case directory changed";
    }
}

}  // namespace

// The transfer's sub-steps are bounded from the inputs (the fastest pair rate times dt), not
// found 128 668 sub-steps into the first step after series.csv and series.h5 exist.
TEST(InputBounds, LiquidTransferTooFastForTheStep) {
    expectRefused("shearFlowLiquid", "shearFlowLiquid/modelC", "--set liquid.Gamma=1e-8",
                  {"liquid.Gamma = 1e-08", "sub-steps", "rate dt <= 1000"});
    expectRefused("shearFlowLiquid", "shearFlowLiquid/modelC", "--set liquid.Gamma=1e-90",
                  {"liquid.Gamma = 1e-90", "sub-steps"});
    expectRefused("shearFlowLiquid", "shearFlowLiquid/modelC", "--set liquid.fillingRate=1e90",
                  {"liquid.fillingRate = 1e+90", "sub-steps"});
    expectRefused("shearFlowLiquid", "shearFlowLiquid/modelC",
                  "--set liquid.model=A --set liquid.Gamma=1e-8",
                  {"liquid.Gamma = 1e-08", "h_c", "sub-steps"});
    expectRefused("binaryCollision", "binaryCollision/modelsB2vsC", "--set liquid.fillingRate=1e90",
                  {"liquid.fillingRate = 1e+90", "sub-steps"});
    expectRefused("staticBed", "staticBed/chainModelC", "--set liquid.fillingRate=1e90",
                  {"liquid.fillingRate = 1e+90", "sub-steps"});
}

TEST(InputBounds, HeatConductionTooFastForTheStep) {
    expectRefused("shearFlowHeat", "shearFlowHeat/conduction", "--set heat.Pe=1e-90",
                  {"heat.Pe = 1e-90", "sub-steps"});
    expectRefused("shearFlowHeat", "shearFlowHeat/conduction",
                  "--set heat.conductanceConstant=1e90",
                  {"heat.conductanceConstant = 1e+90", "sub-steps"});
}

// Predicted before the run: the overlap of the impact, and a run.endTime before the contact
// has ended (on 77fe909: "the spheres did not meet", exit 1, series written).
TEST(InputBounds, CollisionThatCannotBeMeasured) {
    expectRefused("binaryCollision", "binaryCollision/headOn", "--set contact.youngsModulus=1e-90",
                  {"contact.youngsModulus = 1e-90", "overlap", "at most 0.5 d_p"});
    expectRefused("binaryCollision", "binaryCollision/headOn", "--set collision.velocity=1e90",
                  {"collision.velocity = 1e+90", "overlap"});
    // (Hertz's contact time at that speed overflows already.)
    expectRefused("binaryCollision", "binaryCollision/hertz", "--set collision.velocity=1e90",
                  {"collision.velocity = 1e+90", "overlap", "hertzMindlin"});
    expectRefused("binaryCollision", "binaryCollision/headOn", "--set run.endTime=1e-6",
                  {"run.endTime = 1e-06", "met and parted", "allowed: run.endTime >="});
    expectRefused("binaryCollision", "binaryCollision/headOn", "--set collision.film0=1e90",
                  {"collision.film0 = 1e90", "0 <= value <= 100"});
}

// On 77fe909: "CaseDictionary::reject: key contact.stiffness was not read", exit 1, and the
// list of valid keys offered `stiffness`, which no shear case takes.
TEST(InputBounds, StiffnessOfTheLinearSpringWithHertzMindlinInAShearCase) {
    for (const auto& [app, tutorial] : {std::pair{"shearFlowLiquid", "shearFlowLiquid/dry"},
                                        std::pair{"shearFlowHeat", "shearFlowHeat/conduction"}}) {
        expectRefused(app, tutorial, "--set contact.model=hertzMindlin --set contact.stiffness=100",
                      {"--set: unknown key contact.stiffness",
                       "valid keys in [contact]: characteristicVelocity, friction, model, "
                       "poissonRatio, restitution, stiffnessRatio"});
    }
}

// On 77fe909 "contact is overdamped" (exit 1), naming no key: k_n or m_eff overflowed. The values
// of the issue (1e+-300) are now refused by their magnitude; within the magnitudes a case may give
// (1e+-100), a product of them can still overflow, and is refused naming its input.
TEST(InputBounds, OverflowingContactCoefficientsNameTheirInput) {
    for (const std::string kv : {"particles.diameter=1e300", "particles.density=1e-300",
                                 "shear.shearRate=1e300", "particles.density=1e300"}) {
        const std::string key = kv.substr(0, kv.find('='));
        expectRefused(
            "shearFlowLiquid", "shearFlowLiquid/dry", "--set " + kv,
            {key + " = " + kv.substr(kv.find('=') + 1), "beyond the magnitudes a case may give"});
    }
    expectRefused("shearFlowLiquid", "shearFlowLiquid/dry", "--set particles.diameter=1e90",
                  {"particles.diameter = 1e+90", "not finite positive numbers"});
    expectRefused("binaryCollision", "binaryCollision/headOn", "--set particles.diameter=1e90",
                  {"particles.diameter = 1e+90", "not finite positive numbers"});
}

// On 77fe909 "-297528130221121849 sample(s)": the step count overflowed.
TEST(InputBounds, StepCountsAreBoundedBeforeTheyOverflow) {
    expectRefused("shearFlowLiquid", "shearFlowLiquid/dry", "--set run.endStrain=1e90",
                  {"run.endStrain = 1e+90", "steps (allowed: at most 1e+12 steps"});
    expectRefused("shearFlowLiquid", "shearFlowLiquid/dry",
                  "--set run.endStrain=auto --set run.maxStrain=1e90",
                  {"run.maxStrain = 1e+90", "at most 1e+12 steps"});
    expectRefused("binaryCollision", "binaryCollision/headOn", "--set run.endTime=1e90",
                  {"run.endTime = 1e+90", "at most 1e+12 steps"});
    expectRefused("staticBed", "staticBed/chainModelC", "--set run.endTransferTimes=1e90",
                  {"run.endTransferTimes = 1e+90", "at most 1e+12 steps"});
}

TEST(InputBounds, RegimeMapJobsAndGridAreBounded) {
    expectRefused("regimeMap", "regimeMap/models", "--jobs 100000",
                  {"--jobs 100000 is out of range (allowed: 1 <= J <= 256)"});
    // 10⁹ points: on 77fe909 3 GB and std::bad_alloc, also with --dry-run.
    std::string list;
    for (int k = 1; k <= 1000; ++k) list += std::to_string(k) + " ";
    expectRefused("regimeMap", "regimeMap/models", "",
                  {"sweepDict:5: values.shear.gammaStar makes the grid 1000000 points or more",
                   "at most 100000"},
                  [&](const CaseCopy& c) {
                      std::ofstream(c.path() / "system" / "sweepDict")
                          << "[sweep]\nsolver = shearFlowLiquid\n[values]\n"
                          << "particles.volumeFraction = " << list << "\nshear.gammaStar = " << list
                          << "\nparticles.boxLength = " << list << "\n";
                  });
    expectRefused("regimeMap", "regimeMap/models", "",
                  {"sweepDict:4: values.particles.volumeFraction lists '0.5' and '0.50', the "
                   "same number, twice"},
                  [&](const CaseCopy& c) {
                      std::ofstream(c.path() / "system" / "sweepDict")
                          << "[sweep]\nsolver = shearFlowLiquid\n[values]\n"
                          << "particles.volumeFraction = 0.5 0.50 5e-1\n";
                  });
}

// A discrete class that no sphere of the bed gets is marked, not reported as 0 ± 0.
TEST(InputBounds, AnEmptySizeClassIsMarked) {
    CaseCopy c("shearFlowLiquid/polydisperse");
    const auto replaceIn = [&](const std::string& file, const std::string& from,
                               const std::string& to) {
        std::ifstream in(c.path() / file);
        std::string text((std::istreambuf_iterator<char>(in)), {});
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, text.find('\n', at) - at, to);
        std::ofstream(c.path() / file) << text;
    };
    replaceIn("constant/particleProperties", "sizeDistribution = lognormal",
              "sizeDistribution = discrete\ndiameters = 1 1.2\nnumberFractions = 0.999 0.001");
    replaceIn("constant/particleProperties", "sizeSpread = ", "");
    replaceIn("system/controlDict", "sizeClasses = ", "");
    const auto r = runApplication("shearFlowLiquid", c.path(),
                                  "--set particles.boxLength=5 --set run.endStrain=0.2 "
                                  "--set run.averageFromStrain=0.1");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = c.summary();
    const auto& classes = s["sizeClasses"]["classes"];
    ASSERT_EQ(classes.size(), 2u) << s["sizeClasses"].dump();
    EXPECT_FALSE(classes[0].contains("particles")) << classes[0].dump();
    EXPECT_TRUE(classes[0]["Zc"].is_number());
    EXPECT_EQ(classes[1]["particles"], 0) << classes[1].dump();
    for (const char* key : {"Zc", "ZcError", "numberFraction", "liquid"})
        EXPECT_TRUE(classes[1][key].is_null()) << key << ": " << classes[1].dump();
    for (const auto& p : s["sizeClasses"]["pairings"]) {
        const bool withEmpty = p["classes"][1] == 1;
        EXPECT_EQ(p["qcondY"].is_null(), withEmpty) << p.dump();
    }
}

// An output interval longer than any run writes what one longer than this run writes (on
// 77fe909 1e90 overflowed the step count to 1: a snapshot every step, 402 files).
TEST(InputBounds, AnOutputIntervalBeyondAnyRunIsNotRoundedToOneStep) {
    const auto snapshots = [](const std::string& interval) {
        CaseCopy c("binaryCollision/headOn");
        const auto r =
            runApplication("binaryCollision", c.path(), "--set write.vtkInterval=" + interval);
        EXPECT_EQ(r.status, 0) << r.output;
        std::size_t n = 0;
        for (const auto& e : std::filesystem::recursive_directory_iterator(c.path()))
            n += e.path().extension() == ".vtp" ? 1 : 0;
        return n;
    };
    EXPECT_EQ(snapshots("1e90"), snapshots("1"));  // the run lasts about 1e-4 s
}
