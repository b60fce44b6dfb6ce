// What every application takes from its command line: the case directory, --set overrides,
// --restart, --dry-run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pendular::io {

/// The parsed common command line of a pendular application (docs/cases.md).
struct CommandLineOptions {
    /// Case directory (--case DIR, default "."); checked to exist.
    std::filesystem::path caseDir = ".";
    /// --set section.key=value, in command-line order (a later one wins); validated by
    /// CaseDictionary::read.
    std::vector<std::string> overrides;
    /// --restart: continue from checkpoint/state.h5.
    bool restart = false;
    /// --dry-run: read and check the case, print what the run would do, write nothing.
    bool dryRun = false;
};

/// The optional common options an application offers (others are refused as unknown and are
/// not listed in --help).
struct CommandLineFeatures {
    bool restart = false;  ///< --restart: the application writes checkpoints
    bool dryRun = false;   ///< --dry-run: the application can describe a run without running it
};

}  // namespace pendular::io
