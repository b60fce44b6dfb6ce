// Tests of SummaryWriter: atomic replacement, formatting, and rejection of non-finite numbers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "TempDirectory.hpp"
#include "io/SummaryWriter.hpp"

namespace pendular::io {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

json sampleSummary() {
    return json{{"inputs", {{"particles.volumeFraction", "0.3"}}},
                {"derived", {{"k_n", 1.5e3}, {"t_c", 2.0e-4}}},
                {"averages", {{"q_cond", json::array({0.0, 1.25, -3.5})}}},
                {"steps", 1000}};
}

TEST(SummaryWriterTest, WritesPrettyJsonThatReadsBack) {
    test::TempDirectory dir;
    const auto path = dir.path() / "postProcessing" / "summary.json";
    SummaryWriter::writeJsonAtomically(path, sampleSummary());
    const auto text = test::TempDirectory::read(path);
    EXPECT_EQ(json::parse(text), sampleSummary());
    EXPECT_EQ(text, sampleSummary().dump(2) + "\n");
    EXPECT_THAT(text, HasSubstr("\n  \"averages\": {\n    \"q_cond\": ["));
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST(SummaryWriterTest, ReplacesAnExistingFile) {
    test::TempDirectory dir;
    const auto path = dir.path() / "summary.json";
    dir.write("summary.json", "{\"old\": true}\n");
    SummaryWriter::writeJsonAtomically(path, json{{"new", 1}});
    EXPECT_EQ(json::parse(test::TempDirectory::read(path)), (json{{"new", 1}}));
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST(SummaryWriterTest, NaNIsRejectedNamingTheKeyAndNothingIsWritten) {
    test::TempDirectory dir;
    const auto path = dir.path() / "summary.json";
    dir.write("summary.json", "{\"old\": true}\n");
    auto doc = sampleSummary();
    doc["derived"]["t_ref"] = std::numeric_limits<double>::quiet_NaN();
    try {
        SummaryWriter::writeJsonAtomically(path, doc);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), HasSubstr("derived.t_ref"));
        EXPECT_THAT(e.what(), HasSubstr("not finite"));
    }
    EXPECT_EQ(test::TempDirectory::read(path), "{\"old\": true}\n");
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST(SummaryWriterTest, InfinityInAnArrayIsRejectedNamingTheElement) {
    test::TempDirectory dir;
    auto doc = sampleSummary();
    doc["averages"]["q_cond"][1] = -std::numeric_limits<double>::infinity();
    try {
        SummaryWriter::writeJsonAtomically(dir.path() / "summary.json", doc);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_THAT(e.what(), HasSubstr("averages.q_cond[1]"));
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "summary.json"));
}

TEST(SummaryWriterTest, NonFiniteTopLevelValueIsRejected) {
    test::TempDirectory dir;
    EXPECT_THROW(SummaryWriter::writeJsonAtomically(dir.path() / "x.json",
                                                    json(std::numeric_limits<double>::infinity())),
                 std::invalid_argument);
}

TEST(SummaryWriterTest, UnwritableDirectoryThrows) {
    test::TempDirectory dir;
    dir.write("aFile", "x");
    EXPECT_THROW(
        SummaryWriter::writeJsonAtomically(dir.path() / "aFile" / "summary.json", sampleSummary()),
        std::exception);
}

}  // namespace
}  // namespace pendular::io
