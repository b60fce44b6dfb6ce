// The solvers by application name, for running a case in-process (regime-map sweeps).
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/CaseDictionary.hpp"
#include "run/RunPlan.hpp"

namespace pendular::run {

/// Explicit table of the solvers a sweep can run through the library instead of starting their
/// programs: shearFlowLiquid, shearFlowHeat, staticBed and binaryCollision. Each entry validates a
/// case exactly as its application does and either returns the run's plan or runs it. The case lock
/// is the caller's (run::CaseRunner or the sweep).
class SolverRegistry {
public:
    /// Builds the run from the dictionary (every key checked; throws io::InputError); with
    /// execute, runs it, otherwise returns its plan only.
    using Entry = RunPlan (*)(const std::filesystem::path& caseDir, const io::CaseDictionary& dict,
                              bool restart, bool execute);
    struct Registration {
        std::string_view name;
        Entry entry;
        bool restartable;  ///< writes checkpoints and continues with --restart
    };

    static std::span<const Registration> entries();
    static std::vector<std::string> names();
    /// The registration of a solver; io::InputError listing the names if unknown.
    static const Registration& find(const std::string& name);
};

}  // namespace pendular::run
