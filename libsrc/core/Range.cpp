// Allowed interval of a numeric input value, used to validate case keys.
#include "core/Range.hpp"

#include <sstream>

namespace pendular::core {

bool Range::contains(double v) const {
    if (lower && (lowerInclusive ? v < *lower : v <= *lower)) return false;
    if (upper && (upperInclusive ? v > *upper : v >= *upper)) return false;
    return true;
}

bool Range::within(const Range& outer) const {
    if (outer.lower) {
        if (!lower || *lower < *outer.lower) return false;
        if (*lower == *outer.lower && lowerInclusive && !outer.lowerInclusive) return false;
    }
    if (outer.upper) {
        if (!upper || *upper > *outer.upper) return false;
        if (*upper == *outer.upper && upperInclusive && !outer.upperInclusive) return false;
    }
    return true;
}

std::string Range::describe() const {
    std::ostringstream s;
    s.precision(12);
    if (!lower && !upper) return "any value";
    if (lower) s << *lower << (lowerInclusive ? " <= " : " < ");
    s << "value";
    if (upper) s << (upperInclusive ? " <= " : " < ") << *upper;
    return s.str();
}

}  // namespace pendular::core
