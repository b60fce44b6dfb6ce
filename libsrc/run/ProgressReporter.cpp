// Progress lines of long runs at a fixed wall-clock interval.
#include "run/ProgressReporter.hpp"

#include <cstdio>

namespace pendular::run {

ProgressReporter::ProgressReporter(std::ostream& out, std::string label, double end,
                                   double intervalSeconds, std::size_t particles)
    : out_(out),
      label_(std::move(label)),
      end_(end),
      interval_(intervalSeconds),
      particles_(particles),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

double ProgressReporter::elapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double ProgressReporter::rate(long long steps) const {
    const double t = elapsedSeconds();
    const long long done = firstStep_ < 0 ? 0 : steps - firstStep_;
    return t > 0.0 ? static_cast<double>(done) * static_cast<double>(particles_) / t : 0.0;
}

void ProgressReporter::update(double reached, long long steps) {
    if (firstStep_ < 0) firstStep_ = steps;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_) return;
    last_ = now;
    const double fraction = end_ > 0.0 ? reached / end_ : 1.0;
    const double t = elapsedSeconds();
    const double left = fraction > 0.0 ? t * (1.0 - fraction) / fraction : 0.0;
    char line[256];
    std::snprintf(line, sizeof line, "%s %.4g/%.4g (%.1f %%)  %.3g particle-steps/s  %.0f s left",
                  label_.c_str(), reached, end_, 100.0 * fraction, rate(steps), left);
    out_ << line << std::endl;
}

void ProgressReporter::finish(double reached, long long steps) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "done: %s %.4g in %lld steps, %.1f s wall, %.3g particle-steps/s", label_.c_str(),
                  reached, steps, elapsedSeconds(), rate(steps));
    out_ << line << std::endl;
}

}  // namespace pendular::run
