// Allowed interval of a numeric input value, used to validate case keys.
#pragma once

#include <optional>
#include <string>

namespace pendular::core {

/// Allowed interval of a numeric value. Each bound is optional and open or closed.
struct Range {
    std::optional<double> lower = std::nullopt;
    bool lowerInclusive = true;
    std::optional<double> upper = std::nullopt;
    bool upperInclusive = true;

    static Range any() { return {}; }
    /// (0, inf)
    static Range positive() { return {.lower = 0.0, .lowerInclusive = false}; }
    /// [0, inf)
    static Range nonNegative() { return {.lower = 0.0}; }
    /// (a, b)
    static Range open(double a, double b) {
        return {.lower = a, .lowerInclusive = false, .upper = b, .upperInclusive = false};
    }
    /// [a, b]
    static Range closed(double a, double b) { return {.lower = a, .upper = b}; }
    /// (a, b]
    static Range leftOpen(double a, double b) {
        return {.lower = a, .lowerInclusive = false, .upper = b};
    }
    /// [a, b): from a up to, not including, b
    static Range rightOpen(double a, double b) {
        return {.lower = a, .upper = b, .upperInclusive = false};
    }
    /// [a, inf)
    static Range atLeast(double a) { return {.lower = a}; }

    bool contains(double v) const;
    /// Whether every value this range allows is allowed by outer as well.
    bool within(const Range& outer) const;
    /// Human-readable form used in messages, e.g. "0 < value <= 1".
    std::string describe() const;
};

}  // namespace pendular::core
