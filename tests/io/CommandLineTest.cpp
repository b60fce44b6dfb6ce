// Tests of CommandLine: the options every application shares.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "TempDirectory.hpp"
#include "core/Version.hpp"
#include "io/CommandLine.hpp"
#include "io/InputError.hpp"

namespace pendular::io {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Owns argv storage for one call of CommandLine::parse.
class Argv {
public:
    explicit Argv(std::vector<std::string> args) : args_(std::move(args)) {
        args_.insert(args_.begin(), "testApp");
        for (auto& a : args_) pointers_.push_back(a.data());
        pointers_.push_back(nullptr);
    }
    int argc() const { return static_cast<int>(args_.size()); }
    char** argv() { return pointers_.data(); }

private:
    std::vector<std::string> args_;
    std::vector<char*> pointers_;
};

// A solver's command line: --restart and --dry-run offered.
constexpr CommandLineFeatures solver{.restart = true, .dryRun = true};

std::optional<CommandLineOptions> parse(std::vector<std::string> args, std::ostream& out,
                                        const CommandLineFeatures& features = solver) {
    Argv a(std::move(args));
    return CommandLine::parse(a.argc(), a.argv(), "testApp", "Runs a test.", out, features);
}

std::optional<CommandLineOptions> parse(std::vector<std::string> args,
                                        const CommandLineFeatures& features = solver) {
    std::ostringstream out;
    auto result = parse(std::move(args), out, features);
    EXPECT_EQ(out.str(), "") << "nothing is printed unless --help or --version is given";
    return result;
}

TEST(CommandLineTest, Defaults) {
    const auto options = parse({});
    ASSERT_TRUE(options.has_value());
    EXPECT_EQ(options->caseDir, std::filesystem::path("."));
    EXPECT_TRUE(options->overrides.empty());
    EXPECT_FALSE(options->restart);
    EXPECT_FALSE(options->dryRun);
}

TEST(CommandLineTest, DryRun) {
    const auto options = parse({"--dry-run"});
    ASSERT_TRUE(options.has_value());
    EXPECT_TRUE(options->dryRun);
    EXPECT_FALSE(options->restart);
}

// Applications that do not checkpoint neither list nor accept --restart (and likewise
// --dry-run where it is not offered).
TEST(CommandLineTest, RestartAndDryRunOnlyWhereOffered) {
    for (const auto& [option, features] : std::vector<std::pair<std::string, CommandLineFeatures>>{
             {"--restart", {.restart = false, .dryRun = true}},
             {"--dry-run", {.restart = true, .dryRun = false}}}) {
        std::ostringstream help;
        EXPECT_FALSE(parse({"--help"}, help, features).has_value());
        EXPECT_THAT(help.str(), ::testing::Not(HasSubstr(option)));
        try {
            parse({option}, features);
            FAIL() << option << " accepted where it is not offered";
        } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr(option));
        }
    }
}

TEST(CommandLineTest, CaseSetAndRestart) {
    test::TempDirectory dir;
    const auto options =
        parse({"--case", dir.path().string(), "--set", "particles.volumeFraction=0.3", "--restart",
               "--set=liquid.model=B2", "--set", "particles.volumeFraction=0.4"});
    ASSERT_TRUE(options.has_value());
    EXPECT_EQ(options->caseDir, dir.path());
    EXPECT_THAT(options->overrides, ElementsAre("particles.volumeFraction=0.3", "liquid.model=B2",
                                                "particles.volumeFraction=0.4"));
    EXPECT_TRUE(options->restart);
}

TEST(CommandLineTest, HelpPrintsUsageAndStops) {
    std::ostringstream out;
    EXPECT_FALSE(parse({"--help"}, out).has_value());
    const auto text = out.str();
    EXPECT_THAT(text, HasSubstr("Usage: testApp [options]"));
    EXPECT_THAT(text, HasSubstr("Runs a test."));
    for (const char* option :
         {"--case", "--set", "--restart", "--dry-run", "--help", "--version"}) {
        EXPECT_THAT(text, HasSubstr(option));
    }
}

TEST(CommandLineTest, HelpDoesNotNeedAnExistingCase) {
    std::ostringstream out;
    EXPECT_FALSE(parse({"--case", "/no/such/case", "--help"}, out).has_value());
    EXPECT_THAT(out.str(), HasSubstr("Usage:"));
}

TEST(CommandLineTest, VersionPrintsAppAndLibraryVersion) {
    std::ostringstream out;
    EXPECT_FALSE(parse({"--version"}, out).has_value());
    EXPECT_EQ(out.str(), std::string("testApp (pendular ") + pendular::version + ")\n");
    EXPECT_STRNE(pendular::version, "");
}

TEST(CommandLineTest, UnknownOptionIsAnInputError) {
    try {
        parse({"--cse", "."});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("--cse"));
        EXPECT_THAT(e.what(), HasSubstr("testApp --help"));
    }
}

TEST(CommandLineTest, AbbreviationsAreNotGuessed) { EXPECT_THROW(parse({"--rest"}), InputError); }

TEST(CommandLineTest, PositionalArgumentIsAnInputError) {
    EXPECT_THROW(parse({"myCase"}), InputError);
    try {
        parse({"--case", ".", "myCase"});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        // The stray word is named, with a hint.
        EXPECT_NE(std::string(e.what()).find("unexpected argument 'myCase'"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("see testApp --help"), std::string::npos);
    }
}

TEST(CommandLineTest, MissingOptionValueIsAnInputError) {
    EXPECT_THROW(parse({"--case"}), InputError);
    EXPECT_THROW(parse({"--set"}), InputError);
}

TEST(CommandLineTest, MissingCaseDirectoryIsAnInputError) {
    test::TempDirectory dir;
    const auto missing = dir.path() / "noSuchCase";
    try {
        parse({"--case", missing.string()});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(missing.string()));
        EXPECT_THAT(e.what(), HasSubstr("does not exist"));
    }
}

TEST(CommandLineTest, CaseThatIsAFileIsAnInputError) {
    test::TempDirectory dir;
    dir.write("aFile", "x");
    try {
        parse({"--case", (dir.path() / "aFile").string()});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("is not a directory"));
    }
}

}  // namespace
}  // namespace pendular::io
