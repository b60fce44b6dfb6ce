// Test-only core::Dictionary over a std::map of strings.
#pragma once

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"

namespace pendular::transfer::test {

/// Minimal dictionary for the model factories: values are strings, validation failures throw
/// std::invalid_argument naming the key, the value and the allowed range or words (as
/// io::CaseDictionary does). Remembers which keys were read.
class MapDictionary : public core::Dictionary {
public:
    MapDictionary() = default;
    MapDictionary(std::initializer_list<std::pair<const std::string, std::string>> values)
        : values_(values) {}

    void set(const std::string& key, const std::string& value) { values_[key] = value; }
    const std::set<std::string>& readKeys() const { return read_; }

    double getReal(const std::string& key, const core::Range& range) const override {
        const auto it = values_.find(key);
        if (it == values_.end()) throw std::invalid_argument("missing required key " + key);
        return checked(key, it->second, range);
    }
    double getReal(const std::string& key, double defaultValue,
                   const core::Range& range) const override {
        const auto it = values_.find(key);
        if (it == values_.end()) {
            read_.insert(key);
            return defaultValue;
        }
        return checked(key, it->second, range);
    }
    long getInt(const std::string& key, long defaultValue,
                const core::Range& range) const override {
        return static_cast<long>(getReal(key, static_cast<double>(defaultValue), range));
    }
    bool getBool(const std::string& key, bool defaultValue) const override {
        read_.insert(key);
        const auto it = values_.find(key);
        return it == values_.end() ? defaultValue : it->second == "true";
    }
    std::string getWord(const std::string& key, const std::string& defaultValue,
                        const std::vector<std::string>& allowed) const override {
        read_.insert(key);
        const auto it = values_.find(key);
        const std::string v = it == values_.end() ? defaultValue : it->second;
        if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            throw std::invalid_argument(key + ": '" + v + "' is not valid (allowed: " + list + ")");
        }
        return v;
    }
    bool contains(const std::string& key) const override { return values_.count(key) != 0; }

private:
    double checked(const std::string& key, const std::string& text,
                   const core::Range& range) const {
        read_.insert(key);
        const double v = std::stod(text);
        if (!range.contains(v))
            throw std::invalid_argument(key + " = " + text + " is out of range (" +
                                        range.describe() + ")");
        return v;
    }

    std::map<std::string, std::string> values_;
    mutable std::set<std::string> read_;
};

}  // namespace pendular::transfer::test
