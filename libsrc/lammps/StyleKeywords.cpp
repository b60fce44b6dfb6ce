// The keyword/value arguments of a LAMMPS style as a core::Dictionary.
#include "lammps/StyleKeywords.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/NumberText.hpp"

namespace pendular::lammps {

namespace {
std::string allowedText(const core::Range& range) { return " (allowed: " + range.describe() + ")"; }

std::string join(const std::vector<std::string>& words) {
    std::string s;
    for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
    return s;
}
}  // namespace

StyleKeywords::StyleKeywords(std::string style) : style_(std::move(style)) {}

std::invalid_argument StyleKeywords::error(const std::string& text) const {
    return std::invalid_argument(style_ + ": " + text);
}

void StyleKeywords::define(const std::string& keyword, const std::string& key) {
    keyOfKeyword_[keyword] = key;
    keywordOfKey_[key] = keyword;
}

bool StyleKeywords::defines(const std::string& keyword) const {
    return keyOfKeyword_.contains(keyword);
}

void StyleKeywords::set(const std::string& keyword, const std::string& value) {
    const auto it = keyOfKeyword_.find(keyword);
    if (it == keyOfKeyword_.end()) throw error("unknown keyword " + keyword);
    if (values_.contains(it->second)) throw error("keyword " + keyword + " given twice");
    values_[it->second] = value;
    order_.push_back(it->second);
}

const std::string& StyleKeywords::keywordOf(const std::string& key) const {
    const auto it = keywordOfKey_.find(key);
    // A factory reading a key the style has no keyword for is a programming error.
    if (it == keywordOfKey_.end())
        throw std::logic_error(style_ + ": no keyword stands for " + key);
    return it->second;
}

const std::string* StyleKeywords::find(const std::string& key) const {
    (void)keywordOf(key);
    read_.insert(key);
    const auto it = values_.find(key);
    return it == values_.end() ? nullptr : &it->second;
}

double StyleKeywords::getReal(const std::string& key, const core::Range& range) const {
    const std::string* v = find(key);
    if (!v) throw error("missing required keyword " + keywordOf(key) + allowedText(range));
    return getReal(key, 0.0, range);
}

double StyleKeywords::getReal(const std::string& key, double defaultValue,
                              const core::Range& range) const {
    const std::string* v = find(key);
    if (!v) return defaultValue;
    const auto x = io::numberOf(*v);
    const std::string& kw = keywordOf(key);
    if (!x) throw error(kw + " " + *v + " is not a finite number" + allowedText(range));
    if (!range.contains(*x)) throw error(kw + " " + *v + " is out of range" + allowedText(range));
    return *x;
}

long StyleKeywords::getInt(const std::string& key, long defaultValue,
                           const core::Range& range) const {
    const double x = getReal(key, static_cast<double>(defaultValue), range);
    if (x != std::floor(x))
        throw error(keywordOf(key) + " " + *find(key) + " is not an integer" + allowedText(range));
    return static_cast<long>(x);
}

bool StyleKeywords::getBool(const std::string& key, bool defaultValue) const {
    const std::string* v = find(key);
    if (!v) return defaultValue;
    if (*v == "yes" || *v == "on" || *v == "true") return true;
    if (*v == "no" || *v == "off" || *v == "false") return false;
    throw error(keywordOf(key) + " " + *v + " is not valid (allowed: yes, no)");
}

std::string StyleKeywords::getWord(const std::string& key, const std::string& defaultValue,
                                   const std::vector<std::string>& allowed) const {
    const std::string* v = find(key);
    if (!v) return defaultValue;
    if (std::find(allowed.begin(), allowed.end(), *v) == allowed.end())
        throw error(keywordOf(key) + " " + *v + " is not valid (allowed: " + join(allowed) + ")");
    return *v;
}

bool StyleKeywords::contains(const std::string& key) const { return values_.contains(key); }

void StyleKeywords::reject(const std::string& key, const std::string& why) const {
    const std::string* v = find(key);
    throw error(keywordOf(key) + " " + (v ? *v : std::string("(default)")) + " " + why);
}

void StyleKeywords::checkAllRead(const std::string& model) const {
    for (const auto& key : order_)
        if (!read_.contains(key))
            throw error("keyword " + keywordOf(key) + " is not used by model " + model);
}

}  // namespace pendular::lammps
