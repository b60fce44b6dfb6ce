// --where column=value filters of the table tools (plotSweep, collapseFit).
#include "io/RowFilter.hpp"

#include <algorithm>
#include <cmath>

#include "io/InputError.hpp"

namespace pendular::io {

RowFilter::RowFilter(const std::vector<std::string>& conditions) {
    for (const auto& w : conditions) {
        const auto eq = w.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError("--where '" + w + "' is not of the form column=value");
        Condition c{w.substr(0, eq), w.substr(eq + 1), std::nullopt};
        c.number = SeriesReader::parseNumber(c.value);
        conditions_.push_back(c);
    }
}

void RowFilter::checkColumns(const SeriesReader& table) const {
    for (const auto& c : conditions_) table.columnIndex(c.column);
}

bool RowFilter::sameNumber(double a, double b) {
    return a == b || std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b));
}

bool RowFilter::keeps(const SeriesReader& table, std::size_t r) const {
    return std::all_of(conditions_.begin(), conditions_.end(), [&](const Condition& c) {
        const auto& cell = table.cell(r, c.column);
        if (c.number) {
            if (const auto v = SeriesReader::parseNumber(cell)) return sameNumber(*v, *c.number);
        }
        return cell == c.value;
    });
}

}  // namespace pendular::io
