// The keyword/value arguments of a LAMMPS style as a core::Dictionary, so that pendular's own
// factories read and validate them (fix pendular/liquid model C epsilon 1e-3 ...).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"

namespace pendular::lammps {

/// Values given as LAMMPS keywords, looked up by pendular's case keys: the style maps each of
/// its keywords to one key (`epsilon` -> `liquid.epsilon`), and the model factories
/// (transfer::LiquidModelRegistry) read them with their own defaults and ranges. Every failure
/// throws std::invalid_argument with a message in LAMMPS's words, naming the style, the
/// keyword, the value and the allowed range:
///     fix pendular/liquid: epsilon 0.2 is out of range (allowed: 0 < value <= 0.1)
///     fix pendular/liquid: missing required keyword Gamma (allowed: 0 < value)
class StyleKeywords : public core::Dictionary {
public:
    /// style: the words that start every message ("fix pendular/liquid").
    explicit StyleKeywords(std::string style);

    /// Keyword `keyword` of the style stands for case key `key`.
    void define(const std::string& keyword, const std::string& key);
    /// Stores the value of a keyword; throws for a keyword not defined or given twice.
    void set(const std::string& keyword, const std::string& value);
    /// Whether the keyword was defined with define().
    bool defines(const std::string& keyword) const;

    double getReal(const std::string& key, const core::Range& range) const override;
    double getReal(const std::string& key, double defaultValue,
                   const core::Range& range) const override;
    long getInt(const std::string& key, long defaultValue, const core::Range& range) const override;
    bool getBool(const std::string& key, bool defaultValue) const override;
    std::string getWord(const std::string& key, const std::string& defaultValue,
                        const std::vector<std::string>& allowed) const override;
    bool contains(const std::string& key) const override;
    [[noreturn]] void reject(const std::string& key, const std::string& why) const override;

    /// Throws for the first keyword given whose key nobody read (given to a model that does not
    /// use it), naming the keyword and the model.
    void checkAllRead(const std::string& model) const;

    /// "fix pendular/liquid: " + text, as an exception to throw.
    std::invalid_argument error(const std::string& text) const;

private:
    const std::string& keywordOf(const std::string& key) const;
    const std::string* find(const std::string& key) const;  // marks the key as read

    std::string style_;
    std::map<std::string, std::string> keyOfKeyword_, keywordOfKey_;
    std::map<std::string, std::string> values_;  // by key
    std::vector<std::string> order_;             // keys in the order given
    mutable std::set<std::string> read_;
};

}  // namespace pendular::lammps
