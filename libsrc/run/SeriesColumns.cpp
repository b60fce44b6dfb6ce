// The series columns of shear runs and static beds, each defined once.
#include "run/SeriesColumns.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "run/RunKeys.hpp"

namespace pendular::run {

namespace {

enum class Unit { seconds, one, flux, gradient };

/// One column; "{}" in the description stands for the quantity's name ("liquid", "heat").
struct Definition {
    const char* name;
    Unit unit;
    const char* description;
    double (*value)(const RunSample&);
};

using S = const RunSample&;
const std::array definitions{
    Definition{keys::time, Unit::seconds, "simulation time", [](S s) { return s.time; }},
    Definition{keys::strain, Unit::one, "shear strain gamma t", [](S s) { return s.strain; }},
    Definition{keys::qcondX, Unit::flux, "conductive {} flux, x (Eq. 31)",
               [](S s) { return s.transport.qCond.x(); }},
    Definition{keys::qcondY, Unit::flux, "conductive {} flux, y (Eq. 31)",
               [](S s) { return s.transport.qCond.y(); }},
    Definition{keys::qcondZ, Unit::flux, "conductive {} flux, z (Eq. 31)",
               [](S s) { return s.transport.qCond.z(); }},
    Definition{keys::qconvX, Unit::flux, "convective {} flux, x",
               [](S s) { return s.transport.qConv.x(); }},
    Definition{keys::qconvY, Unit::flux, "convective {} flux, y",
               [](S s) { return s.transport.qConv.y(); }},
    Definition{keys::qconvZ, Unit::flux, "convective {} flux, z",
               [](S s) { return s.transport.qConv.z(); }},
    Definition{keys::qcondStar, Unit::one,
               "scaled conductive flux, imposed gradient (Eq. 32, 43-44 or 30)",
               [](S s) { return s.transport.qCondStar; }},
    Definition{keys::qconvStar, Unit::one,
               "scaled convective flux, imposed gradient (Eq. 32, 43-44 or 30)",
               [](S s) { return s.transport.qConvStar; }},
    Definition{keys::qcondStarFitted, Unit::one, "scaled conductive flux, fitted gradient",
               [](S s) { return s.transport.qCondStarFitted; }},
    Definition{keys::qconvStarFitted, Unit::one, "scaled convective flux, fitted gradient",
               [](S s) { return s.transport.qConvStarFitted; }},
    Definition{keys::fittedGradient, Unit::gradient, "gradient of the binned mean profile",
               [](S s) { return s.transport.fittedGradient; }},
    Definition{keys::Zc, Unit::one, "contact coordination number in the region (Eq. 33)",
               [](S s) { return s.transport.Zc; }},
    Definition{keys::Zb, Unit::one, "bridge coordination number in the region (Eq. 33)",
               [](S s) { return s.transport.Zb; }},
    Definition{keys::pcStar, Unit::one, "contact pressure p_c d_p/k_n (Eq. 28)",
               [](S s) { return s.pcStar; }},
    Definition{keys::pkStar, Unit::one, "kinetic pressure d_p/k_n", [](S s) { return s.pkStar; }},
    Definition{keys::sigmaxyStar, Unit::one, "shear stress sigma_xy d_p/k_n (Eq. 27)",
               [](S s) { return s.sigmaxyStar; }},
    Definition{keys::granularTemperatureStar, Unit::one, "granular temperature T/(gamma d_p)^2",
               [](S s) { return s.temperatureStar; }},
    Definition{keys::balanceRelError, Unit::one, "relative error of the {} balance",
               [](S s) { return s.transport.balanceRelError; }},
    Definition{keys::maxOverlapOverDiameter, Unit::one, "largest overlap / d_p",
               [](S s) { return s.maxOverlapStar; }},
    Definition{keys::capillaryForceStar, Unit::one,
               "mean capillary force of the pulling bridges / (rho_p d_p^4 gamma^2)",
               [](S s) { return s.capillaryForceStar; }},
    Definition{keys::pullingBridgesPerParticle, Unit::one, "bridges whose forces act, per particle",
               [](S s) { return s.pullingBridgesPerParticle; }},
};

std::string withQuantity(std::string text, std::string_view quantity) {
    if (const auto at = text.find("{}"); at != std::string::npos) text.replace(at, 2, quantity);
    return text;
}

}  // namespace

SeriesColumns::Layout SeriesColumns::of(const std::vector<const char*>& names,
                                        const Transport::Quantity& quantity) {
    Layout layout;
    for (const char* name : names) {
        const Definition* d = nullptr;
        for (const auto& candidate : definitions)
            if (std::string_view(candidate.name) == name) d = &candidate;
        if (!d) throw std::logic_error(std::string("SeriesColumns: no column ") + name);
        const std::string unit = d->unit == Unit::seconds ? "s"
                                 : d->unit == Unit::one   ? "1"
                                 : d->unit == Unit::flux  ? std::string(quantity.fluxUnit)
                                                          : std::string(quantity.gradientUnit);
        // The balance column carries the quantity's name: liquidBalanceRelError.
        const std::string column = d->name == std::string_view(keys::balanceRelError)
                                       ? std::string(quantity.name) + d->name
                                       : std::string(d->name);
        layout.add(column, unit, withQuantity(d->description, quantity.name), d->value);
    }
    return layout;
}

SeriesColumns::Layout SeriesColumns::shearFlow(const Transport::Quantity& quantity,
                                               bool bridgeForces) {
    using namespace keys;
    std::vector<const char*> names{time,
                                   strain,
                                   qcondX,
                                   qcondY,
                                   qcondZ,
                                   qconvX,
                                   qconvY,
                                   qconvZ,
                                   qcondStar,
                                   qconvStar,
                                   qcondStarFitted,
                                   qconvStarFitted,
                                   fittedGradient,
                                   Zc,
                                   Zb,
                                   pcStar,
                                   pkStar,
                                   sigmaxyStar,
                                   granularTemperatureStar,
                                   balanceRelError,
                                   maxOverlapOverDiameter};
    if (bridgeForces) names.insert(names.end(), {capillaryForceStar, pullingBridgesPerParticle});
    return of(names, quantity);
}

SeriesColumns::Layout SeriesColumns::staticBed(const Transport::Quantity& quantity) {
    using namespace keys;
    return of({time, qcondX, qcondY, qcondZ, qconvY, qcondStar, qconvStar, qcondStarFitted,
               fittedGradient, Zc, Zb, balanceRelError},
              quantity);
}

}  // namespace pendular::run
