// Test helper: run a shell command and capture its output and exit status.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace pendular::test {

struct RunResult {
    int status;          ///< exit status (-1 if the command did not exit normally)
    std::string output;  ///< stdout and stderr together
};

/// Runs `command 2>&1` through the shell.
inline RunResult runCommand(const std::string& command) {
    RunResult r{-1, {}};
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
    const int raw = pclose(pipe);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return r;
}

}  // namespace pendular::test
