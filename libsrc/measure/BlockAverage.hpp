// Running time average of a series with a block-averaging error estimate.
#pragma once

#include <cstddef>
#include <vector>

namespace pendular::measure {

/// Mean of a correlated time series and the standard error of the mean by block averaging
/// (Flyvbjerg & Petersen 1989): the samples are averaged in pairs repeatedly; the error is the
/// largest estimate σ/sqrt(n_blocks − 1) over blocking levels that still have at least
/// minBlocks blocks, which approaches the plateau from below for correlated data.
class BlockAverage {
public:
    explicit BlockAverage(std::size_t minBlocks = 8) : minBlocks_(minBlocks) {}

    void add(double x) { samples_.push_back(x); }
    void clear() { samples_.clear(); }
    std::size_t count() const { return samples_.size(); }
    const std::vector<double>& samples() const { return samples_; }
    void setSamples(std::vector<double> s) { samples_ = std::move(s); }

    /// Arithmetic mean (0 for no samples).
    double mean() const;
    /// Standard error of the mean; 0 with fewer than two samples.
    double error() const;

private:
    std::size_t minBlocks_;
    std::vector<double> samples_;
};

}  // namespace pendular::measure
