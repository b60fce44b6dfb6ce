// The description of a parameter sweep: system/sweepDict of a sweep case.
#include "sweep/SweepDict.hpp"

#include <algorithm>
#include <boost/program_options.hpp>
#include <sstream>

#include "io/CaseDictionary.hpp"
#include "io/IniFile.hpp"
#include "io/InputError.hpp"

namespace pendular::sweep {

namespace {

namespace po = boost::program_options;

std::vector<std::string> words(const std::string& text) {
    std::string t = text;
    std::replace(t.begin(), t.end(), ',', ' ');
    std::istringstream in(t);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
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
    std::istringstream in(io::IniFile::readText(file, name));  // a regular file of at most 1 MiB
    po::parsed_options parsed(nullptr);
    try {
        parsed = po::parse_config_file(in, po::options_description(), true);
    } catch (const po::error& e) {
        throw io::InputError(name + ": syntax error: " + e.what());
    }
    std::vector<std::string> excludeLines;
    bool haveSolver = false;
    for (const auto& o : parsed.options) {
        const std::string& key = o.string_key;
        const std::string value = o.value.empty() ? std::string() : o.value.front();
        if (key == "sweep.solver") {
            d.solver = value;
            haveSolver = true;
        } else if (key == "sweep.steadyState") {
            if (value == "true" || value == "yes" || value == "on" || value == "1")
                d.steadyState = true;
            else if (value == "false" || value == "no" || value == "off" || value == "0")
                d.steadyState = false;
            else
                throw io::InputError(name + ": sweep.steadyState = '" + value +
                                     "' is not a boolean (allowed: true, false)");
        } else if (key == "sweep.exclude") {
            excludeLines.push_back(value);
        } else if (key.rfind("values.", 0) == 0) {
            const std::string caseKey = key.substr(7);
            const auto dot = caseKey.find('.');
            if (dot == std::string::npos || dot == 0 || dot + 1 == caseKey.size())
                throw io::InputError(name + ": values." + caseKey +
                                     " is not a case key of the form section.key");
            try {
                io::CaseDictionary::fileOfSection(caseKey.substr(0, dot));
            } catch (const std::invalid_argument&) {
                throw io::InputError(name + ": values." + caseKey + " names an unknown section [" +
                                     caseKey.substr(0, dot) + "]");
            }
            for (const auto& [k, v] : d.values)
                if (k == caseKey)
                    throw io::InputError(name + ": " + caseKey +
                                         " is given more than once in [values]");
            auto list = words(value);
            if (list.empty())
                throw io::InputError(name + ": values." + caseKey + " is an empty list");
            for (std::size_t i = 0; i < list.size(); ++i)
                for (std::size_t j = 0; j < i; ++j)
                    if (list[i] == list[j])
                        throw io::InputError(name + ": values." + caseKey + " lists '" + list[i] +
                                             "' twice");
            d.values.emplace_back(caseKey, std::move(list));
        } else {
            throw io::InputError(
                name + ": unknown key " + key +
                " (valid: sweep.solver, sweep.steadyState, sweep.exclude, values.<section>.<key>)");
        }
    }
    if (!haveSolver) throw io::InputError(name + ": missing required key sweep.solver");
    if (d.values.empty()) throw io::InputError(name + ": no [values]: nothing to sweep");
    for (const auto& line : excludeLines) {
        std::map<std::string, std::string> match;
        for (const auto& item : words(line)) {
            const auto eq = item.find('=');
            if (eq == std::string::npos)
                throw io::InputError(name + ": sweep.exclude '" + line + "': '" + item +
                                     "' is not key=value");
            const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
            const auto it = std::find_if(d.values.begin(), d.values.end(),
                                         [&](const auto& kv) { return kv.first == key; });
            if (it == d.values.end())
                throw io::InputError(name + ": sweep.exclude '" + line + "': " + key +
                                     " is not a varied key");
            if (std::find(it->second.begin(), it->second.end(), value) == it->second.end())
                throw io::InputError(name + ": sweep.exclude '" + line + "': " + value +
                                     " is not among the values of " + key);
            match[key] = value;
        }
        if (match.empty()) throw io::InputError(name + ": sweep.exclude is empty");
        d.excludes.push_back(std::move(match));
    }
    return d;
}

}  // namespace pendular::sweep
