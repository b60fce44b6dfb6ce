// The table of every case key: which applications read it, its kind, its static range or words.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/Range.hpp"

namespace pendular::io {

/// One key of the case files, as docs/cases.md lists it.
struct KeySpec {
    /// The applications that accept the key (bits, in the column order of docs/cases.md).
    enum App : unsigned {
        shearFlowLiquid = 1u,
        shearFlowHeat = 2u,
        staticBed = 4u,
        binaryCollision = 8u,
    };
    /// The type of the value: a real, an integer, a boolean, one word of a list, a list of
    /// reals, or free text.
    enum class Kind { real, integer, boolean, word, realList, text };

    std::string key;  ///< section.key
    unsigned apps;    ///< the App bits of the applications that accept the key
    Kind kind;
    /// real, integer, realList (each item): the widest range any case allows; a reader may
    /// check a narrower one that depends on other keys (e.g. run.innerSkin < neighbourSkin).
    core::Range range;
    /// word: the allowed words; real: words allowed instead of a number (run.endStrain = auto).
    std::vector<std::string> words;
    /// The default as docs/cases.md gives it (KeyTableTest compares them), or "required"; where it
    /// is one plain value, CaseDictionary::checkKeyTable refuses a reader with another default.
    std::string defaultText;

    bool readBy(App app) const { return (apps & app) != 0; }
};

/// The single list of every key of system/controlDict, constant/particleProperties and
/// constant/transferProperties. CaseDictionary checks every key a case gives against it (kind
/// and static range, whether or not the run reads the key), the typed getters check that the
/// keys they read are in it with a range inside its range, and the tests check that
/// docs/cases.md lists exactly these keys and give each of them hostile values.
class KeyTable {
public:
    /// Every key, in the order of docs/cases.md.
    static std::span<const KeySpec> all();
    /// The key's row, or nullptr for a key that is not in the table.
    static const KeySpec* find(std::string_view key);
    /// The applications of the App bits, in their column order: {bit, name, abbreviation}.
    struct AppName {
        KeySpec::App app;
        std::string_view name;
        std::string_view abbreviation;
    };
    static std::span<const AppName> applications();
};

}  // namespace pendular::io
