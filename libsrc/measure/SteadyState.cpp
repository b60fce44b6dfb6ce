// Steady-state rule for a shear run: end of the transient (MSER-5), window means, convergence.
#include "measure/SteadyState.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "measure/BlockAverage.hpp"

namespace pendular::measure {

namespace {

std::string brief(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

bool allFinite(std::span<const double> x) {
    return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

/// Mean and block-averaging error of x[first, last).
std::pair<double, double> windowStatistics(const std::vector<double>& x, std::size_t first,
                                           std::size_t last, std::size_t minBlocks) {
    BlockAverage avg(minBlocks);
    avg.setSamples(std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(first),
                                       x.begin() + static_cast<std::ptrdiff_t>(last)));
    return {avg.mean(), avg.error()};
}

/// a/b with 0/0 = 0 and a/0 = infinity, for the two criteria's measures.
double ratio(double a, double b) {
    if (b > 0.0) return a / b;
    return a == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
}

std::string describe(const SteadyState::SeriesResult& s, const SteadyState::Settings& settings) {
    std::string text = s.name + ": ";
    if (!s.finite) return text + "non-finite samples in the window (failed)";
    text += "error/|mean| = " + brief(s.relativeError) + (s.relativeErrorMet ? " <= " : " > ") +
            brief(settings.relativeTolerance) + (s.relativeErrorMet ? " (held)" : " (failed)");
    text += ", halves differ by " + brief(s.halvesDistance) + " combined errors" +
            (s.halvesAgree ? " <= " : " > ") + brief(settings.halvesFactor) +
            (s.halvesAgree ? " (held)" : " (failed)");
    if (s.truncationAtSearchLimit) text += ", MSER minimum at the end of the searched half";
    return text;
}

}  // namespace

SteadyState::SteadyState(std::vector<std::string> names, Settings settings)
    : names_(std::move(names)), settings_(settings), series_(names_.size()) {
    if (names_.empty()) throw std::invalid_argument("SteadyState: no series named");
    for (const auto& n : names_) {
        if (n.empty()) throw std::invalid_argument("SteadyState: a series name is empty");
    }
    validate(settings_);
}

SteadyState::SteadyState(std::vector<std::string> names)
    : SteadyState(std::move(names), Settings{}) {}

void SteadyState::validate(const Settings& s) {
    if (!(s.relativeTolerance > 0.0)) {
        throw std::invalid_argument("SteadyState: relativeTolerance must be > 0");
    }
    if (!(s.halvesFactor > 0.0)) {
        throw std::invalid_argument("SteadyState: halvesFactor must be > 0");
    }
    if (s.batchSize < 1) throw std::invalid_argument("SteadyState: batchSize must be >= 1");
    if (s.minBlocks < 2) throw std::invalid_argument("SteadyState: minBlocks must be >= 2");
    if (s.minWindowSamples < 4) {
        throw std::invalid_argument("SteadyState: minWindowSamples must be >= 4");
    }
}

void SteadyState::add(std::span<const double> sample) {
    if (sample.size() != series_.size()) {
        throw std::invalid_argument("SteadyState::add: " + std::to_string(sample.size()) +
                                    " values for " + std::to_string(series_.size()) + " series");
    }
    for (std::size_t k = 0; k < sample.size(); ++k) series_[k].push_back(sample[k]);
}

void SteadyState::clear() {
    for (auto& s : series_) s.clear();
}

SteadyState::Result SteadyState::evaluate() const { return evaluate(series_, names_, settings_); }

std::size_t SteadyState::mserTruncation(std::span<const double> x, std::size_t batchSize,
                                        bool* atSearchLimit) {
    if (batchSize < 1) throw std::invalid_argument("SteadyState: batchSize must be >= 1");
    if (!allFinite(x)) throw std::invalid_argument("SteadyState: MSER of non-finite samples");
    if (atSearchLimit) *atSearchLimit = false;
    const std::size_t m = x.size() / batchSize;
    if (m < 2) return 0;
    // Batch means about a reference value, so the sums of squares below lose no digits to a
    // large common offset (Z_c ≈ 6 fluctuating by 10⁻²).
    std::vector<double> z(m);
    for (std::size_t j = 0; j < m; ++j) {
        double s = 0.0;
        for (std::size_t i = 0; i < batchSize; ++i) s += x[j * batchSize + i];
        z[j] = s / static_cast<double>(batchSize);
    }
    const double reference = z[m / 2];
    for (double& v : z) v -= reference;
    // Suffix sums: MSER(d) from Σ_{j>=d} z and Σ_{j>=d} z² in O(1) each.
    std::vector<double> s1(m + 1, 0.0), s2(m + 1, 0.0);
    for (std::size_t j = m; j-- > 0;) {
        s1[j] = s1[j + 1] + z[j];
        s2[j] = s2[j + 1] + z[j] * z[j];
    }
    const std::size_t dMax = m / 2;
    std::size_t best = 0;
    double bestValue = std::numeric_limits<double>::infinity();
    for (std::size_t d = 0; d <= dMax; ++d) {
        const double k = static_cast<double>(m - d);
        const double mean = s1[d] / k;
        const double squares = std::max(0.0, s2[d] - k * mean * mean);
        const double value = squares / (k * k);
        if (value < bestValue) bestValue = value, best = d;
    }
    if (atSearchLimit) *atSearchLimit = best == dMax && dMax > 0;
    return best * batchSize;
}

SteadyState::Result SteadyState::evaluate(const std::vector<std::vector<double>>& series,
                                          const std::vector<std::string>& names,
                                          const Settings& settings) {
    validate(settings);
    if (series.empty() || series.size() != names.size()) {
        throw std::invalid_argument("SteadyState::evaluate: " + std::to_string(series.size()) +
                                    " series for " + std::to_string(names.size()) + " names");
    }
    const std::size_t n = series.front().size();
    for (const auto& s : series) {
        if (s.size() != n) {
            throw std::invalid_argument("SteadyState::evaluate: series of different lengths");
        }
    }

    Result r;
    r.samples = n;
    r.series.resize(series.size());
    for (std::size_t k = 0; k < series.size(); ++k) {
        auto& s = r.series[k];
        s.name = names[k];
        s.finite = allFinite(series[k]);
        if (s.finite) {
            s.ownTruncation =
                mserTruncation(series[k], settings.batchSize, &s.truncationAtSearchLimit);
        }
        r.truncation = std::max(r.truncation, s.ownTruncation);
    }
    r.window = n - r.truncation;
    r.enoughSamples = r.window >= settings.minWindowSamples;

    const std::size_t middle = r.truncation + r.window / 2;
    bool all = true;
    for (std::size_t k = 0; k < series.size(); ++k) {
        auto& s = r.series[k];
        if (s.finite && r.window >= 2) {
            std::tie(s.mean, s.error) =
                windowStatistics(series[k], r.truncation, n, settings.minBlocks);
            std::tie(s.firstHalfMean, s.firstHalfError) =
                windowStatistics(series[k], r.truncation, middle, settings.minBlocks);
            std::tie(s.secondHalfMean, s.secondHalfError) =
                windowStatistics(series[k], middle, n, settings.minBlocks);
            s.relativeError = ratio(s.error, std::abs(s.mean));
            s.halvesDistance = ratio(std::abs(s.firstHalfMean - s.secondHalfMean),
                                     std::hypot(s.firstHalfError, s.secondHalfError));
            s.relativeErrorMet = s.relativeError <= settings.relativeTolerance;
            s.halvesAgree = s.halvesDistance <= settings.halvesFactor;
        } else if (!s.finite) {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            s.mean = s.error = s.firstHalfMean = s.firstHalfError = nan;
            s.secondHalfMean = s.secondHalfError = s.relativeError = s.halvesDistance = nan;
        }
        s.converged = s.finite && s.relativeErrorMet && s.halvesAgree;
        all = all && s.converged;
    }
    r.converged = r.enoughSamples && all;

    std::string text = r.converged ? "converged" : "not converged";
    text += ": truncation " + std::to_string(r.truncation) + " of " + std::to_string(n) +
            " samples, window " + std::to_string(r.window) + (r.enoughSamples ? " >= " : " < ") +
            std::to_string(settings.minWindowSamples) +
            (r.enoughSamples ? " (held)" : " (failed: too few samples)");
    for (const auto& s : r.series) text += "; " + describe(s, settings);
    r.reason = text;
    return r;
}

}  // namespace pendular::measure
