#include "io/NumberText.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace pendular::io {

std::string exactText(double v) {
    std::array<char, 32> buf{};  // the longest double, -2.2250738585072014e-308, is 24
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    if (ec != std::errc()) throw std::logic_error("exactText: a double did not fit 32 characters");
    return {buf.data(), end};
}

std::optional<double> numberOf(std::string_view s) {
    if (s.size() > 1 && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return std::nullopt;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::string durationText(double seconds) {
    char buf[64];
    if (seconds < 120.0)
        std::snprintf(buf, sizeof buf, "%.3g s", seconds);
    else if (seconds < 7200.0)
        std::snprintf(buf, sizeof buf, "%.3g min", seconds / 60.0);
    else if (seconds < 172800.0)
        std::snprintf(buf, sizeof buf, "%.3g h", seconds / 3600.0);
    else
        std::snprintf(buf, sizeof buf, "%.3g days", seconds / 86400.0);
    return buf;
}

}  // namespace pendular::io
