// The key table: data only, in the order and with the columns of docs/cases.md.
#include "io/KeyTable.hpp"

#include <algorithm>

namespace pendular::io {

namespace {

using core::Range;
using Kind = KeySpec::Kind;

constexpr unsigned SL = KeySpec::shearFlowLiquid;
constexpr unsigned SH = KeySpec::shearFlowHeat;
constexpr unsigned SB = KeySpec::staticBed;
constexpr unsigned BC = KeySpec::binaryCollision;
constexpr unsigned shear = SL | SH;
constexpr unsigned liquid = SL | SB | BC;
constexpr unsigned heat = SH | SB;
constexpr unsigned moving = SL | SH | BC;  // the applications with a contact law

KeySpec real(std::string key, unsigned apps, Range range, std::string defaultText,
             std::vector<std::string> words = {}) {
    return {std::move(key), apps, Kind::real, range, std::move(words), std::move(defaultText)};
}

KeySpec integer(std::string key, unsigned apps, Range range, std::string defaultText) {
    return {std::move(key), apps, Kind::integer, range, {}, std::move(defaultText)};
}

KeySpec word(std::string key, unsigned apps, std::vector<std::string> words,
             std::string defaultText) {
    return {std::move(key),        apps, Kind::word, Range::any(), std::move(words),
            std::move(defaultText)};
}

KeySpec list(std::string key, unsigned apps, Range range, std::string defaultText) {
    return {std::move(key), apps, Kind::realList, range, {}, std::move(defaultText)};
}

std::vector<KeySpec> makeTable() {
    const double halfPi = 1.5707963267948966;
    return {
        // system/controlDict [run]
        real("run.endStrain", shear, Range::positive(), "required", {"auto"}),
        real("run.maxStrain", shear, Range::positive(), "20"),
        real("run.steadyTolerance", shear, Range::open(0.0, 1.0), "0.05"),
        real("run.steadyMinStrain", shear, Range::nonNegative(), "5"),
        real("run.averageFromStrain", shear, Range::nonNegative(), "endStrain/2; 0 with auto"),
        integer("run.stepsPerContactTime", moving, Range::atLeast(10.0),
                "50 (shear, Table 5); 64 (collision, Table 2)"),
        integer("run.seed", SL | SH | SB, Range::nonNegative(), "1"),
        integer("run.threads", SL | SH | SB, Range::atLeast(1.0), "1"),
        real("run.neighbourSkin", shear, Range::open(0.0, 1.0), "0.2"),
        real("run.innerSkin", shear, Range::rightOpen(0.0, 1.0), "0.03; 0 if neighbourSkin ≤ 0.03"),
        real("run.endTime", SB | BC, Range::positive(),
             "SB: endTransferTimes transfer times; BC: the time to close the gap plus 3 t_c"),
        real("run.endTransferTimes", SB, Range::positive(), "1000"),
        real("run.averageFromTime", SB, Range::nonNegative(), "0.8 endTime"),
        real("run.stepsPerTransferTime", SB, Range::atLeast(1.0), "50"),
        // system/controlDict [write]
        real("write.seriesInterval", SL | SH | SB, Range::positive(), "0.01; SB: endTime/200"),
        real("write.vtkInterval", SL | SH | SB | BC, Range::nonNegative(), "0 (none)"),
        real("write.checkpointInterval", shear, Range::nonNegative(),
             "0 (only at the end); points of a regimeMap shear sweep: 1"),
        real("write.progressInterval", SL | SH | SB | BC, Range::nonNegative(), "10"),
        integer("write.profileBins", SL | SH | SB, Range::atLeast(3.0), "15"),
        integer("write.sizeClasses", shear, Range::closed(1.0, 100.0), "4"),
        // constant/particleProperties [particles]
        real("particles.diameter", SL | SH | SB | BC, Range::positive(), "1e-3"),
        real("particles.density", SL | SH | SB | BC, Range::positive(), "1000"),
        real("particles.volumeFraction", SL | SH | SB, Range::open(0.0, 0.7), "required; SB: 0.64"),
        real("particles.boxLength", SL | SH | SB, Range::atLeast(4.0), "15"),
        word("particles.sizeDistribution", shear, {"mono", "uniform", "lognormal", "discrete"},
             "mono"),
        real("particles.sizeSpread", shear, Range::leftOpen(0.0, 0.8), "required there"),
        list("particles.diameters", shear, Range::positive(), "required there"),
        list("particles.numberFractions", shear, Range::positive(), "required there"),
        // [contact]
        word("contact.model", moving, {"linearSpringDashpot", "hertzMindlin"},
             "linearSpringDashpot"),
        real("contact.restitution", moving, Range::leftOpen(0.0, 1.0), "0.9"),
        real("contact.friction", moving, Range::nonNegative(), "0.1"),
        real("contact.poissonRatio", moving, Range::rightOpen(0.0, 0.5), "0.45"),
        real("contact.stiffnessRatio", moving, Range::positive(), "1"),
        real("contact.characteristicVelocity", moving, Range::positive(),
             "γ d_p; BC: the impact speed √(v² + v_t²)"),
        real("contact.stiffness", BC, Range::positive(), "– (Y is used)"),
        real("contact.youngsModulus", BC, Range::positive(), "5e6"),
        // [shear]
        real("shear.gammaStar", shear, Range::positive(), "required"),
        real("shear.shearRate", shear, Range::positive(), "10"),
        // [bed]
        word("bed.type", SB, {"random", "chain"}, "random"),
        integer("bed.chainLength", SB, Range::atLeast(2.0), "20"),
        // [collision]
        real("collision.velocity", BC, Range::positive(), "1"),
        real("collision.transverseVelocity", BC, Range::any(), "0"),
        real("collision.gap", BC, Range::closed(0.0, 5.0), "0.01"),
        real("collision.film0", BC, Range::closed(0.0, 100.0), "1"),
        real("collision.film1", BC, Range::closed(0.0, 100.0), "1"),
        // constant/transferProperties [liquid]
        word("liquid.model", liquid, {"none", "A", "B1", "B2", "C"},
             "required (SL, BC); SB: this or heat.model"),
        real("liquid.epsilon", liquid, Range::leftOpen(0.0, 0.1), "required"),
        real("liquid.Gamma", liquid, Range::positive(), "required there"),
        real("liquid.referenceTime", liquid, Range::positive(), "required in SB"),
        real("liquid.referenceTimeOverContactTime", liquid, Range::positive(),
             "required there, unless referenceTime"),
        real("liquid.fillingRate", liquid, Range::positive(), "1"),
        real("liquid.contactAngle", liquid, Range::closed(0.0, halfPi), "0"),
        word("liquid.bridgeLifetime", liquid, {"lian", "filmContact"},
             "lian; filmContact under rules = study2014"),
        word("liquid.mobileSharing", liquid, {"perBridge", "sharedAmongBridges"},
             "perBridge; sharedAmongBridges under rules = study2014"),
        word("liquid.rules", liquid, {"equations", "study2014"}, "– (the two keys decide)"),
        real("liquid.layerThickness", SL | SB, Range::positive(), "1"),
        word("liquid.bridgeForce", liquid, {"none", "willett", "rabinovich"}, "none"),
        word("liquid.viscousForce", liquid, {"none", "pitois"}, "none"),
        real("liquid.surfaceTension", liquid, Range::positive(), "required (or derived)"),
        real("liquid.viscosity", liquid, Range::positive(), "required (or derived)"),
        real("liquid.viscousMinSeparation", liquid, Range::leftOpen(0.0, 1.0), "1e-3"),
        word("liquid.viscousBelowMinSeparation", liquid, {"hold", "zero"}, "hold"),
        // [heat]
        word("heat.model", heat, {"none", "conduction"}, "required (SH); SB: this or liquid.model"),
        real("heat.Pe", heat, Range::positive(), "required there"),
        real("heat.conductivity", heat, Range::positive(), "required there"),
        real("heat.conductanceConstant", heat, Range::positive(), "1"),
        real("heat.heatCapacity", heat, Range::positive(), "1000"),
        real("heat.referenceTemperature", heat, Range::positive(), "1"),
        real("heat.layerThickness", SH | SB, Range::positive(), "1"),
    };
}

constexpr KeyTable::AppName appNames[] = {
    {KeySpec::shearFlowLiquid, "shearFlowLiquid", "SL"},
    {KeySpec::shearFlowHeat, "shearFlowHeat", "SH"},
    {KeySpec::staticBed, "staticBed", "SB"},
    {KeySpec::binaryCollision, "binaryCollision", "BC"},
};

}  // namespace

std::span<const KeySpec> KeyTable::all() {
    static const std::vector<KeySpec> table = makeTable();
    return table;
}

const KeySpec* KeyTable::find(std::string_view key) {
    const auto table = all();
    const auto it = std::find_if(table.begin(), table.end(),
                                 [key](const KeySpec& spec) { return spec.key == key; });
    return it == table.end() ? nullptr : &*it;
}

std::span<const KeyTable::AppName> KeyTable::applications() { return appNames; }

}  // namespace pendular::io
