// End-to-end, systematic: every key of io::KeyTable, in every application that reads it, gets
// the hostile values (NaN, ±inf, 1e400, 0, −1, 1e±300, its bounds ±1 ulp, an empty string, and
// each allowed word), and so do the keys of system/sweepDict and the main command-line options.
// Each run must exit 2 naming the key and leave the case as it was, or exit 0 with finite
// output; none may exit 1, end by a signal or take longer than the bound. A value the table
// itself forbids must be refused (exit 2), whether or not the run reads the key. Values that a
// dry run accepts for a key that enters the dynamics are then run for a few steps on a tiny box,
// whose summary must be finite.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "RunApplication.hpp"
#include "io/CaseDictionary.hpp"
#include "io/KeyTable.hpp"

using pendular::io::KeySpec;
using pendular::io::KeyTable;
using pendular::test::CaseCopy;
using pendular::test::spawnLogged;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// The longest a single run may take (a dry run takes tens of ms, a short run well under 2 s).
constexpr double boundSeconds = 20.0;
/// A valid value whose run the dry run estimates at longer than this is not run (a gap of
/// 5 d_p, say, is valid and slow); its dry run was judged.
constexpr double maxShortRunEstimate = 3.0;

/// The base case of each application: a tutorial, the --set of its dry runs (a smaller bed),
/// and the --set that make a real run short.
struct Base {
    std::string app;
    KeySpec::App bit;
    std::string tutorial;
    std::vector<std::string> dryRun;
    std::vector<std::string> shortRun;
};

const std::vector<Base>& bases() {
    static const std::vector<Base> b = {
        {"shearFlowLiquid",
         KeySpec::shearFlowLiquid,
         "shearFlowLiquid/cohesiveC",
         {},
         {"particles.boxLength=4", "run.endStrain=0.04", "run.averageFromStrain=0.02",
          "write.seriesInterval=0.01", "write.progressInterval=0", "particles.volumeFraction=0.3"}},
        {"shearFlowHeat",
         KeySpec::shearFlowHeat,
         "shearFlowHeat/conduction",
         {},
         {"particles.boxLength=4", "run.endStrain=0.04", "run.averageFromStrain=0.02",
          "write.seriesInterval=0.01", "write.progressInterval=0", "particles.volumeFraction=0.3"}},
        {"staticBed",
         KeySpec::staticBed,
         "staticBed/denseModelAC",
         {"particles.boxLength=4"},
         {"particles.boxLength=4", "run.endTransferTimes=2"}},
        {"binaryCollision",
         KeySpec::binaryCollision,
         "binaryCollision/modelsB2vsC",
         {"liquid.viscousForce=pitois", "liquid.viscosity=0.001"},
         {"liquid.viscousForce=pitois", "liquid.viscosity=0.001"}},
    };
    return b;
}

/// A run's end: exit status, or the signal that ended it, or a timeout (killed by the test).
struct Outcome {
    int status = -1;
    int signal = 0;
    bool timedOut = false;
    double seconds = 0.0;
    std::string output;
};

/// Runs argv with stdout and stderr to a temporary file; kills it after boundSeconds.
Outcome runBounded(const std::vector<std::string>& args, const fs::path& log) {
    Outcome o;
    const auto start = Clock::now();
    const pid_t pid = spawnLogged(args, log);
    if (pid < 0) {
        o.output = "could not start " + args[0];
        return o;
    }
    int raw = 0;
    while (true) {
        const pid_t w = waitpid(pid, &raw, WNOHANG);
        if (w == pid) break;
        if (std::chrono::duration<double>(Clock::now() - start).count() > boundSeconds) {
            o.timedOut = true;
            kill(pid, SIGKILL);
            waitpid(pid, &raw, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    o.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (WIFEXITED(raw)) o.status = WEXITSTATUS(raw);
    if (WIFSIGNALED(raw)) o.signal = WTERMSIG(raw);
    std::ifstream in(log);
    o.output.assign(std::istreambuf_iterator<char>(in), {});
    return o;
}

/// Names, sizes and times of every entry below dir: what a run must not change.
std::string listing(const fs::path& dir) {
    std::ostringstream s;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::end(it); it.increment(ec)) {
        s << fs::relative(it->path(), dir).string();
        if (it->is_regular_file(ec))
            s << ' ' << it->file_size(ec) << ' '
              << fs::last_write_time(it->path(), ec).time_since_epoch().count();
        s << '\n';
    }
    return s.str();
}

std::string exact(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

/// The hostile values of a key: the common ones, its bounds ±1 ulp (±1 for an integer), and
/// each allowed word.
std::vector<std::string> hostileValues(const KeySpec& spec) {
    std::vector<std::string> v = {"nan", "inf", "-inf", "1e400", "0", "-1", "1e300", "1e-300", ""};
    const bool isInt = spec.kind == KeySpec::Kind::integer;
    for (const auto& bound : {spec.range.lower, spec.range.upper}) {
        if (!bound) continue;
        if (isInt) {
            v.push_back(std::to_string(static_cast<long>(*bound) - 1));
            v.push_back(std::to_string(static_cast<long>(*bound) + 1));
        } else {
            v.push_back(exact(std::nextafter(*bound, -HUGE_VAL)));
            v.push_back(exact(std::nextafter(*bound, HUGE_VAL)));
        }
    }
    if (isInt) v.push_back("9223372036854775808");
    for (const auto& w : spec.words) v.push_back(w);
    // Keep each value once (a bound may be 0 or −1).
    std::vector<std::string> unique;
    for (const auto& s : v)
        if (std::find(unique.begin(), unique.end(), s) == unique.end()) unique.push_back(s);
    return unique;
}

/// Whether the table alone forbids the value (it must then be refused, read or not).
bool tableForbids(const KeySpec& spec, const std::string& value) {
    const auto dict = [&] {
        return pendular::io::CaseDictionary::fromOverrides({spec.key + "=" + value});
    };
    if (value.empty()) return spec.kind != KeySpec::Kind::text;
    try {
        dict();
        return false;
    } catch (const pendular::io::InputError&) {
        return true;
    }
}

/// Keys whose value only a run can judge (they enter the forces or the transfer).
bool needsRun(const std::string& key) {
    for (const char* prefix : {"write.", "run.threads", "run.seed"})
        if (key.rfind(prefix, 0) == 0) return false;
    return true;
}

/// Rewrites the key's file so that it gives key = value (for values --set cannot carry).
void setInFile(const fs::path& caseDir, const std::string& key, const std::string& value) {
    const auto dot = key.find('.');
    const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
    const auto file = caseDir / pendular::io::CaseDictionary::fileOfSection(section);
    std::ifstream in(file);
    std::string line, text, current;
    while (std::getline(in, line)) {
        const auto first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line[first] == '[') {
            current = line.substr(first + 1, line.find(']') - first - 1);
        } else if (current == section && first != std::string::npos &&
                   line.compare(first, name.size(), name) == 0 &&
                   line.find_first_not_of(" \t", first + name.size()) ==
                       line.find('=', first + name.size())) {
            continue;  // the key's own line
        }
        text += line + "\n";
    }
    in.close();
    std::ofstream(file) << text << "\n[" << section << "]\n" << name << " = " << value << "\n";
}

/// A problem found: which run, which input, what happened.
struct Finding {
    std::string what;
    std::string detail;
};

/// The tally of the summary table: outcome -> count.
struct Tally {
    std::mutex mutex;
    std::map<std::string, std::map<std::string, int>> counts;  // group -> outcome -> n
    std::vector<Finding> findings;
    std::vector<std::string> notes;  // exit 2 naming another key: listed, not failures
    void note(const std::string& n) {
        std::lock_guard lock(mutex);
        notes.push_back(n);
    }
    void add(const std::string& group, const std::string& outcome) {
        std::lock_guard lock(mutex);
        ++counts[group][outcome];
    }
    void fail(const std::string& what, const std::string& detail) {
        std::lock_guard lock(mutex);
        findings.push_back({what, detail});
    }
};

/// Whether a message names some key of the table.
bool namesATableKey(const std::string& output) {
    for (const auto& spec : KeyTable::all())
        if (output.find(spec.key) != std::string::npos) return true;
    return false;
}

/// The dry run's estimate of the wall time, or a large number if it printed none.
double estimatedSeconds(const std::string& output) {
    const auto at = output.find("estimatedWallTime");
    if (at == std::string::npos) return 1e9;
    std::istringstream in(output.substr(at + 17));
    double v = 1e9;
    std::string unit;
    in >> v >> unit;
    return unit == "s" ? v : unit == "min" ? 60.0 * v : unit == "h" ? 3600.0 * v : 1e9;
}

/// Judges one run: exit 2 naming `name` with the case unchanged, or exit 0 with finite output.
/// Returns the outcome's class for the tally, and records a finding when it is not allowed.
std::string judge(Tally& tally, const std::string& id, const std::string& phase, const Outcome& o,
                  const std::string& name, bool mustRefuse, bool changed, bool dryRun) {
    std::string problem, outcome;
    if (o.timedOut) {
        outcome = "timeout";
        problem = "took longer than " + exact(boundSeconds) + " s";
    } else if (o.signal != 0) {
        outcome = "signal";
        problem = "ended by signal " + std::to_string(o.signal);
    } else if (o.status == 2) {
        outcome = "exit 2";
        if (!name.empty() && o.output.find(name) == std::string::npos) {
            // A value may make another key wrong (run.endStrain = 1e-300 and the given
            // run.averageFromStrain; a model that needs a key the case lacks): the message must
            // then name that key.
            outcome = "exit 2, names another key";
            if (!namesATableKey(o.output))
                problem = "exit 2 without naming " + name;
            else
                tally.note(id + ": " + o.output.substr(0, 300));
        }
        if (changed) problem = "exit 2, but the case directory changed";
    } else if (o.status == 0) {
        outcome = "exit 0";
        if (mustRefuse)
            problem = "accepted a value that must be refused";
        else if (dryRun && changed)
            problem = "a dry run changed the case directory";
    } else {
        outcome = "exit " + std::to_string(o.status);
        problem = "exit status " + std::to_string(o.status);
    }
    if (!problem.empty()) {
        // The end of the output: a run's message comes after its progress lines.
        const std::string out =
            o.output.size() > 600 ? "..." + o.output.substr(o.output.size() - 600) : o.output;
        tally.fail(id + " (" + phase + ")", problem + " [" + exact(o.seconds) + " s]: " + out);
    }
    return outcome;
}

/// Whether every number in a JSON document is finite (a summary of a run that diverged is not).
bool allFinite(const nlohmann::json& j) {
    if (j.is_number_float()) return std::isfinite(j.get<double>());
    if (j.is_string()) {
        const auto s = j.get<std::string>();
        return s != "nan" && s != "inf" && s != "-inf";
    }
    if (j.is_structured())
        for (const auto& e : j)
            if (!allFinite(e)) return false;
    return true;
}

/// Whether a dry run's table of derived values holds a non-finite number.
bool printsNonFinite(const std::string& output) {
    std::istringstream in(output);
    std::string word;
    while (in >> word) {
        for (auto& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (word == "nan" || word == "inf" || word == "-inf" || word == "-nan") return true;
    }
    return false;
}

/// One probe: an application, a key, a value; made by the workers below.
struct Probe {
    const Base* base;
    const KeySpec* spec;
    std::string value;
    bool mustRefuse;
    bool foreign = false;  ///< the application does not read the key: it must call it unknown
};

/// A value the table allows (for the applications that do not read the key).
std::string allowedValue(const KeySpec& spec) {
    if (!spec.words.empty()) return spec.words.front();
    for (const double v : {1.0, 10.0, 0.05, 0.5})
        if (spec.range.contains(v)) return exact(v);
    return exact(*spec.range.lower + 1.0);
}

/// A worker's own copies of the base cases (runs in parallel must not share a case).
struct Workspace {
    std::map<std::string, std::unique_ptr<CaseCopy>> cases;
    fs::path log;
    CaseCopy& of(const Base& b) {
        auto& c = cases[b.app];
        if (!c) c = std::make_unique<CaseCopy>(b.tutorial);
        return *c;
    }
};

std::string bin(const std::string& app) { return std::string(PENDULAR_BIN_DIR) + "/" + app; }

/// Runs fn(i, workspace) for i < n on two threads.
template <class Fn>
void parallelFor(std::size_t n, Fn fn) {
    std::atomic<std::size_t> next{0};
    auto work = [&](int id) {
        Workspace ws;
        ws.log = fs::temp_directory_path() /
                 ("pendular-hostile-" + std::to_string(getpid()) + "-" + std::to_string(id));
        for (std::size_t i = next++; i < n; i = next++) fn(i, ws);
        fs::remove(ws.log);
    };
    std::thread other(work, 1);
    work(0);
    other.join();
}

void printTally(Tally& t, const std::string& title) {
    std::cout << "\n" << title << "\n";
    for (const auto& [group, outcomes] : t.counts) {
        int total = 0;
        std::string line;
        for (const auto& [o, n] : outcomes) {
            total += n;
            line += "  " + o + ": " + std::to_string(n);
        }
        std::printf("  %-34s %5d runs%s\n", group.c_str(), total, line.c_str());
    }
    std::cout << "  refused naming another key (the value made it wrong): " << t.notes.size()
              << "\n";
    std::sort(t.notes.begin(), t.notes.end());
    for (const auto& n : t.notes) std::cout << "    " << n.substr(0, n.find('\n')) << "\n";
    std::cout << "  findings: " << t.findings.size() << "\n";
    for (const auto& f : t.findings) ADD_FAILURE() << f.what << ": " << f.detail;
}

// Every key of the table in every application that reads it: a dry run per hostile value, then
// a short run on a tiny box for accepted values of keys that enter the dynamics. One test per
// application, so that ctest can run them beside the others.
void probeEveryKey(const std::string& app) {
    // A value the table forbids is refused by CaseDictionary::read, the same code in every
    // application: it goes to one reader of the key (in turn, so that each reader gets some);
    // every allowed value goes to every reader.
    std::vector<Probe> all;
    for (const auto& spec : KeyTable::all()) {
        std::vector<const Base*> readers;
        for (const auto& base : bases()) {
            if (spec.readBy(base.bit))
                readers.push_back(&base);
            else
                all.push_back({&base, &spec, allowedValue(spec), true, true});
        }
        std::size_t turn = 0;
        for (const auto& value : hostileValues(spec)) {
            const bool forbidden = tableForbids(spec, value);
            if (forbidden)
                all.push_back({readers[turn++ % readers.size()], &spec, value, true});
            else
                for (const Base* base : readers) all.push_back({base, &spec, value, false});
        }
    }
    std::vector<Probe> probes;
    for (const auto& p : all)
        if (p.base->app == app) probes.push_back(p);
    Tally tally;
    std::mutex acceptedMutex;
    std::vector<const Probe*> accepted;
    const auto start = Clock::now();
    parallelFor(probes.size(), [&](std::size_t i, Workspace& ws) {
        const Probe& p = probes[i];
        auto& c = ws.of(*p.base);
        const std::string id = p.base->app + " " + p.spec->key + " '" + p.value + "'";
        std::vector<std::string> args = {bin(p.base->app), "--case", c.path().string(),
                                         "--dry-run"};
        for (const auto& s : p.base->dryRun) {
            if (s.rfind(p.spec->key + "=", 0) == 0) continue;  // the probed key wins
            args.push_back("--set");
            args.push_back(s);
        }
        const auto dir = c.path();
        std::string backup;
        const auto file = dir / pendular::io::CaseDictionary::fileOfSection(
                                    p.spec->key.substr(0, p.spec->key.find('.')));
        if (p.value.empty()) {
            std::ifstream in(file);
            backup.assign(std::istreambuf_iterator<char>(in), {});
            setInFile(dir, p.spec->key, p.value);
        } else {
            args.push_back("--set");
            args.push_back(p.spec->key + "=" + p.value);
        }
        const auto before = listing(dir);
        const auto o = runBounded(args, ws.log);
        const bool changed = listing(dir) != before;
        auto outcome = judge(tally, id, "dry run", o, p.spec->key, p.mustRefuse, changed, true);
        if (p.foreign) {
            // The table says this application does not read the key: it must refuse it so.
            const bool named = o.output.find("unknown key " + p.spec->key) != std::string::npos ||
                               o.output.find(p.spec->key + " is not used by") != std::string::npos;
            if (o.status != 2 || !named)
                tally.fail(id + " (dry run)", "the key table says " + p.base->app +
                                                  " does not read it, but it was not refused as "
                                                  "unknown: " +
                                                  o.output.substr(0, 400));
            tally.add("not read (must be unknown): " + p.base->app, outcome);
            return;
        }
        if (o.status == 0 && printsNonFinite(o.output)) {
            outcome = "exit 0, non-finite";
            tally.fail(id + " (dry run)", "printed a non-finite value: " + o.output.substr(0, 600));
        }
        if (p.value.empty()) std::ofstream(file) << backup;
        tally.add("dry run: " + p.base->app, outcome);
        if (o.status == 0 && !p.value.empty() && needsRun(p.spec->key)) {
            if (estimatedSeconds(o.output) > maxShortRunEstimate) {
                tally.add("short run: " + p.base->app, "not run (estimate > 3 s)");
                return;
            }
            std::lock_guard lock(acceptedMutex);
            accepted.push_back(&p);
        }
    });
    const double dryTime = std::chrono::duration<double>(Clock::now() - start).count();

    // Short runs of the accepted values: a fresh copy each (a run writes its outputs).
    parallelFor(accepted.size(), [&](std::size_t i, Workspace& ws) {
        const Probe& p = *accepted[i];
        CaseCopy c(p.base->tutorial);
        std::vector<std::string> args = {bin(p.base->app), "--case", c.path().string()};
        for (const auto& s : p.base->shortRun) {
            if (s.rfind(p.spec->key + "=", 0) == 0) continue;  // the probed key wins
            args.push_back("--set");
            args.push_back(s);
        }
        args.push_back("--set");
        args.push_back(p.spec->key + "=" + p.value);
        const auto before = listing(c.path());
        const auto o = runBounded(args, ws.log);
        const std::string id = p.base->app + " " + p.spec->key + " '" + p.value + "'";
        auto outcome = judge(tally, id, "short run", o, p.spec->key, false,
                             listing(c.path()) != before, false);
        if (o.status == 0) {
            const auto summaryFile = c.path() / "postProcessing" / "summary.json";
            std::ifstream in(summaryFile);
            const auto summary = nlohmann::json::parse(in, nullptr, false);
            if (summary.is_discarded() || !allFinite(summary)) {
                outcome = "exit 0, non-finite";
                tally.fail(id + " (short run)", "summary.json is missing or not finite");
            }
        }
        tally.add("short run: " + p.base->app, outcome);
    });
    const double total = std::chrono::duration<double>(Clock::now() - start).count();

    std::size_t keys = 0, pairs = 0;
    for (const auto& spec : KeyTable::all()) {
        ++keys;
        pairs += hostileValues(spec).size();
    }
    std::ostringstream title;
    title << "HostileInput " << app << " (the table: " << keys << " keys, " << pairs
          << " key x value pairs): " << probes.size() << " dry runs (" << dryTime << " s), "
          << accepted.size() << " short runs (" << total - dryTime << " s); outcomes:";
    printTally(tally, title.str());
}

}  // namespace

TEST(HostileInput, EveryKeyOfShearFlowLiquid) { probeEveryKey("shearFlowLiquid"); }
TEST(HostileInput, EveryKeyOfShearFlowHeat) { probeEveryKey("shearFlowHeat"); }
TEST(HostileInput, EveryKeyOfStaticBed) { probeEveryKey("staticBed"); }
TEST(HostileInput, EveryKeyOfBinaryCollision) { probeEveryKey("binaryCollision"); }

namespace {

/// A sweepDict of one point of shearFlowHeat, with line `key = value` set (replacing the base
/// line of that key, or added to its section).
std::string sweepDictWith(const std::string& key, const std::string& value) {
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> sections = {
        {"sweep", {{"solver", "shearFlowHeat"}}},
        {"values", {{"particles.volumeFraction", "0.5"}}},
    };
    const auto dot = key.find('.');
    const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
    auto& lines = sections[section];
    std::erase_if(lines, [&](const auto& kv) { return kv.first == name; });
    lines.emplace_back(name, value);
    std::string text;
    for (const char* s : {"sweep", "values"}) {
        text += std::string("[") + s + "]\n";
        for (const auto& [k, v] : sections[s]) text += k + " = " + v + "\n";
    }
    return text;
}

}  // namespace

// system/sweepDict: its own keys and a one-point list of every key of the sweep's solver get the
// hostile values; regimeMap --dry-run must refuse them naming the key, or accept them.
TEST(HostileInput, SweepDict) {
    struct SweepProbe {
        std::string key, value;
        bool mustRefuse;
    };
    std::vector<SweepProbe> probes;
    const std::vector<std::string> common = {"nan", "inf",   "-inf",   "1e400", "0",
                                             "-1",  "1e300", "1e-300", ""};
    for (const auto& v : common) {
        probes.push_back({"sweep.solver", v, true});
        probes.push_back({"sweep.steadyState", v, v != "0"});
        probes.push_back({"sweep.exclude", v, true});
    }
    for (const char* v : {"shearFlowLiquid", "shearFlowHeat", "staticBed", "binaryCollision",
                          "regimeMap", "shearFlowheat"})
        probes.push_back({"sweep.solver", v, std::string(v) != "shearFlowHeat"});
    for (const char* v : {"true", "false", "yes", "off", "maybe"})
        probes.push_back({"sweep.steadyState", v, std::string(v) == "maybe"});
    for (const char* v : {"particles.volumeFraction=0.5", "particles.volumeFraction=0.3",
                          "shear.gammaStar=0.1", "particles.volumeFraction", "=0.5"})
        probes.push_back({"sweep.exclude", v, std::string(v) != "particles.volumeFraction=0.5"});
    for (const auto& spec : KeyTable::all()) {
        if (!spec.readBy(KeySpec::shearFlowHeat)) continue;
        for (const auto& v : {std::string("nan"), std::string("1e400"), std::string("-1"),
                              std::string(""), std::string("0.5 0.50 5e-1")})
            probes.push_back(
                {"values." + spec.key, v, v == "0.5 0.50 5e-1" || tableForbids(spec, v)});
    }
    probes.push_back({"values.particles.volumeFractio", "0.5", true});
    probes.push_back({"values.nosuchsection.key", "0.5", true});

    Tally tally;
    parallelFor(probes.size(), [&](std::size_t i, Workspace& ws) {
        const auto& p = probes[i];
        Base sweep{"regimeMap", KeySpec::shearFlowHeat, "regimeMap/heat", {}, {}};
        auto& c = ws.of(sweep);
        std::ofstream(c.path() / "system" / "sweepDict") << sweepDictWith(p.key, p.value);
        const auto before = listing(c.path());
        const auto o =
            runBounded({bin("regimeMap"), "--case", c.path().string(), "--dry-run"}, ws.log);
        // The message names the key as sweepDict spells it, or the case key it varies.
        const std::string named = p.key.rfind("values.", 0) == 0 ? p.key.substr(7) : p.key;
        const std::string id = "regimeMap " + p.key + " '" + p.value + "'";
        const auto outcome = judge(tally, id, "dry run", o, named.substr(named.find('.') + 1),
                                   p.mustRefuse, listing(c.path()) != before, true);
        tally.add("sweepDict: " + p.key.substr(0, p.key.find('.')), outcome);
    });
    printTally(tally, "HostileInput.SweepDict: " + std::to_string(probes.size()) +
                          " regimeMap dry runs; outcomes:");
}

// The main command-line options: odd --case paths, malformed --set, --jobs values, unknown
// options. Each must exit 2 naming the option or its text (or 0 for a valid one), with the
// case unchanged.
TEST(HostileInput, CommandLine) {
    struct CliProbe {
        std::string app;
        std::vector<std::string> args;  // "@CASE" is the case copy
        std::string named;              // what the message must contain
        bool mustRefuse;
    };
    const fs::path scratch =
        fs::temp_directory_path() / ("pendular-cli-" + std::to_string(getpid()));
    fs::create_directories(scratch);
    std::ofstream(scratch / "aFile") << "[run]\n";
    const std::string longPath = "/" + std::string(5000, 'x');
    std::vector<CliProbe> probes;
    for (const auto& b : bases()) {
        const std::string& a = b.app;
        for (const std::string& path :
             {std::string(""), std::string("/nonexistent/case"), (scratch / "aFile").string(),
              std::string("/dev/null"), std::string("-"), longPath, std::string("a\nb"),
              std::string("/proc/self")})
            probes.push_back(
                {a, {"--case", path, "--dry-run"}, path.empty() ? "''" : path.substr(0, 40), true});
        for (const std::string set : {"", "=", "a", "a=", ".=1", "run.=1", "x.y=1", "run.seed==1",
                                      "run.seed", "run.seed= ", "run. seed=1", "run.seed=1=2"})
            probes.push_back({a, {"--case", "@CASE", "--dry-run", "--set", set}, "--set", true});
        for (const std::vector<std::string>& extra : {std::vector<std::string>{"--foo"},
                                                      {"-x"},
                                                      {"--dry-run=1"},
                                                      {"extra"},
                                                      {"--set"},
                                                      {"--case"},
                                                      {"--restart", "--restart"},
                                                      {"--help"},
                                                      {"--version"}}) {
            // After --case and --dry-run, so that nothing can run in the working directory.
            std::vector<std::string> args = {"--case", "@CASE", "--dry-run"};
            args.insert(args.end(), extra.begin(), extra.end());
            const bool fine = extra.front() == "--help" || extra.front() == "--version" ||
                              extra.front() == "--restart";
            probes.push_back({a, args, extra.front().substr(0, 6), !fine});
        }
    }
    for (const std::string jobs :
         {"0", "-1", "nan", "1e400", "100000", "", "abc", "2.5", "99999999999", "1", "2"})
        probes.push_back({"regimeMap",
                          {"--case", "@CASE", "--dry-run", "--jobs", jobs},
                          "--jobs",
                          jobs != "1" && jobs != "2"});
    probes.push_back(
        {"regimeMap", {"--case", "@CASE", "--dry-run", "--set", "run.seed=2"}, "--set", true});
    probes.push_back({"regimeMap",
                      {"--case", "@CASE", "--dry-run", "--dict", "/nonexistent"},
                      "/nonexistent",
                      true});
    probes.push_back({"regimeMap", {"--case", "@CASE", "--dry-run", "--dict", ""}, "--dict", true});
    // regimeMap's own base: one point of shearFlowHeat; its common options as the others'.
    for (const auto& p : std::vector<CliProbe>(probes))
        if (p.app == "shearFlowHeat") {
            auto q = p;
            q.app = "regimeMap";
            probes.push_back(q);
        }

    Tally tally;
    parallelFor(probes.size(), [&](std::size_t i, Workspace& ws) {
        const auto& p = probes[i];
        const Base* base = nullptr;
        for (const auto& b : bases())
            if (b.app == p.app) base = &b;
        Base sweep{"regimeMap", KeySpec::shearFlowHeat, "regimeMap/heat", {}, {}};
        auto& c = ws.of(base ? *base : sweep);
        if (!base)
            std::ofstream(c.path() / "system" / "sweepDict")
                << sweepDictWith("sweep.solver", "shearFlowHeat");
        std::vector<std::string> args = {bin(p.app)};
        for (const auto& a : p.args) args.push_back(a == "@CASE" ? c.path().string() : a);
        const auto before = listing(c.path());
        const auto o = runBounded(args, ws.log);
        std::string id = p.app;
        for (const auto& a : p.args)
            id += " '" + (a == "@CASE" ? std::string("<case>") : a.substr(0, 40)) + "'";
        const auto outcome = judge(tally, id, "command line", o, p.named, p.mustRefuse,
                                   listing(c.path()) != before, true);
        tally.add("command line: " + p.app, outcome);
    });
    fs::remove_all(scratch);
    printTally(tally,
               "HostileInput.CommandLine: " + std::to_string(probes.size()) + " runs; outcomes:");
}

// Issue 23, defect 6: keys the run does not read were not checked at all (exit 0 on 77fe909).
// Now a run and its dry run refuse them with exit 2, naming the key, before any file is written.
TEST(HostileInput, KeysTheRunDoesNotReadAreChecked) {
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"shearFlowLiquid", {"run.maxStrain=nan"}},
        {"shearFlowLiquid", {"run.steadyTolerance=inf"}},
        {"shearFlowLiquid", {"run.steadyMinStrain=1e400"}},
        {"shearFlowLiquid", {"run.maxStrain=-inf"}},
        {"shearFlowLiquid", {"liquid.referenceTime=nan"}},
        {"shearFlowHeat", {"run.maxStrain=-5"}},
        {"shearFlowHeat", {"run.steadyTolerance=5"}},
        {"shearFlowLiquid", {"liquid.contactAngle=9"}},
        {"shearFlowLiquid", {"liquid.model=A", "liquid.fillingRate=nan"}},
    };
    for (const auto& [app, sets] : cases) {
        const std::string tutorial =
            app == "shearFlowLiquid" ? "shearFlowLiquid/modelC" : "shearFlowHeat/conduction";
        const std::string key = sets.back().substr(0, sets.back().find('='));
        for (const bool dryRun : {true, false}) {
            SCOPED_TRACE(app + " " + sets.back() + (dryRun ? " --dry-run" : ""));
            CaseCopy c(tutorial);
            std::string args = dryRun ? "--dry-run" : "";
            for (const auto& s : sets) args += " --set " + s;
            const auto before = c.snapshot();
            const auto r = pendular::test::runApplication(app, c.path(), args);
            EXPECT_EQ(r.status, 2) << r.output;
            EXPECT_NE(r.output.find("--set: " + key + " = "), std::string::npos) << r.output;
            EXPECT_EQ(c.snapshot(), before);
        }
    }
}

// Every key that the tutorials' cases make an application read (or mark as known) is in the key
// table, read with its kind and a range inside the table's: the applications check it
// (CaseDictionary::checkKeyTable, an internal error otherwise), so a dry run of every tutorial
// exits 0.
TEST(HostileInput, EveryTutorialReadsOnlyKeysOfTheTable) {
    const fs::path root = fs::path(PENDULAR_SOURCE_DIR) / "tutorials";
    std::vector<std::pair<std::string, std::string>> runs;  // application, tutorial
    for (const auto& appDir : fs::directory_iterator(root)) {
        // tutorials/lammps holds LAMMPS inputs for pendular-lammps (tests/tutorials runs them),
        // not the cases of one pendular application.
        if (!appDir.is_directory() || appDir.path().filename() == "lammps") continue;
        for (const auto& caseDir : fs::directory_iterator(appDir.path()))
            if (fs::exists(caseDir.path() / "system"))
                runs.emplace_back(
                    appDir.path().filename().string(),
                    appDir.path().filename().string() + "/" + caseDir.path().filename().string());
    }
    ASSERT_GE(runs.size(), 15u);
    std::sort(runs.begin(), runs.end());
    Tally tally;
    parallelFor(runs.size(), [&](std::size_t i, Workspace& ws) {
        const auto& [app, tutorial] = runs[i];
        CaseCopy c(tutorial);
        const auto o = runBounded({bin(app), "--case", c.path().string(), "--dry-run"}, ws.log);
        if (o.status != 0 || o.output.find("KeyTable") != std::string::npos)
            tally.fail(tutorial, "dry run: exit " + std::to_string(o.status) + ": " + o.output);
        tally.add("tutorials: " + app,
                  o.status == 0 ? "exit 0" : "exit " + std::to_string(o.status));
    });
    printTally(tally, "HostileInput.EveryTutorialReadsOnlyKeysOfTheTable: " +
                          std::to_string(runs.size()) + " dry runs; outcomes:");
}
