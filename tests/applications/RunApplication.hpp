// Test helper: copy a tutorial case to a temporary directory and run an application on it.
#pragma once

#include <fcntl.h>
#include <fnmatch.h>
#include <spawn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/RunCommand.hpp"

namespace pendular::test {

/// Runs `<bin>/<app> --case <dir> <args>` and captures its output and exit status.
inline RunResult runApplication(const std::string& app, const std::filesystem::path& caseDir,
                                const std::string& args) {
    return runCommand(std::string(PENDULAR_BIN_DIR) + "/" + app + " --case '" + caseDir.string() +
                      "' " + args);
}

/// The names (shell patterns) of what a run writes into a case: etc/caseOutputs, the list that
/// the tutorials' Allclean scripts remove.
inline std::vector<std::string> caseOutputPatterns() {
    std::ifstream in(std::filesystem::path(PENDULAR_SOURCE_DIR) / "etc" / "caseOutputs");
    if (!in) throw std::runtime_error("cannot read etc/caseOutputs");
    std::vector<std::string> patterns;
    for (std::string line; std::getline(in, line);) {
        line = line.substr(0, line.find('#'));
        std::erase_if(line, [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
        if (!line.empty()) patterns.push_back(line);
    }
    return patterns;
}

/// Whether name, an entry of a case directory, is an output of a run (etc/caseOutputs).
inline bool isCaseOutput(const std::string& name) {
    static const std::vector<std::string> patterns = caseOutputPatterns();
    for (const auto& p : patterns)
        if (::fnmatch(p.c_str(), name.c_str(), FNM_PERIOD) == 0) return true;
    return false;
}

/// The tutorials the tests copy: tutorials/ of the source tree, or $PENDULAR_TEST_TUTORIALS (the
/// test tutorial.readmeOrder points it at a tree in which ./Allrun has run).
inline std::filesystem::path tutorialsDirectory() {
    const char* other = std::getenv("PENDULAR_TEST_TUTORIALS");
    return other != nullptr && *other != '\0'
               ? std::filesystem::path(other)
               : std::filesystem::path(PENDULAR_SOURCE_DIR) / "tutorials";
}

/// A fresh copy of tutorials/<name> in a unique temporary directory, removed at destruction.
/// Only the case's input is copied: the outputs of runs made in the tutorial (./Allrun in the
/// source tree) are left out, so no test depends on whether a tutorial has been run.
class CaseCopy {
public:
    explicit CaseCopy(const std::string& tutorial,
                      const std::filesystem::path& tutorials = tutorialsDirectory()) {
        std::random_device rd;
        dir_ = std::filesystem::temp_directory_path() /
               ("pendular-test-" + std::to_string(rd()) + "-" + std::to_string(rd()));
        std::filesystem::create_directories(dir_);
        for (const auto& e : std::filesystem::directory_iterator(tutorials / tutorial)) {
            const std::string name = e.path().filename().string();
            if (isCaseOutput(name)) continue;
            std::filesystem::copy(e.path(), dir_ / name, std::filesystem::copy_options::recursive);
        }
    }
    ~CaseCopy() { std::filesystem::remove_all(dir_); }
    CaseCopy(const CaseCopy&) = delete;
    CaseCopy& operator=(const CaseCopy&) = delete;

    const std::filesystem::path& path() const { return dir_; }

    /// Every file below the case with its size and contents, to check that nothing changed.
    std::set<std::string> snapshot() const {
        std::set<std::string> s;
        for (const auto& e : std::filesystem::recursive_directory_iterator(dir_)) {
            std::string entry = std::filesystem::relative(e.path(), dir_).string();
            if (e.is_regular_file()) {
                std::ifstream in(e.path(), std::ios::binary);
                const std::string contents((std::istreambuf_iterator<char>(in)), {});
                entry.push_back(':');
                entry.append(contents);
            }
            s.insert(entry);
        }
        return s;
    }

    nlohmann::json summary() const {
        std::ifstream in(dir_ / "postProcessing" / "summary.json");
        return nlohmann::json::parse(in);
    }

private:
    std::filesystem::path dir_;
};

/// Starts argv[0] (a path) with the arguments in the background, its stdout and stderr to log;
/// returns its pid (waitpid it), or -1 if it could not be started.
inline pid_t spawnLogged(std::vector<std::string> args, const std::filesystem::path& log) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string logPath = log.string();
    posix_spawn_file_actions_addopen(&actions, 1, logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = -1;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

/// Starts the application on the case in the background with the extra arguments, its stdout
/// and stderr to log; returns its pid (waitpid it), or -1 if it could not be started.
inline pid_t spawnApplication(const std::string& app, const std::filesystem::path& caseDir,
                              const std::vector<std::string>& extra,
                              const std::filesystem::path& log) {
    std::vector<std::string> args = {std::string(PENDULAR_BIN_DIR) + "/" + app, "--case",
                                     caseDir.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return spawnLogged(std::move(args), log);
}

}  // namespace pendular::test
