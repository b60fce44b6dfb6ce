// One INI-style case file, parsed line by line so that every key keeps its line number.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace pendular::io {

/// Parser of the INI syntax of the case files, the dialect of Boost.Program_options'
/// parse_config_file that pendular used before: `#` starts a comment anywhere on a line;
/// blank lines are skipped; `[section]` starts a section; `key = value` (value trimmed, may be
/// empty or contain `=`) gives the entry `section.key`, or `key` before the first section.
/// Section names are letters, digits and `_`; key names also `.`. Unlike Boost it reports
/// where the problem is, and refuses what is not plain text:
///
///     constant/particleProperties:12: syntax error: 'volumeFraction 0.3' is not ...
///     constant/transferProperties: starts with a UTF-8 byte-order mark; save it without BOM
///     constant/transferProperties:3: contains a NUL byte at column 7; is it a text file?
///
/// The text must be UTF-8 without a byte-order mark, NUL bytes or control characters other
/// than tab (and the carriage return of CRLF line ends). Every error is an InputError whose
/// message starts with the file's name (as given) and, where there is one, its line.
class IniFile {
public:
    struct Entry {
        std::string key;    ///< "section.key", or "key" before any section
        std::string value;  ///< trimmed, comment removed
        int line;           ///< 1-based line number in the file
    };

    /// Parses text; name labels the messages (e.g. "constant/particleProperties").
    static std::vector<Entry> parse(std::string_view text, const std::string& name);

    /// Reads path and parses it (readText, then parse).
    static std::vector<Entry> read(const std::filesystem::path& path, const std::string& name);

    /// The largest case file read: 1 MiB (the largest case file of the tutorials is 3 kB).
    static constexpr std::size_t maxBytes = std::size_t{1} << 20;

    /// The text of the case file path, labelled name in messages. An InputError names the file
    /// and the reason if it cannot be read, is not a regular file (a named pipe, /dev/zero, a
    /// directory: refused without waiting on it, never read) or is larger than maxBytes.
    static std::string readText(const std::filesystem::path& path, const std::string& name);
};

}  // namespace pendular::io
