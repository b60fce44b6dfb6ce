// Progress lines of long runs at a fixed wall-clock interval.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace pendular::run {

/// Prints one line every `interval` seconds of wall-clock time:
/// `<label> 0.52/2 (26.0 %)  1.23e+07 particle-steps/s  12 s left`, and a closing line.
class ProgressReporter {
public:
    ProgressReporter(std::ostream& out, std::string label, double end, double intervalSeconds,
                     std::size_t particles);

    /// Reports progress at `reached` (same unit as end) after `steps` steps in total.
    void update(double reached, long long steps);
    /// Prints the final one-line summary.
    void finish(double reached, long long steps);

    double elapsedSeconds() const;
    /// Particle-steps per second since the start.
    double rate(long long steps) const;

private:
    std::ostream& out_;
    std::string label_;
    double end_;
    double interval_;
    std::size_t particles_;
    long long firstStep_ = -1;
    std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace pendular::run
