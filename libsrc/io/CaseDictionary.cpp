// Case dictionaries: reading the three case files and --set overrides, and validating values.
#include "io/CaseDictionary.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>

#include "io/IniFile.hpp"
#include "io/KeyTable.hpp"
#include "io/NumberText.hpp"

namespace pendular::io {

namespace {

struct SectionFile {
    std::string_view section;
    std::string_view file;
};

// The one table deciding which file a section lives in (see the class comment).
constexpr std::array<SectionFile, 11> sectionFiles{{
    {"run", "system/controlDict"},
    {"write", "system/controlDict"},
    {"particles", "constant/particleProperties"},
    {"contact", "constant/particleProperties"},
    {"shear", "constant/particleProperties"},
    {"packing", "constant/particleProperties"},
    {"chain", "constant/particleProperties"},
    {"collision", "constant/particleProperties"},
    {"bed", "constant/particleProperties"},
    {"liquid", "constant/transferProperties"},
    {"heat", "constant/transferProperties"},
}};

constexpr std::array<std::string_view, 3> caseFiles{
    "system/controlDict", "constant/particleProperties", "constant/transferProperties"};

constexpr std::string_view overrideOrigin = "--set";

std::optional<std::string> lookupFile(std::string_view section) {
    for (const auto& sf : sectionFiles) {
        if (sf.section == section) return std::string(sf.file);
    }
    return std::nullopt;
}

std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& w : words) {
        if (!out.empty()) out += ", ";
        out += w;
    }
    return out;
}

std::string sectionsOfFile(std::string_view file) {
    std::vector<std::string> names;
    for (const auto& sf : sectionFiles) {
        if (file.empty() || sf.file == file) names.emplace_back(sf.section);
    }
    return join(names);
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Splits "section.key" at the first dot; empty section when there is no dot.
std::pair<std::string, std::string> splitKey(const std::string& key) {
    const auto dot = key.find('.');
    if (dot == std::string::npos) return {"", key};
    return {key.substr(0, dot), key.substr(dot + 1)};
}

std::string sectionOf(const std::string& key) {
    auto [section, name] = splitKey(key);
    if (section.empty() || name.empty()) {
        throw std::invalid_argument("CaseDictionary: key '" + key +
                                    "' is not of the form section.key");
    }
    return section;
}

std::string trim(std::string_view s) {
    const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return std::string(s);
}

bool isKeyName(std::string_view s) {
    if (s.empty()) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '.';
    });
}

std::string formatNumber(double v) { return exactText(v); }

// Parses the whole string as a finite double (io::numberOf).
std::optional<double> parseReal(const std::string& text) { return numberOf(text); }

// The magnitudes a case may give (docs/cases.md, "Every key is checked"): no input of a run in SI
// units lies beyond them, and within them products of a few inputs neither overflow nor
// underflow (1e300 or 1e-300 would, and then surface as NaN deep in a run).
constexpr double smallestMagnitude = 1e-100, largestMagnitude = 1e100;
bool magnitudeAllowed(double v) {
    const double a = std::abs(v);
    return a == 0.0 || (a >= smallestMagnitude && a <= largestMagnitude);
}
const char* const magnitudeText =
    " is beyond the magnitudes a case may give (allowed: 0, or "
    "1e-100 <= |value| <= 1e100)";

std::optional<long> parseInt(const std::string& text) {
    std::string_view s = text;
    if (s.size() > 1 && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return std::nullopt;
    long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 10);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

std::optional<bool> parseBool(const std::string& text) {
    std::string s = text;
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (s == "true" || s == "yes" || s == "on" || s == "1") return true;
    if (s == "false" || s == "no" || s == "off" || s == "0") return false;
    return std::nullopt;
}

std::string allowedSuffix(const Range& range) { return " (allowed: " + range.describe() + ")"; }

void checkDefault(const std::string& key, double defaultValue, const Range& range) {
    if (!range.contains(defaultValue)) {
        throw std::logic_error("CaseDictionary: default " + formatNumber(defaultValue) + " of " +
                               key + " is outside its own range " + range.describe());
    }
}

// The value of a key table default that a reader's default can be compared with: the whole
// text, or its first word when only a remark in parentheses follows ("0 (none)"); empty when the
// default is not one value of the key's kind (required, derived, or depending on other keys).
std::string plainDefault(const KeySpec& spec) {
    const std::string& t = spec.defaultText;
    const auto space = t.find(' ');
    const bool remarkOnly = space != std::string::npos && t.compare(space, 2, " (") == 0 &&
                            t.back() == ')' &&
                            t.find_first_of(";(", space + 2) == std::string::npos;
    const std::string v = space == std::string::npos ? t : remarkOnly ? t.substr(0, space) : "";
    switch (spec.kind) {
        case KeySpec::Kind::real:
        case KeySpec::Kind::integer:
            return parseReal(v) ? v : "";
        case KeySpec::Kind::boolean:
            return parseBool(v) ? v : "";
        case KeySpec::Kind::word:
            return std::find(spec.words.begin(), spec.words.end(), v) != spec.words.end() ? v : "";
        default:
            return "";
    }
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// Reading

CaseDictionary CaseDictionary::read(const std::filesystem::path& caseDir,
                                    const std::vector<std::string>& overrides) {
    std::error_code ec;
    if (!std::filesystem::is_directory(caseDir, ec)) {
        throw InputError("case directory '" + caseDir.string() + "' does not exist");
    }

    CaseDictionary dict;
    dict.caseDir_ = caseDir;
    for (const auto fileView : caseFiles) {
        const std::string file(fileView);
        const auto path = caseDir / file;
        if (!std::filesystem::exists(path, ec)) continue;  // a missing file is an empty file
        if (std::filesystem::is_directory(path, ec)) {
            throw InputError(file + ": is a directory, expected a dictionary file");
        }
        for (const auto& entry : IniFile::read(path, file)) {
            const std::string& key = entry.key;
            const std::string& value = entry.value;
            const std::string at = file + ":" + std::to_string(entry.line);
            const auto [section, name] = splitKey(key);
            if (section.empty()) {
                throw InputError(at + ": " + key + " = " + quoted(value) +
                                 " is outside any section (sections of " + file + ": " +
                                 sectionsOfFile(file) + ")");
            }
            const auto owner = lookupFile(section);
            if (!owner) {
                throw InputError(at + ": " + key + " = " + quoted(value) +
                                 " has unknown section [" + section + "] (sections of " + file +
                                 ": " + sectionsOfFile(file) + ")");
            }
            if (*owner != file) {
                throw InputError(at + ": " + key + " = " + quoted(value) +
                                 " is in the wrong file (section [" + section + "] belongs in " +
                                 *owner + ")");
            }
            if (const auto earlier = dict.entries_.find(key); earlier != dict.entries_.end()) {
                throw InputError(at + ": " + key + " is given more than once (also on line " +
                                 std::to_string(earlier->second.line) + ")");
            }
            dict.entries_.emplace(key, Entry{value, file, entry.line});
        }
    }
    dict.applyOverrides(overrides);
    dict.validateAgainstTable();
    return dict;
}

CaseDictionary CaseDictionary::fromOverrides(const std::vector<std::string>& overrides) {
    CaseDictionary dict;
    dict.applyOverrides(overrides);
    dict.validateAgainstTable();
    return dict;
}

void CaseDictionary::validateAgainstTable() const {
    // Every key of the table that the case gives is parsed with its kind and static range,
    // whether or not this run reads it (keys of unused models, run.maxStrain of a fixed-strain
    // run). Nothing is recorded as read: summary.json and the restart comparison stay as they
    // were. Keys outside the table are left to checkAllUsed(), which names the valid ones.
    for (const auto& [key, entry] : entries_) {
        const KeySpec* spec = KeyTable::find(key);
        if (!spec) continue;
        switch (spec->kind) {
            case KeySpec::Kind::real:
                if (std::find(spec->words.begin(), spec->words.end(), entry.value) ==
                    spec->words.end())
                    parseRealEntry(key, entry, spec->range);
                break;
            case KeySpec::Kind::integer:
                parseIntEntry(key, entry, spec->range);
                break;
            case KeySpec::Kind::boolean:
                parseBoolEntry(key, entry);
                break;
            case KeySpec::Kind::word:
                checkWordEntry(key, entry, spec->words);
                break;
            case KeySpec::Kind::realList:
                parseListEntry(key, entry, spec->range);
                break;
            case KeySpec::Kind::text:
                break;
        }
    }
}

void CaseDictionary::applyOverrides(const std::vector<std::string>& overrides) {
    // Later --set options win over earlier ones, as a user running a sweep expects.
    for (const auto& text : overrides) {
        const auto malformed = [&text](const std::string& why) {
            return InputError("--set " + quoted(text) + ": " + why +
                              " (expected --set section.key=value)");
        };
        const auto eq = text.find('=');
        if (eq == std::string::npos) throw malformed("missing '='");
        const std::string key = trim(std::string_view(text).substr(0, eq));
        const std::string value = trim(std::string_view(text).substr(eq + 1));
        const auto [section, name] = splitKey(key);
        if (section.empty() || name.empty() || !isKeyName(key)) {
            throw malformed("'" + key + "' is not of the form section.key");
        }
        if (value.empty()) throw malformed("empty value");
        if (!lookupFile(section)) {
            throw malformed("unknown section [" + section +
                            "] (valid sections: " + sectionsOfFile("") + ")");
        }
        entries_[key] = Entry{value, std::string(overrideOrigin), 0};
    }
}

// ---------------------------------------------------------------------------------------------
// Typed access

const CaseDictionary::Entry* CaseDictionary::find(const std::string& key) const {
    knownKeys_[sectionOf(key)].insert(splitKey(key).second);
    used_.insert(key);
    noteTableKey(key);
    const auto it = entries_.find(key);
    return it == entries_.end() ? nullptr : &it->second;
}

std::string CaseDictionary::Entry::where() const {
    return line > 0 ? origin + ":" + std::to_string(line) : origin;
}

void CaseDictionary::fail(const std::string& key, const Entry& e, const std::string& why) const {
    throw InputError(e.where() + ": " + key + " = " + why);
}

double CaseDictionary::parseRealEntry(const std::string& key, const Entry& e,
                                      const Range& range) const {
    const auto v = parseReal(e.value);
    if (!v) fail(key, e, quoted(e.value) + " is not a finite number" + allowedSuffix(range));
    if (!range.contains(*v)) fail(key, e, e.value + " is out of range" + allowedSuffix(range));
    if (!magnitudeAllowed(*v)) fail(key, e, e.value + magnitudeText);
    return *v;
}

long CaseDictionary::parseIntEntry(const std::string& key, const Entry& e,
                                   const Range& range) const {
    const auto v = parseInt(e.value);
    if (!v) fail(key, e, quoted(e.value) + " is not an integer" + allowedSuffix(range));
    if (!range.contains(static_cast<double>(*v))) {
        fail(key, e, e.value + " is out of range" + allowedSuffix(range));
    }
    return *v;
}

void CaseDictionary::recordUse(const std::string& key, const Entry* e,
                               std::string canonical) const {
    usedValues_[key] = UsedValue{std::move(canonical), e ? e->origin : std::string("default")};
}

double CaseDictionary::getReal(const std::string& key, const Range& range) const {
    noteTableRange(key, KeySpec::Kind::real, range);
    const Entry* e = find(key);
    if (!e) {
        throw InputError(fileOfSection(sectionOf(key)) + ": missing required key " + key +
                         allowedSuffix(range));
    }
    const double v = parseRealEntry(key, *e, range);
    recordUse(key, e, formatNumber(v));
    return v;
}

double CaseDictionary::getReal(const std::string& key, double defaultValue,
                               const Range& range) const {
    checkDefault(key, defaultValue, range);
    noteTableRange(key, KeySpec::Kind::real, range);
    noteTableDefault(key, formatNumber(defaultValue));
    const Entry* e = find(key);
    const double v = e ? parseRealEntry(key, *e, range) : defaultValue;
    recordUse(key, e, formatNumber(v));
    return v;
}

std::optional<double> CaseDictionary::findReal(const std::string& key, const Range& range) const {
    noteTableRange(key, KeySpec::Kind::real, range);
    const Entry* e = find(key);
    if (!e) return std::nullopt;
    const double v = parseRealEntry(key, *e, range);
    recordUse(key, e, formatNumber(v));
    return v;
}

std::vector<double> CaseDictionary::parseListEntry(const std::string& key, const Entry& e,
                                                   const Range& range,
                                                   std::string* canonical) const {
    std::vector<double> values;
    std::string item;
    auto take = [&] {
        if (item.empty()) return;
        const auto v = parseReal(item);
        const std::string place =
            quoted(e.value) + ": item " + std::to_string(values.size() + 1) + " (" + item + ")";
        if (!v) fail(key, e, place + " is not a finite number" + allowedSuffix(range));
        if (!range.contains(*v)) fail(key, e, place + " is out of range" + allowedSuffix(range));
        if (!magnitudeAllowed(*v)) fail(key, e, place + magnitudeText);
        values.push_back(*v);
        if (canonical) {
            if (!canonical->empty()) *canonical += ' ';
            *canonical += formatNumber(*v);
        }
        item.clear();
    };
    for (const char c : e.value) {
        if (c == ' ' || c == '\t' || c == ',')
            take();
        else
            item.push_back(c);
    }
    take();
    if (values.empty()) fail(key, e, quoted(e.value) + " is empty (a list of numbers is needed)");
    return values;
}

std::vector<double> CaseDictionary::getRealList(const std::string& key, const Range& range) const {
    noteTableRange(key, KeySpec::Kind::realList, range);
    const Entry* e = find(key);
    if (!e) {
        throw InputError(fileOfSection(sectionOf(key)) + ": missing required key " + key +
                         " (a list of numbers" + allowedSuffix(range) + ")");
    }
    std::string canonical;
    auto values = parseListEntry(key, *e, range, &canonical);
    recordUse(key, e, canonical);
    return values;
}

long CaseDictionary::getInt(const std::string& key, long defaultValue, const Range& range) const {
    checkDefault(key, static_cast<double>(defaultValue), range);
    noteTableRange(key, KeySpec::Kind::integer, range);
    noteTableDefault(key, std::to_string(defaultValue));
    const Entry* e = find(key);
    const long v = e ? parseIntEntry(key, *e, range) : defaultValue;
    recordUse(key, e, std::to_string(v));
    return v;
}

long CaseDictionary::getInt(const std::string& key, const Range& range) const {
    noteTableRange(key, KeySpec::Kind::integer, range);
    const Entry* e = find(key);
    if (!e) {
        throw InputError(fileOfSection(sectionOf(key)) + ": missing required key " + key +
                         allowedSuffix(range));
    }
    const long v = parseIntEntry(key, *e, range);
    recordUse(key, e, std::to_string(v));
    return v;
}

bool CaseDictionary::parseBoolEntry(const std::string& key, const Entry& e) const {
    const auto parsed = parseBool(e.value);
    if (!parsed) {
        fail(key, e,
             quoted(e.value) + " is not a boolean (allowed: true, false, yes, no, on, off, 1, 0)");
    }
    return *parsed;
}

bool CaseDictionary::getBool(const std::string& key, bool defaultValue) const {
    noteTableKind(key, KeySpec::Kind::boolean);
    noteTableDefault(key, defaultValue ? "true" : "false");
    const Entry* e = find(key);
    const bool v = e ? parseBoolEntry(key, *e) : defaultValue;
    recordUse(key, e, v ? "true" : "false");
    return v;
}

void CaseDictionary::checkWordEntry(const std::string& key, const Entry& e,
                                    const std::vector<std::string>& allowed) const {
    if (std::find(allowed.begin(), allowed.end(), e.value) == allowed.end())
        fail(key, e, quoted(e.value) + " is not valid (allowed: " + join(allowed) + ")");
}

std::string CaseDictionary::getWord(const std::string& key, const std::string& defaultValue,
                                    const std::vector<std::string>& allowed) const {
    if (std::find(allowed.begin(), allowed.end(), defaultValue) == allowed.end()) {
        throw std::logic_error("CaseDictionary: default '" + defaultValue + "' of " + key +
                               " is not one of its allowed words (" + join(allowed) + ")");
    }
    noteTableWords(key, allowed);
    noteTableDefault(key, defaultValue);
    const Entry* e = find(key);
    if (e) checkWordEntry(key, *e, allowed);
    const std::string v = e ? e->value : defaultValue;
    recordUse(key, e, v);
    return v;
}

std::string CaseDictionary::getString(const std::string& key,
                                      const std::string& defaultValue) const {
    const Entry* e = find(key);
    const std::string v = e ? e->value : defaultValue;
    recordUse(key, e, v);
    return v;
}

bool CaseDictionary::contains(const std::string& key) const {
    // Asking about a key makes it a valid name, but does not consume it: a key that is present
    // and only tested for presence is still reported by checkAllUsed().
    knownKeys_[sectionOf(key)].insert(splitKey(key).second);
    noteTableKey(key);
    return entries_.count(key) != 0;
}

void CaseDictionary::markUsed(const std::string& key) const {
    knownKeys_[sectionOf(key)].insert(splitKey(key).second);
    noteTableKey(key);
    used_.insert(key);
}

// ---------------------------------------------------------------------------------------------
// Agreement of the readers with the key table (programming errors, not input errors)

void CaseDictionary::noteTableKey(const std::string& key) const {
    if (!KeyTable::find(key)) tableMismatches_.insert(key + " is not in the key table");
}

const KeySpec* CaseDictionary::noteTableKind(const std::string& key, KeySpec::Kind kind) const {
    const KeySpec* spec = KeyTable::find(key);
    if (spec && spec->kind != kind)
        tableMismatches_.insert(key + " is read as another kind than the key table's");
    return spec && spec->kind == kind ? spec : nullptr;
}

void CaseDictionary::noteTableRange(const std::string& key, KeySpec::Kind kind,
                                    const Range& range) const {
    const KeySpec* spec = noteTableKind(key, kind);
    if (spec && !range.within(spec->range)) {
        tableMismatches_.insert(key + " is read with the range " + range.describe() +
                                ", which is not inside the key table's " + spec->range.describe());
    }
}

void CaseDictionary::noteTableWords(const std::string& key,
                                    const std::vector<std::string>& allowed) const {
    const KeySpec* spec = noteTableKind(key, KeySpec::Kind::word);
    if (!spec) return;
    for (const auto& w : allowed) {
        if (std::find(spec->words.begin(), spec->words.end(), w) == spec->words.end())
            tableMismatches_.insert(key + " allows the word '" + w +
                                    "', which the key table lacks");
    }
}

void CaseDictionary::noteTableDefault(const std::string& key, const std::string& fallback) const {
    const KeySpec* spec = KeyTable::find(key);
    if (!spec) return;
    const std::string plain = plainDefault(*spec);
    if (plain.empty()) return;
    const auto a = parseReal(plain), b = parseReal(fallback);
    const auto p = parseBool(plain), q = parseBool(fallback);
    const bool same = a && b ? *a == *b : p && q ? *p == *q : plain == fallback;
    if (!same)
        tableMismatches_.insert(key + " is read with the default " + fallback +
                                ", the key table's (and docs/cases.md's) is " + plain);
}

void CaseDictionary::checkKeyTable() const {
    if (tableMismatches_.empty()) return;
    std::string message = "CaseDictionary: the readers disagree with io/KeyTable.cpp:";
    for (const auto& m : tableMismatches_) message += "\n  " + m;
    throw std::logic_error(message);
}

void CaseDictionary::checkAllUsed(const std::map<std::string, std::string>& sectionHints) const {
    for (const auto& [key, entry] : entries_) {
        if (used_.count(key) != 0) continue;
        const auto section = splitKey(key).first;
        const auto hint = sectionHints.find(section);
        if (hint != sectionHints.end()) {
            throw InputError(entry.where() + ": " + key + " is not used by this application (" +
                             hint->second + ")");
        }
        std::string message = entry.where() + ": unknown key " + key;
        const auto known = knownKeys_.find(section);
        if (known == knownKeys_.end() || known->second.empty()) {
            message += " (no keys in [" + section + "] are used by this application)";
        } else {
            message += " (valid keys in [" + section +
                       "]: " + join({known->second.begin(), known->second.end()}) + ")";
        }
        throw InputError(message);
    }
}

std::map<std::string, std::string> CaseDictionary::entries() const {
    std::map<std::string, std::string> out;
    for (const auto& [key, entry] : entries_) out.emplace(key, entry.value);
    return out;
}

void CaseDictionary::require(const std::string& key, const std::string& what) const {
    if (entries_.count(key) != 0) return;
    const std::string file = fileOfSection(sectionOf(key));
    std::string message = file + ": missing required key " + key + " (" + what + ")";
    std::error_code ec;
    if (!caseDir_.empty() && !std::filesystem::exists(caseDir_ / file, ec)) {
        const auto dir = (caseDir_ / file).parent_path();
        std::vector<std::string> present;
        for (const auto& e : std::filesystem::directory_iterator(dir, ec))
            present.push_back(e.path().filename().string());
        std::sort(present.begin(), present.end());
        message += "; " + file + " does not exist in " + caseDir_.string();
        if (!present.empty()) {
            message += " (" + std::filesystem::path(file).parent_path().string() +
                       "/ holds: " + join(present) + ")";
        }
    }
    throw InputError(message);
}

void CaseDictionary::reject(const std::string& key, const std::string& why) const {
    const auto used = usedValues_.find(key);
    if (used == usedValues_.end())
        throw std::logic_error("CaseDictionary::reject: key " + key + " was not read");
    // The value's line, if it came from a file (usedValues_ keeps the file only: it is compared
    // on --restart, where a line that moved is not a different value).
    const auto given = entries_.find(key);
    const std::string origin = used->second.origin == "default"
                                   ? fileOfSection(sectionOf(key)) + " (default)"
                               : given != entries_.end() ? given->second.where()
                                                         : used->second.origin;
    throw InputError(origin + ": " + key + " = " + used->second.value + " " + why);
}

std::vector<std::string> CaseDictionary::unreadKeys() const {
    std::vector<std::string> out;
    for (const auto& [key, entry] : entries_)
        if (usedValues_.count(key) == 0) out.push_back(key);
    return out;
}

std::string CaseDictionary::fileOfSection(const std::string& section) {
    const auto file = lookupFile(section);
    if (!file) {
        throw std::invalid_argument("CaseDictionary: unknown section [" + section +
                                    "] (valid sections: " + sectionsOfFile("") + ")");
    }
    return *file;
}

}  // namespace pendular::io
