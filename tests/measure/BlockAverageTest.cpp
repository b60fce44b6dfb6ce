// Tests of the block-averaging error estimate against known statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "measure/BlockAverage.hpp"

using pendular::measure::BlockAverage;

TEST(BlockAverage, MeanOfKnownSeries) {
    BlockAverage a;
    for (int i = 1; i <= 10; ++i) a.add(i);
    EXPECT_DOUBLE_EQ(a.mean(), 5.5);
    EXPECT_EQ(a.count(), 10u);
}

TEST(BlockAverage, UncorrelatedErrorIsSigmaOverSqrtN) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(3.0, 2.0);
    BlockAverage a;
    const int n = 1 << 14;
    for (int i = 0; i < n; ++i) a.add(g(rng));
    const double expected = 2.0 / std::sqrt(n);
    EXPECT_NEAR(a.mean(), 3.0, 4.0 * expected);
    // The maximum over blocking levels overestimates slightly for white noise.
    EXPECT_GT(a.error(), 0.8 * expected);
    EXPECT_LT(a.error(), 1.5 * expected);
}

TEST(BlockAverage, CorrelatedSeriesErrorIncludesCorrelationTime) {
    // AR(1): x_{k+1} = ρ x_k + e_k; the standard error of the mean is
    // σ_x/sqrt(N) sqrt((1+ρ)/(1−ρ)) with σ_x² = σ_e²/(1 − ρ²).
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(0.0, 1.0);
    const double rho = 0.9;
    const int n = 1 << 16;
    BlockAverage a;
    double x = 0.0;
    for (int i = 0; i < n; ++i) {
        x = rho * x + g(rng);
        a.add(x);
    }
    const double sigmaX = 1.0 / std::sqrt(1.0 - rho * rho);
    const double expected = sigmaX / std::sqrt(n) * std::sqrt((1.0 + rho) / (1.0 - rho));
    EXPECT_GT(a.error(), 0.7 * expected);
    EXPECT_LT(a.error(), 1.4 * expected);
    // A naive error ignoring correlation would be 4.4 times smaller.
    EXPECT_GT(a.error(), 2.0 * sigmaX / std::sqrt(n));
}

TEST(BlockAverage, FewSamples) {
    BlockAverage a;
    EXPECT_EQ(a.error(), 0.0);
    a.add(1.0);
    EXPECT_EQ(a.error(), 0.0);
    a.add(3.0);
    EXPECT_GT(a.error(), 0.0);
}
