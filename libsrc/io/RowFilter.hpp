// --where column=value filters of the table tools (plotSweep, collapseFit).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/SeriesReader.hpp"

namespace pendular::io {

/// The rows of a table to keep: every `column=value` must hold, numerically (relative tolerance
/// 1e-9) where both the value and the cell are numbers, as text otherwise.
class RowFilter {
public:
    /// Parses the --where values; InputError for one that is not column=value.
    explicit RowFilter(const std::vector<std::string>& conditions = {});

    /// Checks that every filtered column exists (InputError listing the table's columns).
    void checkColumns(const SeriesReader& table) const;
    /// Whether row r of the table passes.
    bool keeps(const SeriesReader& table, std::size_t r) const;
    bool empty() const { return conditions_.empty(); }

    /// Whether two numbers are equal within the relative tolerance.
    static bool sameNumber(double a, double b);
    static constexpr double tolerance = 1e-9;

private:
    struct Condition {
        std::string column, value;
        std::optional<double> number;  ///< the value as a number, if it is one
    };
    std::vector<Condition> conditions_;
};

}  // namespace pendular::io
