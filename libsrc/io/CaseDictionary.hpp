// Case dictionaries: the INI-style files of a case directory plus --set overrides.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/Range.hpp"
#include "io/InputError.hpp"
#include "io/KeyTable.hpp"

namespace pendular::io {

/// The allowed interval of a value; one type shared with the physics library, whose models
/// read their coefficients through core::Dictionary.
using Range = core::Range;

/// All key = value pairs of a case: system/controlDict, constant/particleProperties and
/// constant/transferProperties (INI syntax: `[section]`, `key = value`, `#` comments; parsed by
/// IniFile, which keeps each key's line and refuses files that are not UTF-8 text), overridden
/// by command-line `--set section.key=value`.
///
/// The section of a key decides its file: `run`, `write` -> system/controlDict;
/// `particles`, `contact`, `shear`, `packing`, `chain`, `collision`, `bed` ->
/// constant/particleProperties; `liquid`, `heat` -> constant/transferProperties. A file that
/// does not exist is treated as empty. Keys are read with typed getters that validate the
/// value; every failure throws InputError naming the file and line (or "--set"), the key, the
/// value and the allowed range, e.g.
///     system/controlDict:4: run.threads = 0 is out of range (allowed: 1 <= value)
/// After all consumers have read their keys, checkAllUsed() rejects every key that nobody read
/// (unknown keys, typos), listing the keys that are valid in that section.
///
/// Implements core::Dictionary, so models in the physics library read their own coefficients
/// from it without depending on pendularIO.
class CaseDictionary : public core::Dictionary {
public:
    /// Reads the case files in caseDir and applies overrides ("section.key=value"; a later
    /// override wins over an earlier one and over the files). Throws InputError if caseDir is
    /// not a directory, and for syntax errors, a key outside a known section, a key in the
    /// wrong file, a key given twice in a file, or a malformed override, and for a key of
    /// KeyTable whose value is not of its kind or outside its static range, whether or not the
    /// run will read it (without counting it as read: usedValues() is unchanged).
    static CaseDictionary read(const std::filesystem::path& caseDir,
                               const std::vector<std::string>& overrides = {});

    /// An empty dictionary (all defaults) with optional overrides; for tests and tools.
    static CaseDictionary fromOverrides(const std::vector<std::string>& overrides);

    /// Required real value.
    double getReal(const std::string& key, const Range& range) const override;
    /// Real value with a default.
    double getReal(const std::string& key, double defaultValue, const Range& range) const override;
    /// Optional real value (no default): empty when absent.
    std::optional<double> findReal(const std::string& key, const Range& range) const;
    /// Integer value (must parse as an integer, e.g. "50"; "50.5" is a type error).
    long getInt(const std::string& key, long defaultValue, const Range& range) const override;
    long getInt(const std::string& key, const Range& range) const;
    /// Boolean: true/false, yes/no, on/off, 1/0.
    bool getBool(const std::string& key, bool defaultValue) const override;
    /// A word from a fixed list (e.g. model names); the message lists the allowed words.
    std::string getWord(const std::string& key, const std::string& defaultValue,
                        const std::vector<std::string>& allowed) const override;
    /// Required list of real values separated by spaces or commas (e.g. `0.8 1.2`), each
    /// checked against range; at least one. The message of a bad item names it and its place.
    std::vector<double> getRealList(const std::string& key, const Range& range) const;
    /// Free text (e.g. a file name).
    std::string getString(const std::string& key, const std::string& defaultValue) const;

    /// Whether the key is given; does not count as reading it (see checkAllUsed).
    bool contains(const std::string& key) const override;

    /// Marks a key as known without reading it (keys kept for other tools).
    void markUsed(const std::string& key) const;

    /// Throws InputError for the first key that was present but never read. sectionHints maps
    /// a section to a sentence saying where its keys belong (e.g. "[heat] is read by
    /// shearFlowHeat"), used instead of the list of valid keys for keys of that section.
    void checkAllUsed(const std::map<std::string, std::string>& sectionHints = {}) const;

    /// Throws std::logic_error if a key read (or marked, or asked about) is not in KeyTable, is
    /// read as another kind, with a range or words that are not inside the table's, or with a
    /// default other than the table's (where that is one plain value): the
    /// applications call it after reading, so that a key without a table row fails every test
    /// that runs them.
    void checkKeyTable() const;

    /// Throws InputError if key is not given: "missing required key <key> (<what>)". When the
    /// key's file does not exist the message says so and lists the files that are there, so
    /// that a misnamed file is found (no silent defaults for a choice such as the model).
    void require(const std::string& key, const std::string& what) const;

    /// Every key and value as given (after overrides), for the run summary.
    std::map<std::string, std::string> entries() const;

    /// A value an application read: canonical text (numbers in shortest round-trip form, so
    /// 0.5 and 5e-1 are the same value) and where it came from.
    struct UsedValue {
        std::string value;
        std::string origin;  ///< the file, "--set", or "default"
        bool operator==(const UsedValue&) const = default;
    };
    /// Every key a typed getter has read, with the value used, defaults included: what defines
    /// the run (stored in checkpoints, compared on --restart, listed in summary.json).
    const std::map<std::string, UsedValue>& usedValues() const { return usedValues_; }
    /// Throws InputError "<origin>: key = value <why>" for a value that passed its range check
    /// but makes no sense with the rest of the case (origin: the file, --set, or "default").
    /// The key must have been read.
    [[noreturn]] void reject(const std::string& key, const std::string& why) const override;

    /// Keys that are given but were only marked as known (markUsed), not read: coefficients of
    /// models the case does not use.
    std::vector<std::string> unreadKeys() const;

    /// The file (relative to the case) that a section's keys belong in; throws
    /// std::invalid_argument for a section that is not in the table.
    static std::string fileOfSection(const std::string& section);

private:
    struct Entry {
        std::string value;
        std::string origin;  // "constant/particleProperties" or "--set"
        int line;            // line in the file, 0 for --set
        /// "constant/particleProperties:12" or "--set", the start of every message about it.
        std::string where() const;
    };
    void applyOverrides(const std::vector<std::string>& overrides);
    /// Parses every given key of KeyTable with its kind and static range (see read()).
    void validateAgainstTable() const;
    /// Looks a key up and records it as read (used) and as a valid name of its section.
    const Entry* find(const std::string& key) const;
    double parseRealEntry(const std::string& key, const Entry& e, const Range& range) const;
    long parseIntEntry(const std::string& key, const Entry& e, const Range& range) const;
    bool parseBoolEntry(const std::string& key, const Entry& e) const;
    void checkWordEntry(const std::string& key, const Entry& e,
                        const std::vector<std::string>& allowed) const;
    /// The items of a list; canonical (if given) gets them in shortest round-trip form.
    std::vector<double> parseListEntry(const std::string& key, const Entry& e, const Range& range,
                                       std::string* canonical = nullptr) const;
    void noteTableKey(const std::string& key) const;
    const KeySpec* noteTableKind(const std::string& key, KeySpec::Kind kind) const;
    void noteTableRange(const std::string& key, KeySpec::Kind kind, const Range& range) const;
    void noteTableWords(const std::string& key, const std::vector<std::string>& allowed) const;
    /// Notes a mismatch when the table's default is one plain value and the reader's differs.
    void noteTableDefault(const std::string& key, const std::string& fallback) const;
    [[noreturn]] void fail(const std::string& key, const Entry& e, const std::string& why) const;

    void recordUse(const std::string& key, const Entry* e, std::string canonical) const;

    std::filesystem::path caseDir_;  // empty for fromOverrides()
    std::map<std::string, Entry> entries_;
    mutable std::set<std::string> used_;
    mutable std::map<std::string, UsedValue> usedValues_;
    mutable std::map<std::string, std::set<std::string>> knownKeys_;  // section -> keys read
    mutable std::set<std::string> tableMismatches_;                   // see checkKeyTable()
};

}  // namespace pendular::io
