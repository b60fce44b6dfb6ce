// End-to-end tests of benchmarkShear: the output line of a case and bad input (no timings are
// asserted: they are noisy on shared machines).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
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
