// Case dictionaries: the INI-style files of a case directory plus --set overrides.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/InputError.hpp"

namespace pendular::io {

/// Allowed interval of a numeric value. Each bound is optional and open or closed.
struct Range {
    std::optional<double> lower;
    bool lowerInclusive = true;
    std::optional<double> upper;
    bool upperInclusive = true;

    static Range any() { return {}; }
    static Range positive() { return {0.0, false, std::nullopt, true}; }     // (0, inf)
    static Range nonNegative() { return {0.0, true, std::nullopt, true}; }   // [0, inf)
    static Range open(double a, double b) { return {a, false, b, false}; }   // (a, b)
    static Range closed(double a, double b) { return {a, true, b, true}; }   // [a, b]
    static Range leftOpen(double a, double b) { return {a, false, b, true}; } // (a, b]
    static Range atLeast(double a) { return {a, true, std::nullopt, true}; }  // [a, inf)

    bool contains(double v) const;
    /// Human-readable form used in messages, e.g. "0 < value <= 1".
    std::string describe() const;
};

/// All key = value pairs of a case: system/controlDict, constant/particleProperties and
/// constant/transferProperties (INI syntax: `[section]`, `key = value`, `#` comments, read with
/// Boost.Program_options' config-file parser), overridden by command-line `--set section.key=value`.
///
/// The section of a key decides its file: `run`, `write` -> system/controlDict;
/// `particles`, `contact`, `shear`, `packing`, `chain`, `collision` -> constant/particleProperties;
/// `liquid`, `heat` -> constant/transferProperties. A file that does not exist is treated as
/// empty. Keys are read with typed getters that validate the value; every failure throws
/// InputError naming the file (or "--set"), the key, the value and the allowed range.
/// After all consumers have read their keys, checkAllUsed() rejects every key that nobody read
/// (unknown keys, typos), listing the keys that are valid in that section.
class CaseDictionary {
public:
    /// Reads the case files in caseDir and applies overrides ("section.key=value").
    /// Throws InputError for syntax errors, a key in the wrong file, or a malformed override.
    static CaseDictionary read(const std::filesystem::path& caseDir,
                               const std::vector<std::string>& overrides = {});

    /// An empty dictionary (all defaults) with optional overrides; for tests and tools.
    static CaseDictionary fromOverrides(const std::vector<std::string>& overrides);

    /// Required real value.
    double getReal(const std::string& key, const Range& range) const;
    /// Real value with a default.
    double getReal(const std::string& key, double defaultValue, const Range& range) const;
    /// Optional real value (no default): empty when absent.
    std::optional<double> findReal(const std::string& key, const Range& range) const;
    /// Integer value (must parse as an integer, e.g. "50"; "50.5" is a type error).
    long getInt(const std::string& key, long defaultValue, const Range& range) const;
    long getInt(const std::string& key, const Range& range) const;
    /// Boolean: true/false, yes/no, on/off, 1/0.
    bool getBool(const std::string& key, bool defaultValue) const;
    /// A word from a fixed list (e.g. model names); the message lists the allowed words.
    std::string getWord(const std::string& key, const std::string& defaultValue,
                        const std::vector<std::string>& allowed) const;
    /// Free text (e.g. a file name).
    std::string getString(const std::string& key, const std::string& defaultValue) const;

    bool contains(const std::string& key) const;

    /// Marks a key as known without reading it (keys kept for other tools).
    void markUsed(const std::string& key) const;

    /// Throws InputError for the first key that was present but never read.
    void checkAllUsed() const;

    /// Every key and value as given (after overrides), for the run summary.
    std::map<std::string, std::string> entries() const;

    /// The file (relative to the case) that a section's keys belong in.
    static std::string fileOfSection(const std::string& section);

private:
    struct Entry {
        std::string value;
        std::string origin;  // "constant/particleProperties" or "--set"
    };
    const Entry* find(const std::string& key) const;
    [[noreturn]] void fail(const std::string& key, const Entry& e, const std::string& why) const;

    std::map<std::string, Entry> entries_;
    mutable std::set<std::string> used_;
    mutable std::map<std::string, std::set<std::string>> knownKeys_;  // section -> keys read
};

}  // namespace pendular::io
