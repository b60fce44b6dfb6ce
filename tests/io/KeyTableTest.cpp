// Tests of KeyTable: docs/cases.md lists exactly its keys with the same applications; every key
// a case gives is checked against it, read or not; readers that disagree with it are caught.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "io/CaseDictionary.hpp"
#include "io/KeyTable.hpp"

namespace pendular::io {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> out;
    std::string cell;
    for (std::size_t i = 1; i < row.size(); ++i) {
        if (row[i] == '|') {
            const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
            out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
            cell.clear();
        } else {
            cell += row[i];
        }
    }
    return out;
}

unsigned appOfAbbreviation(const std::string& a) {
    for (const auto& app : KeyTable::applications())
        if (app.abbreviation == a) return app.app;
    return 0;
}

// A key of docs/cases.md's tables of system/controlDict and constant/*: the bits of the
// applications that read it (the ✓ (or any text) in the SL, SH, SB, BC columns; in a table
// without them, the applications named in its heading, unless the "used by" cell names some by
// their abbreviations, as "(SL, BC)" or "SL; SB random bed"), and its default cell without the
// backticks.
struct DocumentedKey {
    unsigned apps = 0;
    std::string defaultText;
};

std::map<std::string, DocumentedKey> documentedKeys() {
    std::ifstream in(std::string(PENDULAR_SOURCE_DIR) + "/docs/cases.md");
    EXPECT_TRUE(in) << "docs/cases.md";
    const std::regex heading(R"(^### `\[(\w+)\]`(.*)$)");
    const std::regex listed(R"(\(((SL|SH|SB|BC)(, (SL|SH|SB|BC))*)\))");
    const std::regex leading(R"(^(SL|SH|SB|BC); (SL|SH|SB|BC)\b)");
    std::map<std::string, DocumentedKey> keys;
    std::string line, section;
    unsigned headingApps = 0;
    std::vector<std::string> columns;
    std::smatch m;
    while (std::getline(in, line)) {
        if (std::regex_match(line, m, heading)) {
            section = m[1];
            headingApps = 0;
            for (const auto& app : KeyTable::applications())
                if (m[2].str().find(std::string(app.name)) != std::string::npos)
                    headingApps |= app.app;
            columns.clear();
        } else if (line.rfind("## ", 0) == 0) {
            section.clear();
        } else if (!section.empty() && line.rfind("| key |", 0) == 0) {
            columns = cells(line);
        } else if (!section.empty() && !columns.empty() && line.rfind("| `", 0) == 0) {
            const auto row = cells(line);
            const std::string name = row[0].substr(1, row[0].size() - 2);
            unsigned apps = 0;
            std::string defaultText;
            for (std::size_t c = 1; c < columns.size() && c < row.size(); ++c) {
                if (columns[c] == "default") {
                    std::remove_copy(row[c].begin(), row[c].end(), std::back_inserter(defaultText),
                                     '`');
                } else if (columns[c] == "used by") {
                    const std::string usedBy = row[c];
                    std::string found;
                    if (std::regex_search(usedBy, m, listed))
                        found = m[1];
                    else if (std::regex_search(usedBy, m, leading))
                        found = m[1].str() + ", " + m[2].str();
                    for (const std::string a : {"SL", "SH", "SB", "BC"})
                        if (found.find(a) != std::string::npos) apps |= appOfAbbreviation(a);
                } else if (!row[c].empty()) {
                    apps |= appOfAbbreviation(columns[c]);
                }
            }
            keys[section + "." + name] = {apps != 0 ? apps : headingApps, defaultText};
        } else if (line.empty()) {
            columns.clear();
        }
    }
    return keys;
}

std::string appsText(unsigned apps) {
    std::string s;
    for (const auto& app : KeyTable::applications())
        if (apps & app.app) s += std::string(s.empty() ? "" : " ") + std::string(app.abbreviation);
    return s;
}

TEST(KeyTable, DocsListExactlyItsKeysWithTheSameApplications) {
    const auto documented = documentedKeys();
    ASSERT_GT(documented.size(), 40u);
    std::set<std::string> inTable;
    for (const auto& spec : KeyTable::all()) {
        inTable.insert(spec.key);
        const auto it = documented.find(spec.key);
        if (it == documented.end()) {
            ADD_FAILURE() << spec.key << " is in io/KeyTable.cpp but not in docs/cases.md";
            continue;
        }
        EXPECT_EQ(appsText(it->second.apps), appsText(spec.apps))
            << spec.key << ": applications in docs/cases.md vs io/KeyTable.cpp";
    }
    for (const auto& [key, doc] : documented)
        EXPECT_TRUE(inTable.count(key)) << key << " is in docs/cases.md but not in io/KeyTable.cpp";
}

// Defaults live in the key table: docs/cases.md's default column says the same, and the
// readers' defaults are compared with it by checkKeyTable (the next tests and every run).
TEST(KeyTable, DocsGiveTheTableDefaults) {
    const auto documented = documentedKeys();
    std::size_t compared = 0;
    for (const auto& spec : KeyTable::all()) {
        const auto it = documented.find(spec.key);
        if (it == documented.end()) continue;  // reported by the test above
        EXPECT_EQ(it->second.defaultText, spec.defaultText)
            << spec.key << ": default in docs/cases.md vs io/KeyTable.cpp";
        ++compared;
    }
    EXPECT_EQ(compared, KeyTable::all().size());
}

TEST(KeyTable, RowsAreConsistent) {
    std::set<std::string> seen;
    for (const auto& spec : KeyTable::all()) {
        EXPECT_TRUE(seen.insert(spec.key).second) << spec.key << " twice";
        EXPECT_NE(spec.apps, 0u) << spec.key;
        EXPECT_NO_THROW(CaseDictionary::fileOfSection(spec.key.substr(0, spec.key.find('.'))))
            << spec.key;
        if (spec.kind == KeySpec::Kind::word) {
            EXPECT_FALSE(spec.words.empty()) << spec.key;
        }
        EXPECT_FALSE(spec.defaultText.empty()) << spec.key;
    }
}

// Defect 6 of issue 23: keys the run does not read were not checked at all.
TEST(KeyTable, KeysThatARunDoesNotReadAreStillChecked) {
    const auto refuse = [](const std::string& set) {
        try {
            CaseDictionary::fromOverrides({set});
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    for (const char* v : {"nan", "inf", "-inf", "1e400"}) {
        for (const char* key : {"run.maxStrain", "run.steadyTolerance", "run.steadyMinStrain",
                                "liquid.referenceTime", "liquid.fillingRate"}) {
            EXPECT_THAT(
                refuse(std::string(key) + "=" + v),
                HasSubstr(std::string("--set: ") + key + " = '" + v + "' is not a finite number"));
        }
    }
    EXPECT_EQ(refuse("run.maxStrain=-5"),
              "--set: run.maxStrain = -5 is out of range (allowed: 0 < value)");
    EXPECT_EQ(refuse("run.steadyTolerance=5"),
              "--set: run.steadyTolerance = 5 is out of range (allowed: 0 < value < 1)");
    EXPECT_THAT(refuse("liquid.contactAngle=9"),
                HasSubstr("--set: liquid.contactAngle = 9 is out of range (allowed: 0 <= value <= "
                          "1.57079632679)"));
    EXPECT_EQ(refuse("run.seed=2.5"),
              "--set: run.seed = '2.5' is not an integer (allowed: 0 <= value)");
    EXPECT_THAT(refuse("heat.model=cond"), HasSubstr("heat.model = 'cond' is not valid"));
    EXPECT_THAT(refuse("particles.diameters=1 nan"), HasSubstr("item 2 (nan) is not a finite"));
    EXPECT_EQ(refuse("run.endStrain=auto"), "accepted");
    EXPECT_EQ(refuse("run.endStrain=3"), "accepted");
    EXPECT_THAT(refuse("run.endStrain=car"), HasSubstr("run.endStrain = 'car'"));
    // A key outside the table is left to checkAllUsed, which lists the valid keys.
    EXPECT_EQ(refuse("run.endStrian=nan"), "accepted");
}

TEST(KeyTable, CheckingDoesNotCountAsReading) {
    const auto dict = CaseDictionary::fromOverrides({"run.maxStrain=30", "liquid.Gamma=0.1"});
    EXPECT_TRUE(dict.usedValues().empty());
    EXPECT_EQ(dict.unreadKeys(), (std::vector<std::string>{"liquid.Gamma", "run.maxStrain"}));
}

TEST(KeyTable, ReadersThatDisagreeWithTheTableAreProgrammingErrors) {
    const auto mismatch = [](const std::function<void(const CaseDictionary&)>& read) {
        const auto dict = CaseDictionary::fromOverrides({});
        read(dict);
        try {
            dict.checkKeyTable();
        } catch (const std::logic_error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(mismatch([](const CaseDictionary& d) {
                  d.getReal("run.maxStrain", 20.0, Range::positive());
                  d.getReal("run.averageFromStrain", 1.0, Range::rightOpen(0.0, 2.0));
                  d.getWord("liquid.model", "none", {"none", "A"});
                  d.markUsed("liquid.Gamma");
              }),
              "");
    EXPECT_THAT(mismatch([](const CaseDictionary& d) { d.markUsed("liquid.newKey"); }),
                HasSubstr("liquid.newKey is not in the key table"));
    EXPECT_THAT(mismatch([](const CaseDictionary& d) {
                    d.getReal("run.maxStrain", 20.0, Range::nonNegative());
                }),
                HasSubstr("run.maxStrain is read with the range 0 <= value"));
    EXPECT_THAT(
        mismatch([](const CaseDictionary& d) { d.getInt("run.maxStrain", 20, Range::positive()); }),
        HasSubstr("run.maxStrain is read as another kind"));
    EXPECT_THAT(mismatch([](const CaseDictionary& d) {
                    d.getWord("liquid.model", "none", {"none", "D"});
                }),
                HasSubstr("allows the word 'D'"));
    // A default other than the table's plain value; defaults that depend on other keys or on
    // the application ("endStrain/2; 0 with auto") are not compared.
    EXPECT_THAT(mismatch([](const CaseDictionary& d) {
                    d.getReal("run.maxStrain", 30.0, Range::positive());
                }),
                HasSubstr("run.maxStrain is read with the default 30, the key table's (and "
                          "docs/cases.md's) is 20"));
    EXPECT_THAT(mismatch([](const CaseDictionary& d) {
                    d.getReal("write.vtkInterval", 0.5, Range::nonNegative());
                }),
                HasSubstr("write.vtkInterval is read with the default 0.5"));
    EXPECT_THAT(
        mismatch([](const CaseDictionary& d) { d.getInt("run.seed", 2, Range::nonNegative()); }),
        HasSubstr("run.seed is read with the default 2"));
    EXPECT_THAT(mismatch([](const CaseDictionary& d) {
                    d.getWord("liquid.bridgeForce", "willett", {"none", "willett"});
                }),
                HasSubstr("liquid.bridgeForce is read with the default willett"));
    EXPECT_EQ(mismatch([](const CaseDictionary& d) {
                  d.getReal("write.vtkInterval", 0.0, Range::nonNegative());
                  d.getInt("run.seed", 1, Range::nonNegative());
                  d.getWord("liquid.bridgeForce", "none", {"none", "willett"});
                  d.getReal("run.averageFromStrain", 7.0, Range::nonNegative());
              }),
              "");
}

TEST(Range, Within) {
    EXPECT_TRUE(Range::open(0.0, 1.0).within(Range::positive()));
    EXPECT_TRUE(Range::closed(1.0, 2.0).within(Range::positive()));
    EXPECT_FALSE(Range::nonNegative().within(Range::positive()));
    EXPECT_TRUE(Range::positive().within(Range::nonNegative()));
    EXPECT_FALSE(Range::any().within(Range::positive()));
    EXPECT_TRUE(Range::any().within(Range::any()));
    EXPECT_FALSE(Range::closed(0.0, 1.0).within(Range::rightOpen(0.0, 1.0)));
    EXPECT_TRUE(Range::rightOpen(0.0, 0.5).within(Range::rightOpen(0.0, 1.0)));
}

}  // namespace
}  // namespace pendular::io
