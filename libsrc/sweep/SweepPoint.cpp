// One point of a sweep: its values, its name and its own case directory under points/.
#include "sweep/SweepPoint.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "io/CaseDictionary.hpp"
#include "io/NumberText.hpp"

namespace pendular::sweep {

namespace {

/// Longest value text a name takes as written; a longer number is named by its shortest exact
/// text (io::exactText, at most 24 characters), so 0.5000…0 of any length gives `0.5`.
constexpr std::size_t longestValueText = 32;
/// Longest point name (a file name has at most 255 bytes): a longer one keeps its first
/// characters and ends in a hash of the whole name, stable across runs and machines.
constexpr std::size_t longestName = 200;

/// The part of a point's name for one value: a word (a model, a rule) stands alone; a number
/// follows a short name of its key (phi, eps, the last part of other keys).
std::string namePart(const std::string& key, const std::string& given) {
    char* end = nullptr;
    std::strtod(given.c_str(), &end);
    if (given.empty() || end != given.c_str() + given.size()) return given;
    const auto number = io::numberOf(given);
    const std::string value =
        given.size() > longestValueText && number ? io::exactText(*number) : given;
    if (key == "particles.volumeFraction") return "phi" + value;
    if (key == "liquid.epsilon") return "eps" + value;
    if (key == "run.stepsPerTransferTime") return "steps" + value;
    return key.substr(key.rfind('.') + 1) + value;
}

std::string safe(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+';
        out += ok ? c : '-';
    }
    return out;
}

/// name, or (longer than longestName) its first characters and the FNV-1a hash of all of it.
std::string bounded(const std::string& name) {
    if (name.size() <= longestName) return name;
    std::uint64_t hash = 14695981039346656037ull;
    for (const char c : name) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 1099511628211ull;
    }
    char tail[24];
    std::snprintf(tail, sizeof tail, "_%016llx", static_cast<unsigned long long>(hash));
    return name.substr(0, longestName - 17) + tail;
}

}  // namespace

std::vector<SweepPoint> SweepPoint::grid(const SweepDict& dict) {
    std::vector<SweepPoint> points;
    std::vector<std::size_t> index(dict.values.size(), 0);
    while (true) {
        SweepPoint p;
        for (std::size_t k = 0; k < dict.values.size(); ++k) {
            const auto& [key, list] = dict.values[k];
            p.values.emplace_back(key, list[index[k]]);
            const std::string part = safe(namePart(key, list[index[k]]));
            p.name += (p.name.empty() ? "" : "_") + part;
        }
        p.name = bounded(p.name);
        bool excluded = false;
        for (const auto& ex : dict.excludes) {
            bool all = true;
            for (const auto& [key, value] : ex) {
                for (const auto& [k, v] : p.values)
                    if (k == key && v != value) all = false;
            }
            excluded = excluded || all;
        }
        if (!excluded) points.push_back(std::move(p));
        // Next combination, the last key fastest.
        std::size_t k = dict.values.size();
        while (k > 0) {
            --k;
            if (++index[k] < dict.values[k].second.size()) break;
            index[k] = 0;
            if (k == 0) return points;
        }
        if (dict.values.empty()) return points;
    }
}

std::vector<std::string> SweepPoint::overrides() const {
    std::vector<std::string> out;
    for (const auto& [key, value] : values) out.push_back(key + "=" + value);
    return out;
}

std::filesystem::path SweepPoint::directory(const std::filesystem::path& sweepCase) const {
    return sweepCase / "points" / name;
}

std::vector<std::pair<std::string, std::string>> SweepPoint::caseFiles(
    const std::filesystem::path& baseCase, const std::vector<std::string>& overrides) {
    const auto dict = io::CaseDictionary::read(baseCase, overrides);
    // file -> section -> key = value
    std::map<std::string, std::map<std::string, std::vector<std::pair<std::string, std::string>>>>
        files;
    for (const auto& [key, value] : dict.entries()) {
        const auto dot = key.find('.');
        const std::string section = key.substr(0, dot);
        files[io::CaseDictionary::fileOfSection(section)][section].emplace_back(key.substr(dot + 1),
                                                                                value);
    }
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [file, sections] : files) {
        std::string text =
            "# Written by regimeMap: the sweep's base case with this point's values.\n";
        for (const auto& [section, entries] : sections) {
            text += "\n[" + section + "]\n";
            for (const auto& [key, value] : entries) text += key + " = " + value + "\n";
        }
        out.emplace_back(file, text);
    }
    return out;
}

}  // namespace pendular::sweep
