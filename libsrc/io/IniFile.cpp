// One INI-style case file, parsed line by line so that every key keeps its line number.
#include "io/IniFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "io/InputError.hpp"

namespace pendular::io {

namespace {

std::string_view trim(std::string_view s) {
    const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
}

bool isName(std::string_view s, bool dots) {
    if (s.empty()) return false;
    for (const char c : s) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || (dots && c == '.');
        if (!ok) return false;
    }
    return true;
}

std::string hexByte(unsigned char c) {
    std::array<char, 8> buf{};
    std::snprintf(buf.data(), buf.size(), "0x%02x", static_cast<unsigned>(c));
    return buf.data();
}

// A line as it appears in a message: quoted, long lines shortened. Only called on lines that
// passed checkText, so nothing unprintable reaches the terminal.
std::string shown(std::string_view line) {
    constexpr std::size_t longest = 60;
    line = trim(line);
    if (line.size() <= longest) return "'" + std::string(line) + "'";
    std::size_t cut = longest;
    while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
    return "'" + std::string(line.substr(0, cut)) + "...'";
}

// Length of the UTF-8 sequence that starts at s[i], or 0 if none does (overlong forms,
// surrogates and code points above U+10FFFF are not UTF-8).
std::size_t utf8Length(std::string_view s, std::size_t i) {
    const auto lead = static_cast<unsigned char>(s[i]);
    if (lead < 0x80) return 1;
    std::size_t n = 0;
    char32_t code = 0, least = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        n = 2, code = lead & 0x1Fu, least = 0x80;
    } else if ((lead & 0xF0u) == 0xE0) {
        n = 3, code = lead & 0x0Fu, least = 0x800;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        n = 4, code = lead & 0x07u, least = 0x10000;
    } else {
        return 0;
    }
    if (i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        const auto next = static_cast<unsigned char>(s[i + k]);
        if ((next & 0xC0u) != 0x80) return 0;
        code = (code << 6) | (next & 0x3Fu);
    }
    if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
    return n;
}

// Refuses what a text editor would not show as text: NUL bytes, control characters other than
// tab (and the CR of a CRLF line end), bytes that are not UTF-8.
void checkText(std::string_view line, const std::string& at) {
    for (std::size_t i = 0; i < line.size();) {
        const auto c = static_cast<unsigned char>(line[i]);
        const std::string column = " at column " + std::to_string(i + 1);
        if (c == 0) {
            throw InputError(at + ": contains a NUL byte" + column + "; is it a text file?");
        }
        if (c == '\r' && i + 1 == line.size()) break;
        if ((c < 0x20 && c != '\t') || c == 0x7F) {
            const std::string what = c == '\r'   ? " (a carriage return inside a line)"
                                     : c == 0x1B ? " (escape)"
                                                 : "";
            throw InputError(at + ": contains the control character " + hexByte(c) + what + column +
                             "; case files are plain text");
        }
        const std::size_t n = utf8Length(line, i);
        if (n == 0) {
            throw InputError(at + ": contains bytes that are not UTF-8 text (" + hexByte(c) +
                             column + "); is it a text file? save it as UTF-8");
        }
        i += n;
    }
}

}  // namespace

std::vector<IniFile::Entry> IniFile::parse(std::string_view text, const std::string& name) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") {
        throw InputError(name + ": starts with a UTF-8 byte-order mark; save it without BOM");
    }
    if (text.substr(0, 2) == "\xFF\xFE" || text.substr(0, 2) == "\xFE\xFF") {
        throw InputError(name + ": is UTF-16 text (it starts with a byte-order mark); save it " +
                         "as UTF-8 without BOM");
    }
    std::vector<Entry> entries;
    std::string section;
    int number = 0;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++number;
        const std::string at = name + ":" + std::to_string(number);
        checkText(line, at);

        const std::string_view content = trim(line.substr(0, line.find('#')));
        if (content.empty()) continue;
        const auto syntaxError = [&](const std::string& why) {
            return InputError(at + ": syntax error: " + shown(content) + " " + why);
        };
        if (content.front() == '[') {
            if (content.back() != ']') throw syntaxError("is not a section header [section]");
            const std::string_view header = trim(content.substr(1, content.size() - 2));
            if (!isName(header, false)) {
                throw syntaxError(
                    "is not a section header (a section name is letters, "
                    "digits and '_')");
            }
            section = header;
            continue;
        }
        const std::size_t eq = content.find('=');
        if (eq == std::string_view::npos) {
            throw syntaxError("is neither a section header [section] nor key = value");
        }
        const std::string_view key = trim(content.substr(0, eq));
        if (key.empty()) throw syntaxError("has no key before '='");
        if (!isName(key, true)) {
            throw syntaxError("has the key " + shown(key) +
                              ", which is not a name (letters, digits, '_' and '.')" +
                              (key.front() == ';' ? "; comments start with '#'" : ""));
        }
        entries.push_back({section.empty() ? std::string(key) : section + "." + std::string(key),
                           std::string(trim(content.substr(eq + 1))), number});
    }
    return entries;
}

std::vector<IniFile::Entry> IniFile::read(const std::filesystem::path& path,
                                          const std::string& name) {
    return parse(readText(path, name), name);
}

std::string IniFile::readText(const std::filesystem::path& path, const std::string& name) {
    // O_NONBLOCK: opening a named pipe without a writer must not wait; fstat then refuses it.
    struct Descriptor {
        int fd;
        ~Descriptor() {
            if (fd >= 0) ::close(fd);
        }
    } const file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
    const int fd = file.fd;
    if (fd < 0) {
        throw InputError(name + ": cannot open " + path.string() + ": " + std::strerror(errno));
    }
    struct stat info {};
    if (::fstat(fd, &info) != 0) {
        throw InputError(name + ": cannot read " + path.string() + ": " + std::strerror(errno));
    }
    if (!S_ISREG(info.st_mode)) {
        const char* what = S_ISFIFO(info.st_mode)   ? "a named pipe (FIFO)"
                           : S_ISCHR(info.st_mode)  ? "a character device"
                           : S_ISBLK(info.st_mode)  ? "a block device"
                           : S_ISDIR(info.st_mode)  ? "a directory"
                           : S_ISSOCK(info.st_mode) ? "a socket"
                                                    : "not a regular file";
        throw InputError(name + ": " + path.string() + " is " + what +
                         ", not a regular file; a case file must be a plain text file");
    }
    const auto tooLarge = [&](std::uintmax_t bytes) {
        return InputError(name + ": " + path.string() + " is " + std::to_string(bytes) +
                          " bytes, larger than a case file may be (" + std::to_string(maxBytes) +
                          " bytes, 1 MiB); is it a case file?");
    };
    if (static_cast<std::uintmax_t>(info.st_size) > maxBytes) {
        throw tooLarge(static_cast<std::uintmax_t>(info.st_size));
    }
    std::string text;
    std::array<char, 65536> buffer{};
    for (;;) {
        const ssize_t got = ::read(fd, buffer.data(), buffer.size());
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            throw InputError(name + ": cannot read " + path.string() + ": " + std::strerror(errno));
        }
        if (got == 0) break;
        text.append(buffer.data(), static_cast<std::size_t>(got));
        if (text.size() > maxBytes) throw tooLarge(text.size());  // it grew while read
    }
    return text;
}

}  // namespace pendular::io
