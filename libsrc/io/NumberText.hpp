// exactText: the text of a double that every pendular output writes, so that files keep all bits;
// durationText: a duration as people read it; numberOf: a real as the case files read it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace pendular::io {

/// The shortest text that reads back as exactly v (std::to_chars, locale-independent): 0.1,
/// 1e-05, 6.02e+23; non-finite values as std::to_chars writes them (nan, -nan, inf, -inf).
/// Used by the series, tables, summaries of inputs, PVD collections and gnuplot scripts.
std::string exactText(double v);

/// The whole of text as a finite double (std::from_chars, locale-independent; one leading '+'
/// allowed), or nothing: how the case files and system/sweepDict read a real.
std::optional<double> numberOf(std::string_view text);

/// A duration for people, to three significant digits in the largest fitting unit: "42.5 s",
/// "9.5 min", "10 h", "3.1 days". For estimates, progress lines and ETAs.
std::string durationText(double seconds);

}  // namespace pendular::io
