// End-to-end tests of benchmarkShear: the output line of a case and bad input (no timings are
// asserted: they are noisy on shared machines).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "RunUtility.hpp"

namespace pendular::utilities::test {
namespace {

std::vector<std::string> words(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string s; in >> s;) w.push_back(s);
    return w;
}

TEST(BenchmarkShear, PrintsOneLinePerCaseWithItsFields) {
    // A liquid case runs the transfer pass through run::LiquidTransport, on 2 threads here.
    const auto r = runUtility("benchmarkShear",
                              "--cases dry-phi0.50,C-phi0.50-eps1e-3 --steps 20 --warmup 5 "
                              "--threads 2 --parts");
    ASSERT_EQ(r.status, 0) << r.output;
    std::istringstream out(r.output);
    std::vector<std::vector<std::string>> rows;
    bool parts = false;
    int roundTrips = 0;
    for (std::string line; std::getline(out, line);) {
        if (line.find("us/step") != std::string::npos) {
            parts = true;
            continue;
        }
        // With threads: "<case> thread round trip: <t> ns before, <t> ns after" (or "not
        // measured" where the threads could not meet in time).
        if (line.find(" thread round trip: ") != std::string::npos) {
            EXPECT_NE(line.find(" before, "), std::string::npos) << line;
            EXPECT_NE(line.find(" after"), std::string::npos) << line;
            ++roundTrips;
            continue;
        }
        rows.push_back(words(line));
    }
    EXPECT_TRUE(parts) << r.output;
    EXPECT_EQ(roundTrips, 2) << r.output;
    ASSERT_EQ(rows.size(), 2u) << r.output;
    EXPECT_EQ(rows[0][0], "dry-phi0.50");
    EXPECT_EQ(rows[1][0], "C-phi0.50-eps1e-3");
    for (const auto& w : rows) {
        // <case> <N> <steps> <seconds> <particle-steps/s> <peak-RSS-bytes> <peak-RSS-bytes/N>
        ASSERT_EQ(w.size(), 7u);
        const double n = std::stod(w[1]), steps = std::stod(w[2]), sec = std::stod(w[3]);
        EXPECT_GT(n, 3000.0);  // φ = 0.5 in a box of 15 d_p: about 3223 spheres
        EXPECT_LT(n, 3500.0);
        EXPECT_EQ(steps, 20.0);
        EXPECT_GT(sec, 0.0);
        EXPECT_NEAR(std::stod(w[4]), n * steps / sec, 1e-3 * n * steps / sec);
        EXPECT_GT(std::stod(w[5]), 0.0);
        EXPECT_NEAR(std::stod(w[6]), std::stod(w[5]) / n, 1e-3 * std::stod(w[6]));
    }
}

TEST(BenchmarkShear, WritesTheDryStateForLammps) {
    // --lammps DIR: the state after the warm-up as a LAMMPS data file, and gran/hooke/history
    // coefficients that are the same contact law: e_n = 0.9 and Δt = t_c/50 follow from them in
    // closed form (damped oscillator of m_eff = m/2, F = −k_n δ − m_eff γ_n v_n). A liquid case
    // writes nothing and says so.
    const TempCase dir;
    const auto r = runUtility("benchmarkShear",
                              "--cases dry-phi0.50,C-phi0.50-eps1e-3 --steps 8 "
                              "--warmup 4 --lammps " +
                                  dir.quoted("lmp"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("C-phi0.50-eps1e-3: no LAMMPS files"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "lmp" / "C-phi0.50-eps1e-3.data"));
    const std::size_t n = std::stoul(words(r.output.substr(r.output.find("dry-phi0.50 ")))[1]);

    std::map<std::string, std::string> vars;
    std::istringstream varText(TempCase::read(dir.path() / "lmp" / "dry-phi0.50.vars"));
    for (std::string line; std::getline(varText, line);) {
        const auto w = words(line);
        ASSERT_EQ(w.size(), 4u) << line;
        EXPECT_EQ(w[0], "variable");
        vars[w[1]] = w[3];
    }
    EXPECT_EQ(vars["data"], "dry-phi0.50.data");
    EXPECT_EQ(vars["steps"], "8");
    const double d = 1e-3, rho = 1000.0;
    const double meff = 0.5 * rho * std::numbers::pi * d * d * d / 6.0;
    const double kn = std::stod(vars["kn"]), gn = std::stod(vars["gn"]);
    const double omega0 = std::sqrt(kn / meff), zeta = 0.5 * gn / omega0;
    EXPECT_NEAR(std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta)), 0.9, 1e-12);
    const double tc = std::numbers::pi / (omega0 * std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(std::stod(vars["dt"]), tc / 50.0, 1e-12 * tc);
    EXPECT_EQ(std::stod(vars["kt"]), kn);  // contact.stiffnessRatio = 1
    EXPECT_EQ(std::stod(vars["gt"]), gn);
    EXPECT_EQ(std::stod(vars["mu"]), 0.1);
    EXPECT_NEAR(std::stod(vars["skin"]), 0.2 * d, 1e-15);

    // Header, box with the Lees–Edwards offset as tilt, N atoms and N velocities.
    std::istringstream data(TempCase::read(dir.path() / "lmp" / "dry-phi0.50.data"));
    std::string line;
    double h = 0.0, tilt = 1.0;
    std::size_t atoms = 0, velocities = 0;
    std::string section;
    while (std::getline(data, line)) {
        const auto w = words(line);
        if (w.empty()) continue;
        if (w.size() == 2 && w[1] == "atoms") {
            EXPECT_EQ(std::stoul(w[0]), n);
        }
        if (w.size() == 4 && w[2] == "ylo") h = std::stod(w[1]);
        if (w.size() == 6 && w[3] == "xy") tilt = std::stod(w[0]);
        if (w[0] == "Atoms" || w[0] == "Velocities") {
            section = w[0];
            continue;
        }
        if (section == "Atoms") {
            ASSERT_EQ(w.size(), 7u) << line;  // id type diameter density x y z
            EXPECT_EQ(std::stoul(w[0]), ++atoms);
            EXPECT_EQ(std::stod(w[2]), d);
            EXPECT_EQ(std::stod(w[3]), rho);
            for (int c = 4; c < 7; ++c) {
                EXPECT_GE(std::stod(w[c]), 0.0) << line;
                EXPECT_LT(std::stod(w[c]), h) << line;
            }
        } else if (section == "Velocities") {
            ASSERT_EQ(w.size(), 7u) << line;  // id v w
            EXPECT_EQ(std::stoul(w[0]), ++velocities);
        }
    }
    EXPECT_NEAR(h, 15.0 * d, 0.01 * d);
    EXPECT_GE(tilt, -0.5 * h);
    EXPECT_LT(tilt, 0.5 * h);
    EXPECT_NE(tilt, 0.0);  // the warm-up sheared the box
    EXPECT_EQ(atoms, n);
    EXPECT_EQ(velocities, n);
}

TEST(BenchmarkShear, LammpsDirectoryThatCannotBeMadeIsAnError) {
    const TempCase dir;
    dir.write("file", "not a directory");
    const auto r =
        runUtility("benchmarkShear", "--cases dry-phi0.50 --lammps " + dir.quoted("file/sub"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--lammps: cannot create directory"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("dry-phi0.50 "), std::string::npos) << r.output;  // nothing ran
}

TEST(BenchmarkShear, UnknownCaseListsTheKnownOnes) {
    const auto r = runUtility("benchmarkShear", "--cases dry-phi0.99");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("unknown case 'dry-phi0.99'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("C-phi0.64-eps1e-3"), std::string::npos) << r.output;
}

TEST(BenchmarkShear, BadThreadCountIsAnError) {
    const auto r = runUtility("benchmarkShear", "--threads 0");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
}

TEST(BenchmarkShear, PrintsItsVersion) {
    const auto r = runUtility("benchmarkShear", "--version");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.rfind("benchmarkShear (pendular ", 0), 0u) << r.output;
}

TEST(BenchmarkShear, NonsenseNumbersAreRefusedBeforeAnyCaseRuns) {
    // Before, --steps -5 or 0 quietly ran the whole default benchmark.
    const std::vector<std::pair<std::string, std::string>> bad{
        {"--steps -5", "--steps -5 is out of range (allowed: 1 <= value)"},
        {"--steps 0", "--steps 0 is out of range (allowed: 1 <= value)"},
        {"--warmup -1", "--warmup -1 is out of range (allowed: 0 <= value)"},
        {"--threads 0", "--threads 0 is out of range (allowed: 1 <= value)"},
        {"--threads -2", "--threads -2 is out of range (allowed: 1 <= value)"},
        {"--skin 0", "--skin 0 is out of range (allowed: 0 < value)"},
        {"--inner-skin -0.1", "--inner-skin -0.1 is out of range (allowed: 0 <= value < 0.2)"},
        {"--skin 0.1 --inner-skin 0.1",
         "--inner-skin 0.1 is out of range (allowed: 0 <= value < 0.1)"},
        {"--steps 1.5", "the argument ('1.5') for option '--steps' is invalid"},
    };
    for (const auto& [args, message] : bad) {
        const auto r = runUtility("benchmarkShear", "--cases dry-phi0.50 " + args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.output;
        EXPECT_NE(r.output.find("benchmarkShear: error: " + message), std::string::npos)
            << args << ": " << r.output;
        EXPECT_EQ(r.output.find("dry-phi0.50 "), std::string::npos) << args << ": ran a case";
    }
}

TEST(BenchmarkShear, OptionsAreParsedStrictly) {
    // "--thread" must not silently mean "--threads"; a stray word is named.
    const auto abbreviated = runUtility("benchmarkShear", "--thread 2 --cases dry-phi0.50");
    EXPECT_EQ(abbreviated.status, 2) << abbreviated.output;
    EXPECT_NE(abbreviated.output.find("benchmarkShear --help"), std::string::npos)
        << abbreviated.output;
    const auto stray = runUtility("benchmarkShear", "dry-phi0.50");
    EXPECT_EQ(stray.status, 2) << stray.output;
    EXPECT_NE(stray.output.find("'dry-phi0.50'"), std::string::npos) << stray.output;
}

}  // namespace
}  // namespace pendular::utilities::test
