// benchmarkShear: particle-steps per second of named shear cases (not a test; timings are noisy).
//
// Prints one line per case: <case> <N> <steps> <seconds> <particle-steps/s> <peak-RSS-bytes>,
// measured after a warm-up. Cases: dry-phi0.50, dry-phi0.64 (gamma* = 1e-2, H/d_p = 15,
// e_n = 0.9, mu = 0.1, k_t = k_n, dt = t_c/50).
#include <omp.h>
#include <sys/resource.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/Version.hpp"
#include "io/CaseDictionary.hpp"
#include "run/ParticleParameters.hpp"
#include "run/ShearSetup.hpp"

namespace {

struct BenchCase {
    double volumeFraction;
};

const std::map<std::string, BenchCase>& cases() {
    static const std::map<std::string, BenchCase> table = {
        {"dry-phi0.50", {0.50}},
        {"dry-phi0.64", {0.64}},
    };
    return table;
}

long peakRssBytes() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss * 1024L;
}

}  // namespace

int main(int argc, char** argv) {
    namespace po = boost::program_options;
    using namespace pendular;
    po::options_description desc(
        "benchmarkShear: particle-steps per second of named shear cases\nOptions");
    std::string list = "dry-phi0.50,dry-phi0.64";
    int threads = 1;
    long steps = 4000, warmup = 1000;
    desc.add_options()("help", "print this help")(
        "cases", po::value(&list)->default_value(list), "comma-separated case names")(
        "threads", po::value(&threads)->default_value(1), "OpenMP threads")(
        "steps", po::value(&steps)->default_value(steps), "timed steps per case")(
        "warmup", po::value(&warmup)->default_value(warmup), "untimed steps before timing");
    po::variables_map vm;
    try {
        po::store(po::parse_command_line(argc, argv, desc), vm);
        po::notify(vm);
    } catch (const std::exception& e) {
        std::cerr << "benchmarkShear: error: " << e.what() << "\n";
        return 2;
    }
    if (vm.count("help")) {
        std::cout << desc << "\nCases:";
        for (const auto& [name, c] : cases()) std::cout << " " << name;
        std::cout << "\nOutput: <case> <N> <steps> <seconds> <particle-steps/s> <peak-RSS-bytes>\n";
        return 0;
    }
    std::vector<std::string> names;
    std::stringstream ss(list);
    for (std::string s; std::getline(ss, s, ',');) {
        if (!cases().count(s)) {
            std::cerr << "benchmarkShear: error: unknown case '" << s << "' (allowed:";
            for (const auto& [name, c] : cases()) std::cerr << " " << name;
            std::cerr << ")\n";
            return 2;
        }
        names.push_back(s);
    }
    omp_set_num_threads(threads);

    for (const auto& name : names) {
        const BenchCase& c = cases().at(name);
        const auto dict = io::CaseDictionary::fromOverrides(
            {"shear.gammaStar=1e-2", "contact.restitution=0.9", "contact.friction=0.1",
             "contact.stiffnessRatio=1", "run.stepsPerContactTime=50"});
        const auto params = run::ParticleParameters::read(
            dict, run::ParticleParameters::Stiffness::fromGammaStar, 50);
        run::ShearSetup setup{c.volumeFraction, 15.0, 1, 0.2};
        solver::DemSolver dem = setup.build(params, nullptr);
        for (long s = 0; s < warmup; ++s) dem.step();
        const auto t0 = std::chrono::steady_clock::now();
        for (long s = 0; s < steps; ++s) dem.step();
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::size_t n = dem.particles().size();
        std::cout << name << " " << n << " " << steps << " " << sec << " "
                  << static_cast<double>(n) * static_cast<double>(steps) / sec << " "
                  << peakRssBytes() << std::endl;
    }
    return 0;
}
