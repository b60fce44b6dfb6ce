// Snapshots of LAMMPS text dumps (dump custom / dump local), read for conversion to ParaView.
#include "io/LammpsDump.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/InputError.hpp"
#include "io/NumberText.hpp"

namespace pendular::io {

namespace {

std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

bool startsWith(const std::string& s, const std::string& prefix) {
    return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

Vec3 LammpsDump::Box::minimumImage(Vec3 d) const {
    const Vec3 l = hi - lo;
    // Largest tilt first, as for a triclinic cell: z shifts x and y, y shifts x.
    if (periodic[2] && l.z() > 0.0) {
        const double k = std::round(d.z() / l.z());
        d -= k * Vec3(xz, yz, l.z());
    }
    if (periodic[1] && l.y() > 0.0) {
        const double k = std::round(d.y() / l.y());
        d -= k * Vec3(xy, l.y(), 0.0);
    }
    if (periodic[0] && l.x() > 0.0) d.x() -= std::round(d.x() / l.x()) * l.x();
    return d;
}

std::optional<std::size_t> LammpsDump::Snapshot::column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) return std::nullopt;
    return static_cast<std::size_t>(it - columns.begin());
}

LammpsDump::LammpsDump(std::filesystem::path file) : file_(std::move(file)) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file_, ec)) {
        throw InputError(
            "LAMMPS dump " + file_.string() +
            (std::filesystem::exists(file_, ec) ? ": not a regular file" : ": no such file"));
    }
    auto in = std::make_unique<std::ifstream>(file_);
    if (!*in) throw InputError("LAMMPS dump " + file_.string() + ": cannot be opened");
    in_ = std::move(in);
}

void LammpsDump::fail(const std::string& what) const {
    throw InputError("LAMMPS dump " + file_.string() + ", line " + std::to_string(line_) + ": " +
                     what);
}

bool LammpsDump::readLine(std::string& line) {
    if (!pending_.empty()) {
        line = std::move(pending_);
        pending_.clear();
        return true;
    }
    if (!std::getline(*in_, line)) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
}

std::optional<LammpsDump::Snapshot> LammpsDump::next() {
    Snapshot s;
    std::string line;
    bool haveStep = false, haveCount = false;
    std::size_t count = 0;
    const auto number = [&](const std::string& text, const char* what) {
        const auto v = numberOf(text);
        if (!v) fail(std::string(what) + " '" + text + "' is not a finite number");
        return *v;
    };
    const auto valueLine = [&](const char* what) {
        std::string value;
        if (!readLine(value)) fail(std::string("the file ends inside ITEM: ") + what);
        return value;
    };
    while (true) {
        if (!readLine(line)) {
            if (!haveStep && !haveCount) return std::nullopt;
            fail("the file ends before the ATOMS or ENTRIES section");
        }
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        if (!startsWith(line, "ITEM: ")) fail("expected an ITEM: line, found '" + line + "'");
        const std::string item = line.substr(6);
        if (startsWith(item, "TIMESTEP")) {
            const double step = number(valueLine("TIMESTEP"), "the time step");
            if (step != std::floor(step)) fail("the time step is not an integer");
            s.step = static_cast<std::int64_t>(step);
            haveStep = true;
        } else if (startsWith(item, "TIME")) {
            s.time = number(valueLine("TIME"), "the time");
        } else if (startsWith(item, "NUMBER OF")) {
            const double n = number(valueLine("NUMBER OF"), "the count");
            if (n < 0 || n != std::floor(n) || n > 1e10) fail("the count is not a count");
            count = static_cast<std::size_t>(n);
            haveCount = true;
        } else if (startsWith(item, "BOX BOUNDS")) {
            const auto flags = words(item.substr(10));
            const bool triclinic = !flags.empty() && flags[0] == "xy";
            const std::size_t first = triclinic ? 3 : 0;
            for (int d = 0; d < 3; ++d) {
                const std::size_t k = first + static_cast<std::size_t>(d);
                s.box.periodic[d] = k < flags.size() && flags[k] == "pp";
            }
            double tilt[3] = {0.0, 0.0, 0.0};
            double bound[3][2];
            for (int d = 0; d < 3; ++d) {
                const auto w = words(valueLine("BOX BOUNDS"));
                if (w.size() < (triclinic ? 3u : 2u)) fail("a BOX BOUNDS line needs its bounds");
                bound[d][0] = number(w[0], "a box bound");
                bound[d][1] = number(w[1], "a box bound");
                if (triclinic) tilt[d] = number(w[2], "a tilt");
            }
            s.box.xy = tilt[0];
            s.box.xz = tilt[1];
            s.box.yz = tilt[2];
            // A triclinic dump gives the bounding box: the cell is narrower by the tilts.
            const double xyz = tilt[0] + tilt[1];
            s.box.lo = Vec3(bound[0][0] - std::min({0.0, tilt[0], tilt[1], xyz}),
                            bound[1][0] - std::min(0.0, tilt[2]), bound[2][0]);
            s.box.hi = Vec3(bound[0][1] - std::max({0.0, tilt[0], tilt[1], xyz}),
                            bound[1][1] - std::max(0.0, tilt[2]), bound[2][1]);
        } else if (startsWith(item, "ATOMS") || startsWith(item, "ENTRIES")) {
            if (!haveStep) fail("ITEM: " + item + " before ITEM: TIMESTEP");
            if (!haveCount) fail("ITEM: " + item + " before its ITEM: NUMBER OF");
            s.columns = words(item.substr(startsWith(item, "ATOMS") ? 5 : 7));
            if (s.columns.empty()) fail("ITEM: " + item + " names no column");
            const std::size_t nc = s.columns.size();
            s.values.reserve(count * nc);
            for (std::size_t r = 0; r < count; ++r) {
                const std::string row = valueLine("ATOMS");
                const auto w = words(row);
                if (w.size() != nc) {
                    fail("a row has " + std::to_string(w.size()) + " values for " +
                         std::to_string(nc) + " columns");
                }
                for (const auto& v : w) {
                    const auto x = numberOf(v);
                    // LAMMPS writes non-finite values as text ("nan", "inf"): kept as they are.
                    s.values.push_back(x ? *x : std::strtod(v.c_str(), nullptr));
                }
            }
            return s;
        } else {
            fail("unknown section 'ITEM: " + item + "'");
        }
    }
}

}  // namespace pendular::io
