// Test helper: copy a tutorial case to a temporary directory and run an application on it.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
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

/// A fresh copy of tutorials/<name> in a unique temporary directory, removed at destruction.
class CaseCopy {
public:
    explicit CaseCopy(const std::string& tutorial) {
        std::random_device rd;
        dir_ = std::filesystem::temp_directory_path() /
               ("pendular-test-" + std::to_string(rd()) + "-" + std::to_string(rd()));
        std::filesystem::create_directories(dir_);
        std::filesystem::copy(std::filesystem::path(PENDULAR_SOURCE_DIR) / "tutorials" / tutorial,
                              dir_, std::filesystem::copy_options::recursive);
        std::filesystem::remove_all(dir_ / "postProcessing");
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

/// Starts the application on the case in the background with the extra arguments, its stdout
/// and stderr to log; returns its pid (waitpid it), or -1 if it could not be started.
inline pid_t spawnApplication(const std::string& app, const std::filesystem::path& caseDir,
                              const std::vector<std::string>& extra,
                              const std::filesystem::path& log) {
    std::vector<std::string> args = {std::string(PENDULAR_BIN_DIR) + "/" + app, "--case",
                                     caseDir.string()};
    args.insert(args.end(), extra.begin(), extra.end());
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

}  // namespace pendular::test
