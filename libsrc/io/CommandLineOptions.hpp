// What every application takes from its command line: the case directory, --set overrides,
// --restart.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pendular::io {

/// The parsed common command line of a pendular application (design.md "Case directories").
struct CommandLineOptions {
    /// Case directory (--case DIR, default "."); checked to exist.
    std::filesystem::path caseDir = ".";
    /// --set section.key=value, in command-line order (a later one wins); validated by
    /// CaseDictionary::read.
    std::vector<std::string> overrides;
    /// --restart: continue from checkpoint/state.h5.
    bool restart = false;
};

}  // namespace pendular::io
