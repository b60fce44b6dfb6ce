// The description of a parameter sweep: system/sweepDict of a sweep case.
#include "sweep/SweepDict.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "io/CaseDictionary.hpp"
#include "io/IniFile.hpp"
#include "io/InputError.hpp"
#include "io/NumberText.hpp"

namespace pendular::sweep {

namespace {

std::vector<std::string> words(const std::string& text) {
    std::string t = text;
    std::replace(t.begin(), t.end(), ',', ' ');
    std::istringstream in(t);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

/// Whether two values of a list are the same: the same text, or the same number (0.5, 0.50 and
/// 5e-1 are one value of a numeric key).
bool sameValue(const std::string& a, const std::string& b) {
    if (a == b) return true;
    const auto x = io::numberOf(a), y = io::numberOf(b);
    return x && y && *x == *y;
}

/// The entry of list equal to value (sameValue), or end.
std::vector<std::string>::const_iterator findValue(const std::vector<std::string>& list,
                                                   const std::string& value) {
    return std::find_if(list.begin(), list.end(),
                        [&](const std::string& v) { return sameValue(v, value); });
}

/// A count as an integer (scientific beyond 10¹⁵).
std::string countText(double n) {
    char buf[32];
    std::snprintf(buf, sizeof buf, n < 1e15 ? "%.0f" : "%.3g", n);
    return buf;
}

}  // namespace

SweepDict SweepDict::read(const std::filesystem::path& file) {
    SweepDict d;
    d.file = file;
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw io::InputError(name +
                             ": the sweep description does not exist (a sweep case needs "
                             "system/sweepDict with [sweep] solver and [values])");
    // The parser of the case files: it refuses a BOM, NUL bytes, control characters and
    // invalid UTF-8 with the line and column, so nothing unprintable reaches a message.
    const auto entries = io::IniFile::read(file, name);
    std::vector<std::pair<std::string, int>> excludeLines;  // value, line
    int solverLine = 0, steadyLine = 0;
    double gridSize = 1.0;
    // A key that may be given once: the second line is refused, naming both.
    auto once = [&](int& firstLine, const io::IniFile::Entry& e, const std::string& at) {
        if (firstLine > 0)
            throw io::InputError(at + ": " + e.key + " is given twice (first on line " +
                                 std::to_string(firstLine) + "); give it once");
        firstLine = e.line;
    };
    for (const auto& e : entries) {
        const std::string& key = e.key;
        const std::string& value = e.value;
        const std::string at = name + ":" + std::to_string(e.line);
        if (key == "sweep.solver") {
            once(solverLine, e, at);
            d.solver = value;
        } else if (key == "sweep.steadyState") {
            once(steadyLine, e, at);
            if (value == "true" || value == "yes" || value == "on" || value == "1")
                d.steadyState = true;
            else if (value == "false" || value == "no" || value == "off" || value == "0")
                d.steadyState = false;
            else
                throw io::InputError(at + ": sweep.steadyState = '" + value +
                                     "' is not a boolean (allowed: true, false)");
        } else if (key == "sweep.exclude") {
            excludeLines.emplace_back(value, e.line);
        } else if (key.rfind("values.", 0) == 0) {
            const std::string caseKey = key.substr(7);
            const auto dot = caseKey.find('.');
            if (dot == std::string::npos || dot == 0 || dot + 1 == caseKey.size())
                throw io::InputError(at + ": values." + caseKey +
                                     " is not a case key of the form section.key");
            try {
                io::CaseDictionary::fileOfSection(caseKey.substr(0, dot));
            } catch (const std::invalid_argument&) {
                throw io::InputError(at + ": values." + caseKey + " names an unknown section [" +
                                     caseKey.substr(0, dot) + "]");
            }
            for (const auto& [k, v] : d.values)
                if (k == caseKey)
                    throw io::InputError(at + ": " + caseKey +
                                         " is given more than once in [values]");
            auto list = words(value);
            if (list.empty())
                throw io::InputError(at + ": values." + caseKey + " is an empty list");
            for (std::size_t i = 0; i < list.size(); ++i)
                for (std::size_t j = 0; j < i; ++j)
                    if (sameValue(list[i], list[j]))
                        throw io::InputError(at + ": values." + caseKey + " lists " +
                                             (list[i] == list[j]
                                                  ? "'" + list[i] + "' twice"
                                                  : "'" + list[j] + "' and '" + list[i] +
                                                        "', the same number, twice") +
                                             " (every value is a point: give each once)");
            gridSize *= static_cast<double>(list.size());
            if (gridSize > static_cast<double>(maxPoints))
                throw io::InputError(
                    at + ": values." + caseKey + " makes the grid " + countText(gridSize) +
                    " points or more (the product of the list lengths; "
                    "allowed: at most " +
                    std::to_string(maxPoints) + "): split the sweep or shorten its lists");
            d.values.emplace_back(caseKey, std::move(list));
        } else {
            throw io::InputError(
                at + ": unknown key " + key +
                " (valid: sweep.solver, sweep.steadyState, sweep.exclude, values.<section>.<key>)");
        }
    }
    if (solverLine == 0) throw io::InputError(name + ": missing required key sweep.solver");
    if (d.values.empty()) throw io::InputError(name + ": no [values]: nothing to sweep");
    for (const auto& [line, number] : excludeLines) {
        const std::string at = name + ":" + std::to_string(number);
        std::map<std::string, std::string> match;
        for (const auto& item : words(line)) {
            const auto eq = item.find('=');
            if (eq == std::string::npos)
                throw io::InputError(at + ": sweep.exclude '" + line + "': '" + item +
                                     "' is not key=value");
            const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
            const auto it = std::find_if(d.values.begin(), d.values.end(),
                                         [&](const auto& kv) { return kv.first == key; });
            if (it == d.values.end())
                throw io::InputError(at + ": sweep.exclude '" + line + "': " + key +
                                     " is not a varied key");
            const auto listed = findValue(it->second, value);
            if (listed == it->second.end())
                throw io::InputError(at + ": sweep.exclude '" + line + "': " + value +
                                     " is not among the values of " + key);
            match[key] = *listed;  // as the list writes it, which the points carry
        }
        if (match.empty()) throw io::InputError(at + ": sweep.exclude is empty");
        d.excludes.push_back(std::move(match));
    }
    return d;
}

}  // namespace pendular::sweep
