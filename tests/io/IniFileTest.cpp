// Tests of IniFile: the INI dialect of the case files, line numbers and the refusal of non-text.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <functional>
#include <string>

#include "TempDirectory.hpp"
#include "io/IniFile.hpp"
#include "io/InputError.hpp"

namespace pendular::io {
namespace {

using ::testing::HasSubstr;

std::string inputErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return {};
}

std::vector<IniFile::Entry> parse(const std::string& text) { return IniFile::parse(text, "f"); }

TEST(IniFile, SectionsKeysValuesAndTheirLines) {
    const auto entries = parse(
        "# a comment\n"
        "top = 1\n"
        "\n"
        "[run]   # comment after a header\n"
        "  endStrain =   2.5   # comment after a value\n"
        "\tseed\t=\t7\t\n"
        "label = a = b\n"
        "empty =\n"
        "quoted = \"q\"\n"
        "[ write ]\n"
        "vtk.interval = 0.5\n"
        "[run]\n"
        "threads = 2");  // no line end at the end of the file
    ASSERT_EQ(entries.size(), 8u);
    const std::vector<std::tuple<std::string, std::string, int>> expected{
        {"top", "1", 2},
        {"run.endStrain", "2.5", 5},
        {"run.seed", "7", 6},
        {"run.label", "a = b", 7},
        {"run.empty", "", 8},
        {"run.quoted", "\"q\"", 9},
        {"write.vtk.interval", "0.5", 11},
        {"run.threads", "2", 13}};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(entries[i].key, std::get<0>(expected[i])) << i;
        EXPECT_EQ(entries[i].value, std::get<1>(expected[i])) << i;
        EXPECT_EQ(entries[i].line, std::get<2>(expected[i])) << i;
    }
}

TEST(IniFile, EmptyAndCommentOnlyTextHasNoEntries) {
    EXPECT_TRUE(parse("").empty());
    EXPECT_TRUE(parse("\n\n# only comments\n   # indented\n\r\n").empty());
}

TEST(IniFile, DuplicatesAreKeptForTheCallerToJudge) {
    const auto entries = parse("[run]\nx = 1\nx = 2\n");
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[1].line, 3);
}

TEST(IniFile, SyntaxErrorsNameTheLineAndShowIt) {
    EXPECT_EQ(inputErrorOf([] { parse("[particles]\nvolumeFraction 0.3\n"); }),
              "f:2: syntax error: 'volumeFraction 0.3' is neither a section header [section] nor "
              "key = value");
    EXPECT_EQ(inputErrorOf([] { parse("\n[run\n"); }),
              "f:2: syntax error: '[run' is not a section header [section]");
    EXPECT_THAT(inputErrorOf([] { parse("[run.x]\n"); }),
                HasSubstr("f:1: syntax error: '[run.x]' is not a section header (a section name "
                          "is letters, digits and '_')"));
    EXPECT_THAT(inputErrorOf([] { parse("[]\n"); }), HasSubstr("f:1: syntax error: '[]'"));
    EXPECT_EQ(inputErrorOf([] { parse("[run]\n= 3\n"); }),
              "f:2: syntax error: '= 3' has no key before '='");
    EXPECT_EQ(inputErrorOf([] { parse("[run]\nrun seed = 1\n"); }),
              "f:2: syntax error: 'run seed = 1' has the key 'run seed', which is not a name "
              "(letters, digits, '_' and '.')");
    EXPECT_THAT(inputErrorOf([] { parse("[run]\n; seed = 1\n"); }),
                HasSubstr("comments start with '#'"));
}

TEST(IniFile, LongLinesAreShortenedInMessages) {
    const std::string line(200, 'x');
    const auto message = inputErrorOf([&] { parse("[run]\n" + line + "\n"); });
    EXPECT_THAT(message, HasSubstr("'" + std::string(60, 'x') + "...'"));
    EXPECT_LT(message.size(), 160u);
}

TEST(IniFile, ByteOrderMarksAreRefused) {
    EXPECT_EQ(inputErrorOf([] { parse("\xEF\xBB\xBF[run]\n"); }),
              "f: starts with a UTF-8 byte-order mark; save it without BOM");
    EXPECT_THAT(inputErrorOf([] { parse(std::string("\xFF\xFE[\0r\0", 6)); }),
                HasSubstr("f: is UTF-16 text"));
    EXPECT_THAT(inputErrorOf([] { parse(std::string("\xFE\xFF\0[\0r", 6)); }),
                HasSubstr("f: is UTF-16 text"));
}

TEST(IniFile, ValidUtf8IsText) {
    // 2-, 3- and 4-byte sequences: ρ, ≈, 𝜙 (U+1D719).
    const auto entries = parse("[run]\ntitle = ρ ≈ \xF0\x9D\x9C\x99\n");
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].value, "ρ ≈ \xF0\x9D\x9C\x99");
}

TEST(IniFile, InvalidUtf8IsRefused) {
    for (const std::string bad :
         {"\x80", "\xC3", "\xC3(", "\xE2\x82", "\xED\xA0\x80" /* surrogate */,
          "\xF4\x90\x80\x80" /* > U+10FFFF */, "\xF8\x88\x80\x80\x80",
          "\xE0\x80\xAF" /* overlong */}) {
        SCOPED_TRACE(bad);
        EXPECT_THAT(inputErrorOf([&] { parse("[run]\n# ok\nx = a" + bad + "\n"); }),
                    HasSubstr("f:3: contains bytes that are not UTF-8 text"));
    }
}

TEST(IniFile, ControlCharactersOtherThanTabAreRefused) {
    EXPECT_NO_THROW(parse("[run]\n\tx\t= 1\r\n"));
    for (const char c : {'\x01', '\x07', '\x08', '\x0B', '\x0C', '\x1F', '\x7F'}) {
        SCOPED_TRACE(static_cast<int>(c));
        EXPECT_THAT(inputErrorOf([&] { parse(std::string("[run]\nx = 1") + c + "\n"); }),
                    HasSubstr("f:2: contains the control character 0x"));
    }
}

TEST(IniFile, ReadNamesAFileThatCannotBeOpened) {
    const test::TempDirectory dir;
    const auto message = inputErrorOf([&] { IniFile::read(dir.path() / "absent", "g"); });
    EXPECT_THAT(message, HasSubstr("g: cannot open " + (dir.path() / "absent").string() +
                                   ": No such file or directory"));
    dir.write("file", "[run]\nx = 1\n");
    const auto entries = IniFile::read(dir.path() / "file", "g");
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].key, "run.x");
}

// A named pipe (opening one waits for a writer), /dev/zero (endless) and a directory are refused
// at once, naming the file and what it is; so is a file larger than 1 MiB. A file of exactly
// the limit is read.
TEST(IniFile, ReadRefusesWhatIsNotARegularFileOrTooLarge) {
    const test::TempDirectory dir;
    const auto pipe = dir.path() / "particleProperties";
    ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
    EXPECT_THAT(inputErrorOf([&] { IniFile::read(pipe, "constant/particleProperties"); }),
                HasSubstr("constant/particleProperties: " + pipe.string() +
                          " is a named pipe (FIFO), not a regular file"));
    EXPECT_THAT(inputErrorOf([&] { IniFile::read("/dev/zero", "h"); }),
                HasSubstr("h: /dev/zero is a character device, not a regular file"));
    EXPECT_THAT(inputErrorOf([&] { IniFile::read(dir.path(), "d"); }),
                HasSubstr("is a directory, not a regular file"));

    std::string text = "[run]\nx = 1\n";
    text.resize(IniFile::maxBytes, '\n');
    dir.write("limit", text);
    EXPECT_EQ(IniFile::read(dir.path() / "limit", "l").size(), 1u);
    dir.write("large", text + "\n");
    EXPECT_THAT(inputErrorOf([&] { IniFile::read(dir.path() / "large", "big"); }),
                HasSubstr("big: " + (dir.path() / "large").string() +
                          " is 1048577 bytes, larger than a case file may be (1048576 bytes"));
}

}  // namespace
}  // namespace pendular::io
