#include "io/NumberText.hpp"

#include <array>
#include <charconv>
#include <stdexcept>
#include <system_error>

namespace pendular::io {

std::string exactText(double v) {
    std::array<char, 32> buf{};  // the longest double, -2.2250738585072014e-308, is 24
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    if (ec != std::errc()) throw std::logic_error("exactText: a double did not fit 32 characters");
    return {buf.data(), end};
}

}  // namespace pendular::io
