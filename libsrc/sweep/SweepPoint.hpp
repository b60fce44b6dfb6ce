// One point of a sweep: its values, its name and its own case directory under points/.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sweep/SweepDict.hpp"

namespace pendular::sweep {

/// A point of the grid: the varied keys with this point's values, in the sweepDict's order,
/// and the case directory `<sweep>/points/<name>` that holds its own copy of the case (the base
/// case's values with the point's values and the sweep's settings written in), its outputs and
/// its checkpoint, so it can be opened, rerun or looked at in ParaView alone. The name is built
/// from the values, e.g. `phi0.5_gammaStar1e-4_Gamma0.01`: a number as written, or by its
/// shortest exact text if that is longer than 32 characters; a name longer than 200 characters
/// is cut and ends in a hash of the whole, so every name fits a file name.
struct SweepPoint {
    std::vector<std::pair<std::string, std::string>> values;
    std::string name;

    /// The grid of a sweep description: the product of its lists minus the excluded
    /// combinations, in lexicographic order of the lists (the last key varies fastest).
    static std::vector<SweepPoint> grid(const SweepDict& dict);

    /// The point's values as --set overrides ("section.key=value").
    std::vector<std::string> overrides() const;
    std::filesystem::path directory(const std::filesystem::path& sweepCase) const;

    /// The text of the point's three case files: the base case's entries with the overrides
    /// applied, grouped by file and section (file -> text). Pure: nothing is written.
    static std::vector<std::pair<std::string, std::string>> caseFiles(
        const std::filesystem::path& baseCase, const std::vector<std::string>& overrides);
};

}  // namespace pendular::sweep
