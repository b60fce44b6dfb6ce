// Tests of analysis::PowerLawFit: exact lines, recovery of known exponents under noise, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/PowerLawFit.hpp"

namespace pendular::analysis {
namespace {

TEST(PowerLawFit, ExactLineIsExact) {
    // q ∝ Γ^(−9/20): the study's quasi-static law.
    std::vector<double> x, y, e;
    for (double g : {1e-3, 1e-2, 1e-1, 1.0}) {
        x.push_back(g);
        y.push_back(0.05 * std::pow(g, -0.45));
        e.push_back(0.0);  // no error bars: the floor weighs every point alike
    }
    const auto r = PowerLawFit::fit(x, y, e);
    EXPECT_NEAR(r.exponent, -0.45, 1e-12);
    EXPECT_NEAR(r.log10Prefactor, std::log10(0.05), 1e-12);
    EXPECT_NEAR(r.chi2, 0.0, 1e-20);
    EXPECT_EQ(r.points, 4u);
    EXPECT_EQ(r.dof, 2u);
    // Unscaled errors: those of the floor (0.01 decades) over 3 decades of x.
    EXPECT_NEAR(r.exponentError, 0.01 / std::sqrt(5.0), 1e-12);  // Σ(lx − mean)² = 5
}

TEST(PowerLawFit, RecoversKnownExponentsWithinTheirErrors) {
    std::mt19937_64 rng(3);
    for (double exponent : {-1.1, -0.45, 1.25}) {
        for (double sigma : {0.02, 0.1}) {
            std::normal_distribution<double> noise(0.0, sigma);
            std::vector<double> lx, ly, s;
            for (int i = 0; i <= 12; ++i) {
                lx.push_back(-3.0 + 0.25 * i);
                ly.push_back(0.7 + exponent * lx.back() + noise(rng));
                s.push_back(sigma);
            }
            const auto r = PowerLawFit::fitLog(lx, ly, s);
            EXPECT_NEAR(r.exponent, exponent, 3.0 * r.exponentError) << sigma;
            EXPECT_NEAR(r.log10Prefactor, 0.7, 3.0 * r.log10PrefactorError) << sigma;
            // The expected error σ/sqrt(Σ(lx − mean)²) = σ/sqrt(11.375) (13 points 0.25 apart).
            EXPECT_GE(r.exponentError, sigma / std::sqrt(11.375) * (1.0 - 1e-12));
            EXPECT_LT(r.exponentError, 1.6 * sigma / std::sqrt(11.375));
            EXPECT_NEAR(r.scatterDecades, sigma, 0.6 * sigma);
        }
    }
}

TEST(PowerLawFit, ScatterBeyondTheBarsWidensTheErrors) {
    // Bars of 0.01 decades on data scattered by 0.1: the errors follow the scatter.
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0.0, 0.1);
    std::vector<double> lx, ly, s;
    for (int i = 0; i < 20; ++i) {
        lx.push_back(0.1 * i);
        ly.push_back(2.0 * lx.back() + noise(rng));
        s.push_back(0.01);
    }
    const auto r = PowerLawFit::fitLog(lx, ly, s);
    EXPECT_GT(r.chi2 / static_cast<double>(r.dof), 20.0);
    EXPECT_NEAR(r.exponent, 2.0, 3.0 * r.exponentError);
    EXPECT_GT(r.exponentError, 5.0 * 0.01 / std::sqrt(0.665 * 20));
}

TEST(PowerLawFit, BadInputThrows) {
    EXPECT_THROW(PowerLawFit::fitLog({1.0}, {1.0}, {0.1}), std::invalid_argument);
    EXPECT_THROW(PowerLawFit::fitLog({1.0, 1.0}, {1.0, 2.0}, {0.1, 0.1}), std::invalid_argument);
    EXPECT_THROW(PowerLawFit::fitLog({1.0, 2.0}, {1.0, 2.0}, {0.1, 0.0}), std::invalid_argument);
    EXPECT_THROW(PowerLawFit::fit({1.0, -2.0}, {1.0, 2.0}, {0.1, 0.1}), std::invalid_argument);
    EXPECT_THROW(PowerLawFit::fit({1.0, 2.0}, {1.0, 0.0}, {0.1, 0.1}), std::invalid_argument);
}

}  // namespace
}  // namespace pendular::analysis
