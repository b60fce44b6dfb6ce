// Test helper: a temporary case directory and running a utility binary with captured output.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/RunCommand.hpp"

namespace pendular::utilities::test {

using pendular::test::RunResult;

/// Runs `[prefix] <bin>/<utility> <args>` through the shell and captures output and status.
inline RunResult runUtility(const std::string& utility, const std::string& args,
                            const std::string& prefix = "") {
    return pendular::test::runCommand(prefix + " '" + std::string(PENDULAR_BIN_DIR) + "/" +
                                      utility + "' " + args);
}

/// Whether gnuplot with the pngcairo terminal can be run (tests that need the PNGs skip without).
inline bool gnuplotAvailable() {
    static const bool available =
        std::system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1") == 0;
    return available;
}

/// A unique empty directory per test and process, removed with its contents on destruction.
class TempCase {
public:
    TempCase() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                (std::string("pendular_") + info->test_suite_name() + "_" + info->name() + "_" +
                 std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempCase() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempCase(const TempCase&) = delete;
    TempCase& operator=(const TempCase&) = delete;

    const std::filesystem::path& path() const { return path_; }
    /// The path quoted for the shell.
    std::string quoted(const std::filesystem::path& relative = {}) const {
        std::string q = "'";
        q += (relative.empty() ? path_ : path_ / relative).string();
        q += '\'';
        return q;
    }

    void write(const std::filesystem::path& relative, const std::string& text) const {
        const auto file = path_ / relative;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file) << text;
    }

    static std::string read(const std::filesystem::path& file) {
        std::ifstream in(file, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

private:
    std::filesystem::path path_;
};

}  // namespace pendular::utilities::test
