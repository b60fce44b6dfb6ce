// Tests of the steady-state rule: MSER-5 truncation, window statistics and the convergence test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "measure/SteadyState.hpp"

namespace pendular::measure {
namespace {

/// mean + amplitude·exp(−i/tau) + AR(1) noise x_{i+1} = ρ x_i + e_i scaled to a stationary
/// standard deviation sigma, started from its stationary distribution (fixed seed).
std::vector<double> transientSeries(std::size_t n, double mean, double amplitude, double tau,
                                    double sigma, double rho, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    const double innovation = sigma * std::sqrt(1.0 - rho * rho);
    double noise = sigma * g(rng);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] =
            mean + (tau > 0.0 ? amplitude * std::exp(-static_cast<double>(i) / tau) : 0.0) + noise;
        noise = rho * noise + innovation * g(rng);
    }
    return x;
}

SteadyState::Result evaluateOne(const std::vector<double>& x, const std::string& name = "q",
                                const SteadyState::Settings& settings = {}) {
    return SteadyState::evaluate({x}, {name}, settings);
}

TEST(SteadyState, MserFindsAStepExactly) {
    // 50 samples at 10, then exactly 1: the whole bias is in the first 10 batches.
    std::vector<double> x(400, 1.0);
    for (std::size_t i = 0; i < 50; ++i) x[i] = 10.0;
    EXPECT_EQ(SteadyState::mserTruncation(x), 50u);
    // A constant series needs no truncation; too short a series gives 0.
    EXPECT_EQ(SteadyState::mserTruncation(std::vector<double>(100, 3.0)), 0u);
    EXPECT_EQ(SteadyState::mserTruncation(std::vector<double>{5.0, 1.0, 1.0}), 0u);
    // Other batch sizes: the truncation is a multiple of the batch.
    EXPECT_EQ(SteadyState::mserTruncation(x, 10), 50u);
    EXPECT_EQ(SteadyState::mserTruncation(x, 7) % 7, 0u);
}

TEST(SteadyState, MserSearchesOnlyTheFirstHalf) {
    // A steady decline never settles: MSER(d) keeps falling with d, so the search stops at
    // half the batches and says that its minimum is at the limit.
    std::vector<double> x(200);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = 200.0 - static_cast<double>(i);
    bool atLimit = false;
    EXPECT_EQ(SteadyState::mserTruncation(x, 5, &atLimit), 100u);
    EXPECT_TRUE(atLimit);
    const auto r = SteadyState::evaluate({x}, {"ramp"}, {});
    EXPECT_TRUE(r.series[0].truncationAtSearchLimit);
    EXPECT_FALSE(r.converged);
    EXPECT_NE(r.reason.find("end of the searched half"), std::string::npos) << r.reason;
    // A settled series is not at the limit.
    std::vector<double> step(400, 1.0);
    for (std::size_t i = 0; i < 50; ++i) step[i] = 10.0;
    EXPECT_EQ(SteadyState::mserTruncation(step, 5, &atLimit), 50u);
    EXPECT_FALSE(atLimit);
}

TEST(SteadyState, TransientIsCutAfterItHasDecayedIntoTheNoise) {
    // q* style series: mean 1, transient of amplitude 1 decaying over tau = 100 samples,
    // correlated noise σ = 0.05 (ρ = 0.8). The transient is inside the noise band (3σ) from
    // tau ln(A/(3σ)) = 190 on, and below 1 % of σ from tau ln(100 A/σ) = 760 on. (Over 400
    // seeds MSER-5 cut at 210 to 495 samples, 316 on average.)
    const double mean = 1.0, amplitude = 1.0, tau = 100.0, sigma = 0.05, rho = 0.8;
    const std::size_t n = 3000;
    const double withinNoise = tau * std::log(amplitude / (3.0 * sigma));
    const double farPast = tau * std::log(100.0 * amplitude / sigma);
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
        const auto x = transientSeries(n, mean, amplitude, tau, sigma, rho, seed);
        const auto r = evaluateOne(x);
        SCOPED_TRACE("seed " + std::to_string(seed) + ": " + r.reason);
        EXPECT_GE(static_cast<double>(r.truncation), withinNoise);
        EXPECT_LE(static_cast<double>(r.truncation), farPast);
        ASSERT_EQ(r.series.size(), 1u);
        const auto& s = r.series[0];
        EXPECT_GT(s.error, 0.0);
        EXPECT_LT(std::abs(s.mean - mean), 3.0 * s.error);
        // The untruncated mean is biased by about A tau / n = 0.033, a dozen errors: the
        // truncation is what makes the mean agree.
        double all = 0.0;
        for (double v : x) all += v;
        EXPECT_GT(std::abs(all / static_cast<double>(n) - mean), 5.0 * s.error);
        EXPECT_TRUE(r.converged);
        EXPECT_EQ(r.window, n - r.truncation);
    }
}

TEST(SteadyState, StationaryNoiseConvergesWithATinyTruncation) {
    for (std::uint64_t seed : {11u, 12u, 13u}) {
        const auto x = transientSeries(2000, 6.0, 0.0, 0.0, 0.1, 0.5, seed);
        const auto r = evaluateOne(x, "Zc");
        SCOPED_TRACE(r.reason);
        EXPECT_TRUE(r.converged);
        EXPECT_LE(r.truncation, 100u);  // at most 5 % of the run
        EXPECT_TRUE(r.enoughSamples);
        const auto& s = r.series[0];
        EXPECT_TRUE(s.relativeErrorMet);
        EXPECT_TRUE(s.halvesAgree);
        EXPECT_NEAR(s.mean, 6.0, 3.0 * s.error);
        EXPECT_NE(r.reason.find("Zc: error/|mean|"), std::string::npos);
        EXPECT_EQ(r.reason.rfind("converged", 0), 0u);
    }
}

TEST(SteadyState, LinearDriftIsNotConverged) {
    // A slow drift of 0.3 over the run, noise σ = 0.05: the error is small relative to the
    // mean, but the two halves of any window disagree.
    auto x = transientSeries(2000, 1.0, 0.0, 0.0, 0.05, 0.5, 21);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.3 * static_cast<double>(i) / 2000.0;
    const auto r = evaluateOne(x, "qcondStar");
    SCOPED_TRACE(r.reason);
    EXPECT_FALSE(r.converged);
    const auto& s = r.series[0];
    EXPECT_TRUE(s.relativeErrorMet);
    EXPECT_FALSE(s.halvesAgree);
    EXPECT_GT(s.halvesDistance, 2.0);
    EXPECT_GT(s.secondHalfMean, s.firstHalfMean);
    EXPECT_NE(r.reason.find("qcondStar"), std::string::npos);
    EXPECT_NE(r.reason.find("halves differ"), std::string::npos);
    EXPECT_NE(r.reason.find("(failed)"), std::string::npos);
    EXPECT_EQ(r.reason.rfind("not converged", 0), 0u);
}

TEST(SteadyState, TooShortASeriesIsNotConverged) {
    const auto x = transientSeries(40, 1.0, 0.0, 0.0, 0.01, 0.0, 31);
    const auto r = evaluateOne(x);
    EXPECT_FALSE(r.enoughSamples);
    EXPECT_FALSE(r.converged);
    // The statistics themselves would pass: only the sample count fails.
    EXPECT_TRUE(r.series[0].converged) << r.reason;
    EXPECT_NE(r.reason.find("too few samples"), std::string::npos) << r.reason;
    // The same noise, long enough, converges.
    EXPECT_TRUE(evaluateOne(transientSeries(400, 1.0, 0.0, 0.0, 0.01, 0.0, 31)).converged);
}

TEST(SteadyState, SeveralSeriesAreTruncatedAtTheLatestEnd) {
    // Z_c settles fast (tau = 20), q* slowly (tau = 100): the window starts after both. (The
    // halves test fails about 5 % of such windows by design, so the seeds are fixed.)
    const std::size_t n = 4000;
    const auto zc = transientSeries(n, 5.0, -2.0, 20.0, 0.05, 0.5, 43);
    const auto q = transientSeries(n, 0.2, 0.5, 100.0, 0.01, 0.8, 44);
    SteadyState rule({"Zc", "qcondStar"});
    for (std::size_t i = 0; i < n; ++i) rule.add({zc[i], q[i]});
    EXPECT_EQ(rule.count(), n);
    const auto r = rule.evaluate();
    SCOPED_TRACE(r.reason);
    ASSERT_EQ(r.series.size(), 2u);
    const auto ownZc = SteadyState::mserTruncation(zc);
    const auto ownQ = SteadyState::mserTruncation(q);
    EXPECT_EQ(r.series[0].ownTruncation, ownZc);
    EXPECT_EQ(r.series[1].ownTruncation, ownQ);
    EXPECT_LT(ownZc, ownQ);
    EXPECT_EQ(r.truncation, ownQ);
    EXPECT_EQ(r.series[0].name, "Zc");
    EXPECT_NEAR(r.series[0].mean, 5.0, 3.0 * r.series[0].error);
    EXPECT_NEAR(r.series[1].mean, 0.2, 3.0 * r.series[1].error);
    EXPECT_TRUE(r.converged);
    // The same through the static form.
    const auto again = SteadyState::evaluate({zc, q}, {"Zc", "qcondStar"}, {});
    EXPECT_EQ(again.truncation, r.truncation);
    EXPECT_EQ(again.series[1].mean, r.series[1].mean);
}

TEST(SteadyState, ExactZeroIsConvergedButNoiseAboutZeroIsNot) {
    // Z_b of a dry run: exactly 0 throughout.
    const auto zeros = evaluateOne(std::vector<double>(500, 0.0), "Zb");
    EXPECT_TRUE(zeros.converged) << zeros.reason;
    EXPECT_EQ(zeros.series[0].relativeError, 0.0);
    // A mean of 0.001 under noise of 1: the relative error is far above 5 %.
    const auto r = evaluateOne(transientSeries(1000, 0.001, 0.0, 0.0, 1.0, 0.0, 51));
    EXPECT_FALSE(r.converged);
    EXPECT_FALSE(r.series[0].relativeErrorMet);
    EXPECT_NE(r.reason.find("error/|mean|"), std::string::npos);
    // A looser tolerance cannot rescue it, a tighter one fails a good series.
    SteadyState::Settings tight;
    tight.relativeTolerance = 1e-6;
    EXPECT_FALSE(
        evaluateOne(transientSeries(1000, 1.0, 0.0, 0.0, 0.1, 0.0, 52), "q", tight).converged);
}

TEST(SteadyState, NonFiniteSamplesAreNotConverged) {
    auto x = transientSeries(500, 1.0, 0.0, 0.0, 0.01, 0.0, 61);
    x[300] = std::nan("");
    const auto r = evaluateOne(x);
    EXPECT_FALSE(r.converged);
    EXPECT_FALSE(r.series[0].finite);
    EXPECT_NE(r.reason.find("non-finite"), std::string::npos) << r.reason;
    EXPECT_THROW(SteadyState::mserTruncation(x), std::invalid_argument);
}

TEST(SteadyState, BadArgumentsThrow) {
    EXPECT_THROW(SteadyState({}), std::invalid_argument);
    EXPECT_THROW(SteadyState({""}), std::invalid_argument);
    SteadyState::Settings bad;
    bad.relativeTolerance = 0.0;
    EXPECT_THROW(SteadyState({"q"}, bad), std::invalid_argument);
    bad = {};
    bad.batchSize = 0;
    EXPECT_THROW(SteadyState({"q"}, bad), std::invalid_argument);
    SteadyState rule({"q", "Zc"});
    EXPECT_THROW(rule.add({1.0}), std::invalid_argument);
    EXPECT_THROW(SteadyState::evaluate({{1.0, 2.0}, {1.0}}, {"a", "b"}, {}), std::invalid_argument);
    rule.add({1.0, 2.0});
    rule.clear();
    EXPECT_EQ(rule.count(), 0u);
    EXPECT_FALSE(rule.evaluate().converged);
}

}  // namespace
}  // namespace pendular::measure
