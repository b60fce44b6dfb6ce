// Test helper: copy a tutorial case to a temporary directory and run an application on it.
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>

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

}  // namespace pendular::test
