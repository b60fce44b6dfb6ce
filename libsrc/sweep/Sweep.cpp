// A parameter sweep (regimeMap): its points, their state, the schedule and the results table.
#include "sweep/Sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>

#include "io/AtomicFile.hpp"
#include "io/CaseDictionary.hpp"
#include "io/CaseLock.hpp"
#include "io/InputError.hpp"
#include "io/Interrupted.hpp"
#include "io/NumberText.hpp"
#include "io/TableWriter.hpp"
#include "run/SolverRegistry.hpp"
#include "run/StopRequest.hpp"
#include "sweep/PointEnd.hpp"

namespace pendular::sweep {

namespace {

std::string readText(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

bool isNumber(const std::string& s) {
    if (s.empty()) return false;
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size();
}

const char* stateText(Sweep::State s) {
    switch (s) {
        case Sweep::State::pending:
            return "pending";
        case Sweep::State::running:
            return "running";
        case Sweep::State::done:
            return "done";
        case Sweep::State::failed:
            return "failed";
    }
    return "pending";
}

// Summary entries that are not results (or are nested objects).
const std::set<std::string> notResults = {
    "application", "inputs", "defaultedInputs", "unusedInputs", "parameters", "liquid", "heat"};

}  // namespace

std::filesystem::path Sweep::statusFile(const std::filesystem::path& pointDir) {
    return pointDir / "sweepStatus.json";
}

Sweep::Sweep(const Options& options) : options_(options) {
    if (options_.dictFile.empty()) options_.dictFile = options_.caseDir / "system" / "sweepDict";
    dict_ = SweepDict::read(options_.dictFile);
    const std::string where = options_.dictFile.string();
    const run::SolverRegistry::Registration* reg = nullptr;
    try {
        reg = &run::SolverRegistry::find(dict_.solver);
    } catch (const io::InputError& e) {
        throw io::InputError(where + ": sweep.solver: " + e.what());
    }
    restartable_ = reg->restartable;
    const auto base = io::CaseDictionary::read(options_.caseDir);
    auto varied = [&](const std::string& key) {
        return std::any_of(dict_.values.begin(), dict_.values.end(),
                           [&](const auto& kv) { return kv.first == key; });
    };
    for (auto& sp : SweepPoint::grid(dict_)) {
        Point p;
        p.overrides = sp.overrides();
        if (restartable_ && dict_.steadyState && !varied("run.endStrain"))
            p.overrides.push_back("run.endStrain=auto");
        if (restartable_ && !base.contains("write.checkpointInterval") &&
            !varied("write.checkpointInterval"))
            p.overrides.push_back("write.checkpointInterval=1");
        p.point = std::move(sp);
        try {
            const auto d = io::CaseDictionary::read(options_.caseDir, p.overrides);
            p.estimatedSeconds = reg->entry(options_.caseDir, d, false, false).estimatedSeconds();
        } catch (const io::InputError& e) {
            throw io::InputError(where + ": point " + p.point.name + ": " + e.what());
        }
        readEarlierState(p);
        points_.push_back(std::move(p));
    }
    if (points_.empty()) throw io::InputError(where + ": every combination is excluded");
}

void Sweep::readEarlierState(Point& p) const {
    const auto dir = p.point.directory(options_.caseDir);
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) return;
    const bool hasOutputs = std::filesystem::exists(dir / "postProcessing", ec) ||
                            std::filesystem::exists(dir / "checkpoint", ec);
    for (const auto& [file, text] : SweepPoint::caseFiles(options_.caseDir, p.overrides)) {
        const auto path = dir / file;
        if (std::filesystem::exists(path, ec) && readText(path) != text && hasOutputs) {
            throw io::InputError(
                dir.string() + ": " + file +
                " differs from what this sweep would write (the base case or the point's values "
                "changed since it ran), so its results are not this sweep's; remove " +
                dir.string() + " to run it afresh, or restore the base case");
        }
    }
    p.hasCheckpoint = std::filesystem::exists(dir / "checkpoint" / "state.h5", ec);
    std::string s, message;  // what the status file says ("" if missing or unreadable)
    try {
        const auto j = nlohmann::json::parse(readText(statusFile(dir)));
        s = j.value("status", "");
        message = j.value("message", "");
    } catch (const nlohmann::json::exception&) {
        // missing, or being written when the sweep was killed: the outputs decide
    }
    p.wasRunning = s == "running";
    // The point's own outputs know whether its run finished (PointEnd).
    const auto end =
        restartable_ && p.hasCheckpoint ? PointEnd::of(dir) : PointEnd::State::unfinished;
    if (end == PointEnd::State::finished) {
        p.state = State::done;
        p.rewriteStatus = s != "done" || !message.empty();
        return;
    }
    p.fromStart = end == PointEnd::State::summaryLost;
    if (s == "done" && !p.fromStart &&
        std::filesystem::exists(dir / "postProcessing" / "summary.json", ec)) {
        p.state = State::done;
    } else if (s == "failed") {
        p.state = State::failed;
        p.message = message;
    }
}

std::size_t Sweep::pointsToRun() const {
    return static_cast<std::size_t>(
        std::count_if(points_.begin(), points_.end(), [&](const Point& p) {
            return p.state == State::pending || (p.state == State::failed && options_.retryFailed);
        }));
}

void Sweep::describe(std::ostream& out, const std::optional<std::string>& holder) const {
    // A point runs now if the running sweep says so, or if its own case is locked.
    std::vector<State> states;
    for (const auto& p : points_) {
        const bool runs =
            p.state == State::pending &&
            ((holder && p.wasRunning) || io::CaseLock::holder(p.point.directory(options_.caseDir)));
        states.push_back(runs ? State::running : p.state);
    }
    auto toRun = [&](State s) {
        return s == State::pending || (s == State::failed && options_.retryFailed);
    };
    double total = 0.0;
    out << "regimeMap --dry-run: " << points_.size() << " points of " << dict_.solver << " ("
        << std::count_if(states.begin(), states.end(), toRun) << " to run)";
    if (holder) out << "; the sweep is running now: its case is in use by " << *holder;
    out << "; nothing was written.\n";
    std::size_t width = 8;
    for (const auto& p : points_) width = std::max(width, p.point.name.size() + 2);
    for (std::size_t k = 0; k < points_.size(); ++k) {
        const auto& p = points_[k];
        out << "  " << std::left << std::setw(static_cast<int>(width)) << p.point.name
            << std::setw(9) << stateText(states[k]) << "estimated "
            << io::durationText(p.estimatedSeconds)
            << (p.fromStart && toRun(states[k]) ? " (its summary is lost: reruns from the start)"
                                                : "")
            << '\n';
        if (toRun(states[k])) total += p.estimatedSeconds;
    }
    out << "  total estimated " << io::durationText(total) << " on one slot\n";
    if (holder) out << "note: a run of the sweep now would stop (the case is in use)\n";
}

void Sweep::writePointCase(const Point& p) const {
    const auto dir = p.point.directory(options_.caseDir);
    for (const auto& [file, text] : SweepPoint::caseFiles(options_.caseDir, p.overrides)) {
        const auto path = dir / file;
        std::error_code ec;
        if (std::filesystem::exists(path, ec) && readText(path) == text) continue;
        io::AtomicFile::write(path, text);
    }
}

void Sweep::writeStatus(const Point& p) const {
    const nlohmann::json j = {
        {"status", stateText(p.state)}, {"message", p.message}, {"values", p.point.overrides()}};
    io::AtomicFile::write(statusFile(p.point.directory(options_.caseDir)), j.dump(2) + "\n");
}

void Sweep::progress(std::ostream& out, double elapsed, double speedRatio, int slots) const {
    std::size_t done = 0, running = 0, failed = 0, pending = 0;
    double remaining = 0.0;
    for (const auto& p : points_) {
        switch (p.state) {
            case State::done:
                ++done;
                break;
            case State::failed:
                ++failed;
                break;
            case State::running:
                ++running;
                remaining += std::max(0.0, p.estimatedSeconds * speedRatio - p.wallTime);
                break;
            case State::pending:
                ++pending;
                remaining += p.estimatedSeconds * speedRatio;
                break;
        }
    }
    out << "regimeMap: " << done << "/" << points_.size() << " done, " << running << " running, "
        << failed << " failed, " << pending << " pending; " << io::durationText(elapsed)
        << " elapsed, ETA " << io::durationText(remaining / std::max(slots, 1)) << " (estimates x "
        << std::setprecision(3) << speedRatio << " from the points done)" << std::endl;
}

int Sweep::run(WorkerPool& pool, std::ostream& out) {
    run::StopRequest::install();
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < points_.size(); ++k) {
        auto& p = points_[k];
        if (p.state == State::failed && options_.retryFailed) p.state = State::pending;
        if (p.state == State::pending) order.push_back(k);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return points_[a].estimatedSeconds > points_[b].estimatedSeconds;
    });
    out << "regimeMap: " << points_.size() << " points of " << dict_.solver << ", " << order.size()
        << " to run on " << pool.describe() << ", largest estimated cost first" << std::endl;

    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    std::map<std::size_t, double> startedAt;
    double estimatedDone = 0.0, actualDone = 0.0;
    auto ratio = [&] { return estimatedDone > 0.0 ? actualDone / estimatedDone : 1.0; };
    std::size_t next = 0;
    bool stopping = false;
    int stopSignal = 0;
    double lastProgress = -1e300;
    bool report = false;
    // The finished points whose status file did not say so (PointEnd).
    for (const auto& p : points_)
        if (p.rewriteStatus) writeStatus(p);
    writeTable();
    while (true) {
        bool started = false;
        while (!stopping && next < order.size() && pool.idle() > 0) {
            const std::size_t k = order[next++];
            auto& p = points_[k];
            writePointCase(p);
            const auto dir = p.point.directory(options_.caseDir);
            const bool restart = restartable_ && !p.fromStart &&
                                 std::filesystem::exists(dir / "checkpoint" / "state.h5");
            p.state = State::running;
            p.message.clear();
            writeStatus(p);
            startedAt[k] = elapsed();
            pool.start({k, dict_.solver, dir, restart});
            p.fromStart = false;  // its run writes a new checkpoint from the start on
            started = true;
        }
        if (started) writeTable();  // shows the points running, with any number of slots
        const bool anyRunning = std::any_of(points_.begin(), points_.end(), [](const Point& p) {
            return p.state == State::running;
        });
        if (!anyRunning && (stopping || next >= order.size())) break;
        const double now = elapsed();
        for (auto& [k, t] : startedAt) points_[k].wallTime = now - t;
        // After a point ends (the freed slots refilled above), and at the interval.
        if (report || now - lastProgress >= options_.progressInterval) {
            report = false;
            progress(out, now, ratio(), pool.slots());
            lastProgress = now;
        }
        const auto c = pool.wait(std::min(1.0, options_.progressInterval));
        if (run::StopRequest::requested() && !stopping) {
            stopping = true;
            stopSignal = run::StopRequest::signal();
            out << "regimeMap: signal " << stopSignal
                << ": the running points write checkpoints and stop; no new point starts"
                << std::endl;
            pool.interrupt(stopSignal);
        }
        if (!c) continue;
        auto& p = points_[c->task];
        startedAt.erase(c->task);
        p.wallTime = c->outcome.wallTime;
        p.message = c->outcome.message;
        switch (c->outcome.status) {
            case PointOutcome::Status::done:
                p.state = State::done;
                estimatedDone += p.estimatedSeconds;
                actualDone += c->outcome.wallTime;
                break;
            case PointOutcome::Status::failed:
                p.state = State::failed;
                break;
            case PointOutcome::Status::interrupted:
                p.state = State::pending;
                break;
        }
        writeStatus(p);
        writeTable();
        out << "regimeMap: " << p.point.name << " " << PointOutcome::text(c->outcome.status)
            << " after " << io::durationText(c->outcome.wallTime)
            << (p.message.empty() ? "" : ": " + p.message) << std::endl;
        report = true;
    }
    writeTable();
    if (stopping) {
        throw io::Interrupted("stopped by signal " + std::to_string(stopSignal) +
                                  "; rerun regimeMap to continue the sweep",
                              stopSignal);
    }
    return static_cast<int>(std::count_if(points_.begin(), points_.end(),
                                          [](const Point& p) { return p.state == State::failed; }));
}

namespace {

/// A polydisperse point's per-class results (summary.json's sizeClasses) as columns: the
/// numbers of class k as `sizeClass<k>.<key>` (e.g. sizeClass0.Zc, sizeClass0.filmOverH0) and
/// those of the pairing of classes a <= b as `sizeClassPairing<a>-<b>.<key>` (e.g. the share
/// of the conductive flux, sizeClassPairing0-1.qcondShare), so that a sweep over the size
/// distribution tabulates the segregation of its liquid.
void flattenSizeClasses(nlohmann::json& summary) {
    if (!summary.contains("sizeClasses") || !summary["sizeClasses"].is_object()) return;
    const nlohmann::json block = summary["sizeClasses"];
    if (block.contains("classes") && block["classes"].is_array()) {
        const auto& classes = block["classes"];
        for (std::size_t c = 0; c < classes.size(); ++c)
            for (const auto& [key, v] : classes[c].items())
                if (v.is_number()) summary["sizeClass" + std::to_string(c) + "." + key] = v;
    }
    if (block.contains("pairings") && block["pairings"].is_array()) {
        for (const auto& pairing : block["pairings"]) {
            if (!pairing.contains("classes") || !pairing["classes"].is_array() ||
                pairing["classes"].size() != 2 || !pairing["classes"][0].is_number_integer() ||
                !pairing["classes"][1].is_number_integer())
                continue;
            const std::string head = "sizeClassPairing" +
                                     std::to_string(pairing["classes"][0].get<long>()) + "-" +
                                     std::to_string(pairing["classes"][1].get<long>()) + ".";
            for (const auto& [key, v] : pairing.items())
                if (v.is_number()) summary[head + key] = v;
        }
    }
}

}  // namespace

void Sweep::writeTable() const {
    // The summaries of the points that are done, and the union of their result keys.
    std::vector<nlohmann::json> summaries(points_.size());
    std::vector<std::pair<std::string, io::TableWriter::Kind>> results;
    std::set<std::string> seen;
    for (std::size_t k = 0; k < points_.size(); ++k) {
        if (points_[k].state != State::done) continue;
        try {
            summaries[k] = nlohmann::json::parse(readText(
                points_[k].point.directory(options_.caseDir) / "postProcessing" / "summary.json"));
            // The blocks of results (not of inputs) a summary may nest: their numbers become
            // columns `block.key` (e.g. bridgeForces.cohesionOverInertia).
            for (const char* block : {"bridgeForces"}) {
                if (!summaries[k].contains(block) || !summaries[k][block].is_object()) continue;
                const nlohmann::json nested = summaries[k][block];
                for (const auto& [key, v] : nested.items())
                    if (v.is_primitive()) summaries[k][std::string(block) + "." + key] = v;
            }
            flattenSizeClasses(summaries[k]);
        } catch (const nlohmann::json::exception&) {
            continue;
        }
        for (const auto& [key, v] : summaries[k].items()) {
            if (notResults.count(key) || seen.count(key)) continue;
            if (v.is_number())
                results.emplace_back(key, io::TableWriter::Kind::number);
            else if (v.is_string())
                results.emplace_back(key, io::TableWriter::Kind::text);
            else if (v.is_boolean())
                results.emplace_back(key, io::TableWriter::Kind::number);
            else
                continue;
            seen.insert(key);
        }
    }
    std::sort(results.begin(), results.end());

    using Kind = io::TableWriter::Kind;
    std::vector<io::TableWriter::Column> columns = {{"point", Kind::text}};
    std::vector<bool> numericValue;
    for (const auto& [key, list] : dict_.values) {
        const bool numeric = std::all_of(list.begin(), list.end(), isNumber);
        numericValue.push_back(numeric);
        columns.push_back({key, numeric ? Kind::number : Kind::text});
    }
    for (const char* c : {"status", "message", "steadyState"}) columns.push_back({c, Kind::text});
    for (const char* c : {"strain", "wallTime", "particleSteps"})
        columns.push_back({c, Kind::number});
    std::vector<std::pair<std::string, Kind>> extra;
    for (const auto& r : results)
        if (r.first != "wallTime" && r.first != "particleSteps") extra.push_back(r);
    for (const auto& [key, kind] : extra) columns.push_back({key, kind});

    io::TableWriter table(columns);
    const double nan = std::nan("");
    for (std::size_t k = 0; k < points_.size(); ++k) {
        const auto& p = points_[k];
        const auto& s = summaries[k];
        std::vector<io::TableWriter::Cell> row = {p.point.name};
        for (std::size_t v = 0; v < p.point.values.size(); ++v) {
            const auto& text = p.point.values[v].second;
            if (numericValue[v])
                row.emplace_back(std::strtod(text.c_str(), nullptr));
            else
                row.emplace_back(text);
        }
        row.emplace_back(std::string(stateText(p.state)));
        row.emplace_back(p.message);
        const bool done = s.is_object();
        row.emplace_back(done ? s.value("endCriterion", std::string("fixed")) : std::string());
        auto number = [&](const char* key) {
            return done && s.contains(key) && s[key].is_number() ? s[key].get<double>() : nan;
        };
        row.emplace_back(number("endStrain"));
        row.emplace_back(done ? number("wallTime")
                              : (p.state == State::running ? p.wallTime : nan));
        row.emplace_back(number("particleSteps"));
        for (const auto& [key, kind] : extra) {
            if (kind == Kind::text) {
                row.emplace_back(done && s.contains(key) && s[key].is_string()
                                     ? s[key].get<std::string>()
                                     : std::string());
            } else if (done && s.contains(key) && s[key].is_boolean()) {
                row.emplace_back(s[key].get<bool>() ? 1.0 : 0.0);
            } else {
                row.emplace_back(number(key.c_str()));
            }
        }
        table.addRow(std::move(row));
    }
    table.writeCsv(tablePath(".csv"));
    table.writeH5(tablePath(".h5"));
}

std::filesystem::path Sweep::tablePath(const std::string& extension) const {
    // system/sweepDict -> sweep.csv; system/sweepDict.full -> sweep.full.csv; other ->
    // sweep.<name>.csv
    const std::string name = options_.dictFile.filename().string();
    std::string stem = "sweep";
    if (name.rfind("sweepDict.", 0) == 0)
        stem += name.substr(9);
    else if (name != "sweepDict")
        stem += "." + name;
    return options_.caseDir / "postProcessing" / (stem + extension);
}

}  // namespace pendular::sweep
