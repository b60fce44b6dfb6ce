// benchmarkShear: particle-steps per second of named shear cases (not a test; timings are noisy).
//
// Prints one line per case:
//   <case> <N> <steps> <seconds> <particle-steps/s> <peak-RSS-bytes> <peak-RSS-bytes/N>
// measured after a warm-up. All cases: gamma* = 1e-2, e_n = 0.9, mu = 0.1, k_t = k_n,
// dt = t_c/50, skin 0.2 d_p (--skin), inner skin 0.03 d_p (--inner-skin). Peak RSS is that of
// the process while the case ran (packing included): it is reset before each case where Linux
// allows (/proc/self/clear_refs).
//
// With --threads >= 2 it also prints to stderr, per case, the round trip of a cache line between
// OpenMP threads 0 and 1 before and after the case: on a virtual machine the vCPUs may sit on
// near or far cores, which decides the 2-thread figures.
//
// Cases (see --help): dry-phi0.50, dry-phi0.64 (H/d_p = 15); liquid models C and B2 at the same
// phi with Gamma = 1e-2, eps = 1e-3, the transfer pass run every step as the shearFlowLiquid
// solver does (run::LiquidTransport: beforeStep, step, afterStep with wet/dry layers and the
// liquid books); C-phi0.50-eps1e-3-willett, the same with Willett's capillary force
// (sigma_l = 6e-6 N/m: F_cap/(rho_p d_p^4 gamma^2) = 0.19 at gamma* = 1e-2); dry-phi0.64-hertz, the
// dense case with contact.model = hertzMindlin (Y* of the same largest overlap at gamma d_p);
// scaling cases dry-phi0.60-N1e3 ... N1e6 with H/d_p chosen for that N.
// --set liquid.key=value (repeatable) changes the liquid cases' transfer keys, e.g.
// --set liquid.bridgeLifetime=filmContact to time the bridge rules of B2 and C.
//
// With --lammps DIR each case's state after the warm-up is also written as a LAMMPS data file
// DIR/<case>.data with the matching parameters in DIR/<case>.vars, so that
// utilities/benchmarkShear/lammpsShear.in runs the same particles with LAMMPS
// (docs/performance.md "Against LAMMPS").
#include <omp.h>
#include <sys/resource.h>

#include <atomic>
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/Range.hpp"
#include "core/Version.hpp"
#include "io/Application.hpp"
#include "io/CaseDictionary.hpp"
#include "io/CommandLine.hpp"
#include "io/InputError.hpp"
#include "run/LiquidTransport.hpp"
#include "run/ParticleParameters.hpp"
#include "run/ShearSetup.hpp"

namespace {

struct BenchCase {
    std::string name;
    double volumeFraction;
    double boxLength;                             ///< H/d_p
    std::string liquid;                           ///< liquid.model, empty: dry
    long steps;                                   ///< default timed steps
    std::string contact = "linearSpringDashpot";  ///< contact.model
    std::vector<std::string> extra = {};          ///< further --set of the case
};

/// H/d_p that holds about n spheres at phi (N = phi H^3 / (pi/6)).
double boxFor(double n, double phi) { return std::cbrt(n * std::numbers::pi / (6.0 * phi)); }

const std::vector<BenchCase>& cases() {
    static const std::vector<BenchCase> table = {
        {"dry-phi0.50", 0.50, 15.0, "", 4000},
        {"dry-phi0.64", 0.64, 15.0, "", 4000},
        {"dry-phi0.64-hertz", 0.64, 15.0, "", 4000, "hertzMindlin"},
        {"C-phi0.50-eps1e-3", 0.50, 15.0, "C", 4000},
        {"C-phi0.64-eps1e-3", 0.64, 15.0, "C", 4000},
        {"C-phi0.50-eps1e-3-willett",
         0.50,
         15.0,
         "C",
         4000,
         "linearSpringDashpot",
         {"liquid.bridgeForce=willett", "liquid.surfaceTension=6e-6"}},
        {"B2-phi0.50-eps1e-3", 0.50, 15.0, "B2", 4000},
        {"B2-phi0.64-eps1e-3", 0.64, 15.0, "B2", 4000},
        {"dry-phi0.60-N1e3", 0.60, boxFor(1e3, 0.60), "", 16000},
        {"dry-phi0.60-N1e4", 0.60, boxFor(1e4, 0.60), "", 1600},
        {"dry-phi0.60-N1e5", 0.60, boxFor(1e5, 0.60), "", 400},
        {"dry-phi0.60-N1e6", 0.60, boxFor(1e6, 0.60), "", 40},
    };
    return table;
}

const BenchCase* findCase(const std::string& name) {
    for (const auto& c : cases())
        if (c.name == name) return &c;
    return nullptr;
}

long peakRssBytes() {
    // VmHWM honours a reset through clear_refs; ru_maxrss does not.
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6)) * 1024L;
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss * 1024L;
}

void resetPeakRss() {
    std::ofstream clear("/proc/self/clear_refs");
    if (clear) clear << "5";
}

/// Mean time [ns] for OpenMP threads 0 and 1 to hand a cache line to each other and back
/// (ping-pong on one atomic), or a negative value if 100 ms did not suffice (e.g. both threads
/// on one CPU). The first trips, which include waking the threads, are not timed. On a virtual
/// machine this moves by 5× when the hypervisor places the vCPUs on near or far cores, and the
/// 2-thread figures with it (docs/performance.md, "Threads (OpenMP)").
double threadRoundTripNs() {
    constexpr int untimed = 1000, trips = 5000;
    alignas(64) std::atomic<int> flag{0};
    std::atomic<bool> late{false};
    double ns = -1.0;
    const auto start = std::chrono::steady_clock::now();
    auto waitFor = [&](int value) {
        for (unsigned spins = 1; flag.load(std::memory_order_acquire) != value; ++spins) {
            if (late.load(std::memory_order_relaxed)) return false;
            if (spins % 4096 == 0 &&
                std::chrono::steady_clock::now() - start > std::chrono::milliseconds(100)) {
                late.store(true, std::memory_order_relaxed);
                return false;
            }
        }
        return true;
    };
#pragma omp parallel num_threads(2)
    if (omp_get_num_threads() == 2) {
        if (omp_get_thread_num() == 0) {
            auto timed = start;
            int t = 0;
            for (; t < untimed + trips; ++t) {
                if (t == untimed) timed = std::chrono::steady_clock::now();
                flag.store(2 * t + 1, std::memory_order_release);
                if (!waitFor(2 * t + 2)) break;
            }
            if (t == untimed + trips)
                ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() -
                                                              timed)
                         .count() /
                     trips;
        } else {
            for (int t = 0; t < untimed + trips && waitFor(2 * t + 1); ++t)
                flag.store(2 * t + 2, std::memory_order_release);
        }
    }
    return ns;
}

/// "72 ns", or "not measured" (see threadRoundTripNs).
std::string roundTripText(double ns) {
    if (!(ns > 0.0)) return "not measured";
    std::ostringstream os;
    os << std::lround(ns) << " ns";
    return os.str();
}

/// The dry state of a case as a LAMMPS data file (atom_style sphere, triclinic box whose tilt
/// is the Lees–Edwards offset in [−H/2, H/2), lab-frame velocities) and the pair coefficients
/// of gran/hooke/history with the same contact law (γ_n = η_n/m_eff; k_t, γ_t by the stiffness
/// ratio) as LAMMPS variables, for the comparison in docs/performance.md.
void writeLammps(const std::filesystem::path& dir, const std::string& name,
                 const pendular::solver::DemSolver& dem,
                 const pendular::run::ParticleParameters& params, double skin, long steps) {
    const auto& p = dem.particles();
    const auto& box = dem.box();
    const double h = box.length();
    double tilt = box.offset();
    if (tilt >= 0.5 * h) tilt -= h;
    std::ofstream data(dir / (name + ".data"));
    data << std::setprecision(17);
    data << "pendular benchmarkShear " << name << " after the warm-up\n\n"
         << p.size() << " atoms\n1 atom types\n\n"
         << "0 " << h << " xlo xhi\n0 " << h << " ylo yhi\n0 " << h << " zlo zhi\n"
         << tilt << " 0 0 xy xz yz\n\nAtoms # sphere\n\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto& x = p.position()[i];
        data << i + 1 << " 1 " << 2.0 * p.radius()[i] << " " << p.density()[i] << " " << x.x()
             << " " << x.y() << " " << x.z() << "\n";
    }
    data << "\nVelocities\n\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto& v = p.velocity()[i];
        const auto& w = p.angularVelocity()[i];
        data << i + 1 << " " << v.x() << " " << v.y() << " " << v.z() << " " << w.x() << " "
             << w.y() << " " << w.z() << "\n";
    }
    if (!data) throw std::runtime_error("cannot write " + (dir / (name + ".data")).string());
    const double gn = params.etan / params.effectiveMass();
    std::ofstream vars(dir / (name + ".vars"));
    vars << std::setprecision(17) << "variable data string " << name << ".data\n"
         << "variable kn equal " << params.kn << "\n"
         << "variable kt equal " << params.stiffnessRatio * params.kn << "\n"
         << "variable gn equal " << gn << "\n"
         << "variable gt equal " << params.stiffnessRatio * gn << "\n"
         << "variable mu equal " << params.friction << "\n"
         << "variable dt equal " << params.timeStep << "\n"
         << "variable shear equal " << params.shearRate << "\n"
         << "variable skin equal " << skin * params.diameter << "\n"
         << "variable steps equal " << steps << "\n";
    if (!vars) throw std::runtime_error("cannot write " + (dir / (name + ".vars")).string());
}

}  // namespace

int main(int argc, char** argv) {
    namespace po = boost::program_options;
    using namespace pendular;
    po::options_description desc(
        "benchmarkShear: particle-steps per second of named shear cases\nOptions");
    std::string list =
        "dry-phi0.50,dry-phi0.64,dry-phi0.64-hertz,C-phi0.50-eps1e-3,C-phi0.64-eps1e-3,"
        "C-phi0.50-eps1e-3-willett,"
        "B2-phi0.50-eps1e-3,B2-phi0.64-eps1e-3,dry-phi0.60-N1e3,dry-phi0.60-N1e4,dry-phi0.60-N1e5";
    int threads = 1;
    double skin = 0.2;
    double innerSkin = run::ShearSetup::defaultInnerSkin;
    bool parts = false;
    std::string lammpsDir;
    std::vector<std::string> liquidSets;
    desc.add_options()("help", "print this help")("version", "print the version and exit")(
        "cases", po::value(&list)->default_value(list), "comma-separated case names")(
        "threads", po::value(&threads)->default_value(1), "OpenMP threads (>= 1)")(
        "steps", po::value<long>(), "timed steps per case (>= 1; default: the case's own)")(
        "warmup", po::value<long>(),
        "untimed steps before timing (>= 0; default: a quarter of the timed steps)")(
        "skin", po::value(&skin)->default_value(skin), "Verlet skin [d_p] (> 0)")(
        "inner-skin", po::value(&innerSkin)->default_value(innerSkin),
        "skin of the pairs screened every step [d_p] (run.innerSkin; 0 <= value < --skin; 0: all "
        "listed pairs)")(
        "parts", po::bool_switch(&parts),
        "also print to stderr where the timed steps went (motion, list builds, pair loop, "
        "liquid) and the number of list builds")(
        "set", po::value(&liquidSets)->composing(),
        "liquid.key=value for the liquid cases (repeatable; e.g. "
        "liquid.bridgeLifetime=filmContact, liquid.mobileSharing=sharedAmongBridges)")(
        "lammps", po::value(&lammpsDir),
        "also write each dry case's state after the warm-up as DIR/<case>.data and .vars for "
        "utilities/benchmarkShear/lammpsShear.in");
    // Errors as the applications report them (io::runGuarded): 2 for bad input, 1 otherwise.
    return io::runGuarded("benchmarkShear", [&] {
        po::variables_map vm;
        // Strict, as the applications: no abbreviated options, a stray word named.
        io::CommandLine::store(argc, argv, "benchmarkShear", desc, vm);
        if (vm.count("help")) {
            std::cout << desc << "\nCases (default timed steps):\n";
            for (const auto& c : cases()) std::cout << "  " << c.name << " (" << c.steps << ")\n";
            std::cout << "Output: <case> <N> <steps> <seconds> <particle-steps/s> <peak-RSS-bytes> "
                         "<peak-RSS-bytes/N>\n";
            return 0;
        }
        if (vm.count("version")) {
            std::cout << "benchmarkShear (pendular " << pendular::version << ")\n";
            return 0;
        }
        // Every number is checked before any case runs, in the applications' words.
        const auto check = [](const char* option, double value, const core::Range& range) {
            if (!range.contains(value)) {
                std::ostringstream text;
                text << option << " " << value << " is out of range (allowed: " << range.describe()
                     << ")";
                throw io::InputError(text.str());
            }
        };
        check("--threads", threads, core::Range::atLeast(1));
        const long steps = vm.count("steps") ? vm["steps"].as<long>() : 0;
        if (vm.count("steps")) {
            check("--steps", static_cast<double>(steps), core::Range::atLeast(1));
        }
        const long warmup = vm.count("warmup") ? vm["warmup"].as<long>() : -1;
        if (vm.count("warmup")) {
            check("--warmup", static_cast<double>(warmup), core::Range::nonNegative());
        }
        check("--skin", skin, core::Range::positive());
        check("--inner-skin", innerSkin, core::Range::rightOpen(0.0, skin));
        for (const auto& set : liquidSets)
            if (set.rfind("liquid.", 0) != 0 || set.find('=') == std::string::npos)
                throw io::InputError("--set " + set + ": only liquid.key=value is allowed");
        std::vector<const BenchCase*> chosen;
        std::stringstream ss(list);
        for (std::string s; std::getline(ss, s, ',');) {
            const BenchCase* c = findCase(s);
            if (!c) {
                std::string allowed;
                for (const auto& k : cases()) allowed += " " + k.name;
                throw io::InputError("unknown case '" + s + "' (allowed:" + allowed + ")");
            }
            chosen.push_back(c);
        }
        if (!lammpsDir.empty()) {
            // Before any case runs: a directory that cannot be made is bad input.
            std::error_code error;
            std::filesystem::create_directories(lammpsDir, error);
            if (error || !std::filesystem::is_directory(lammpsDir))
                throw io::InputError("--lammps: cannot create directory '" + lammpsDir + "'" +
                                     (error ? " (" + error.message() + ")" : ""));
        }
        omp_set_num_threads(threads);
        // As the applications do (io::runApplication): freed list buffers leave the resident set.
        io::returnFreedMemoryToSystem();

        for (const BenchCase* c : chosen) {
            // With threads, how far apart the cores are (it decides the 2-thread figures on a
            // virtual machine): measured before and after the case.
            const double tripBefore = threads > 1 ? threadRoundTripNs() : 0.0;
            resetPeakRss();
            std::vector<std::string> overrides = {
                "shear.gammaStar=1e-2",       "contact.restitution=0.9",
                "contact.friction=0.1",       "contact.stiffnessRatio=1",
                "run.stepsPerContactTime=50", "contact.model=" + c->contact};
            if (!c->liquid.empty()) {
                overrides.push_back("liquid.model=" + c->liquid);
                overrides.push_back("liquid.Gamma=1e-2");
                overrides.push_back("liquid.epsilon=1e-3");
                overrides.insert(overrides.end(), liquidSets.begin(), liquidSets.end());
                overrides.insert(overrides.end(), c->extra.begin(), c->extra.end());
            }
            const auto dict = io::CaseDictionary::fromOverrides(overrides);
            const auto params = run::ParticleParameters::read(
                dict, run::ParticleParameters::Stiffness::fromGammaStar, 50);
            run::ShearSetup setup{.volumeFraction = c->volumeFraction,
                                  .boxLengthInDiameters = c->boxLength,
                                  .seed = 1,
                                  .skinInDiameters = skin,
                                  .threads = threads,
                                  .innerSkinInDiameters = innerSkin};
            solver::DemSolver dem = setup.build(params, nullptr);

            // The liquid side exactly as shearFlowLiquid couples it (layers of 1 d_p).
            std::unique_ptr<run::LiquidTransport> liquid;
            if (!c->liquid.empty()) {
                liquid = run::LiquidTransport::read(dict, {.shearRate = params.shearRate,
                                                           .diameter = params.diameter,
                                                           .density = params.density});
                liquid->start(dem, run::Transport::Geometry::betweenLayers(dem.box().length(),
                                                                           params.diameter, 15));
            }
            auto advance = [&] {
                if (liquid) liquid->beforeStep(dem);
                dem.step();
                if (liquid) liquid->afterStep(dem);
            };
            const long timed = steps > 0 ? steps : c->steps;  // 0: --steps not given
            const long untimed = warmup >= 0 ? warmup : timed / 4;
            for (long s = 0; s < untimed; ++s) advance();
            if (!lammpsDir.empty()) {
                if (liquid)
                    std::cerr << c->name << ": no LAMMPS files (LAMMPS has no liquid bridges)\n";
                else if (!std::holds_alternative<contact::LinearSpringDashpot>(
                             params.contactModel()))
                    std::cerr << c->name
                              << ": no LAMMPS files (lammpsShear.in runs the linear spring)\n";
                else
                    writeLammps(lammpsDir, c->name, dem, params, skin, timed);
            }
            dem.resetTimings();
            const std::size_t builds0 = dem.neighbours().buildCount();
            const std::size_t selections0 = dem.innerSelectionCount();
            const auto t0 = std::chrono::steady_clock::now();
            // Per-step means of the liquid pass's pair counts (for --parts).
            double candidates = 0.0, exchanging = 0.0, formations = 0.0, ruptures = 0.0,
                   subSteps = 0.0;
            for (long s = 0; s < timed; ++s) {
                advance();
                if (liquid && parts) {
                    const auto& st = liquid->transferStatistics();
                    candidates += static_cast<double>(st.screenedPairs);
                    exchanging += static_cast<double>(st.activePairs);
                    formations += static_cast<double>(st.formations);
                    ruptures += static_cast<double>(st.ruptures);
                    subSteps += static_cast<double>(st.subSteps);
                }
            }
            const double sec =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (parts) {
                const auto& tm = dem.timings();
                const double perStep = 1e6 / static_cast<double>(timed);
                std::cerr << c->name << " us/step: motion " << tm.motion * perStep
                          << ", list builds " << tm.neighbours * perStep << ", pair loop "
                          << tm.pairs * perStep << ", the rest (liquid) "
                          << (sec - tm.motion - tm.neighbours - tm.pairs) * perStep
                          << "; list builds " << dem.neighbours().buildCount() - builds0 << " in "
                          << timed << " steps, inner pairs selected "
                          << dem.innerSelectionCount() - selections0 << " times; per step "
                          << dem.neighbours().pairCount()
                          << " listed pairs (last), liquid candidates "
                          << candidates / static_cast<double>(timed) << ", exchanging "
                          << exchanging / static_cast<double>(timed) << ", bridges formed "
                          << formations / static_cast<double>(timed) << ", ruptured "
                          << ruptures / static_cast<double>(timed) << ", exchange sub-steps "
                          << subSteps / static_cast<double>(timed) << "\n";
            }
            if (threads > 1)
                std::cerr << c->name << " thread round trip: " << roundTripText(tripBefore)
                          << " before, " << roundTripText(threadRoundTripNs()) << " after\n";
            const std::size_t n = dem.particles().size();
            const long rss = peakRssBytes();
            std::cout << c->name << " " << n << " " << timed << " " << sec << " "
                      << static_cast<double>(n) * static_cast<double>(timed) / sec << " " << rss
                      << " " << static_cast<double>(rss) / static_cast<double>(n) << std::endl;
        }
        return 0;
    });
}
