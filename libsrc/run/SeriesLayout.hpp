// The columns of a run's series, each defined once: name, unit, description and value.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "io/SeriesH5Writer.hpp"

namespace pendular::run {

/// The layout of postProcessing/series.csv and series.h5: one entry per column, holding its
/// name, unit and description and how its value is taken from one sample (State: what a run
/// measures at an output step). columns() and row() read the same entries in the same order,
/// so the header and the rows cannot fall out of step, and size() is the column count the
/// disk-space estimate uses. A value is a std::function call per column and row: rows are
/// written at the output interval, not per pair or particle.
template <class State>
class SeriesLayout {
public:
    using Column = io::SeriesH5Writer::Column;
    using Value = std::function<double(const State&)>;

    /// Appends a column (after those added before).
    SeriesLayout& add(std::string name, std::string unit, std::string description, Value value) {
        entries_.push_back(
            {{std::move(name), std::move(unit), std::move(description)}, std::move(value)});
        return *this;
    }

    /// Number of columns.
    std::size_t size() const { return entries_.size(); }

    /// Name, unit and description of every column, in order (for RunOutputs).
    std::vector<Column> columns() const {
        std::vector<Column> c;
        c.reserve(entries_.size());
        for (const auto& e : entries_) c.push_back(e.column);
        return c;
    }

    /// The values of one sample, in the order of columns().
    std::vector<double> row(const State& sample) const {
        std::vector<double> r;
        r.reserve(entries_.size());
        for (const auto& e : entries_) r.push_back(e.value(sample));
        return r;
    }

private:
    struct Entry {
        Column column;
        Value value;
    };
    std::vector<Entry> entries_;
};

}  // namespace pendular::run
