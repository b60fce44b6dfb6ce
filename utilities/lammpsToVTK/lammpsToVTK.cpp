// lammpsToVTK: ParaView snapshots of LAMMPS text dumps, with the fields of pendular's own VTK
// output (io::VtkWriter), for runs of pendular's LAMMPS styles (docs/lammps.md, "ParaView").
//
// Reads `dump custom` files (--dump, one or more, each with one or more snapshots) and,
// optionally, `dump local` files of the bridges (--bridges), and writes particles_<step>.vtp,
// bridges_<step>.vtp and the particles.pvd / bridges.pvd collections into --output (VTK). Each
// field is taken from the dump column(s) --map names, or from its default columns when the dump
// has them: id (id), position (x,y,z or xu,yu,zu), radius (radius), velocity (vx,vy,vz),
// angularVelocity (omegax,omegay,omegaz); with --fix ID, the liquid fix's per-atom columns
// liquid (f_ID[1]), liquidRelative (f_ID[2]), liquidWithBridges (f_ID[3]), bridges (f_ID[4]);
// temperature and contacts only through --map. A bridge is a row of the local dump with the
// two atom ids and V_b (--map bridgeA=...,bridgeB=...,bridgeVolume=...; defaults c_ID[1..3] of
// --bridge-compute ID), drawn from the atom of smaller id to its side of the other one
// (minimum image of the dump's box).
#include <algorithm>
#include <boost/program_options.hpp>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "io/Application.hpp"
#include "io/InputError.hpp"
#include "io/LammpsDump.hpp"
#include "io/VtkWriter.hpp"

namespace {

namespace po = boost::program_options;
using pendular::Vec3;
using pendular::io::InputError;
using pendular::io::LammpsDump;
using pendular::io::VtkWriter;

constexpr const char* appName = "lammpsToVTK";

// Field name -> its dump columns (1 for a scalar, 3 for a vector).
using ColumnMap = std::map<std::string, std::vector<std::string>>;

const std::map<std::string, int> fieldSizes = {
    {"id", 1},          {"position", 3},        {"radius", 1},
    {"velocity", 3},    {"angularVelocity", 3}, {"fluctuatingVelocity", 3},
    {"liquid", 1},      {"liquidRelative", 1},  {"liquidWithBridges", 1},
    {"temperature", 1}, {"contacts", 1},        {"bridges", 1},
    {"bridgeA", 1},     {"bridgeB", 1},         {"bridgeVolume", 1}};

std::vector<std::string> split(const std::string& text, char by) {
    std::vector<std::string> out;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, by);) out.push_back(item);
    return out;
}

ColumnMap parseMaps(const std::vector<std::string>& given) {
    ColumnMap maps;
    for (const auto& m : given) {
        const auto eq = m.find('=');
        if (eq == std::string::npos) throw InputError("--map '" + m + "': expected FIELD=COLUMNS");
        const std::string field = m.substr(0, eq);
        const auto size = fieldSizes.find(field);
        if (size == fieldSizes.end()) {
            std::string known;
            for (const auto& [name, n] : fieldSizes) known += " " + name;
            throw InputError("--map '" + m + "': unknown field '" + field + "' (known:" + known +
                             ")");
        }
        const auto columns = split(m.substr(eq + 1), ',');
        if (static_cast<int>(columns.size()) != size->second ||
            std::any_of(columns.begin(), columns.end(), [](const auto& c) { return c.empty(); })) {
            throw InputError("--map '" + m + "': field " + field + " takes " +
                             std::to_string(size->second) + " column name(s)");
        }
        maps[field] = columns;
    }
    return maps;
}

// The columns of a field in a snapshot: the mapped ones (which must be there), else the first
// default set the dump has, else none.
std::optional<std::vector<std::size_t>> columnsOf(
    const LammpsDump::Snapshot& s, const LammpsDump& dump, const ColumnMap& maps,
    const std::string& field, const std::vector<std::vector<std::string>>& defaults) {
    const auto find = [&](const std::vector<std::string>& names) {
        std::vector<std::size_t> found;
        for (const auto& n : names) {
            const auto c = s.column(n);
            if (!c) return std::optional<std::vector<std::size_t>>();
            found.push_back(*c);
        }
        return std::optional(found);
    };
    if (const auto m = maps.find(field); m != maps.end()) {
        auto found = find(m->second);
        if (!found) {
            throw InputError("LAMMPS dump " + dump.file().string() + ", step " +
                             std::to_string(s.step) + ": --map " + field + " names a column it " +
                             "does not have");
        }
        return found;
    }
    for (const auto& names : defaults) {
        if (auto found = find(names)) return found;
    }
    return std::nullopt;
}

struct Options {
    std::vector<std::string> dumps, bridges, maps;
    std::string output = "VTK", fix, bridgeCompute;
    double timestep = 0.0;
};

// The particle snapshot of one dump snapshot; returns the positions by id for the bridges.
std::map<std::int64_t, Vec3> writeParticles(VtkWriter& vtk, const LammpsDump& dump,
                                            const LammpsDump::Snapshot& s, const Options& o,
                                            const ColumnMap& maps, double time) {
    const auto need = [&](const std::string& field,
                          const std::vector<std::vector<std::string>>& defaults) {
        auto c = columnsOf(s, dump, maps, field, defaults);
        if (!c) {
            throw InputError("LAMMPS dump " + dump.file().string() + ", step " +
                             std::to_string(s.step) + ": no column for " + field +
                             " (dump it, or name it with --map " + field + "=...)");
        }
        return *c;
    };
    const auto fixColumn = [&](int k) {
        return std::vector<std::vector<std::string>>{
            {"f_" + o.fix + "[" + std::to_string(k) + "]"}};
    };
    const std::size_t n = s.rows();
    const auto idc = need("id", {{"id"}});
    const auto xc = need("position", {{"x", "y", "z"}, {"xu", "yu", "zu"}});
    const auto rc = need("radius", {{"radius"}});
    std::vector<std::int64_t> id(n);
    std::vector<Vec3> x(n);
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i) {
        id[i] = static_cast<std::int64_t>(s.at(i, idc[0]));
        x[i] = Vec3(s.at(i, xc[0]), s.at(i, xc[1]), s.at(i, xc[2]));
        r[i] = s.at(i, rc[0]);
    }
    VtkWriter::ParticleFields fields;
    fields.id = id;
    fields.position = x;
    fields.radius = r;
    // Optional fields: present in the snapshot if their columns are.
    std::map<std::string, std::vector<Vec3>> vectors;
    std::map<std::string, std::vector<double>> scalars;
    std::map<std::string, std::vector<int>> counts;
    // A field of one value per atom, made by make(row, columns) from its columns, or empty.
    const auto take = [&]<class T>(
                          std::map<std::string, std::vector<T>>& store, const std::string& field,
                          const std::vector<std::vector<std::string>>& defaults, auto make) {
        const auto c = columnsOf(s, dump, maps, field, defaults);
        if (!c) return std::span<const T>();
        auto& v = store[field];
        v.resize(n);
        for (std::size_t i = 0; i < n; ++i) v[i] = make(i, *c);
        return std::span<const T>(v);
    };
    const auto vector = [&](const std::string& field,
                            const std::vector<std::vector<std::string>>& defaults) {
        return take(vectors, field, defaults, [&](std::size_t i, const auto& c) {
            return Vec3(s.at(i, c[0]), s.at(i, c[1]), s.at(i, c[2]));
        });
    };
    const auto scalar = [&](const std::string& field,
                            const std::vector<std::vector<std::string>>& defaults) {
        return take(scalars, field, defaults,
                    [&](std::size_t i, const auto& c) { return s.at(i, c[0]); });
    };
    const auto count = [&](const std::string& field,
                           const std::vector<std::vector<std::string>>& defaults) {
        return take(counts, field, defaults,
                    [&](std::size_t i, const auto& c) { return static_cast<int>(s.at(i, c[0])); });
    };
    const bool fix = !o.fix.empty();
    fields.velocity = vector("velocity", {{"vx", "vy", "vz"}});
    fields.fluctuatingVelocity = vector("fluctuatingVelocity", {});
    fields.angularVelocity = vector("angularVelocity", {{"omegax", "omegay", "omegaz"}});
    fields.liquid = scalar("liquid", fix ? fixColumn(1) : std::vector<std::vector<std::string>>{});
    fields.liquidRelative =
        scalar("liquidRelative", fix ? fixColumn(2) : std::vector<std::vector<std::string>>{});
    fields.liquidWithBridges =
        scalar("liquidWithBridges", fix ? fixColumn(3) : std::vector<std::vector<std::string>>{});
    fields.temperature = scalar("temperature", {});
    fields.contacts = count("contacts", {});
    fields.bridges = count("bridges", fix ? fixColumn(4) : std::vector<std::vector<std::string>>{});
    vtk.writeParticles(static_cast<int>(s.step), time, fields);

    std::map<std::int64_t, Vec3> byId;
    for (std::size_t i = 0; i < n; ++i) byId[id[i]] = x[i];
    return byId;
}

void writeBridges(VtkWriter& vtk, const LammpsDump& dump, const LammpsDump::Snapshot& s,
                  const Options& o, const ColumnMap& maps, double time,
                  const std::map<std::int64_t, Vec3>& positions, const LammpsDump::Box& box) {
    const auto column = [&](const std::string& field, int k) {
        std::vector<std::vector<std::string>> defaults;
        if (!o.bridgeCompute.empty())
            defaults.push_back({"c_" + o.bridgeCompute + "[" + std::to_string(k) + "]"});
        const auto c = columnsOf(s, dump, maps, field, defaults);
        if (!c) {
            throw InputError("LAMMPS dump " + dump.file().string() + ", step " +
                             std::to_string(s.step) + ": no column for " + field +
                             " (--bridge-compute ID, or --map " + field + "=...)");
        }
        return (*c)[0];
    };
    const std::size_t ca = column("bridgeA", 1), cb = column("bridgeB", 2),
                      cv = column("bridgeVolume", 3);
    std::vector<VtkWriter::BridgeLine> lines;
    for (std::size_t row = 0; row < s.rows(); ++row) {
        auto a = static_cast<std::int64_t>(s.at(row, ca));
        auto b = static_cast<std::int64_t>(s.at(row, cb));
        const double volume = s.at(row, cv);
        if (!(volume > 0.0)) continue;  // as pendular draws them: bridges holding liquid
        if (b < a) std::swap(a, b);
        const auto pa = positions.find(a), pb = positions.find(b);
        if (pa == positions.end() || pb == positions.end()) {
            throw InputError("LAMMPS dump " + dump.file().string() + ", step " +
                             std::to_string(s.step) + ": bridge " + std::to_string(a) + "-" +
                             std::to_string(b) + " names an atom the atom dump does not have");
        }
        const Vec3 r = box.minimumImage(pa->second - pb->second);
        lines.push_back({a, b, pa->second, pa->second - r, volume});
    }
    vtk.writeBridges(static_cast<int>(s.step), time, std::move(lines));
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    po::options_description extra(appName);
    // clang-format off
    extra.add_options()
        ("dump", po::value(&o.dumps)->multitoken()->value_name("FILE..."),
         "LAMMPS `dump custom` text files (required)")
        ("bridges", po::value(&o.bridges)->multitoken()->value_name("FILE..."),
         "LAMMPS `dump local` text files of the bridges (optional)")
        ("fix", po::value(&o.fix)->value_name("ID"),
         "ID of the pendular/liquid fix whose per-atom columns f_ID[1..4] the dump has")
        ("bridge-compute", po::value(&o.bridgeCompute)->value_name("ID"),
         "ID of the local compute whose columns c_ID[1..3] the bridge dump has")
        ("map", po::value(&o.maps)->multitoken()->value_name("FIELD=COLUMNS"),
         "take FIELD from the named column(s), e.g. temperature=f_heat or velocity=vx,vy,vz")
        ("timestep", po::value(&o.timestep)->value_name("DT"),
         "time step [s]: time = step x DT when the dump has no ITEM: TIME (default: time = step)")
        ("output", po::value(&o.output)->value_name("DIR"), "output directory (default VTK)");
    // clang-format on
    return pendular::io::runApplication(
        argc, argv, appName,
        "Writes LAMMPS text dumps as ParaView .vtp files with .pvd collections, with the fields "
        "of pendular's own snapshots.",
        extra, [&](const pendular::io::CommandLineOptions&, const po::variables_map&) {
            if (o.dumps.empty()) throw InputError("--dump: at least one dump file is needed");
            if (!(o.timestep >= 0.0) || !std::isfinite(o.timestep))
                throw InputError("--timestep: must be a finite time step >= 0");
            const ColumnMap maps = parseMaps(o.maps);
            // The bridge snapshots by step (a local dump is small next to the atoms).
            std::map<std::int64_t, std::pair<std::size_t, LammpsDump::Snapshot>> bridgeSteps;
            std::vector<LammpsDump> bridgeDumps;
            for (const auto& f : o.bridges) {
                bridgeDumps.emplace_back(f);
                while (auto s = bridgeDumps.back().next()) {
                    const std::int64_t step = s->step;
                    bridgeSteps[step] = {bridgeDumps.size() - 1, std::move(*s)};
                }
            }
            VtkWriter vtk(o.output);
            std::size_t snapshots = 0, withBridges = 0;
            for (const auto& f : o.dumps) {
                LammpsDump dump(f);
                while (auto s = dump.next()) {
                    const double time =
                        s->time ? *s->time
                                : static_cast<double>(s->step) * (o.timestep > 0 ? o.timestep : 1);
                    const auto positions = writeParticles(vtk, dump, *s, o, maps, time);
                    const auto b = bridgeSteps.find(s->step);
                    if (!o.bridges.empty()) {
                        // A step without a bridge snapshot gets an empty one, so that both
                        // collections have the same steps.
                        if (b != bridgeSteps.end()) {
                            writeBridges(vtk, bridgeDumps[b->second.first], b->second.second, o,
                                         maps, time, positions, s->box);
                            ++withBridges;
                        } else {
                            vtk.writeBridges(static_cast<int>(s->step), time, {});
                        }
                    }
                    ++snapshots;
                }
            }
            std::cout << appName << ": " << snapshots << " snapshot(s)";
            if (!o.bridges.empty()) std::cout << ", " << withBridges << " with bridges";
            std::cout << " -> " << o.output << "/particles.pvd"
                      << (o.bridges.empty() ? "" : ", bridges.pvd") << "\n";
        });
}
