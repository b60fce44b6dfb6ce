// Read-only access to named, validated coefficients; implemented by io::CaseDictionary.
#pragma once

#include <string>
#include <vector>

#include "core/Range.hpp"

namespace pendular::core {

/// Where models read their own coefficients from (each model reads its own keys): typed getters
/// that validate the value and throw (io::InputError from the case reader) with a message naming
/// the file, key, value and allowed range. Virtual, but used only while a run is set up.
class Dictionary {
public:
    virtual ~Dictionary() = default;
    virtual double getReal(const std::string& key, const Range& range) const = 0;
    virtual double getReal(const std::string& key, double defaultValue,
                           const Range& range) const = 0;
    virtual long getInt(const std::string& key, long defaultValue, const Range& range) const = 0;
    virtual bool getBool(const std::string& key, bool defaultValue) const = 0;
    virtual std::string getWord(const std::string& key, const std::string& defaultValue,
                                const std::vector<std::string>& allowed) const = 0;
    virtual bool contains(const std::string& key) const = 0;
};

}  // namespace pendular::core
