// The transported scalars a run can carry, by the name of their case section: liquid, heat.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/CaseDictionary.hpp"
#include "run/Transport.hpp"

namespace pendular::run {

/// Explicit table of the transported scalars: one row per Transport class, giving the case
/// section that holds its keys (`liquid`, `heat`), the key of its model, the names of its
/// models, the shear-flow application that carries it, and the factory that reads it from the
/// case. ShearFlowRun carries the scalar its application names; StaticBedRun the one whose model
/// the case names. A new scalar is its Transport class and one row here.
class TransportRegistry {
public:
    using Factory = std::unique_ptr<Transport> (*)(const io::CaseDictionary&,
                                                   const Transport::Context&);
    struct Entry {
        std::string_view name;                     ///< the case section: liquid, heat
        std::string_view modelKey;                 ///< liquid.model, heat.model
        std::vector<std::string> (*modelNames)();  ///< the models' names, `none` first
        std::string_view shearApplication;         ///< shearFlowLiquid, shearFlowHeat
        Factory read;
    };

    static std::span<const Entry> entries();
    /// The entry of a scalar; std::invalid_argument listing the names if unknown.
    static const Entry& find(std::string_view name);
    /// "none, A, B1, B2 or C": the models of a scalar, for messages; without none: "A, B1, B2
    /// or C".
    static std::string modelList(const Entry& entry, bool withNone = true);
};

}  // namespace pendular::run
