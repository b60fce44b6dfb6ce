// Allowed interval of a numeric input value, used to validate case keys.
#pragma once

#include <optional>
#include <string>

namespace pendular::core {

/// Allowed interval of a numeric value. Each bound is optional and open or closed.
struct Range {
    std::optional<double> lower;
    bool lowerInclusive = true;
    std::optional<double> upper;
    bool upperInclusive = true;

    static Range any() { return {}; }
    static Range positive() { return {0.0, false, std::nullopt, true}; }      // (0, inf)
    static Range nonNegative() { return {0.0, true, std::nullopt, true}; }    // [0, inf)
    static Range open(double a, double b) { return {a, false, b, false}; }    // (a, b)
    static Range closed(double a, double b) { return {a, true, b, true}; }    // [a, b]
    static Range leftOpen(double a, double b) { return {a, false, b, true}; } // (a, b]
    static Range atLeast(double a) { return {a, true, std::nullopt, true}; }  // [a, inf)

    bool contains(double v) const;
    /// Human-readable form used in messages, e.g. "0 < value <= 1".
    std::string describe() const;
};

}  // namespace pendular::core
