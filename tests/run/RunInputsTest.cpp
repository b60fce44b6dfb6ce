// Tests of RunInputs: what a checkpoint records of its case and which restarts it refuses.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TempDirectory.hpp"
#include "io/CaseDictionary.hpp"
#include "io/CheckpointFile.hpp"
#include "io/CheckpointWriter.hpp"
#include "io/InputError.hpp"
#include "run/RunInputs.hpp"

namespace pendular::run {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

/// A dictionary read the way a shear run reads these keys (some given, some defaulted).
io::CaseDictionary readCase(const std::vector<std::string>& overrides) {
    auto dict = io::CaseDictionary::fromOverrides(overrides);
    dict.getReal("particles.volumeFraction", core::Range::open(0.0, 0.7));
    dict.getReal("run.endStrain", core::Range::positive());
    dict.getReal("run.averageFromStrain", 1.0, core::Range::nonNegative());
    dict.getInt("run.seed", 1, core::Range::nonNegative());
    dict.getInt("run.threads", 1, core::Range::atLeast(1));
    dict.getInt("run.stepsPerContactTime", 50, core::Range::atLeast(10));
    dict.getReal("write.seriesInterval", 0.01, core::Range::positive());
    dict.getWord("liquid.model", "none", {"none", "A", "C"});
    return dict;
}

const std::vector<std::string> base = {"particles.volumeFraction=0.5", "run.endStrain=2"};

class RunInputsTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto dict = readCase(base);
        io::CheckpointWriter w(path());
        RunInputs(dict).save(w, "shearFlowLiquid");
        w.commit();
    }
    std::filesystem::path path() const { return dir_.path() / "state.h5"; }
    /// The message of the refusal, or "" if the restart is accepted.
    std::string restart(std::vector<std::string> changes, RunInputs::Checkpointed at = {1.0, false},
                        const std::string& app = "shearFlowLiquid") const {
        auto overrides = base;
        overrides.insert(overrides.end(), changes.begin(), changes.end());
        const auto dict = readCase(overrides);
        const auto f = io::CheckpointFile::open(path());
        try {
            RunInputs(dict).checkRestart(f, app, at);
        } catch (const io::InputError& e) {
            return e.what();
        }
        return "";
    }

    io::test::TempDirectory dir_;
};

TEST_F(RunInputsTest, TheSameCaseAndRunControlChangesAreAccepted) {
    EXPECT_EQ(restart({}), "");
    EXPECT_EQ(restart({"run.endStrain=5", "run.threads=2", "write.seriesInterval=0.02"}), "");
    // 0.5 and 5e-1 are one value.
    EXPECT_EQ(restart({"particles.volumeFraction=5e-1"}), "");
    // A default given explicitly is the same value.
    EXPECT_EQ(restart({"run.seed=1"}), "");
}

TEST_F(RunInputsTest, EveryChangedPhysicsKeyIsListedWithItsValues) {
    const auto m = restart({"particles.volumeFraction=0.4", "run.seed=2",
                            "run.stepsPerContactTime=60", "liquid.model=C"});
    EXPECT_THAT(m, HasSubstr("--restart refused"));
    EXPECT_THAT(m, HasSubstr("particles.volumeFraction: 0.5 (checkpoint) -> 0.4 (now)"));
    EXPECT_THAT(m, HasSubstr("run.seed: 1 (checkpoint) -> 2 (now)"));
    EXPECT_THAT(m, HasSubstr("run.stepsPerContactTime: 50 (checkpoint) -> 60 (now)"));
    EXPECT_THAT(m, HasSubstr("liquid.model: none (checkpoint) -> C (now)"));
    EXPECT_THAT(m, Not(HasSubstr("run.endStrain:"))) << "run control is not a change";
}

TEST_F(RunInputsTest, EndStrainAtOrBelowTheCheckpointIsRefused) {
    EXPECT_THAT(restart({"run.endStrain=1"}),
                HasSubstr("run.endStrain = 1 is at or below the checkpoint's strain"));
    EXPECT_THAT(restart({"run.endStrain=0.5"}), HasSubstr("nothing is left to run"));
    EXPECT_EQ(restart({"run.endStrain=1.5"}), "") << "an end beyond the checkpoint may be lower";
}

TEST_F(RunInputsTest, AveragingStartMayMoveOnlyBeforeAveragingStarts) {
    EXPECT_EQ(restart({"run.averageFromStrain=1.5"}, {1.0, false}), "");
    EXPECT_THAT(restart({"run.averageFromStrain=1.5"}, {1.0, true}),
                HasSubstr("averages have started"));
    EXPECT_THAT(restart({"run.averageFromStrain=0.5"}, {1.0, false}),
                HasSubstr("samples before it were not taken"));
}

TEST_F(RunInputsTest, AnotherApplicationsCheckpointIsRefused) {
    EXPECT_THAT(restart({}, {1.0, false}, "shearFlowHeat"),
                HasSubstr("checkpoint of shearFlowLiquid, not of shearFlowHeat"));
}

TEST_F(RunInputsTest, ACheckpointWithoutInputsIsRefused) {
    const auto old = dir_.path() / "old.h5";
    {
        io::CheckpointWriter w(old);
        w.putDoubleAttribute("solver/time", 1.0);
        w.commit();
    }
    const auto f = io::CheckpointFile::open(old);
    EXPECT_THROW(RunInputs(readCase(base)).checkRestart(f, "shearFlowLiquid", {1.0, false}),
                 io::InputError);
}

TEST(RunInputs, SummaryListsGivenValuesAndUsedDefaults) {
    const auto dict = readCase(base);
    const RunInputs inputs(dict);
    EXPECT_EQ(inputs.summaryEntries()["particles.volumeFraction"], "0.5");
    EXPECT_EQ(inputs.summaryEntries()["run.seed"], "1");
    EXPECT_EQ(inputs.summaryEntries()["liquid.model"], "none");
    const auto& defaulted = inputs.defaultedKeys();
    EXPECT_NE(std::find(defaulted.begin(), defaulted.end(), "run.seed"), defaulted.end());
    EXPECT_EQ(std::find(defaulted.begin(), defaulted.end(), "run.endStrain"), defaulted.end());
}

}  // namespace
}  // namespace pendular::run
