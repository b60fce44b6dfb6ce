// Tests of CaseDictionary and Range: reading a case, overrides, defaults and every error message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "TempDirectory.hpp"
#include "io/CaseDictionary.hpp"

namespace pendular::io {
namespace {

using ::testing::HasSubstr;

const std::string controlDict = "system/controlDict";
const std::string particleProperties = "constant/particleProperties";
const std::string transferProperties = "constant/transferProperties";

// The message of the InputError thrown by f; fails the test if f does not throw one.
std::string inputErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return {};
}

// The tests of a getter's own messages use keys that are not in io::KeyTable (e.g. run.workers
// for run.threads): read() checks the table's keys itself, with the same messages, before any
// getter runs (KeyTableTest).
class CaseDictionaryTest : public ::testing::Test {
protected:
    CaseDictionary readCase(const std::vector<std::string>& overrides = {}) const {
        return CaseDictionary::read(dir_.path(), overrides);
    }
    test::TempDirectory dir_;
};

// ---------------------------------------------------------------------------------------------
// Reading and typed access

TEST_F(CaseDictionaryTest, ReadsAllThreeFiles) {
    dir_.write(controlDict,
               "# run control\n"
               "[run]\n"
               "endStrain = 20   # total strain\n"
               "stepsPerContactTime = 80\n"
               "[write]\n"
               "vtkInterval = 0.5\n");
    dir_.write(particleProperties,
               "[particles]\n"
               "volumeFraction = 0.3\n"
               "[contact]\n"
               "model = linearSpringDashpot\n");
    dir_.write(transferProperties,
               "[liquid]\n"
               "model = B2\n"
               "Gamma = 1e-3\n"
               "[heat]\n"
               "enabled = yes\n"
               "title = a b c\n");
    const auto dict = readCase();

    EXPECT_DOUBLE_EQ(dict.getReal("run.endStrain", Range::positive()), 20.0);
    EXPECT_EQ(dict.getInt("run.stepsPerContactTime", 50, Range::atLeast(1)), 80);
    EXPECT_DOUBLE_EQ(dict.getReal("write.vtkInterval", Range::positive()), 0.5);
    EXPECT_DOUBLE_EQ(dict.getReal("particles.volumeFraction", Range::open(0.0, 0.7)), 0.3);
    EXPECT_EQ(dict.getWord("contact.model", "linearSpringDashpot", {"linearSpringDashpot"}),
              "linearSpringDashpot");
    EXPECT_EQ(dict.getWord("liquid.model", "none", {"none", "A", "B1", "B2", "C"}), "B2");
    EXPECT_DOUBLE_EQ(dict.getReal("liquid.Gamma", Range::positive()), 1e-3);
    EXPECT_TRUE(dict.getBool("heat.enabled", false));
    EXPECT_EQ(dict.getString("heat.title", ""), "a b c");
    EXPECT_NO_THROW(dict.checkAllUsed());

    const auto entries = dict.entries();
    EXPECT_EQ(entries.size(), 9u);
    EXPECT_EQ(entries.at("liquid.Gamma"), "1e-3");
    EXPECT_EQ(entries.at("run.endStrain"), "20");
}

TEST_F(CaseDictionaryTest, DefaultsApplyWhenKeysAreAbsent) {
    const auto dict = readCase();  // no case files at all: every file is empty
    EXPECT_TRUE(dict.entries().empty());
    EXPECT_DOUBLE_EQ(dict.getReal("particles.diameter", 1e-3, Range::positive()), 1e-3);
    EXPECT_EQ(dict.getInt("run.seed", 1, Range::any()), 1);
    EXPECT_FALSE(dict.getBool("run.verbose", false));
    EXPECT_TRUE(dict.getBool("run.progress", true));
    EXPECT_EQ(dict.getWord("liquid.model", "none", {"none", "A"}), "none");
    EXPECT_EQ(dict.getString("write.prefix", "particles"), "particles");
    EXPECT_FALSE(dict.findReal("run.endTime", Range::positive()).has_value());
    EXPECT_FALSE(dict.contains("run.endTime"));
    EXPECT_NO_THROW(dict.checkAllUsed());
}

TEST_F(CaseDictionaryTest, FindRealReturnsAPresentValue) {
    dir_.write(controlDict, "[run]\nendTime = 0.25\n");
    const auto dict = readCase();
    EXPECT_TRUE(dict.contains("run.endTime"));
    const auto endTime = dict.findReal("run.endTime", Range::positive());
    ASSERT_TRUE(endTime.has_value());
    EXPECT_DOUBLE_EQ(*endTime, 0.25);
}

TEST_F(CaseDictionaryTest, AcceptsNumberSpellings) {
    const auto dict = CaseDictionary::fromOverrides(
        {"run.a=1e-3", "run.b=+2", "run.c=-0.5", "run.d=.5", "run.e=7", "run.f=-12", "run.g=3E2"});
    EXPECT_DOUBLE_EQ(dict.getReal("run.a", Range::any()), 1e-3);
    EXPECT_DOUBLE_EQ(dict.getReal("run.b", Range::any()), 2.0);
    EXPECT_DOUBLE_EQ(dict.getReal("run.c", Range::any()), -0.5);
    EXPECT_DOUBLE_EQ(dict.getReal("run.d", Range::any()), 0.5);
    EXPECT_DOUBLE_EQ(dict.getReal("run.e", Range::any()), 7.0);  // an integer is a real too
    EXPECT_EQ(dict.getInt("run.f", Range::any()), -12);
    EXPECT_DOUBLE_EQ(dict.getReal("run.g", Range::any()), 300.0);
}

TEST_F(CaseDictionaryTest, BooleanSpellings) {
    const auto dict = CaseDictionary::fromOverrides(
        {"run.a=true", "run.b=no", "run.c=On", "run.d=0", "run.e=1", "run.f=FALSE"});
    EXPECT_TRUE(dict.getBool("run.a", false));
    EXPECT_FALSE(dict.getBool("run.b", true));
    EXPECT_TRUE(dict.getBool("run.c", false));
    EXPECT_FALSE(dict.getBool("run.d", true));
    EXPECT_TRUE(dict.getBool("run.e", false));
    EXPECT_FALSE(dict.getBool("run.f", true));
}

TEST_F(CaseDictionaryTest, MissingCaseDirectoryIsAnInputError) {
    const auto message = inputErrorOf([&] { CaseDictionary::read(dir_.path() / "doesNotExist"); });
    EXPECT_THAT(message, HasSubstr("doesNotExist"));
    EXPECT_THAT(message, HasSubstr("does not exist"));
}

// ---------------------------------------------------------------------------------------------
// Overrides

TEST_F(CaseDictionaryTest, OverridesWinOverFilesAndLaterOverridesWin) {
    dir_.write(particleProperties, "[particles]\nvolumeFraction = 0.3\ndensity = 2500\n");
    const auto dict =
        readCase({"particles.volumeFraction=0.5", "shear.gammaStar = 0.1", "shear.gammaStar=0.2"});
    EXPECT_DOUBLE_EQ(dict.getReal("particles.volumeFraction", Range::open(0.0, 0.7)), 0.5);
    EXPECT_DOUBLE_EQ(dict.getReal("particles.density", Range::positive()), 2500.0);
    EXPECT_DOUBLE_EQ(dict.getReal("shear.gammaStar", Range::positive()), 0.2);
    EXPECT_EQ(dict.entries().at("particles.volumeFraction"), "0.5");
}

TEST_F(CaseDictionaryTest, OverriddenValueErrorsNameSetAsOrigin) {
    dir_.write(particleProperties, "[particles]\nfraction = 0.3\n");
    const auto dict = readCase({"particles.fraction=0.8"});
    EXPECT_EQ(inputErrorOf([&] { dict.getReal("particles.fraction", Range::open(0.0, 0.7)); }),
              "--set: particles.fraction = 0.8 is out of range (allowed: 0 < value < 0.7)");
}

TEST_F(CaseDictionaryTest, OverrideValueMayContainEquals) {
    const auto dict = CaseDictionary::fromOverrides({"write.label=a=b"});
    EXPECT_EQ(dict.getString("write.label", ""), "a=b");
}

TEST_F(CaseDictionaryTest, MalformedOverridesNameSetAndTheText) {
    for (const std::string text : {"particles.volumeFraction", "volumeFraction=0.3", "=0.3", ".x=1",
                                   "run.=1", "run.seed=", "run seed=1", "nosuchsection.key=1"}) {
        SCOPED_TRACE(text);
        const auto fromRead = inputErrorOf([&] { readCase({text}); });
        EXPECT_THAT(fromRead, HasSubstr("--set"));
        EXPECT_THAT(fromRead, HasSubstr("'" + text + "'"));
        EXPECT_THAT(fromRead, HasSubstr("section.key=value"));
        const auto fromOverrides = inputErrorOf([&] { CaseDictionary::fromOverrides({text}); });
        EXPECT_EQ(fromOverrides, fromRead);
    }
    EXPECT_THAT(inputErrorOf([&] { readCase({"nosuchsection.key=1"}); }),
                HasSubstr("unknown section [nosuchsection]"));
}

// ---------------------------------------------------------------------------------------------
// Unknown keys

TEST_F(CaseDictionaryTest, UnknownKeyListsTheValidKeysOfItsSection) {
    dir_.write(controlDict, "[run]\nendStrian = 20\naverageFromStrain = 5\n");
    const auto dict = readCase();
    EXPECT_DOUBLE_EQ(dict.getReal("run.endStrain", 10.0, Range::positive()), 10.0);
    dict.getReal("run.averageFromStrain", 0.0, Range::nonNegative());
    dict.getInt("run.stepsPerContactTime", 50, Range::atLeast(1));
    EXPECT_EQ(inputErrorOf([&] { dict.checkAllUsed(); }),
              "system/controlDict:2: unknown key run.endStrian (valid keys in [run]: "
              "averageFromStrain, endStrain, stepsPerContactTime)");
}

TEST_F(CaseDictionaryTest, UnknownKeyInASectionNobodyReads) {
    dir_.write(transferProperties, "[heat]\nPe = 3\n");
    const auto dict = readCase();
    const auto message = inputErrorOf([&] { dict.checkAllUsed(); });
    EXPECT_THAT(message, HasSubstr("constant/transferProperties:2: unknown key heat.Pe"));
    EXPECT_THAT(message, HasSubstr("[heat]"));
}

TEST_F(CaseDictionaryTest, UnknownKeyFromAnOverrideNamesSet) {
    const auto dict = readCase({"run.endStrian=3"});
    dict.getReal("run.endStrain", 10.0, Range::positive());
    EXPECT_EQ(inputErrorOf([&] { dict.checkAllUsed(); }),
              "--set: unknown key run.endStrian (valid keys in [run]: endStrain)");
}

TEST_F(CaseDictionaryTest, ContainsDoesNotConsumeButMarkUsedDoes) {
    const auto dict = CaseDictionary::fromOverrides({"run.endTime=1", "write.extra=x"});
    EXPECT_TRUE(dict.contains("run.endTime"));
    dict.markUsed("write.extra");
    EXPECT_THAT(inputErrorOf([&] { dict.checkAllUsed(); }),
                HasSubstr("unknown key run.endTime (valid keys in [run]: endTime)"));
    dict.getReal("run.endTime", Range::positive());
    EXPECT_NO_THROW(dict.checkAllUsed());
}

// ---------------------------------------------------------------------------------------------
// Missing required keys and wrong types

TEST_F(CaseDictionaryTest, MissingRequiredKeyNamesFileKeyAndRange) {
    const auto dict = readCase();
    EXPECT_EQ(
        inputErrorOf([&] { dict.getReal("particles.volumeFraction", Range::open(0.0, 0.7)); }),
        "constant/particleProperties: missing required key particles.volumeFraction "
        "(allowed: 0 < value < 0.7)");
    EXPECT_EQ(inputErrorOf([&] { dict.getInt("run.seed", Range::atLeast(0)); }),
              "system/controlDict: missing required key run.seed (allowed: 0 <= value)");
}

TEST_F(CaseDictionaryTest, NonIntegerIsATypeError) {
    dir_.write(controlDict, "[run]\nsteps = abc\ncount = 50.5\nworkers = 1e3\n");
    const auto dict = readCase();
    const auto message = inputErrorOf([&] { dict.getInt("run.steps", 50, Range::atLeast(1)); });
    EXPECT_THAT(message, HasSubstr("system/controlDict:2: run.steps = 'abc' is not an integer"));
    EXPECT_THAT(message, HasSubstr("(allowed: 1 <= value)"));
    EXPECT_THAT(inputErrorOf([&] { dict.getInt("run.count", 1, Range::any()); }),
                HasSubstr("system/controlDict:3: run.count = '50.5' is not an integer"));
    EXPECT_THAT(inputErrorOf([&] { dict.getInt("run.workers", 1, Range::atLeast(1)); }),
                HasSubstr("run.workers = '1e3' is not an integer"));
}

TEST_F(CaseDictionaryTest, NonNumberIsATypeError) {
    for (const std::string bad :
         {"0.5x", "abc", "nan", "NaN", "inf", "-inf", "infinity", "1e999", "0x10", "1,5", "--1"}) {
        SCOPED_TRACE(bad);
        dir_.write(particleProperties, "[particles]\nmass = " + bad + "\n");
        const auto dict = readCase();
        const auto message =
            inputErrorOf([&] { dict.getReal("particles.mass", 1000.0, Range::positive()); });
        EXPECT_THAT(message, HasSubstr("constant/particleProperties:2: particles.mass = '" + bad +
                                       "' is not a finite number"));
        EXPECT_THAT(message, HasSubstr("(allowed: 0 < value)"));
    }
}

TEST_F(CaseDictionaryTest, EmptyValueIsATypeError) {
    dir_.write(particleProperties, "[particles]\nmass =\n");
    const auto dict = readCase();
    EXPECT_THAT(inputErrorOf([&] { dict.getReal("particles.mass", Range::positive()); }),
                HasSubstr("particles.mass = '' is not a finite number"));
}

TEST_F(CaseDictionaryTest, NonBooleanIsATypeError) {
    const auto dict = CaseDictionary::fromOverrides({"run.progress=maybe"});
    const auto message = inputErrorOf([&] { dict.getBool("run.progress", true); });
    EXPECT_THAT(message, HasSubstr("--set: run.progress = 'maybe' is not a boolean"));
    EXPECT_THAT(message, HasSubstr("true, false"));
}

TEST_F(CaseDictionaryTest, WordNotInListNamesTheAllowedWords) {
    dir_.write(transferProperties, "[liquid]\nlaw = D\n");
    const auto dict = readCase();
    EXPECT_EQ(inputErrorOf([&] {
                  dict.getWord("liquid.law", "none", {"none", "A", "B1", "B2", "C"});
              }),
              "constant/transferProperties:2: liquid.law = 'D' is not valid "
              "(allowed: none, A, B1, B2, C)");
}

TEST_F(CaseDictionaryTest, WordsAreCaseSensitive) {
    const auto dict = CaseDictionary::fromOverrides({"liquid.law=b1"});
    EXPECT_THAT(inputErrorOf([&] {
                    dict.getWord("liquid.law", "none", {"none", "B1"});
                }),
                HasSubstr("'b1' is not valid"));
}

// ---------------------------------------------------------------------------------------------
// Out of range, for each kind of Range

struct RangeCase {
    const char* name;
    Range range;
    std::vector<std::string> inside;
    std::vector<std::string> outside;
    const char* description;
};

// Beyond 1e+-100 a real is refused whatever its range: products of a few such inputs overflow or
// underflow (docs/cases.md, "Every key is checked").
TEST_F(CaseDictionaryTest, MagnitudesBeyondTheBoundsAreRefused) {
    for (const char* v : {"0", "1e-100", "1e100", "-1e100", "-1e-100", "5"}) {
        const auto dict = CaseDictionary::fromOverrides({std::string("contact.coefficient=") + v});
        EXPECT_NO_THROW(dict.getReal("contact.coefficient", Range::any())) << v;
    }
    for (const char* v : {"1e-101", "1e101", "-1e101", "1e300", "1e-300", "4.9e-324"}) {
        dir_.write(particleProperties, std::string("[contact]\ncoefficient = ") + v + "\n");
        const auto dict = readCase();
        EXPECT_EQ(inputErrorOf([&] { dict.getReal("contact.coefficient", Range::any()); }),
                  std::string("constant/particleProperties:2: contact.coefficient = ") + v +
                      " is beyond the magnitudes a case may give (allowed: 0, or 1e-100 <= "
                      "|value| <= 1e100)");
    }
}

TEST_F(CaseDictionaryTest, OutOfRangeForEveryRangeKind) {
    const std::vector<RangeCase> cases{
        {"positive", Range::positive(), {"1e-100", "5"}, {"0", "-1"}, "0 < value"},
        {"nonNegative", Range::nonNegative(), {"0", "3"}, {"-1e-9"}, "0 <= value"},
        {"open",
         Range::open(0.0, 0.7),
         {"1e-9", "0.3", "0.6999"},
         {"0", "0.7", "0.8"},
         "0 < value < 0.7"},
        {"closed",
         Range::closed(0.0, 1.0),
         {"0", "0.5", "1"},
         {"-0.1", "1.0001"},
         "0 <= value <= 1"},
        {"leftOpen", Range::leftOpen(0.0, 1.0), {"1", "0.5"}, {"0", "1.5"}, "0 < value <= 1"},
        {"atLeast", Range::atLeast(1.0), {"1", "100"}, {"0.999"}, "1 <= value"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        EXPECT_EQ(c.range.describe(), c.description);
        for (const auto& v : c.inside) {
            const auto dict = CaseDictionary::fromOverrides({"contact.coefficient=" + v});
            EXPECT_NO_THROW(dict.getReal("contact.coefficient", c.range)) << v;
        }
        for (const auto& v : c.outside) {
            dir_.write(particleProperties, "[contact]\ncoefficient = " + v + "\n");
            const auto dict = readCase();
            EXPECT_EQ(inputErrorOf([&] { dict.getReal("contact.coefficient", c.range); }),
                      "constant/particleProperties:2: contact.coefficient = " + v +
                          " is out of range (allowed: " + c.description + ")");
        }
    }
}

TEST_F(CaseDictionaryTest, RealListsAreSplitAtSpacesAndCommas) {
    dir_.write(particleProperties, "[particles]\ndiameters = 0.8 1.2,  2e0\n");
    const auto dict = readCase();
    EXPECT_EQ(dict.getRealList("particles.diameters", Range::positive()),
              (std::vector<double>{0.8, 1.2, 2.0}));
    EXPECT_EQ(dict.usedValues().at("particles.diameters").value, "0.8 1.2 2");
}

TEST_F(CaseDictionaryTest, RealListErrorsNameTheItem) {
    dir_.write(particleProperties, "[particles]\nsizes = 0.8 -1\nfractions = 0.5 x\n");
    const auto dict = readCase();
    EXPECT_EQ(inputErrorOf([&] { dict.getRealList("particles.sizes", Range::positive()); }),
              particleProperties +
                  ":2: particles.sizes = '0.8 -1': item 2 (-1) is out of range (allowed: 0 < "
                  "value)");
    EXPECT_THAT(inputErrorOf([&] { dict.getRealList("particles.fractions", Range::positive()); }),
                HasSubstr(":3: particles.fractions = '0.5 x': item 2 (x) is not a finite number"));
    EXPECT_THAT(inputErrorOf([&] { dict.getRealList("particles.missing", Range::positive()); }),
                HasSubstr("missing required key particles.missing"));
    const auto empty = CaseDictionary::fromOverrides({"particles.sizes= , "});
    EXPECT_THAT(inputErrorOf([&] { empty.getRealList("particles.sizes", Range::positive()); }),
                HasSubstr("is empty"));
}

TEST_F(CaseDictionaryTest, IntegerOutOfRange) {
    dir_.write(controlDict, "[run]\nworkers = 0\n");
    const auto dict = readCase();
    EXPECT_EQ(inputErrorOf([&] { dict.getInt("run.workers", 1, Range::atLeast(1)); }),
              "system/controlDict:2: run.workers = 0 is out of range (allowed: 1 <= value)");
}

TEST_F(CaseDictionaryTest, OptionalRealIsRangeChecked) {
    const auto dict = CaseDictionary::fromOverrides({"run.stopTime=-1"});
    EXPECT_THAT(inputErrorOf([&] { dict.findReal("run.stopTime", Range::positive()); }),
                HasSubstr("--set: run.stopTime = -1 is out of range (allowed: 0 < value)"));
}

// Models in the physics library refuse a value that does not fit the rest of the case through
// core::Dictionary: the case dictionary's answer names the file and line.
TEST_F(CaseDictionaryTest, RejectThroughTheCoreInterfaceNamesTheFileAndLine) {
    dir_.write(transferProperties, "[liquid]\nmodel = C\nviscosity = 2\n");
    const auto dict = readCase();
    const core::Dictionary& physics = dict;
    physics.getReal("liquid.viscosity", Range::positive());
    EXPECT_EQ(inputErrorOf([&] { physics.reject("liquid.viscosity", "does not fit"); }),
              "constant/transferProperties:3: liquid.viscosity = 2 does not fit");
}

// ---------------------------------------------------------------------------------------------
// File structure errors

TEST_F(CaseDictionaryTest, KeyInTheWrongFile) {
    dir_.write(controlDict, "[run]\nendStrain = 1\n[liquid]\nmodel = A\n");
    EXPECT_EQ(inputErrorOf([&] { readCase(); }),
              "system/controlDict:4: liquid.model = 'A' is in the wrong file "
              "(section [liquid] belongs in constant/transferProperties)");
}

TEST_F(CaseDictionaryTest, KeyInTheWrongFileFromParticleProperties) {
    dir_.write(particleProperties, "[write]\nvtkInterval = 1\n");
    EXPECT_THAT(inputErrorOf([&] { readCase(); }),
                HasSubstr("constant/particleProperties:2: write.vtkInterval = '1' is in the wrong "
                          "file (section [write] belongs in system/controlDict)"));
}

TEST_F(CaseDictionaryTest, UnknownSectionInAFile) {
    dir_.write(transferProperties, "[liquids]\nmodel = A\n");
    const auto message = inputErrorOf([&] { readCase(); });
    EXPECT_THAT(message, HasSubstr("constant/transferProperties:2: liquids.model = 'A'"));
    EXPECT_THAT(message, HasSubstr("unknown section [liquids]"));
    EXPECT_THAT(message, HasSubstr("liquid, heat"));
}

TEST_F(CaseDictionaryTest, KeyOutsideAnySection) {
    dir_.write(controlDict, "endStrain = 1\n");
    const auto message = inputErrorOf([&] { readCase(); });
    EXPECT_THAT(message, HasSubstr("system/controlDict:1: endStrain = '1' is outside any section"));
    EXPECT_THAT(message, HasSubstr("run, write"));
}

TEST_F(CaseDictionaryTest, DuplicateKeyInAFile) {
    dir_.write(controlDict, "[run]\nendStrain = 1\n[run]\nendStrain = 2\n");
    EXPECT_EQ(inputErrorOf([&] { readCase(); }),
              "system/controlDict:4: run.endStrain is given more than once (also on line 2)");
}

TEST_F(CaseDictionaryTest, SyntaxErrorNamesTheFileAndTheLine) {
    dir_.write(particleProperties, "[particles]\nvolumeFraction 0.3\n");
    const auto message = inputErrorOf([&] { readCase(); });
    EXPECT_THAT(message, HasSubstr("constant/particleProperties:2: syntax error"));
    EXPECT_THAT(message, HasSubstr("volumeFraction 0.3"));
}

// ---------------------------------------------------------------------------------------------
// Line numbers and what is not text (IniFile does the parsing; see IniFileTest)

TEST_F(CaseDictionaryTest, EveryMessageAboutAValueFromAFileGivesItsLine) {
    dir_.write(particleProperties,
               "# particles and contacts\n"
               "\n"
               "[particles]\n"
               "diameter = 1e-3   # [m]\n"
               "mass = heavy\n"
               "\n"
               "[contact]\n"
               "law = hertz\n"
               "grip = yes\n"
               "\n"
               "\n"
               "coefficient = 2\n"
               "ratio = 1\n");
    const auto dict = readCase({"contact.ratio=-1"});
    EXPECT_EQ(inputErrorOf([&] { dict.getReal("contact.coefficient", Range::leftOpen(0.0, 1.0)); }),
              "constant/particleProperties:12: contact.coefficient = 2 is out of range "
              "(allowed: 0 < value <= 1)");
    EXPECT_THAT(inputErrorOf([&] { dict.getReal("particles.mass", Range::positive()); }),
                HasSubstr("constant/particleProperties:5: particles.mass = 'heavy' is not a "
                          "finite number"));
    EXPECT_THAT(inputErrorOf([&] { dict.getWord("contact.law", "none", {"none"}); }),
                HasSubstr("constant/particleProperties:8: contact.law = 'hertz' is not valid"));
    EXPECT_THAT(inputErrorOf([&] { dict.getInt("contact.grip", 1, Range::any()); }),
                HasSubstr("constant/particleProperties:9: contact.grip = 'yes' is not an "
                          "integer"));
    // An override replaces the file's value, and its messages name --set, without a line.
    EXPECT_EQ(inputErrorOf([&] { dict.getReal("contact.ratio", Range::positive()); }),
              "--set: contact.ratio = -1 is out of range (allowed: 0 < value)");
    EXPECT_THAT(inputErrorOf([&] { dict.checkAllUsed(); }),
                HasSubstr("constant/particleProperties:4: unknown key particles.diameter"));
}

TEST_F(CaseDictionaryTest, LineNumbersCountCrlfLineEnds) {
    dir_.write(controlDict, "[run]\r\nendStrain = 2\r\n\r\nworkers = 0\r\n");
    const auto dict = readCase();
    EXPECT_DOUBLE_EQ(dict.getReal("run.endStrain", Range::positive()), 2.0);
    EXPECT_EQ(inputErrorOf([&] { dict.getInt("run.workers", 1, Range::atLeast(1)); }),
              "system/controlDict:4: run.workers = 0 is out of range (allowed: 1 <= value)");
}

TEST_F(CaseDictionaryTest, AFileWithAByteOrderMarkIsRefused) {
    dir_.write(transferProperties, "\xEF\xBB\xBF[liquid]\nmodel = C\n");
    EXPECT_EQ(inputErrorOf([&] { readCase(); }),
              "constant/transferProperties: starts with a UTF-8 byte-order mark; save it without "
              "BOM");
}

TEST_F(CaseDictionaryTest, BinaryGarbageIsReportedByLineNotEchoed) {
    struct Garbage {
        std::string text;
        std::string message;
    };
    const std::string nul(1, '\0');
    const std::vector<Garbage> cases{
        {"[liquid]\nmodel = C\nGamma = 1" + nul + nul + "\n",
         "constant/transferProperties:3: contains a NUL byte at column 10; is it a text file?"},
        {"[liquid]\nmodel = \xFF\xFE"
         "C\n",
         "constant/transferProperties:2: contains bytes that are not UTF-8 text (0xff at column "
         "9); is it a text file? save it as UTF-8"},
        {"[liquid]\nmodel = \xC0\xAF\n",  // an overlong '/'
         "constant/transferProperties:2: contains bytes that are not UTF-8 text (0xc0 at column "
         "9); is it a text file? save it as UTF-8"},
        {"[liquid]\nmodel = \x1B[31mC\n",
         "constant/transferProperties:2: contains the control character 0x1b (escape) at "
         "column 9; case files are plain text"},
        {"[liquid]\rmodel = C\r",
         "constant/transferProperties:1: contains the control character 0x0d (a carriage "
         "return inside a line) at column 9; case files are plain text"},
        {"\x89HDF\r\n\x1A\n",  // the start of an HDF5 file
         "constant/transferProperties:1: contains bytes that are not UTF-8 text (0x89 at column "
         "1); is it a text file? save it as UTF-8"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.message);
        dir_.write(transferProperties, c.text);
        const auto message = inputErrorOf([&] { readCase(); });
        EXPECT_EQ(message, c.message);
        for (const char ch : message) {
            EXPECT_TRUE(ch >= 0x20 && ch < 0x7F) << "unprintable byte in the message";
        }
    }
}

TEST_F(CaseDictionaryTest, UnicodeTextInCommentsAndValuesIsFine) {
    dir_.write(particleProperties,
               "# ρ_p in kg/m³, d_p in m\n[particles]\ndensity = 2500  # ≈ glass\n");
    const auto dict = readCase({"write.title=Fig. 7 — φ sweep"});
    EXPECT_DOUBLE_EQ(dict.getReal("particles.density", Range::positive()), 2500.0);
    EXPECT_EQ(dict.getString("write.title", ""), "Fig. 7 — φ sweep");
}

TEST_F(CaseDictionaryTest, ModelsReadThroughTheCoreDictionaryInterface) {
    dir_.write(particleProperties, "[contact]\nrestitution = 0.8\ngrip = -1\n");
    const auto dict = readCase();
    const core::Dictionary& coefficients = dict;
    EXPECT_DOUBLE_EQ(coefficients.getReal("contact.restitution", Range::leftOpen(0.0, 1.0)), 0.8);
    EXPECT_TRUE(coefficients.contains("contact.grip"));
    EXPECT_EQ(
        inputErrorOf([&] { coefficients.getReal("contact.grip", 0.1, Range::nonNegative()); }),
        "constant/particleProperties:3: contact.grip = -1 is out of range "
        "(allowed: 0 <= value)");
    EXPECT_NO_THROW(dict.checkAllUsed());
}

TEST(CaseDictionaryStatic, FileOfSection) {
    EXPECT_EQ(CaseDictionary::fileOfSection("run"), "system/controlDict");
    EXPECT_EQ(CaseDictionary::fileOfSection("write"), "system/controlDict");
    for (const char* s : {"particles", "contact", "shear", "packing", "chain", "collision"}) {
        EXPECT_EQ(CaseDictionary::fileOfSection(s), "constant/particleProperties") << s;
    }
    EXPECT_EQ(CaseDictionary::fileOfSection("liquid"), "constant/transferProperties");
    EXPECT_EQ(CaseDictionary::fileOfSection("heat"), "constant/transferProperties");
    EXPECT_THROW(CaseDictionary::fileOfSection("nosuch"), std::invalid_argument);
}

TEST(CaseDictionaryStatic, DefaultOutsideItsRangeIsAProgrammingError) {
    const auto dict = CaseDictionary::fromOverrides({});
    EXPECT_THROW(dict.getReal("run.endStrain", -1.0, Range::positive()), std::logic_error);
    EXPECT_THROW(dict.getWord("liquid.model", "X", {"none", "A"}), std::logic_error);
}

}  // namespace
}  // namespace pendular::io
