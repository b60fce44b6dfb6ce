// The description of a parameter sweep: system/sweepDict of a sweep case.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pendular::sweep {

/// system/sweepDict (INI syntax like the other case files):
///
///     [sweep]
///     solver = shearFlowLiquid      # shearFlowLiquid | shearFlowHeat | staticBed
///     steadyState = true            # shear solvers: every point runs with run.endStrain = auto
///     exclude = particles.volumeFraction=0.3 shear.gammaStar=1e-4   # repeatable
///
///     [values]
///     particles.volumeFraction = 0.3 0.5 0.64    # any case key: the values to take
///     shear.gammaStar = 1e-4 1e-2 1
///
/// The grid is the product of the value lists in the order the keys appear, without the
/// combinations an `exclude` line names (every key=value of the line must match; a line may name
/// any subset of the varied keys). Everything else of a point comes from the sweep case's own
/// system/ and constant/ files, the base case. The file is read by the parser of the case files
/// (io::IniFile: plain UTF-8 text, no BOM, NUL or control characters). Problems are
/// io::InputError naming the file, line and key: a missing or unknown solver, a solver or
/// steadyState given twice, no [values], an empty list, a value given twice (as text, or as a
/// number: 0.5 and 5e-1 are one value), a grid of more than maxPoints points, an exclude naming
/// a key that is not varied or a value not in its list, an unknown section or key.
struct SweepDict {
    /// Largest grid, the product of the list lengths (before excludes): beyond it a sweep is
    /// refused before its points are enumerated (each point is a case directory and a row).
    static constexpr std::size_t maxPoints = 100000;

    std::filesystem::path file;  ///< where it was read from (for messages)
    std::string solver;
    bool steadyState = true;
    /// The varied keys with their values (as written), in the order of the file. An exclude's
    /// values are those of the lists (as the lists write them).
    std::vector<std::pair<std::string, std::vector<std::string>>> values;
    std::vector<std::map<std::string, std::string>> excludes;

    /// Reads and checks the file (default system/sweepDict of caseDir).
    static SweepDict read(const std::filesystem::path& file);
};

}  // namespace pendular::sweep
