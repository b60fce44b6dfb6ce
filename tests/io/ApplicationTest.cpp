// Tests of runApplication: exit statuses and error messages of an application's main().
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "TempDirectory.hpp"
#include "io/Application.hpp"
#include "io/InputError.hpp"

namespace pendular::io {
namespace {

using ::testing::HasSubstr;

// Redirects a stream into a string for the lifetime of the object.
class Capture {
public:
    explicit Capture(std::ostream& stream) : stream_(stream), old_(stream.rdbuf(text_.rdbuf())) {}
    ~Capture() { stream_.rdbuf(old_); }
    Capture(const Capture&) = delete;
    Capture& operator=(const Capture&) = delete;
    std::string str() const { return text_.str(); }

private:
    std::ostream& stream_;
    std::ostringstream text_;
    std::streambuf* old_;
};

int run(std::vector<std::string> args, const std::function<void(const CommandLineOptions&)>& body) {
    args.insert(args.begin(), "myApp");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    return runApplication(static_cast<int>(args.size()), argv.data(), "myApp", "Does things.",
                          body);
}

TEST(ApplicationTest, SuccessReturnsZeroAndPassesTheOptions) {
    test::TempDirectory dir;
    CommandLineOptions seen;
    bool ran = false;
    Capture err(std::cerr);
    const int status = run({"--case", dir.path().string(), "--set", "run.seed=3"},
                           [&](const CommandLineOptions& o) {
                               seen = o;
                               ran = true;
                           });
    EXPECT_EQ(status, 0);
    EXPECT_TRUE(ran);
    EXPECT_EQ(seen.caseDir, dir.path());
    ASSERT_EQ(seen.overrides.size(), 1u);
    EXPECT_EQ(seen.overrides[0], "run.seed=3");
    EXPECT_EQ(err.str(), "");
}

TEST(ApplicationTest, HelpReturnsZeroWithoutRunning) {
    Capture out(std::cout);
    bool ran = false;
    EXPECT_EQ(run({"--help"}, [&](const CommandLineOptions&) { ran = true; }), 0);
    EXPECT_FALSE(ran);
    EXPECT_THAT(out.str(), HasSubstr("Usage: myApp"));
}

TEST(ApplicationTest, InputErrorInBodyReturnsTwo) {
    Capture err(std::cerr);
    const int status = run({}, [](const CommandLineOptions&) {
        throw InputError("system/controlDict: run.seed = 'x' is not an integer");
    });
    EXPECT_EQ(status, 2);
    EXPECT_EQ(err.str(), "myApp: error: system/controlDict: run.seed = 'x' is not an integer\n");
}

TEST(ApplicationTest, BadCommandLineReturnsTwoWithoutRunning) {
    Capture err(std::cerr);
    bool ran = false;
    EXPECT_EQ(run({"--bogus"}, [&](const CommandLineOptions&) { ran = true; }), 2);
    EXPECT_FALSE(ran);
    EXPECT_THAT(err.str(), HasSubstr("myApp: error: "));
    EXPECT_THAT(err.str(), HasSubstr("--bogus"));
}

TEST(ApplicationTest, OtherExceptionReturnsOne) {
    Capture err(std::cerr);
    const int status =
        run({}, [](const CommandLineOptions&) { throw std::runtime_error("disk full"); });
    EXPECT_EQ(status, 1);
    EXPECT_EQ(err.str(), "myApp: error: disk full\n");
}

TEST(ApplicationTest, NonStandardExceptionReturnsOne) {
    Capture err(std::cerr);
    EXPECT_EQ(run({}, [](const CommandLineOptions&) { throw 42; }), 1);
    EXPECT_THAT(err.str(), HasSubstr("myApp: error:"));
}

}  // namespace
}  // namespace pendular::io
