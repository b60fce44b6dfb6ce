// Steady-state rule for a shear run: end of the transient (MSER-5), window means, convergence.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace pendular::measure {

/// Decides from equally spaced samples of several series (in a shear run q*_cond and Z_c, one
/// sample per write.seriesInterval of strain) where the start-up transient ends, what the
/// steady means and their errors are, and whether the run may stop (`run.endStrain = auto`).
///
/// End of the transient: MSER-5 (White, Simulation 69 (1997) 323–334; White, Cobb & Spratt,
/// Proc. Winter Simulation Conf. 2000). The samples x_1..x_n are grouped into m = ⌊n/5⌋ batch
/// means Z_1..Z_m of 5 consecutive samples (an incomplete last batch is left out of this
/// search only); for each truncation of d batches the statistic
///     MSER(d) = Σ_{j>d} (Z_j − Z̄_d)² / (m − d)²,   Z̄_d the mean of Z_{d+1..m},
/// is evaluated for d = 0 .. ⌊m/2⌋ (at most half of the data is searched, as is standard: near
/// the end the statistic rests on too few batches), and the smallest d with the least value is
/// taken; the truncation is 5·d samples. For several series the truncation is the largest of
/// theirs, so every series is past its transient. A series whose minimum sits at the end of the
/// searched half is flagged (truncationAtSearchLimit): its transient may not be over, which the
/// halves test below usually confirms.
///
/// Window statistics: over the samples after the truncation, each series' mean and the standard
/// error of the mean by block averaging (BlockAverage, Flyvbjerg & Petersen 1989, minBlocks
/// blocks at least), and the same for the first and the second half of the window.
///
/// Converged, when all of these hold:
///  - enough samples: the window holds at least minWindowSamples samples (default 64, so each
///    half has 32: BlockAverage's minBlocks = 8 blocks of 4 samples, three blocking levels);
///  - for every series, error/|mean| <= relativeTolerance (default 0.05); a series with mean 0
///    and error 0 (a quantity that is exactly zero, e.g. Z_b of a dry run) counts as converged;
///  - for every series, the halves agree: |m₁ − m₂| <= halvesFactor · sqrt(e₁² + e₂²) with the
///    default factor 2 (for a stationary series with correct errors the difference of the halves
///    is normal with that standard deviation, so the test passes about 95 % of the time; a
///    drift of more than about two combined errors across the window fails it).
///  - every sample of the window is finite.
/// Result::reason says, per series, which criterion held or failed, with the numbers.
///
/// Cost: evaluate() is O(k n) in time and O(n) in extra memory for k series of n samples (one
/// pass for the batch means and the MSER sums, one per blocking level, halving each time);
/// measured (Release, shared 2-core machine) about 15 ms for two series of 10⁵ samples and
/// 1.5 ms for 10⁴, mostly the block averaging. Calling it at every new sample therefore costs
/// O(n²) over a run: fine up to a few thousand samples; beyond that call it every N samples
/// (e.g. every 100), which delays the stop by at most N samples. add() is amortised O(k).
/// Samples are dimensionless or in any consistent unit; only ratios and differences are used.
class SteadyState {
public:
    /// Parameters of the rule; defaults as in the class comment.
    struct Settings {
        double relativeTolerance = 0.05;    ///< largest error/|mean| of a converged series, > 0
        double halvesFactor = 2.0;          ///< halves agree within this many combined errors, > 0
        std::size_t batchSize = 5;          ///< MSER batch length (MSER-5), >= 1
        std::size_t minBlocks = 8;          ///< BlockAverage's fewest blocks, >= 2
        std::size_t minWindowSamples = 64;  ///< fewest samples after the truncation, >= 4
    };

    /// What evaluate() found for one series.
    struct SeriesResult {
        std::string name;
        std::size_t ownTruncation = 0;         ///< this series' MSER truncation [samples]
        bool truncationAtSearchLimit = false;  ///< its MSER minimum is at the end of the search
        bool finite = true;                    ///< every sample is finite
        double mean = 0.0;                     ///< mean over the window
        double error = 0.0;                    ///< block-averaging standard error of mean
        double firstHalfMean = 0.0, firstHalfError = 0.0;
        double secondHalfMean = 0.0, secondHalfError = 0.0;
        double relativeError = 0.0;   ///< error/|mean| (0 for 0/0, infinity for e/0)
        double halvesDistance = 0.0;  ///< |m₁ − m₂| / sqrt(e₁² + e₂²) (0 for 0/0)
        bool relativeErrorMet = false;
        bool halvesAgree = false;
        bool converged = false;  ///< finite, relativeErrorMet and halvesAgree
    };

    /// What evaluate() found for all series together.
    struct Result {
        bool converged = false;
        std::string reason;          ///< the verdict and, per series, each criterion's numbers
        std::size_t samples = 0;     ///< n
        std::size_t truncation = 0;  ///< samples dropped at the start (largest of the series')
        std::size_t window = 0;      ///< n − truncation
        bool enoughSamples = false;  ///< window >= minWindowSamples
        std::vector<SeriesResult> series;  ///< in the order of the names
    };

    /// One series per name (at least one, names not empty); invalid settings or names throw
    /// std::invalid_argument.
    SteadyState(std::vector<std::string> names, Settings settings);
    /// The same with the default settings.
    explicit SteadyState(std::vector<std::string> names);

    /// Appends one sample: one value per series, in the order of the names (a wrong count
    /// throws std::invalid_argument). Non-finite values are stored; they make a window
    /// unconverged.
    void add(std::span<const double> sample);
    void add(std::initializer_list<double> sample) {
        add(std::span(sample.begin(), sample.size()));
    }
    void clear();

    std::size_t count() const { return series_.empty() ? 0 : series_.front().size(); }
    const std::vector<std::string>& names() const { return names_; }
    const Settings& settings() const { return settings_; }
    const std::vector<double>& samples(std::size_t series) const { return series_.at(series); }

    /// The rule applied to the samples so far.
    Result evaluate() const;

    /// The same for series given whole (all of the same length, one per name).
    static Result evaluate(const std::vector<std::vector<double>>& series,
                           const std::vector<std::string>& names, const Settings& settings);

    /// MSER truncation of one series in samples (a multiple of batchSize; 0 for fewer than two
    /// batches). With atSearchLimit, also whether the minimum lies at the end of the search.
    /// Non-finite samples throw std::invalid_argument.
    static std::size_t mserTruncation(std::span<const double> x, std::size_t batchSize = 5,
                                      bool* atSearchLimit = nullptr);

private:
    static void validate(const Settings& settings);

    std::vector<std::string> names_;
    Settings settings_;
    std::vector<std::vector<double>> series_;  // [series][sample]
};

}  // namespace pendular::measure
